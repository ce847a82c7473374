find_package(GTest REQUIRED)
include(GoogleTest)

# mps_add_gtest(NAME name SOURCES ... LIBS ... [LABELS ...] [THREADS 1 2])
# Registers the executable once per thread count, as <name>.t<N>, so that
# every test runs on 1 and 2 OpenMP threads.
function(mps_add_gtest)
  cmake_parse_arguments(T "" "NAME" "SOURCES;LIBS;LABELS;THREADS" ${ARGN})
  add_executable(${T_NAME} ${T_SOURCES})
  target_link_libraries(${T_NAME} PRIVATE ${T_LIBS} GTest::gtest GTest::gtest_main)
  target_compile_definitions(${T_NAME} PRIVATE MPS_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
  if(NOT T_THREADS)
    set(T_THREADS 1 2)
  endif()
  if(NOT T_LABELS)
    set(T_LABELS unit)
  endif()
  foreach(nt ${T_THREADS})
    add_test(NAME ${T_NAME}.t${nt} COMMAND ${T_NAME})
    set_tests_properties(${T_NAME}.t${nt} PROPERTIES
      ENVIRONMENT "OMP_NUM_THREADS=${nt};OMP_WAIT_POLICY=PASSIVE" LABELS "${T_LABELS}" TIMEOUT 900)
  endforeach()
endfunction()

foreach(dir unit neighbor setup io backend regression validation robustness fuzz app)
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${dir}/CMakeLists.txt)
    add_subdirectory(${dir})
  endif()
endforeach()
