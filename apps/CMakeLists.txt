add_executable(mps mps.cpp)
target_link_libraries(mps PRIVATE mps_app CLI11::CLI11)
set_target_properties(mps PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/bin)
