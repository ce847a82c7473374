# filled in by the io module
