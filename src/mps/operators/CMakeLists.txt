set(sources pnd.cpp explicit_forces.cpp advance.cpp collision.cpp free_surface.cpp
  curvature.cpp pressure_gradient.cpp particle_shifting.cpp
  free_fluid_momentum.cpp wall_penetration.cpp)
# scheme_constants.cpp (host only, g++): the radii, lattice n0 and lambda and C
# of kondo2007 that the operators and the PPE read, computed from kernels/.
add_library(mps_operators STATIC ${sources} scheme_constants.cpp)
mps_kernel_sources(${sources})
target_link_libraries(mps_operators PUBLIC mps_kernels mps_neighbor)
