# The MPI domain decomposition and the PETSc pressure solve (MPS_ENABLE_MPI).
add_library(mps_distributed STATIC orb_decomposition.cpp mpi_exchange.cpp petsc_solver.cpp)
target_link_libraries(mps_distributed PUBLIC mps_time MPI::MPI_CXX PkgConfig::PETSC)
target_compile_definitions(mps_distributed PUBLIC MPS_HAVE_MPI)
