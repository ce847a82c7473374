# One target per module; the dependency direction is
# exec <- core <- neighbor, kernels <- operators <- ppe <- time <- setup, io <- app.
foreach(module exec core neighbor kernels operators ppe time setup io app)
  add_subdirectory(${module})
endforeach()
