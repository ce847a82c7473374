#pragma once
// Geometry primitives of a case, as read from [[geometry.*]] tables.
#include <array>
#include <cstddef>
#include <vector>

#include "mps/exec/config.hpp"

namespace mps {

using Point3 = std::array<Real, 3>;  // the third entry is ignored in 2D

/// A box of fluid; particles on the lattice (k + 1/2) l0 that fall inside.
struct FluidBox {
  Point3 min{}, max{};
  Point3 velocity{};
};

/// A sphere (3D) or circle (2D) of fluid, on a lattice centred on center.
/// With semi_axes (every entry > 0) it is the ellipsoid (ellipse)
/// sum_d (x_d / a_d)^2 < 1 instead, on the same lattice; radius must then be
/// the largest semi-axis. All zero (the default): the sphere of radius.
struct FluidSphere {
  Point3 center{};
  Real radius = 0;
  Point3 velocity{};
  Point3 semi_axes{};
};

/// An open-top (or closed) container whose inner faces are min and max.
/// wall_layers of wall particles, then dummy_layers of dummy particles;
/// dummy_layers < 0 means "enough for the largest radius in use".
struct Container {
  Point3 min{}, max{};
  int wall_layers = 2;
  int dummy_layers = -1;
  bool open_top = true;
};

/// A solid block: wall particles, wrapped in dummy layers on its faces.
struct WallBox {
  Point3 min{}, max{};
  bool dummy = false;  ///< every particle dummy (a plain PND filler)
};

struct Geometry {
  std::vector<FluidBox> fluid_boxes;
  std::vector<FluidSphere> fluid_spheres;
  std::vector<Container> containers;
  std::vector<WallBox> wall_boxes;
  /// build_particles refuses (before allocating) a geometry with more particles.
  std::size_t max_particles = 200000000;
};

}  // namespace mps
