add_library(mps_app STATIC run_command.cpp run_summary.cpp info_command.cpp progress.cpp)
target_link_libraries(mps_app PUBLIC mps_time mps_setup mps_io spdlog::spdlog)
target_compile_definitions(mps_app PRIVATE MPS_VERSION="${PROJECT_VERSION}")
