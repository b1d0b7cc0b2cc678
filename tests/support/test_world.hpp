// World objects made of the tests' voxel solids (test_solids.hpp), for tests that build worlds in code.
#pragma once

#include <Eigen/Geometry>
#include <string>

#include "engine/world/world.hpp"
#include "tests/support/test_solids.hpp"

namespace apo::testing {

/// The object `name` with the polyhedron of `solid` at X_WB (no model, no file).
inline world::WorldObject world_object_of(const std::string& name, const VoxelSolid& solid,
                                          const Eigen::Isometry3d& X_WB) {
  world::WorldObject o;
  o.name = name;
  o.polyhedron = polyhedron_of(solid);
  o.X_WB = X_WB;
  return o;
}

}  // namespace apo::testing
