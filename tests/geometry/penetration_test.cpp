// Interpenetration depth (the diameter of the largest ball inside both solids): touching solids have
// none, overlaps within the tolerance are contact, a sunk, crossing or contained solid has the depth of
// its overlap. Random boxes are checked against an independent exact computation (the largest ball in the
// intersection of two boxes is a small linear program, solved here by enumerating its vertices).
#include "engine/geometry/penetration.hpp"

#include <gtest/gtest.h>

#include <Eigen/LU>
#include <random>

#include "tests/geometry/geometry_test_util.hpp"

namespace apo::geometry {
namespace {

using testing::VoxelSolid;

constexpr double kTolerance = 1e-3;

Eigen::Isometry3d translation(double x, double y, double z) {
  Eigen::Isometry3d X = Eigen::Isometry3d::Identity();
  X.translation() = Eigen::Vector3d(x, y, z);
  return X;
}

// The slab z in [-1, 0] cm and a 2 cm cube on it.
std::shared_ptr<const Polyhedron> slab() {
  return testing::polyhedron_of(VoxelSolid{}.fill(-3, 6, -3, 6, -1, 0));
}
std::shared_ptr<const Polyhedron> cube() {
  return testing::polyhedron_of(VoxelSolid{}.fill(0, 2, 0, 2, 0, 2));
}

//   ____
//  |cube|
//  ======  slab: the cube rests on it, under random rigid motions of both
TEST(Penetration, FaceOnFaceTouchingIsNotPenetration) {
  const auto s = slab(), c = cube();
  std::mt19937 rng(5);
  for (int trial = 0; trial < 10; ++trial) {
    const Eigen::Isometry3d X = testing::random_pose(rng, 1.0);
    const Penetration p = find_penetration(*c, X, *s, X, kTolerance);
    EXPECT_FALSE(p.penetrating);
    EXPECT_EQ(p.depth, 0.0);
    EXPECT_FALSE(penetrates(*c, X, *s, X, kTolerance));
  }
}

//  [B]          [B]
//     [A]   and    [A] one level down: cubes touching along an edge, and at a corner only
TEST(Penetration, EdgeAndVertexTouchingIsNotPenetration) {
  const auto a = cube();
  const auto edge = testing::polyhedron_of(VoxelSolid{}.fill(2, 4, 2, 4, 0, 2));
  const auto vertex = testing::polyhedron_of(VoxelSolid{}.fill(2, 4, 2, 4, 2, 4));
  std::mt19937 rng(7);
  for (int trial = 0; trial < 5; ++trial) {
    const Eigen::Isometry3d X = testing::random_pose(rng, 1.0);
    EXPECT_FALSE(find_penetration(*a, X, *edge, X, kTolerance).penetrating);
    EXPECT_FALSE(find_penetration(*a, X, *vertex, X, kTolerance).penetrating);
  }
  // A cube turned 45 degrees about y, standing on one edge on the slab.
  const auto s = slab();
  Eigen::Isometry3d X_on_edge = Eigen::Isometry3d::Identity();
  X_on_edge.linear() = Eigen::AngleAxisd(-std::numbers::pi / 4, Eigen::Vector3d::UnitY()).toRotationMatrix();
  EXPECT_FALSE(find_penetration(*a, X_on_edge, *s, Eigen::Isometry3d::Identity(), kTolerance).penetrating);
  // The same, 3 mm down: the overlap is a prism of 6 mm width and 3 mm height; its largest ball is
  // the inscribed circle of the right isosceles triangle with legs 3 sqrt(2) mm.
  const double leg = 0.003 * std::sqrt(2.0);
  const Penetration sunk = find_penetration(*a, translation(0, 0, -0.003) * X_on_edge, *s,
                                            Eigen::Isometry3d::Identity(), kTolerance);
  EXPECT_TRUE(sunk.penetrating);
  EXPECT_NEAR(sunk.depth, leg * (2.0 - std::sqrt(2.0)), 1e-7);
}

// The cube pressed into the slab: 0.5 mm is within the tolerance (contact), 2 and 4 mm are not.
TEST(Penetration, SunkCubeHasItsDepth) {
  const auto s = slab(), c = cube();
  std::mt19937 rng(6);
  for (double sink : {0.0005, 0.0009, 0.002, 0.004}) {
    const Eigen::Isometry3d X = testing::random_pose(rng, 1.0);
    const Penetration p = find_penetration(*c, X * translation(0, 0, -sink), *s, X, kTolerance);
    EXPECT_EQ(p.penetrating, sink > kTolerance) << sink;
    EXPECT_EQ(penetrates(*c, X * translation(0, 0, -sink), *s, X, kTolerance), sink > kTolerance) << sink;
    if (sink > kTolerance) {
      EXPECT_NEAR(p.depth, sink, 1e-7) << sink;
      EXPECT_NEAR((X.inverse() * p.p_W).z(), -0.5 * sink, 1e-6);  // the ball's centre mid-overlap
    }
  }
}

//     ___
//  __|   |__
// |__|   |__|  a square stick through a block's square hole, its sides on the hole's walls: touching
//    |___|     (and still contact 0.5 mm to the side, 2 mm deep into the wall 2 mm to the side)
TEST(Penetration, StickInAHoleTouchesItsWalls) {
  const auto block = testing::polyhedron_of(VoxelSolid{}.fill(0, 5, 0, 5, 0, 3).carve(2, 3, 2, 3, 0, 3));
  const auto stick = testing::polyhedron_of(VoxelSolid{}.fill(2, 3, 2, 3, -1, 5));
  std::mt19937 rng(11);
  for (int trial = 0; trial < 5; ++trial) {
    const Eigen::Isometry3d X = testing::random_pose(rng, 1.0);
    EXPECT_FALSE(find_penetration(*stick, X, *block, X, kTolerance).penetrating);
    EXPECT_FALSE(find_penetration(*block, X, *stick, X, kTolerance).penetrating);
    EXPECT_FALSE(find_penetration(*stick, X * translation(0.0005, 0, 0), *block, X, kTolerance).penetrating);
    const Penetration p = find_penetration(*stick, X * translation(0.002, 0, 0), *block, X, kTolerance);
    EXPECT_TRUE(p.penetrating);
    EXPECT_NEAR(p.depth, 0.002, 1e-7);
  }
}

// A stick crossing a plate sideways, no vertex of either inside the other: the overlap is a 1 cm cube.
TEST(Penetration, CrossingWithoutAVertexInsideHasTheCrossingsDepth) {
  const auto stick = testing::polyhedron_of(VoxelSolid{}.fill(-2, 4, 0, 1, 0, 1));
  const auto plate = testing::polyhedron_of(VoxelSolid{}.fill(0, 1, -2, 3, -1, 2));
  std::mt19937 rng(12);
  for (int trial = 0; trial < 5; ++trial) {
    const Eigen::Isometry3d X = testing::random_pose(rng, 1.0);
    const Penetration p = find_penetration(*stick, X, *plate, X, kTolerance);
    EXPECT_TRUE(p.penetrating);
    EXPECT_NEAR(p.depth, 0.01, 1e-7);
  }
}

// A small cube wholly inside a big one: no surfaces cross, yet the solids overlap by the small cube.
TEST(Penetration, ContainedSolidIsFound) {
  const auto big = testing::polyhedron_of(VoxelSolid{}.fill(0, 6, 0, 6, 0, 6));
  const auto small = testing::polyhedron_of(VoxelSolid{}.fill(2, 3, 2, 3, 2, 3));
  const Eigen::Isometry3d I = Eigen::Isometry3d::Identity();
  const Penetration p = find_penetration(*small, I, *big, I, kTolerance);
  EXPECT_TRUE(p.penetrating);
  EXPECT_NEAR(p.depth, 0.01, 1e-7);  // the small cube's edge
  EXPECT_TRUE(find_penetration(*big, I, *small, I, kTolerance).penetrating);
  EXPECT_FALSE(find_penetration(*small, translation(1.0, 0, 0), *big, I, kTolerance).penetrating);
  // Two copies of one solid at one pose overlap wholly.
  EXPECT_NEAR(find_penetration(*big, I, *big, I, kTolerance).depth, 0.06, 1e-7);
}

TEST(Penetration, NonPositiveToleranceIsRejected) {
  const auto c = cube();
  EXPECT_THROW(find_penetration(*c, Eigen::Isometry3d::Identity(), *c, Eigen::Isometry3d::Identity(), 0.0),
               std::invalid_argument);
}

// An oriented box: size s (metres) from its body origin, placed at X_WB.
struct Box {
  Eigen::Vector3d size;
  Eigen::Isometry3d X_WB;
  // The distance from p_W to the box's surface when inside, else a negative number.
  double clearance(const Eigen::Vector3d& p_W) const {
    const Eigen::Vector3d p = X_WB.inverse() * p_W;
    return std::min(p.minCoeff(), (size - p).minCoeff());
  }
};

// The radius of the largest ball in two boxes (negative when they do not meet): maximise r subject to
// a_i . c + r <= b_i for the twelve face planes, at a vertex of the feasible set, by enumeration.
double largest_common_ball(const Box& a, const Box& b) {
  std::vector<Eigen::Vector4d> rows;
  std::vector<double> rhs;
  for (const Box* box : {&a, &b}) {
    const Eigen::Matrix3d R = box->X_WB.linear();
    const Eigen::Vector3d t = box->X_WB.translation();
    for (int i = 0; i < 3; ++i) {
      rows.push_back(Eigen::Vector4d(-R(0, i), -R(1, i), -R(2, i), 1.0));
      rhs.push_back(-R.col(i).dot(t));
      rows.push_back(Eigen::Vector4d(R(0, i), R(1, i), R(2, i), 1.0));
      rhs.push_back(box->size[i] + R.col(i).dot(t));
    }
  }
  double best = -std::numeric_limits<double>::infinity();
  const int n = static_cast<int>(rows.size());
  for (int i = 0; i < n; ++i)
    for (int j = i + 1; j < n; ++j)
      for (int k = j + 1; k < n; ++k)
        for (int l = k + 1; l < n; ++l) {
          Eigen::Matrix4d M;
          M << rows[i].transpose(), rows[j].transpose(), rows[k].transpose(), rows[l].transpose();
          const Eigen::FullPivLU<Eigen::Matrix4d> lu(M);
          if (!lu.isInvertible()) continue;
          const Eigen::Vector4d x = lu.solve(Eigen::Vector4d(rhs[i], rhs[j], rhs[k], rhs[l]));
          bool feasible = true;
          for (int m = 0; m < n && feasible; ++m) feasible = rows[m].dot(x) <= rhs[m] + 1e-12;
          if (feasible) best = std::max(best, x[3]);
        }
  return best;
}

// Random boxes of 1 to 4 cm, in random poses that make them overlap by anything from nothing to a lot:
// the depth found is never more than the true one, its ball is really inside both, and an overlap
// clearly beyond the tolerance is always found (and found nearly in full).
TEST(Penetration, RandomBoxesAgreeWithTheLargestCommonBall) {
  std::mt19937 rng(2024);
  std::uniform_int_distribution<int> cells(1, 4);
  std::uniform_real_distribution<double> offset(-0.02, 0.02);
  int penetrating = 0, found_in_full = 0;
  for (int trial = 0; trial < 120; ++trial) {
    Box boxes[2];
    std::shared_ptr<const Polyhedron> solids[2];
    for (int k = 0; k < 2; ++k) {
      const int nx = cells(rng), ny = cells(rng), nz = cells(rng);
      solids[k] = testing::polyhedron_of(VoxelSolid{}.fill(0, nx, 0, ny, 0, nz));
      boxes[k].size = 0.01 * Eigen::Vector3d(nx, ny, nz);
      boxes[k].X_WB = testing::random_pose(rng, 0.0);
      // Centre each box near the origin, then move the second one a little.
      boxes[k].X_WB.translation() = -(boxes[k].X_WB.linear() * (0.5 * boxes[k].size));
    }
    boxes[1].X_WB.translation() += Eigen::Vector3d(offset(rng), offset(rng), offset(rng));
    const double truth = 2.0 * std::max(0.0, largest_common_ball(boxes[0], boxes[1]));
    const Penetration p = find_penetration(*solids[0], boxes[0].X_WB, *solids[1], boxes[1].X_WB, kTolerance);
    SCOPED_TRACE(::testing::Message() << "trial " << trial << " true depth " << truth);
    EXPECT_LE(p.depth, truth + 1e-9);
    if (p.penetrating) {
      EXPECT_GE(2.0 * std::min(boxes[0].clearance(p.p_W), boxes[1].clearance(p.p_W)), p.depth - 1e-9);
    } else {
      EXPECT_EQ(p.depth, 0.0);
    }
    if (truth > 1.5 * kTolerance) {
      ++penetrating;
      EXPECT_TRUE(p.penetrating);
      found_in_full += p.depth > 0.99 * truth;
    }
    if (truth <= kTolerance) {
      EXPECT_FALSE(p.penetrating);
    }
  }
  // Nearly all random overlaps are found to their full depth (97 of 104 when written).
  EXPECT_GT(penetrating, 40);
  EXPECT_GE(found_in_full, penetrating * 9 / 10) << found_in_full << " of " << penetrating;
}

// Moving the whole scene rigidly changes nothing.
TEST(Penetration, DepthIsInvariantUnderRigidMotion) {
  const auto block = testing::polyhedron_of(VoxelSolid{}.fill(0, 5, 0, 5, 0, 3).carve(2, 3, 2, 3, 1, 3));
  const auto stick = testing::polyhedron_of(VoxelSolid{}.fill(2, 3, 2, 3, 0, 5));
  std::mt19937 rng(13);
  const Eigen::Isometry3d X_WS =
      translation(0.003, 0.001, 0.0) *
      Eigen::Isometry3d(Eigen::AngleAxisd(0.1, Eigen::Vector3d(1, 2, 3).normalized()));
  const Penetration reference =
      find_penetration(*stick, X_WS, *block, Eigen::Isometry3d::Identity(), kTolerance);
  ASSERT_TRUE(reference.penetrating);
  for (int trial = 0; trial < 10; ++trial) {
    const Eigen::Isometry3d X = testing::random_pose(rng, 1.0);
    const Penetration p = find_penetration(*stick, X * X_WS, *block, X, kTolerance);
    EXPECT_TRUE(p.penetrating);
    EXPECT_NEAR(p.depth, reference.depth, 1e-6);
  }
}

}  // namespace
}  // namespace apo::geometry
