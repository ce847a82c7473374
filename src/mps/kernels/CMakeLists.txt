# Pure MPS_HD math, header only: host-testable, device-callable.
add_library(mps_kernels INTERFACE)
target_link_libraries(mps_kernels INTERFACE mps_core)
