# One target per module; the dependency direction is
# exec <- core <- neighbor, kernels <- operators <- ppe <- time <- setup, io <- app,
# and time <- distributed <- app with MPS_ENABLE_MPI.
foreach(module exec core neighbor kernels operators ppe time setup io)
  add_subdirectory(${module})
endforeach()
if(MPS_ENABLE_MPI)
  add_subdirectory(distributed)
endif()
add_subdirectory(app)
