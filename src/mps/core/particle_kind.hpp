#pragma once
#include <cstdint>

namespace mps {

/// Particle kinds, with the integer codes written to the output files.
/// Wall particles are PPE unknowns that do not move; dummy particles only
/// complete the particle number density of the wall.
enum class Kind : std::uint8_t { fluid = 0, wall = 1, dummy = 2 };

constexpr std::uint8_t kind_code(Kind k) {
  return static_cast<std::uint8_t>(k);
}

}  // namespace mps
