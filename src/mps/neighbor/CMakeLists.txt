# filled in by the neighbor module
