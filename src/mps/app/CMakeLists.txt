# filled in by the app module
