#pragma once
// The output directory of a run and its log: console and log.txt on rank 0,
// silent on the other ranks.
#include <memory>

#include <spdlog/logger.h>

#include "mps/app/run_command.hpp"
#include "mps/exec/space.hpp"
#include "mps/io/case.hpp"

namespace mps::app {

/// Creates the output directory and the logger, and writes
/// case_resolved.toml; throws CaseError naming the directory. Called only
/// once the input has been checked, so that a bad case never damages an
/// earlier run.
std::shared_ptr<spdlog::logger> open_output(const Case& c, const RunOptions& o,
                                            exec::Backend backend);

}  // namespace mps::app
