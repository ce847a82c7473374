# The layering is enforced by the include paths (mps_module_headers in the
# top-level CMakeLists.txt): a target sees only the headers of the modules it
# links. Each probe is a one-line source that links one module, as that
# module's own sources do, and includes one header. A "fail" probe includes a
# header of a higher layer, which that module does not link: building it must
# fail with "No such file" for exactly that header. A "pass" probe includes a
# header the module does link and must build, so that the others cannot pass
# for a reason of their own. Each test builds its probe target with
# cmake --build (about a second); RESOURCE_LOCK keeps them off each other.
# module:header:fail|pass
set(mps_layering_probes
  core:kernels/lattice.hpp:fail  # make_scheme_constants' old home
  kernels:operators/operators.hpp:fail
  kernels:neighbor/neighbor_search.hpp:fail
  operators:ppe/pcg.hpp:fail
  ppe:time/solver.hpp:fail
  setup:io/case.hpp:fail
  io:app/progress.hpp:fail
  time:app/progress.hpp:fail
  setup:time/solver.hpp:fail
  io:setup/geometry.hpp:pass)
if(MPS_ENABLE_MPI)
  list(APPEND mps_layering_probes time:distributed/mpi_exchange.hpp:fail)
endif()

foreach(probe IN LISTS mps_layering_probes)
  string(REPLACE ":" ";" fields ${probe})
  list(GET fields 0 module)
  list(GET fields 1 header)
  list(GET fields 2 expect)
  string(MAKE_C_IDENTIFIER "${module}_${header}" id)
  set(target layering_probe_${id})
  set(source ${CMAKE_CURRENT_BINARY_DIR}/${target}.cpp)
  file(CONFIGURE OUTPUT ${source} CONTENT "#include \"mps/${header}\"\n")
  add_library(${target} OBJECT EXCLUDE_FROM_ALL ${source})
  target_link_libraries(${target} PRIVATE mps_${module})
  set(name layering.${module}.${expect}.${header})
  add_test(NAME ${name}
    COMMAND ${CMAKE_COMMAND} --build ${PROJECT_BINARY_DIR} --target ${target} --config $<CONFIG>)
  set_tests_properties(${name} PROPERTIES LABELS "unit;layering" TIMEOUT 120
    RESOURCE_LOCK mps_build_tree)
  if(expect STREQUAL "fail")
    # g++: "mps/x/y.hpp: No such file or directory"; clang: "'mps/x/y.hpp' file not found"
    string(REPLACE "." "\\." pattern "mps/${header}")
    set_tests_properties(${name} PROPERTIES
      PASS_REGULAR_EXPRESSION "${pattern}'?:? (No such file|file not found)")
  endif()
endforeach()
