#include "mps/app/info_command.hpp"

#include <sstream>

#include "mps/app/distribution.hpp"
#include "mps/exec/config.hpp"
#include "mps/exec/space.hpp"

namespace mps::app {

std::string info_text() {
  std::ostringstream o;
  o << "mps " << MPS_VERSION << " (Moving Particle Semi-implicit)\n"
    << "precision:  " << (sizeof(Real) == 8 ? "double" : "single") << "\n"
    << "backends:   host" << (exec::cuda_compiled() ? ", cuda" : "") << "\n"
    << "host:       " << exec::host_description() << "\n"
    << "threads:    " << exec::host_threads() << " OpenMP thread(s)\n"
    << "gpu:        " << exec::cuda_device_description() << "\n"
    << "mpi:        " << distribution_description() << "\n";
  return o.str();
}

}  // namespace mps::app
