# filled in by the ppe module
