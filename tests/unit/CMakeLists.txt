# The exec, kernel, PPE and multigrid suites are parameterised over the
# backends of the build (tests/support/backends.hpp). Their launches live in
# *_launches.cpp, kernel sources that nvcc compiles in the CUDA build; the
# test bodies themselves stay g++ (nvcc rejects extended lambdas in them).
mps_kernel_sources(${CMAKE_CURRENT_SOURCE_DIR}/exec_launches.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/kernel_launches.cpp)
mps_add_gtest(NAME mps_kernel_tests SOURCES test_kernels.cpp kernel_launches.cpp
  LIBS mps_operators mps_neighbor mps_kernels)
mps_add_gtest(NAME mps_exec_tests SOURCES test_exec.cpp exec_launches.cpp LIBS mps_exec)
mps_add_gtest(NAME mps_solver_tests SOURCES test_solver_setup.cpp test_mirror_exchange.cpp
  test_free_surface.cpp test_particle_shifting.cpp test_wall_penetration.cpp
  LIBS mps_time mps_setup)
find_package(Eigen3 REQUIRED NO_MODULE)
mps_add_gtest(NAME mps_ppe_tests SOURCES test_ppe.cpp LIBS mps_ppe mps_operators mps_setup Eigen3::Eigen)
mps_add_gtest(NAME mps_multigrid_tests SOURCES test_multigrid.cpp LIBS mps_ppe mps_operators mps_setup mps_time Eigen3::Eigen)
