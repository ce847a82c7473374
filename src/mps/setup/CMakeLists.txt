# filled in by the setup module
