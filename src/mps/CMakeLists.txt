# One target per module, mps_<module>, that links exactly the modules its
# sources include and exposes only its own headers (mps_module_headers in the
# top-level CMakeLists.txt), so an include of a module it does not link fails
# to compile. The graph (docs/architecture.md draws it):
#   exec <- core <- kernels <- neighbor <- operators <- ppe <- time <- io <- app
#   kernels <- setup <- io
#   time <- distributed <- app            (MPS_ENABLE_MPI)
set(mps_modules exec core kernels neighbor operators ppe time setup io)
if(MPS_ENABLE_MPI)
  list(APPEND mps_modules distributed)
endif()
list(APPEND mps_modules app)
foreach(module ${mps_modules})
  add_subdirectory(${module})
  mps_module_headers(${module})
endforeach()
