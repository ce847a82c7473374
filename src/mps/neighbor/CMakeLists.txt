add_library(mps_neighbor STATIC neighbor_search.cpp)
mps_kernel_sources(${CMAKE_CURRENT_SOURCE_DIR}/neighbor_search.cpp)
# mps_kernels: neighbor_loop.hpp weighs each pair with kernels/weight.hpp.
target_link_libraries(mps_neighbor PUBLIC mps_kernels mps_core)
