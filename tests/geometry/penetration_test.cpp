// Interpenetration depth (the diameter of the largest ball inside both solids): touching solids have
// none, overlaps within the tolerance are contact, a sunk, crossing or contained solid has the depth of
// its overlap. Random boxes are checked against an independent exact computation (the largest ball in the
// intersection of two boxes is a small linear program, solved here by enumerating its vertices).
#include "engine/geometry/penetration.hpp"

#include <gtest/gtest.h>

#include <Eigen/LU>
#include <algorithm>
#include <limits>
#include <random>

#include "engine/geometry/angle.hpp"
#include "tests/support/test_solids.hpp"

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
  X_on_edge.linear() = Eigen::AngleAxisd(-kPi / 4, Eigen::Vector3d::UnitY()).toRotationMatrix();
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

// The distance (metres) from p_B to the surface of a voxel solid, brute force over its boundary squares,
// and whether p_B is inside (its cell filled): independent of the meshes.
struct VoxelClearance {
  const VoxelSolid& solid;
  std::vector<VoxelSolid::Square> squares = solid.boundary();
  bool inside(const Eigen::Vector3d& p_B) const {
    const Eigen::Vector3d c = p_B / solid.h;
    return solid.filled({static_cast<int>(std::floor(c.x())), static_cast<int>(std::floor(c.y())),
                         static_cast<int>(std::floor(c.z()))});
  }
  double operator()(const Eigen::Vector3d& p_B) const {
    const Eigen::Vector3d c = p_B / solid.h;
    double best = std::numeric_limits<double>::infinity();
    for (const auto& s : squares) {
      // The square: cell face on plane `axis` = cell + (sign > 0), spanning one cell in the other two.
      Eigen::Vector3d q;
      for (int i = 0; i < 3; ++i) {
        const double lo = s.cell[i], hi = s.cell[i] + 1.0;
        q[i] = i == s.axis ? (s.sign > 0 ? hi : lo) : std::clamp(c[i], lo, hi);
      }
      best = std::min(best, (c - q).norm());
    }
    return best * solid.h;
  }
};

// Random non-convex voxel solids (boxes with a notch and a slot cut) in random overlapping poses, against
// dense sampling of the overlap at 1 mm: the clearance is 1-Lipschitz, so the true depth lies between
// twice the best sample's clearance and that plus a sample spacing's diagonal. An overlap clearly beyond
// the tolerance is found nearly in full, and a depth found is a real ball inside both (overlaps within
// the tolerance: StaircaseInterfacesTouchWithoutPenetrating).
TEST(Penetration, RandomNonConvexSolidsAgreeWithDenseSampling) {
  std::mt19937 rng(2025);
  std::uniform_int_distribution<int> cell(0, 3);
  std::uniform_real_distribution<double> shift(-0.012, 0.012);
  constexpr double kSpacing = 0.001;
  const double slack = kSpacing * std::sqrt(3.0);  // twice the half diagonal of a sample cell
  int deep = 0;
  for (int trial = 0; trial < 24; ++trial) {
    VoxelSolid solids[2];
    std::shared_ptr<const Polyhedron> polyhedra[2];
    Eigen::Isometry3d X_WB[2];
    for (int k = 0; k < 2; ++k) {
      solids[k].fill(0, 4, 0, 3, 0, 3);
      const int x = cell(rng), y = cell(rng) % 3;
      solids[k].carve(x, x + 1, 0, 3, 1 + cell(rng) % 2, 3).carve(0, 4, y, y + 1, 2, 3);
      polyhedra[k] = testing::polyhedron_of(solids[k]);
      X_WB[k] = testing::random_pose(rng, 0.0);
      X_WB[k].translation() = -(X_WB[k].linear() * Eigen::Vector3d(0.02, 0.015, 0.015));
    }
    X_WB[1].translation() += Eigen::Vector3d(shift(rng), shift(rng), shift(rng));
    const VoxelClearance clearance[2] = {{solids[0]}, {solids[1]}};
    // The clearance of a point inside both, else a negative number.
    auto common = [&](const Eigen::Vector3d& p_W) {
      const Eigen::Vector3d p_0 = X_WB[0].inverse() * p_W, p_1 = X_WB[1].inverse() * p_W;
      if (!clearance[0].inside(p_0) || !clearance[1].inside(p_1)) return -1.0;
      return std::min(clearance[0](p_0), clearance[1](p_1));
    };
    // The best sample over the two world boxes' intersection.
    Eigen::AlignedBox3d box[2];
    for (int k = 0; k < 2; ++k)
      for (int c = 0; c < 8; ++c)
        box[k].extend(X_WB[k] * polyhedra[k]->box_B.corner(static_cast<Eigen::AlignedBox3d::CornerType>(c)));
    const Eigen::AlignedBox3d overlap = box[0].intersection(box[1]);
    double sampled = 0.0;
    if (!overlap.isEmpty())
      for (double x = overlap.min().x(); x <= overlap.max().x(); x += kSpacing)
        for (double y = overlap.min().y(); y <= overlap.max().y(); y += kSpacing)
          for (double z = overlap.min().z(); z <= overlap.max().z(); z += kSpacing) {
            sampled = std::max(sampled, common(Eigen::Vector3d(x, y, z)));
          }
    const double lower = 2.0 * sampled, upper = 2.0 * sampled + slack;
    const Penetration p = find_penetration(*polyhedra[0], X_WB[0], *polyhedra[1], X_WB[1], kTolerance);
    SCOPED_TRACE(::testing::Message()
                 << "trial " << trial << ": depth in [" << lower << ", " << upper << "], found " << p.depth);
    EXPECT_LE(p.depth, upper + 1e-9);
    if (lower > 1.5 * kTolerance) {
      ++deep;
      EXPECT_TRUE(p.penetrating);
      EXPECT_GE(p.depth, 0.9 * lower);
    }
    if (p.penetrating) {
      EXPECT_GE(2.0 * common(p.p_W), p.depth - 1e-9);
    }
  }
  EXPECT_GT(deep, 10) << "of 24";
}

//  +--+  +--+      a box of voxels cut in two along a random staircase (a height per column): the two
//  |B +--+  |      pieces touch over every step, under random rigid motions of the whole; pushed 2 mm
//  +--+  +--+      into each other they penetrate
//  |   A    |
//  +--------+
TEST(Penetration, StaircaseInterfacesTouchWithoutPenetrating) {
  std::mt19937 rng(2026);
  std::uniform_int_distribution<int> height(1, 3);
  for (int trial = 0; trial < 8; ++trial) {
    VoxelSolid a, b;
    for (int i = 0; i < 4; ++i)
      for (int j = 0; j < 4; ++j) {
        const int z = height(rng);
        a.fill(i, i + 1, j, j + 1, 0, z);
        b.fill(i, i + 1, j, j + 1, z, 4);
      }
    const auto pa = testing::polyhedron_of(a), pb = testing::polyhedron_of(b);
    const Eigen::Isometry3d X = testing::random_pose(rng, 1.0);
    SCOPED_TRACE(::testing::Message() << "trial " << trial);
    EXPECT_FALSE(find_penetration(*pa, X, *pb, X, kTolerance).penetrating);
    EXPECT_FALSE(find_penetration(*pb, X, *pa, X, kTolerance).penetrating);
    EXPECT_FALSE(find_penetration(*pb, X * translation(0, 0, -0.0005), *pa, X, kTolerance).penetrating);
    const Penetration pushed = find_penetration(*pb, X * translation(0, 0, -0.002), *pa, X, kTolerance);
    EXPECT_TRUE(pushed.penetrating);
    EXPECT_NEAR(pushed.depth, 0.002, 1e-6);
  }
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
