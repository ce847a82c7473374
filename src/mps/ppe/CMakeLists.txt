set(sources pcg.cpp pressure_system.cpp pressure_solver.cpp multigrid.cpp aggregation_grid.cpp)
add_library(mps_ppe STATIC ${sources} dense_cholesky.cpp)
mps_kernel_sources(${sources})
target_link_libraries(mps_ppe PUBLIC mps_operators mps_kernels mps_neighbor)
