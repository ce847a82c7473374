# Host-only I/O: case files, VTU/PVD frames, CSV stats, JSON summaries.
# Links mps_setup (a case holds the geometry primitives of setup/geometry.hpp)
# and mps_time (frames and checkpoints of a run: time/solver.hpp,
# time/domain_exchange.hpp).
# Compiled by g++ only: toml++, spdlog and fmt do not build under nvcc.
add_library(mps_io STATIC
  atomic_file.cpp
  case_schema.cpp
  case_reader.cpp
  case_writer.cpp
  case_doc.cpp
  toml_values.cpp
  vtu_writer.cpp
  vtu_reader.cpp
  pvd_collection.cpp
  stats_csv.cpp
  summary_json.cpp
  frame_writer.cpp
  checkpoint.cpp
  checkpoint_writer.cpp)
target_link_libraries(mps_io PUBLIC mps_time mps_setup mps_core tomlplusplus::tomlplusplus
                      spdlog::spdlog fmt::fmt nlohmann_json::nlohmann_json)
