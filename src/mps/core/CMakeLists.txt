add_library(mps_core STATIC particle_set.cpp)
mps_kernel_sources(particle_set.cpp)
target_link_libraries(mps_core PUBLIC mps_exec)
