#pragma once
#include <stdexcept>
#include <string>

namespace mps {

/// A geometry that cannot be turned into particles (overlaps, no fluid,
/// too many particles, degenerate primitives). The message says which
/// primitive and why.
class GeometryError : public std::runtime_error {
 public:
  explicit GeometryError(const std::string& what) : std::runtime_error(what) {}
};

}  // namespace mps
