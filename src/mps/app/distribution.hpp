#pragma once
// What a run needs from MPI and PETSc, without naming them: in a build
// without MPS_ENABLE_MPI every function here is the one-process case.
#include <memory>
#include <string>

#include "mps/core/particle_set.hpp"
#include "mps/io/case.hpp"
#include "mps/ppe/external_solver.hpp"
#include "mps/time/domain_exchange.hpp"

namespace mps::app {

/// MPI (through PETSc) for the life of the process; rank 0 alone logs to
/// the console. A no-op without MPS_ENABLE_MPI.
class ProcessSession {
 public:
  ProcessSession();
  ~ProcessSession();
  ProcessSession(const ProcessSession&) = delete;
  ProcessSession& operator=(const ProcessSession&) = delete;

 private:
  struct Impl;  ///< the PETSc session, in MPS_ENABLE_MPI builds
  std::unique_ptr<Impl> impl_;
};

/// "PETSc 3.18.5, 4 MPI ranks", or why there is no MPI (for mps info).
std::string distribution_description();

int process_rank();
int process_count();
bool mpi_available();

/// The largest of the codes every rank passes (collective; the code itself
/// on one process): so that all ranks stop together on bad input.
int agree_on(int code);

/// Ends every rank with code (MPI_Abort) when a run on several ranks hits
/// an error that only some of them see; returns code on one process.
int abort_all_if_distributed(int code);

/// The decomposition and the outside pressure solver of one run.
template <int D>
struct Distribution {
  std::unique_ptr<DomainExchange<D>> exchange;    ///< null: one process
  std::unique_ptr<ppe::ExternalSolver> external;  ///< null: our PCG

  /// Collective: this rank's share of all (the full set, read on rank 0
  /// only) into mine (host). Copies all into mine on one process.
  void distribute(const ParticleSet<D>& all, ParticleSet<D>& mine);
};

/// From ppe.solver and the number of processes; throws CaseError naming
/// the key when the case asks for what this build or process count cannot.
template <int D>
Distribution<D> make_distribution(const Case& c, const std::string& case_file);

}  // namespace mps::app
