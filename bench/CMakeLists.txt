# mps_bench: cost of the step, CG iterations and SpMV bandwidth on the
# dam-break cases (docs/performance.md). Host C++ only: it calls the
# libraries with Backend::host or Backend::cuda.
add_executable(mps_bench bench_solver.cpp)
target_link_libraries(mps_bench PRIVATE mps_time mps_setup mps_io nlohmann_json::nlohmann_json)
target_compile_definitions(mps_bench PRIVATE MPS_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
set_target_properties(mps_bench PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/bin)

# Smoke run (opt-in: the default test command excludes the bench label).
if(MPS_BUILD_TESTS)
  add_test(NAME bench.smoke
    COMMAND mps_bench --steps 2 --warmup-steps 2 --case-filter 2d_a20 --spmv-repeats 3
            --copy-mib 64 --copy-repeats 2 --json ${CMAKE_CURRENT_BINARY_DIR}/bench_smoke.json)
  set_tests_properties(bench.smoke PROPERTIES LABELS bench TIMEOUT 300)
endif()
