# filled in by the operators module
