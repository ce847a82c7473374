#pragma once
#include <string>

namespace mps::app {

/// Version, backends, precision, threads and GPU, as printed by `mps info`.
std::string info_text();

}  // namespace mps::app
