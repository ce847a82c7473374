set(sources pcg.cpp pressure_system.cpp pressure_solver.cpp multigrid.cpp aggregation_grid.cpp)
add_library(mps_ppe STATIC ${sources} dense_cholesky.cpp)
mps_kernel_sources(${sources})
target_link_libraries(mps_ppe PUBLIC mps_operators mps_kernels mps_neighbor)
# g++ vectorises the four partial sums of a float row (csr_row_sum) into
# 16-wide masked gathers, which made the single-precision smoother 1.5 times
# slower than four scalar loads per step on the CPU measured
# (docs/performance.md, "The pressure solve and the multigrid setup").
if(CMAKE_CXX_COMPILER_ID STREQUAL "GNU")
  set_source_files_properties(
    multigrid.cpp PROPERTIES COMPILE_OPTIONS
    "$<$<COMPILE_LANGUAGE:CXX>:-fno-tree-vectorize>;$<$<COMPILE_LANGUAGE:CUDA>:-Xcompiler=-fno-tree-vectorize>")
endif()
