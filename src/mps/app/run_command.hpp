#pragma once
#include <string>
#include <vector>

namespace mps::app {

struct RunOptions {
  std::string case_file;
  std::string out_dir;                 ///< overrides output.directory when set
  std::vector<std::string> overrides;  ///< --set key=value
  int threads = 0;                     ///< 0: OpenMP's default
  std::string backend = "host";
  std::string restart;  ///< checkpoint file to continue from
};

/// Exit codes of mps run.
enum ExitCode { kExitOk = 0, kExitBadInput = 2, kExitDiverged = 3, kExitInternal = 1 };

/// Runs a case; returns the process exit code.
int run_case(const RunOptions& options);

}  // namespace mps::app
