# MPI runs (label mpi; MPS_ENABLE_MPI builds only): scripts/test-mpi runs them.
# mpirun --oversubscribe starts up to 4 ranks on a 2-core machine, one
# OpenMP thread each; RUN_SERIAL keeps ctest -j from oversubscribing more.
set(mps_mpi_env
  "OMP_NUM_THREADS=1;OMP_WAIT_POLICY=PASSIVE;OMPI_ALLOW_RUN_AS_ROOT=1;OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1;OMPI_MCA_rmaps_base_oversubscribe=1")

add_executable(mps_mpi_tests test_distributed.cpp)
target_link_libraries(mps_mpi_tests PRIVATE mps_distributed mps_setup GTest::gtest)
foreach(np 1 2 4)
  add_test(NAME mps_mpi_tests.np${np}
    COMMAND ${MPIEXEC_EXECUTABLE} --oversubscribe ${MPIEXEC_NUMPROC_FLAG} ${np} ${MPIEXEC_PREFLAGS}
            $<TARGET_FILE:mps_mpi_tests> ${MPIEXEC_POSTFLAGS})
  set_tests_properties(mps_mpi_tests.np${np} PROPERTIES
    ENVIRONMENT "${mps_mpi_env}" LABELS mpi TIMEOUT 600 RUN_SERIAL TRUE)
endforeach()

# Whole runs on 1, 2 and 4 ranks against one process (check_distributed_run.sh
# and docs/distributed.md give the tolerances and why).
# name case l0 steps pos_tol p_tol
set(mps_mpi_runs
  "dam_break_2d_50_steps\;dam_break_2d\;0.0028575\;50\;1e-6\;1e-6"
  "dam_break_2d_300_steps\;dam_break_2d\;0.0028575\;300\;1e-3\;1e-2"
  "dam_break_3d_30_steps\;dam_break_3d\;0.005715\;30\;1e-6\;1e-6")
foreach(run ${mps_mpi_runs})
  list(GET run 0 name)
  list(GET run 1 case)
  list(GET run 2 l0)
  list(GET run 3 steps)
  list(GET run 4 pos_tol)
  list(GET run 5 p_tol)
  add_test(NAME mpi_${name}
    COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/check_distributed_run.sh $<TARGET_FILE:mps>
            ${MPIEXEC_EXECUTABLE} ${PROJECT_SOURCE_DIR}/cases/${case}.toml ${l0} ${steps}
            ${pos_tol} ${p_tol} ${CMAKE_CURRENT_BINARY_DIR}/${name} 2 4)
  set_tests_properties(mpi_${name} PROPERTIES
    ENVIRONMENT "${mps_mpi_env}" LABELS mpi TIMEOUT 900 RUN_SERIAL TRUE)
endforeach()

add_test(NAME mpi_exit_codes
  COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/check_exit_codes.sh $<TARGET_FILE:mps> ${MPIEXEC_EXECUTABLE}
          ${PROJECT_SOURCE_DIR}/tests/data ${CMAKE_CURRENT_BINARY_DIR}/exit_codes)
set_tests_properties(mpi_exit_codes PROPERTIES
  ENVIRONMENT "${mps_mpi_env}" LABELS mpi TIMEOUT 600 RUN_SERIAL TRUE)

add_test(NAME mpi_restart_on_other_ranks
  COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/check_restart.sh $<TARGET_FILE:mps> ${MPIEXEC_EXECUTABLE}
          ${PROJECT_SOURCE_DIR}/cases/dam_break_2d.toml 0.0028575
          ${CMAKE_CURRENT_BINARY_DIR}/restart)
set_tests_properties(mpi_restart_on_other_ranks PROPERTIES
  ENVIRONMENT "${mps_mpi_env}" LABELS mpi TIMEOUT 600 RUN_SERIAL TRUE)
