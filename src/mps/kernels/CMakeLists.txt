# filled in by the kernels module
