mps_add_gtest(NAME mps_kernel_tests SOURCES test_kernels.cpp LIBS mps_kernels)
mps_add_gtest(NAME mps_exec_tests SOURCES test_exec.cpp LIBS mps_exec)
mps_add_gtest(NAME mps_solver_tests SOURCES test_solver_setup.cpp LIBS mps_time mps_setup)
