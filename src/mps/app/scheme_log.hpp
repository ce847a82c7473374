#pragma once
// The start-up lines that say which scheme a run uses and what follows
// from it: lattice constants, surface tension, the speed limit.
#include <spdlog/logger.h>

#include "mps/io/case.hpp"
#include "mps/operators/scheme_constants.hpp"

namespace mps::app {

/// speed_limit_is_automatic: simulation.speed_limit was derived from the
/// geometry rather than given.
void log_scheme(spdlog::logger& log, const Case& c, int dim, const SchemeConstants& k,
                bool speed_limit_is_automatic);

}  // namespace mps::app
