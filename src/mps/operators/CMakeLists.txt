set(sources pnd.cpp explicit_forces.cpp advance.cpp collision.cpp free_surface.cpp
  pressure_gradient.cpp)
add_library(mps_operators STATIC ${sources})
mps_kernel_sources(${sources})
target_link_libraries(mps_operators PUBLIC mps_kernels mps_neighbor)
