// Interpenetration depth: touching faces have none; a sunk or crossing solid has the depth it reaches.
#include "engine/geometry/penetration.hpp"

#include <gtest/gtest.h>

#include <random>

#include "tests/geometry/geometry_test_util.hpp"

namespace apo::geometry {
namespace {

using testing::VoxelSolid;

TEST(Penetration, TouchingSolidsHaveNoDepth) {
  const auto slab = testing::polyhedron_of(VoxelSolid{}.fill(-3, 6, -3, 6, -1, 0));
  const auto cube = testing::polyhedron_of(VoxelSolid{}.fill(0, 2, 0, 2, 0, 2));
  std::mt19937 rng(5);
  for (int trial = 0; trial < 10; ++trial) {
    const Eigen::Isometry3d X = testing::random_pose(rng, 1.0);
    const Penetration p = find_penetration(*cube, X, *slab, X, 1e-3);
    EXPECT_FALSE(p.penetrating);
    EXPECT_LT(p.depth, 1e-9);
  }
}

TEST(Penetration, SunkCubeHasItsDepth) {
  const auto slab = testing::polyhedron_of(VoxelSolid{}.fill(-3, 6, -3, 6, -1, 0));
  const auto cube = testing::polyhedron_of(VoxelSolid{}.fill(0, 2, 0, 2, 0, 2));
  std::mt19937 rng(6);
  for (double sink : {0.0005, 0.002, 0.004}) {
    const Eigen::Isometry3d X = testing::random_pose(rng, 1.0);
    Eigen::Isometry3d down = Eigen::Isometry3d::Identity();
    down.translation().z() = -sink;
    const Penetration p = find_penetration(*cube, X * down, *slab, X, 1e-3);
    EXPECT_NEAR(p.depth, sink, 1e-9) << sink;
    EXPECT_EQ(p.penetrating, sink > 1e-3);
  }
}

}  // namespace
}  // namespace apo::geometry

namespace apo::geometry {
namespace {

// A small cube wholly inside a big one: no triangles cross, yet the solids overlap.
TEST(Penetration, ContainedSolidIsFound) {
  const auto big = testing::polyhedron_of(VoxelSolid{}.fill(0, 6, 0, 6, 0, 6));
  const auto small = testing::polyhedron_of(VoxelSolid{}.fill(2, 3, 2, 3, 2, 3));
  const Eigen::Isometry3d I = Eigen::Isometry3d::Identity();
  const Penetration p = find_penetration(*small, I, *big, I, 1e-3);
  EXPECT_TRUE(p.penetrating);
  EXPECT_NEAR(p.depth, 0.03, 1e-9);  // the small cube's corner (3, 3, 3) cm is 3 cm inside every face
  EXPECT_TRUE(find_penetration(*big, I, *small, I, 1e-3).penetrating);
  Eigen::Isometry3d away = I;
  away.translation().x() = 1.0;
  EXPECT_FALSE(find_penetration(*small, away, *big, I, 1e-3).penetrating);
}

}  // namespace
}  // namespace apo::geometry
