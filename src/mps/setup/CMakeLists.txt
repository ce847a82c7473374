# Host-only (g++ in every configuration): initial particles from primitives.
add_library(mps_setup STATIC particle_builder.cpp speed_limit.cpp lattice_shear_moduli.cpp)
target_link_libraries(mps_setup PUBLIC mps_core mps_kernels)
