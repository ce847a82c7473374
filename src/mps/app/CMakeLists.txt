add_library(mps_app STATIC run_command.cpp run_summary.cpp info_command.cpp progress.cpp render.cpp render_font.cpp)
find_package(PNG REQUIRED)
target_link_libraries(mps_app PUBLIC mps_time mps_setup mps_io spdlog::spdlog PRIVATE PNG::PNG)
target_compile_definitions(mps_app PRIVATE MPS_VERSION="${PROJECT_VERSION}")
