#pragma once
// Geometry shared by tests: water from the origin to water_max in an
// open-top container whose inner faces run from the origin to tank_max.
#include "mps/setup/geometry.hpp"

namespace mps::test {

inline Geometry water_in_tank(const Point3& water_max, const Point3& tank_max) {
  Geometry g;
  FluidBox water;
  water.max = water_max;
  g.fluid_boxes.push_back(water);
  Container tank;
  tank.max = tank_max;
  g.containers.push_back(tank);
  return g;
}

}  // namespace mps::test
