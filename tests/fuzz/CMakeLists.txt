# Fuzzing of the case reader (label fuzz, not in the default run). With clang
# the target is a libFuzzer binary; with other compilers fuzz_driver.cpp
# replays the corpus and random mutations of it. Both stop after
# MPS_FUZZ_SECONDS.
set(MPS_FUZZ_SECONDS 60 CACHE STRING "Wall-clock seconds of the fuzz test")
if(CMAKE_CXX_COMPILER_ID MATCHES "Clang")
  add_executable(fuzz_case_reader fuzz_case_reader.cpp)
  target_compile_options(fuzz_case_reader PRIVATE -fsanitize=fuzzer,address,undefined)
  target_link_options(fuzz_case_reader PRIVATE -fsanitize=fuzzer,address,undefined)
  set(fuzz_args -max_total_time=${MPS_FUZZ_SECONDS} -max_len=8192 -timeout=10)
else()
  add_executable(fuzz_case_reader fuzz_case_reader.cpp fuzz_driver.cpp)
  set(fuzz_args -max_total_time=${MPS_FUZZ_SECONDS})
endif()
target_link_libraries(fuzz_case_reader PRIVATE mps_io)
set(fuzz_dir ${CMAKE_CURRENT_BINARY_DIR}/fuzz_work)
file(MAKE_DIRECTORY ${fuzz_dir}/corpus)
add_test(NAME fuzz_case_reader
  COMMAND fuzz_case_reader ${fuzz_args} ${fuzz_dir}/corpus
    ${PROJECT_SOURCE_DIR}/tests/data/bad_cases ${PROJECT_SOURCE_DIR}/cases
    ${PROJECT_SOURCE_DIR}/tests/data/robustness
  WORKING_DIRECTORY ${fuzz_dir})
math(EXPR fuzz_timeout "${MPS_FUZZ_SECONDS} + 120")
set_tests_properties(fuzz_case_reader PROPERTIES LABELS fuzz TIMEOUT ${fuzz_timeout})
