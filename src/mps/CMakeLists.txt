# One target per module; the dependency direction is
# exec <- core <- neighbor, kernels <- operators <- ppe <- time <- setup, io <- app,
# and time <- dist <- app with MPS_ENABLE_MPI.
foreach(module exec core neighbor kernels operators ppe time setup io)
  add_subdirectory(${module})
endforeach()
if(MPS_ENABLE_MPI)
  add_subdirectory(dist)
endif()
add_subdirectory(app)
