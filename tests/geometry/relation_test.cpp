// Tests of engine/geometry/relation: the ten relations of Fig. 8 from the paper's figures, seeded random
// configurations of every relation checked against an independent computation (a brute-force linear
// programme for the DOF, a Fibonacci sphere of directions for the admissible region), invariants (DOF
// sum, rotation, order, duplicates, scale) and the tolerance (sets a hair from a special position).
#include "engine/geometry/relation.hpp"

#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <Eigen/SVD>
#include <algorithm>
#include <cmath>
#include <optional>
#include <random>
#include <stdexcept>
#include <vector>

#include "engine/geometry/angle.hpp"

namespace apo::geometry {
namespace {

using Eigen::Vector3d;
using Normals = std::vector<Vector3d>;

constexpr double kDeg = radians(1.0);

Relation relation_of(const Normals& normals, double tol = kDefaultAngleTolerance) {
  return classify(normals, tol).relation;
}

// ---------------------------------------------------------------------------------------------------
// The independent computation: the DOF triple straight from the definition, by a brute-force linear
// programme. Maintaining = 3 - rank N. Constraint i is an implicit equality iff max N_i . d over the
// polytope {N d >= 0, |d|_inf <= 1} is 0; that maximum is found by enumerating the polytope's vertices
// (every three of its planes). Constraining = rank of the implicit equalities; detaching = the rest.
// Exact arithmetic up to rounding: for configurations without tolerance effects.
int numeric_rank(const Normals& normals) {
  if (normals.empty()) return 0;
  Eigen::MatrixXd m(normals.size(), 3);
  for (std::size_t i = 0; i < normals.size(); ++i)
    m.row(static_cast<Eigen::Index>(i)) = normals[i].transpose();
  Eigen::JacobiSVD<Eigen::MatrixXd> svd(m);
  int rank = 0;
  for (Eigen::Index i = 0; i < svd.singularValues().size(); ++i) rank += svd.singularValues()[i] > 1e-7;
  return rank;
}

Dof reference_dof(const Normals& normals) {
  if (normals.empty()) return {3, 0, 0};
  // The half-spaces a . d >= b of the polytope.
  std::vector<Vector3d> a;
  std::vector<double> b;
  for (const auto& n : normals) a.push_back(n.normalized()), b.push_back(0.0);
  for (int j = 0; j < 3; ++j) {
    a.push_back(Vector3d::Unit(j)), b.push_back(-1.0);
    a.push_back(-Vector3d::Unit(j)), b.push_back(-1.0);
  }
  // Its vertices: feasible intersections of three planes.
  std::vector<Vector3d> vertices;
  for (std::size_t i = 0; i < a.size(); ++i) {
    for (std::size_t j = i + 1; j < a.size(); ++j) {
      for (std::size_t k = j + 1; k < a.size(); ++k) {
        Eigen::Matrix3d m;
        m << a[i].transpose(), a[j].transpose(), a[k].transpose();
        if (std::abs(m.determinant()) < 1e-9) continue;
        const Vector3d d = m.fullPivLu().solve(Vector3d(b[i], b[j], b[k]));
        bool feasible = true;
        for (std::size_t r = 0; r < a.size(); ++r) feasible = feasible && a[r].dot(d) >= b[r] - 1e-9;
        if (feasible) vertices.push_back(d);
      }
    }
  }
  Normals implicit;
  for (std::size_t i = 0; i < normals.size(); ++i) {
    double best = 0.0;
    for (const auto& v : vertices) best = std::max(best, a[i].dot(v));
    if (best < 1e-7) implicit.push_back(a[i]);
  }
  const int maintaining = 3 - numeric_rank(normals);
  const int constraining = numeric_rank(implicit);
  return {maintaining, 3 - maintaining - constraining, constraining};
}

// ---------------------------------------------------------------------------------------------------
// Random helpers, all from a seeded std::mt19937.
Vector3d random_unit(std::mt19937& rng) {
  std::normal_distribution<double> g;
  Vector3d v;
  do v = Vector3d(g(rng), g(rng), g(rng));
  while (v.norm() < 1e-3);
  return v.normalized();
}

Eigen::Matrix3d random_rotation(std::mt19937& rng) {
  std::normal_distribution<double> g;
  return Eigen::Quaterniond(g(rng), g(rng), g(rng), g(rng)).normalized().toRotationMatrix();
}

double uniform(std::mt19937& rng, double lo, double hi) {
  return std::uniform_real_distribution<double>(lo, hi)(rng);
}

// A rotation of `v` by `angle` about a random axis perpendicular to it.
Vector3d tilt(const Vector3d& v, double angle, std::mt19937& rng) {
  const Vector3d axis = v.cross(random_unit(rng)).normalized();
  return Eigen::AngleAxisd(angle, axis) * v;
}

// The unit vector at `angle` in the plane z = 0, lifted by `elevation` towards +z.
Vector3d polar(double angle, double elevation = 0.0) {
  return {std::cos(elevation) * std::cos(angle), std::cos(elevation) * std::sin(angle), std::sin(elevation)};
}

// Sorted random angles in [lo, hi] at least `gap` apart.
std::vector<double> spaced_angles(std::mt19937& rng, int count, double lo, double hi, double gap) {
  for (;;) {
    std::vector<double> angles;
    for (int i = 0; i < count; ++i) angles.push_back(uniform(rng, lo, hi));
    std::sort(angles.begin(), angles.end());
    bool ok = true;
    for (int i = 1; i < count; ++i) ok = ok && angles[i] - angles[i - 1] >= gap;
    if (ok) return angles;
  }
}

// A random configuration of the given relation, exactly in its special position, in a frame where the
// relation's plane (if any) is z = 0; the caller rotates it. Each draws from the general family of the
// relation, not only the paper's example.
Normals random_configuration(Relation relation, std::mt19937& rng) {
  std::uniform_int_distribution<int> extra(0, 2);
  Normals n;
  switch (relation) {
    case Relation::S:
      break;
    case Relation::A:  // one direction, possibly several patches
      n.assign(1 + extra(rng), Vector3d::UnitZ());
      break;
    case Relation::B:  // an opposite pair
      n = {Vector3d::UnitX(), -Vector3d::UnitX()};
      break;
    case Relation::C:  // 2 to 4 coplanar directions within an open half-plane (at most 150 degrees wide)
      for (double a : spaced_angles(rng, 2 + extra(rng), 0.0, 150.0 * kDeg, 12.0 * kDeg))
        n.push_back(polar(a));
      break;
    case Relation::D:  // an opposite pair and more coplanar directions strictly on one side
      n = {polar(0.0), polar(kPi)};
      for (double a : spaced_angles(rng, 1 + extra(rng), 15.0 * kDeg, 165.0 * kDeg, 12.0 * kDeg)) {
        n.push_back(polar(a));
      }
      break;
    case Relation::E: {  // coplanar directions positively spanning the plane (every gap below 150 degrees)
      for (;;) {
        n.clear();
        const auto angles = spaced_angles(rng, 3 + extra(rng), 0.0, 2.0 * kPi, 15.0 * kDeg);
        double gap = angles.front() + 2.0 * kPi - angles.back();
        for (std::size_t i = 1; i < angles.size(); ++i) gap = std::max(gap, angles[i] - angles[i - 1]);
        if (gap > 150.0 * kDeg) continue;
        for (double a : angles) n.push_back(polar(a));
        break;
      }
      break;
    }
    case Relation::F: {  // 3 directions in general position in an open hemisphere, plus interior ones
      // Well away from coplanar, so that the tolerance does not come into it.
      do {
        n.clear();
        const auto phases = spaced_angles(rng, 3, 0.0, 2.0 * kPi, 80.0 * kDeg);
        for (double p : phases) n.push_back(polar(p, uniform(rng, 25.0, 65.0) * kDeg));
      } while (std::abs(n[0].cross(n[1]).dot(n[2])) < 0.3);
      const int interior = extra(rng);
      for (int i = 0; i < interior; ++i) {
        n.push_back((uniform(rng, 0.3, 1) * n[0] + uniform(rng, 0.3, 1) * n[1] + uniform(rng, 0.3, 1) * n[2])
                        .normalized());
      }
      break;
    }
    case Relation::G: {  // an opposite pair +-z, and directions whose projections on z = 0 are in an open
                         // half-plane, lifted off it
      n = {Vector3d::UnitZ(), -Vector3d::UnitZ()};
      for (double a : spaced_angles(rng, 2 + extra(rng) / 2, 0.0, 120.0 * kDeg, 25.0 * kDeg)) {
        const double sign = uniform(rng, -1, 1) < 0 ? -1.0 : 1.0;
        n.push_back(polar(a, sign * uniform(rng, 15.0, 60.0) * kDeg));
      }
      break;
    }
    case Relation::H: {  // an E (positively spanning z = 0) and directions above it
      n = random_configuration(Relation::E, rng);
      const int above = 1 + extra(rng) / 2;
      for (int i = 0; i < above; ++i)
        n.push_back(polar(uniform(rng, 0, 2 * kPi), uniform(rng, 20, 90) * kDeg));
      break;
    }
    case Relation::I: {  // directions positively spanning space: a jittered tetrahedron, maybe one more
      const Normals tetra = {{1, 1, 1}, {1, -1, -1}, {-1, 1, -1}, {-1, -1, 1}};
      for (const auto& t : tetra) n.push_back(tilt(t.normalized(), uniform(rng, 0, 15) * kDeg, rng));
      if (extra(rng) == 2) n.push_back(random_unit(rng));
      break;
    }
  }
  return n;
}

Normals rotated(const Normals& normals, const Eigen::Matrix3d& r) {
  Normals out;
  for (const auto& n : normals) out.push_back(r * n);
  return out;
}

constexpr Relation kAll[] = {Relation::S, Relation::A, Relation::B, Relation::C, Relation::D,
                             Relation::E, Relation::F, Relation::G, Relation::H, Relation::I};

// ---------------------------------------------------------------------------------------------------
// The relations and their letters and triples.
TEST(Relation, LettersRoundTripAndTriplesAreThoseOfFigure8) {
  const char* letters = "SABCDEFGHI";
  const int triples[10][3] = {{3, 0, 0}, {2, 1, 0}, {2, 0, 1}, {1, 2, 0}, {1, 1, 1},
                              {1, 0, 2}, {0, 3, 0}, {0, 2, 1}, {0, 1, 2}, {0, 0, 3}};
  for (int i = 0; i < 10; ++i) {
    const Relation r = kAll[i];
    EXPECT_EQ(relation_letter(r), letters[i]);
    EXPECT_EQ(relation_from_letter(letters[i]), r);
    EXPECT_EQ(relation_dof(r), (Dof{triples[i][0], triples[i][1], triples[i][2]}));
    EXPECT_EQ(relation_of_dof(relation_dof(r)), r);
  }
  EXPECT_FALSE(relation_from_letter('J').has_value());
  EXPECT_FALSE(relation_from_letter('a').has_value());
  EXPECT_THROW(relation_of_dof({1, 1, 0}), std::invalid_argument);
}

// ---------------------------------------------------------------------------------------------------
// One test per relation, from the paper's figures.

// No contact at all.
TEST(Relation, NoContactIsS) {
  const Classification c = classify(Normals{});
  EXPECT_EQ(c.relation, Relation::S);
  EXPECT_EQ(c.dof, (Dof{3, 0, 0}));
  EXPECT_EQ(c.region.kind, RegionKind::kSphere);
  EXPECT_EQ(c.maintaining_basis_W.cols(), 3);
}

//   Fig. 3: a box on a table, several patches with one normal.
//     +-----+
//     | box |
//   ==+==+==+== table, N = +z at every patch
TEST(Relation, PatchesWithOneDirectionAreA) {
  const Classification c = classify(Normals{{0, 0, 1}, {0, 0, 2}, {0, 0, 1}});
  EXPECT_EQ(c.relation, Relation::A);
  EXPECT_EQ(c.dof, (Dof{2, 1, 0}));
  EXPECT_EQ(c.directions_W.size(), 1u);
  EXPECT_EQ(c.group_of_input, (std::vector<int>{0, 0, 0}));
  EXPECT_EQ(c.region.kind, RegionKind::kHemisphere);
  EXPECT_NEAR(c.region.normal_W.z(), 1.0, 1e-12);
  EXPECT_NEAR(c.detaching_basis_W.col(0).z(), 1.0, 1e-12);
}

//   Fig. 4(b): a plate between two parallel walls.
//   |>  plate  <|   N = +x and -x
TEST(Relation, OppositePairIsB) {
  const Classification c = classify(Normals{{1, 0, 0}, {-1, 0, 0}});
  EXPECT_EQ(c.relation, Relation::B);
  EXPECT_EQ(c.region.kind, RegionKind::kGreatCircle);
  EXPECT_NEAR(std::abs(c.region.normal_W.x()), 1.0, 1e-12);
  EXPECT_EQ(c.maintaining_basis_W.cols(), 2);
  EXPECT_EQ(c.detaching_basis_W.cols(), 0);
}

//   Fig. 4(a): a block in the corner of a wall and the floor.
//   |
//   |[blk]     N = +x (wall), +z (floor)
//   +======
TEST(Relation, TwoIndependentDirectionsAreC) {
  const Classification c = classify(Normals{{1, 0, 0}, {0, 0, 1}});
  EXPECT_EQ(c.relation, Relation::C);
  EXPECT_EQ(c.region.kind, RegionKind::kBiangle);
  EXPECT_NEAR(std::abs(c.region.axis_W.y()), 1.0, 1e-12);  // the maintaining line is the corner's edge
  ASSERT_EQ(c.region.arc.size(), 3u);
  // With the normals at 90 degrees the pure detaching arc is the quarter circle from +z to +x.
  const Vector3d s = c.region.arc.front(), e = c.region.arc.back();
  EXPECT_TRUE((s - Vector3d::UnitX()).norm() < 1e-9 || (s - Vector3d::UnitZ()).norm() < 1e-9);
  EXPECT_TRUE((e - Vector3d::UnitX()).norm() < 1e-9 || (e - Vector3d::UnitZ()).norm() < 1e-9);
  EXPECT_NEAR(c.region.arc[1].dot(Vector3d(1, 0, 1).normalized()), 1.0, 1e-9);
}

//   Fig. 5(d): a block in a slot on the floor.
//   |[blk]|    N = +x, -x (slot walls), +z (floor)
//   +=====+
TEST(Relation, OppositePairAndThirdCoplanarIsD) {
  const Classification c = classify(Normals{{1, 0, 0}, {-1, 0, 0}, {0, 0, 1}});
  EXPECT_EQ(c.relation, Relation::D);
  EXPECT_EQ(c.dof, (Dof{1, 1, 1}));
  EXPECT_EQ(c.region.kind, RegionKind::kHalfCircle);
  EXPECT_NEAR(std::abs(c.region.axis_W.y()), 1.0, 1e-12);
  EXPECT_NEAR(c.region.normal_W.z(), 1.0, 1e-12);  // the pure detaching direction is up
}

//   Fig. 5(c): three coplanar normals 120 degrees apart (a triangular stick in a triangular hole).
//        N2
//         \   N1 ->      all in z = 0, every gap below 180 degrees
//         /
//        N3
TEST(Relation, ThreeCoplanarNormalsSpanningPlaneIsE) {
  const Classification c = classify(Normals{polar(0), polar(2 * kPi / 3), polar(4 * kPi / 3)});
  EXPECT_EQ(c.relation, Relation::E);
  EXPECT_EQ(c.dof, (Dof{1, 0, 2}));
  EXPECT_EQ(c.region.kind, RegionKind::kPolePair);
  EXPECT_NEAR(std::abs(c.region.axis_W.z()), 1.0, 1e-12);
}

//   III.B.5(3): a square stick in a square through hole; four coplanar normals in two opposite pairs.
//   +-------+
//   | +---+ |   N = +x, -x, +y, -y
//   | |stk| |
//   | +---+ |
//   +-------+
TEST(Relation, TwoOppositePairsInOnePlaneAreE) {
  EXPECT_EQ(relation_of(Normals{{1, 0, 0}, {-1, 0, 0}, {0, 1, 0}, {0, -1, 0}}), Relation::E);
}

//   Fig. 5(a): a block in the corner of a room: three independent normals.
TEST(Relation, ThreeIndependentNormalsAreF) {
  const Classification c = classify(Normals{{1, 0, 0}, {0, 1, 0}, {0, 0, 1}});
  EXPECT_EQ(c.relation, Relation::F);
  EXPECT_EQ(c.region.kind, RegionKind::kTriangle);
  ASSERT_EQ(c.region.arc.size(), 3u);  // the octant's three edges
  for (const auto& v : c.region.arc) EXPECT_NEAR(v.cwiseAbs().maxCoeff(), 1.0, 1e-9);
}

//   Fig. 7(a): a fourth constraint plane cutting a corner off the triangle leaves a tetra-angular region,
//   which the paper counts as F.
TEST(Relation, TetraAngularRegionIsF) {
  const Classification c =
      classify(Normals{{1, 0, 0}, {0, 1, 0}, {0, 0, 1}, Vector3d(1, 1, -0.5).normalized()});
  EXPECT_EQ(c.relation, Relation::F);
  EXPECT_EQ(c.region.arc.size(), 4u);
}

//   Fig. 6: a fourth constraint whose detaching hemisphere holds the whole triangle changes nothing.
TEST(Relation, FourthNormalAdmittingTheWholeTriangleLeavesF) {
  const Classification c = classify(Normals{{1, 0, 0}, {0, 1, 0}, {0, 0, 1}, Vector3d(1, 1, 1).normalized()});
  EXPECT_EQ(c.relation, Relation::F);
  EXPECT_EQ(c.region.arc.size(), 3u);
}

//   Fig. 7(b): a block in a slot (walls +x, -x) against a back wall (+y) on the floor (+z): the region is
//   the arc from +y to +z.
TEST(Relation, TriangleAndOppositeOfAnEdgeIsG) {
  const Classification c = classify(Normals{{1, 0, 0}, {0, 1, 0}, {0, 0, 1}, {-1, 0, 0}});
  EXPECT_EQ(c.relation, Relation::G);
  EXPECT_EQ(c.dof, (Dof{0, 2, 1}));
  EXPECT_EQ(c.region.kind, RegionKind::kArc);
  ASSERT_EQ(c.region.arc.size(), 3u);
  const Vector3d s = c.region.arc.front(), e = c.region.arc.back();
  EXPECT_NEAR(s.dot(e), 0.0, 1e-9);
  EXPECT_NEAR(std::abs(s.y()) + std::abs(s.z()), 1.0, 1e-9);
  EXPECT_NEAR(c.region.arc[1].dot(Vector3d(0, 1, 1).normalized()), 1.0, 1e-9);
}

//   Fig. 7(c): a fourth normal coplanar with two others, the triangle on its prohibited side: only the
//   vertex +z is left (a peg in a blind triangular hole).
TEST(Relation, FourthNormalThroughAVertexWithTriangleProhibitedIsH) {
  const Classification c =
      classify(Normals{{1, 0, 0}, {0, 1, 0}, {0, 0, 1}, Vector3d(-1, -1, 0).normalized()});
  EXPECT_EQ(c.relation, Relation::H);
  EXPECT_EQ(c.dof, (Dof{0, 1, 2}));
  EXPECT_EQ(c.region.kind, RegionKind::kPole);
  EXPECT_NEAR(c.region.axis_W.z(), 1.0, 1e-9);
}

//   A square peg at the bottom of a blind square hole: four walls and the floor.
TEST(Relation, PegInBlindSquareHoleIsH) {
  const Classification c = classify(Normals{{1, 0, 0}, {-1, 0, 0}, {0, 1, 0}, {0, -1, 0}, {0, 0, 1}});
  EXPECT_EQ(c.relation, Relation::H);
  EXPECT_NEAR(c.region.axis_W.z(), 1.0, 1e-9);
}

//   Fig. 6 (prohibited side): normals positively spanning space leave no admissible direction.
TEST(Relation, NormalsPositivelySpanningSpaceAreI) {
  const Classification c =
      classify(Normals{{1, 0, 0}, {0, 1, 0}, {0, 0, 1}, Vector3d(-1, -1, -1).normalized()});
  EXPECT_EQ(c.relation, Relation::I);
  EXPECT_EQ(c.dof, (Dof{0, 0, 3}));
  EXPECT_EQ(c.region.kind, RegionKind::kEmpty);
}

//   III.B.5(2b): the biangular region and a fourth coplanar normal give C, D or E.
TEST(Relation, BiangularRegionAndFourthCoplanarNormalGivesCDOrE) {
  const Normals c3 = {polar(0), polar(40 * kDeg), polar(80 * kDeg)};
  auto with = [&](double angle) {
    Normals n = c3;
    n.push_back(polar(angle));
    return relation_of(n);
  };
  EXPECT_EQ(with(120 * kDeg), Relation::C);  // still in an open half-plane
  EXPECT_EQ(with(180 * kDeg), Relation::D);  // opposite of the first
  EXPECT_EQ(with(220 * kDeg), Relation::E);  // now spanning the plane
}

// ---------------------------------------------------------------------------------------------------
// Seeded random configurations of every relation against the independent computation.

TEST(Relation, RandomConfigurationsOfEveryRelationMatchTheLinearProgramme) {
  std::mt19937 rng(20260613);
  for (const Relation expected : kAll) {
    for (int trial = 0; trial < 60; ++trial) {
      const Normals n = rotated(random_configuration(expected, rng), random_rotation(rng));
      const Dof reference = reference_dof(n);
      ASSERT_EQ(relation_of_dof(reference), expected) << "generator broken for " << relation_letter(expected);
      const Classification c = classify(n);
      EXPECT_EQ(c.relation, expected) << relation_letter(expected) << " trial " << trial;
      EXPECT_EQ(c.dof, reference);
    }
  }
}

TEST(Relation, RandomGeneralNormalsMatchTheLinearProgramme) {
  std::mt19937 rng(7);
  int seen[10] = {};
  for (int trial = 0; trial < 400; ++trial) {
    Normals n(std::uniform_int_distribution<int>(0, 6)(rng));
    for (auto& v : n) v = random_unit(rng);
    // A tiny tolerance: random directions are in general position, the exact answer is wanted.
    const Classification c = classify(n, 1e-7);
    EXPECT_EQ(c.dof, reference_dof(n)) << "trial " << trial;
    ++seen[static_cast<int>(c.relation)];
  }
  // General positions reach S, A, C, F and I.
  for (Relation r : {Relation::S, Relation::A, Relation::C, Relation::F, Relation::I}) {
    EXPECT_GT(seen[static_cast<int>(r)], 0) << relation_letter(r);
  }
}

// The admissible region against a Fibonacci sphere of directions: every point of the region returned is
// admissible, and every direction admissible within a small slack lies on or near the region (for the
// full-dimensional regions A, C and F: exactly the admissible directions are inside).
std::vector<Vector3d> fibonacci_sphere(int count) {
  std::vector<Vector3d> points;
  const double golden = kPi * (3.0 - std::sqrt(5.0));
  for (int i = 0; i < count; ++i) {
    const double z = 1.0 - (2.0 * i + 1.0) / count;
    const double r = std::sqrt(1.0 - z * z);
    points.emplace_back(r * std::cos(golden * i), r * std::sin(golden * i), z);
  }
  return points;
}

// Dense points of a lower-dimensional region.
std::vector<Vector3d> region_points(const AdmissibleRegion& region) {
  std::vector<Vector3d> pts;
  auto great_arc = [&](const Vector3d& from, const Vector3d& to) {
    const double angle = std::acos(std::clamp(from.dot(to), -1.0, 1.0));
    const Vector3d ortho = (to - from.dot(to) * from).normalized();
    for (int i = 0; i <= 200; ++i) {
      const double t = angle * i / 200.0;
      pts.push_back(std::cos(t) * from + std::sin(t) * ortho);
    }
  };
  switch (region.kind) {
    case RegionKind::kPole:
      pts.push_back(region.axis_W);
      break;
    case RegionKind::kPolePair:
      pts = {region.axis_W, -region.axis_W};
      break;
    case RegionKind::kGreatCircle: {
      const Vector3d e1 = region.normal_W.unitOrthogonal(), e2 = region.normal_W.cross(e1);
      for (int i = 0; i < 400; ++i)
        pts.push_back(std::cos(i * kPi / 200) * e1 + std::sin(i * kPi / 200) * e2);
      break;
    }
    case RegionKind::kHalfCircle:
      great_arc(region.axis_W, region.normal_W);
      great_arc(region.normal_W, -region.axis_W);
      break;
    case RegionKind::kArc:
      great_arc(region.arc[0], region.arc[1]);
      great_arc(region.arc[1], region.arc[2]);
      break;
    default:
      break;
  }
  return pts;
}

// Whether `s` is inside a full-dimensional region; nullopt when too near its boundary to tell.
std::optional<bool> inside_full_region(const Classification& c, const Vector3d& s) {
  constexpr double kMargin = 1e-3;
  std::vector<double> sides;  // s . (inward normal of each edge)
  if (c.region.kind == RegionKind::kHemisphere) {
    sides.push_back(s.dot(c.region.normal_W));
  } else if (c.region.kind == RegionKind::kBiangle) {
    const Vector3d& a = c.region.axis_W;
    const Vector3d start = c.region.arc.front(), end = c.region.arc.back(), mid = c.region.arc[1];
    // The crescent is bounded by the half planes through the axis and each end, on the middle's side.
    for (const Vector3d& edge : {start, end}) {
      Vector3d inward = a.cross(edge);
      if (inward.dot(mid) < 0) inward = -inward;
      sides.push_back(s.dot(inward));
    }
  } else if (c.region.kind == RegionKind::kTriangle) {
    const auto& v = c.region.arc;
    Vector3d center = Vector3d::Zero();
    for (const auto& p : v) center += p;
    for (std::size_t k = 0; k < v.size(); ++k) {
      Vector3d inward = v[k].cross(v[(k + 1) % v.size()]);
      if (inward.dot(center) < 0) inward = -inward;
      sides.push_back(s.dot(inward.normalized()));
    }
  }
  bool inside = true;
  for (double side : sides) {
    if (std::abs(side) < kMargin) return std::nullopt;
    inside = inside && side > 0;
  }
  return inside;
}

TEST(Relation, AdmissibleRegionMatchesFibonacciSphereSampling) {
  std::mt19937 rng(1994);
  const auto sphere = fibonacci_sphere(20000);
  const double slack = std::sin(0.5 * kDeg);
  for (const Relation expected : kAll) {
    for (int trial = 0; trial < 8; ++trial) {
      const Normals n = rotated(random_configuration(expected, rng), random_rotation(rng));
      const Classification c = classify(n);
      ASSERT_EQ(c.relation, expected);
      auto min_dot = [&](const Vector3d& s) {
        double worst = 1.0;
        for (const auto& m : n) worst = std::min(worst, m.normalized().dot(s));
        return worst;
      };
      const bool full = c.region.kind == RegionKind::kSphere || c.region.kind == RegionKind::kHemisphere ||
                        c.region.kind == RegionKind::kBiangle || c.region.kind == RegionKind::kTriangle;
      if (full) {
        // Inside the region exactly when admissible, away from the boundary.
        for (const auto& s : sphere) {
          const double worst = min_dot(s);
          if (std::abs(worst) < 1e-3) continue;
          if (c.region.kind == RegionKind::kSphere) continue;
          const auto inside = inside_full_region(c, s);
          if (!inside) continue;
          ASSERT_EQ(*inside, worst > 0) << relation_letter(expected) << " trial " << trial;
        }
        for (const auto& v : c.region.arc) EXPECT_GE(min_dot(v), -1e-9);
        continue;
      }
      // A thin region: its points are admissible, and what is admissible with a slack is near it.
      const auto pts = region_points(c.region);
      for (const auto& p : pts) ASSERT_GE(min_dot(p), -1e-9) << relation_letter(expected);
      int near_admissible = 0;
      for (const auto& s : sphere) {
        if (min_dot(s) < -slack) continue;
        ++near_admissible;
        double closest = -1.0;
        for (const auto& p : pts) closest = std::max(closest, s.dot(p));
        ASSERT_GT(closest, std::cos(6.0 * kDeg)) << relation_letter(expected) << " trial " << trial;
      }
      if (expected == Relation::I) {
        EXPECT_EQ(near_admissible, 0);
      }
    }
  }
}

// ---------------------------------------------------------------------------------------------------
// Invariants.

void expect_orthonormal_columns(const Eigen::Matrix3Xd& m) {
  if (m.cols() == 0) return;
  EXPECT_TRUE((m.transpose() * m).isApprox(Eigen::MatrixXd::Identity(m.cols(), m.cols()), 1e-9));
}

TEST(Relation, DofSumsToThreeAndBasesMatchIt) {
  std::mt19937 rng(11);
  for (const Relation r : kAll) {
    for (int trial = 0; trial < 20; ++trial) {
      const Normals n = rotated(random_configuration(r, rng), random_rotation(rng));
      const Classification c = classify(n);
      EXPECT_EQ(c.dof.maintaining + c.dof.detaching + c.dof.constraining, 3);
      ASSERT_EQ(c.maintaining_basis_W.cols(), c.dof.maintaining);
      ASSERT_EQ(c.detaching_basis_W.cols(), c.dof.detaching);
      expect_orthonormal_columns(c.maintaining_basis_W);
      expect_orthonormal_columns(c.detaching_basis_W);
      // Maintaining directions keep every contact; detaching ones are orthogonal to them.
      const Eigen::Matrix3Xd maintaining = c.maintaining_basis_W, detaching = c.detaching_basis_W;
      for (const auto& m : n) {
        if (maintaining.cols() > 0) {
          EXPECT_LT((m.transpose() * maintaining).cwiseAbs().maxCoeff(), 1e-9);
        }
      }
      if (maintaining.cols() > 0 && detaching.cols() > 0) {
        EXPECT_LT((maintaining.transpose() * detaching).cwiseAbs().maxCoeff(), 1e-9);
      }
      // Every input belongs to a group within the tolerance of it.
      ASSERT_EQ(c.group_of_input.size(), n.size());
      for (std::size_t i = 0; i < n.size(); ++i) {
        EXPECT_GE(n[i].normalized().dot(c.directions_W[c.group_of_input[i]]),
                  std::cos(kDefaultAngleTolerance));
      }
    }
  }
}

TEST(Relation, RotationOrderDuplicatesAndScaleChangeNothing) {
  std::mt19937 rng(42);
  for (const Relation r : kAll) {
    for (int trial = 0; trial < 30; ++trial) {
      const Normals n = rotated(random_configuration(r, rng), random_rotation(rng));
      const Relation base = relation_of(n);
      EXPECT_EQ(relation_of(rotated(n, random_rotation(rng))), base);
      Normals shuffled = n;
      std::shuffle(shuffled.begin(), shuffled.end(), rng);
      EXPECT_EQ(relation_of(shuffled), base);
      Normals doubled = n;
      for (const auto& m : n) doubled.push_back(uniform(rng, 0.1, 10.0) * m);
      std::shuffle(doubled.begin(), doubled.end(), rng);
      EXPECT_EQ(relation_of(doubled), base);
      if (!n.empty()) {
        const Classification c = classify(doubled);
        EXPECT_EQ(c.directions_W.size(), classify(n).directions_W.size());
      }
    }
  }
}

// ---------------------------------------------------------------------------------------------------
// The tolerance: sets a hair from a special position count as that position.

TEST(Relation, EveryRelationSurvivesHalfDegreeNoise) {
  std::mt19937 rng(5);
  for (const Relation r : kAll) {
    for (int trial = 0; trial < 60; ++trial) {
      Normals n = random_configuration(r, rng);
      for (auto& m : n) m = tilt(m, uniform(rng, 0, 0.5) * kDeg, rng);
      EXPECT_EQ(relation_of(rotated(n, random_rotation(rng))), r) << relation_letter(r) << " trial " << trial;
    }
  }
}

TEST(Relation, NormalsHalfADegreeFromCoplanarAreCoplanar) {
  // Three normals spanning z = 0, one lifted half a degree: still E, not F.
  Normals n = {polar(0), polar(2 * kPi / 3), polar(4 * kPi / 3, 0.5 * kDeg)};
  EXPECT_EQ(relation_of(n), Relation::E);
  // With a tolerance smaller than the lift the exact answer returns: three independent normals, F.
  EXPECT_EQ(relation_of(n, 0.1 * kDeg), Relation::F);
}

TEST(Relation, NearOppositesWithinToleranceAreB) {
  EXPECT_EQ(relation_of(Normals{polar(0), polar(kPi + 1.5 * kDeg)}), Relation::B);
  EXPECT_EQ(relation_of(Normals{polar(0), polar(kPi - 1.5 * kDeg, 1.0 * kDeg)}), Relation::B);
  // Beyond the tolerance, the pair is a (thin) biangle.
  EXPECT_EQ(relation_of(Normals{polar(0), polar(kPi + 3 * kDeg)}), Relation::C);
}

TEST(Relation, NearDuplicatesWithinToleranceAreOneGroup) {
  const Classification c = classify(Normals{polar(0), polar(1.5 * kDeg), polar(0, -1 * kDeg)});
  EXPECT_EQ(c.relation, Relation::A);
  EXPECT_EQ(c.directions_W.size(), 1u);
  EXPECT_EQ(relation_of(Normals{polar(0), polar(3 * kDeg)}), Relation::C);
}

// The grouping as the definition states it, by a scan of every group: each direction joins the first group
// whose mean is within the tolerance, then the first pair of groups within it is merged, again and again.
std::vector<Vector3d> reference_groups(const Normals& unit, double tol, std::vector<int>& group_of) {
  const double cos_tol = std::cos(tol);
  std::vector<Vector3d> sums, means;
  group_of.assign(unit.size(), -1);
  for (std::size_t i = 0; i < unit.size(); ++i) {
    int found = -1;
    for (std::size_t g = 0; g < means.size() && found < 0; ++g)
      if (unit[i].dot(means[g]) >= cos_tol) found = static_cast<int>(g);
    if (found < 0) {
      sums.push_back(unit[i]);
      means.push_back(unit[i]);
      found = static_cast<int>(means.size()) - 1;
    } else {
      sums[found] += unit[i];
      means[found] = sums[found].normalized();
    }
    group_of[i] = found;
  }
  for (bool merged = true; merged;) {
    merged = false;
    for (std::size_t a = 0; a < means.size() && !merged; ++a)
      for (std::size_t b = a + 1; b < means.size() && !merged; ++b) {
        if (means[a].dot(means[b]) < cos_tol) continue;
        sums[a] += sums[b];
        means[a] = sums[a].normalized();
        sums.erase(sums.begin() + static_cast<std::ptrdiff_t>(b));
        means.erase(means.begin() + static_cast<std::ptrdiff_t>(b));
        for (int& g : group_of)
          g = g == static_cast<int>(b) ? static_cast<int>(a) : g > static_cast<int>(b) ? g - 1 : g;
        merged = true;
      }
  }
  return means;
}

TEST(Relation, GroupingMatchesTheScanOfEveryGroup) {
  // Seeded clusters of directions whose means drift together as they grow, at several tolerances.
  std::mt19937 rng(11);
  std::normal_distribution<double> normal(0.0, 1.0);
  for (int trial = 0; trial < 200; ++trial) {
    const double tol = std::uniform_real_distribution<double>(0.0, 10.0)(rng) * kDeg;
    const int clusters = 1 + trial % 7;
    Normals centres, unit;
    for (int c = 0; c < clusters; ++c)
      centres.push_back(Vector3d(normal(rng), normal(rng), normal(rng)).normalized());
    for (int i = 0; i < 60; ++i) {
      const Vector3d& centre = centres[static_cast<std::size_t>(i) % centres.size()];
      unit.push_back((centre + 1.5 * tol * Vector3d(normal(rng), normal(rng), normal(rng))).normalized());
    }
    std::vector<int> expected_of, actual_of;
    const auto expected = reference_groups(unit, tol, expected_of);
    const auto actual = detail::group_directions(unit, tol, actual_of);
    ASSERT_EQ(actual.size(), expected.size()) << trial;
    for (std::size_t g = 0; g < expected.size(); ++g) EXPECT_EQ(actual[g], expected[g]) << trial;
    EXPECT_EQ(actual_of, expected_of) << trial;
  }
}

// Its time against the count of normals: bench/geometry/relation_bench.cpp, BM_ClassifyNormals.
TEST(Relation, HundredThousandDistinctNormalsOnALineAreC) {
  // Normals (1, t, 1 + t/2) for t on a grid: a line, so their directions lie on one plane through the
  // origin (C). Before, a zero tolerance sent them to the cubic spatial classification (1,000 took 0.9 s)
  // and grouping scanned every group for each normal.
  Normals line;
  for (int i = 0; i < 100000; ++i) line.emplace_back(1.0, 1e-3 * i, 1.0 + 0.5e-3 * i);
  for (const double tol : {0.0, 1e-9, kDefaultAngleTolerance}) {
    EXPECT_EQ(relation_of(line, tol), Relation::C) << tol;
  }
}

TEST(Relation, SlotWithWallsAHairFromParallelIsStillD) {
  // The slot's walls 1 degree from parallel, opening either way, on the floor.
  for (const double skew : {1.0, -1.0}) {
    EXPECT_EQ(relation_of(Normals{polar(0), polar(kPi + skew * kDeg), {0, 1, 0}}), Relation::D) << skew;
  }
}

TEST(Relation, GAndHSurviveOpeningOrClosingByHalfTheTolerance) {
  // G: the slot walls +-x open or close by 1 degree.
  for (const double skew : {1.0, -1.0}) {
    const Normals g = {{1, 0, 0}, {0, 1, 0}, {0, 0, 1}, polar(kPi, skew * kDeg)};
    EXPECT_EQ(relation_of(g), Relation::G) << skew;
    // H: the fourth wall of Fig. 7(c) tilted up or down by 1 degree.
    const Normals h = {{1, 0, 0}, {0, 1, 0}, {0, 0, 1}, polar(1.25 * kPi, skew * kDeg)};
    EXPECT_EQ(relation_of(h), Relation::H) << skew;
  }
}

TEST(Relation, ZeroOrNonFiniteNormalIsAnError) {
  EXPECT_THROW(classify(Normals{{0, 0, 0}}), std::invalid_argument);
  EXPECT_THROW(classify(Normals{{1, 0, 0}, {std::nan(""), 0, 0}}), std::invalid_argument);
  EXPECT_THROW(classify(Normals{{INFINITY, 0, 0}}), std::invalid_argument);
  EXPECT_THROW(classify(Normals{{1, 0, 0}}, -1.0), std::invalid_argument);
}

// ---------------------------------------------------------------------------------------------------
// The minimax plane, against brute force over a Fibonacci sphere of poles.
TEST(Relation, BestPlaneIsTheMinimaxPlane) {
  std::mt19937 rng(3);
  const auto poles = fibonacci_sphere(30000);  // about 1.2 degrees apart
  for (int trial = 0; trial < 40; ++trial) {
    Normals n(std::uniform_int_distribution<int>(3, 7)(rng));
    for (auto& v : n) v = random_unit(rng);
    const detail::PlaneFit fit = detail::best_plane(n);
    double brute = 1.0;
    for (const auto& p : poles) {
      double worst = 0.0;
      for (const auto& m : n) worst = std::max(worst, std::abs(m.dot(p)));
      brute = std::min(brute, worst);
    }
    double check = 0.0;
    for (const auto& m : n) check = std::max(check, std::abs(m.dot(fit.pole)));
    EXPECT_NEAR(check, fit.max_abs_dot, 1e-12);
    EXPECT_LE(fit.max_abs_dot, brute + 1e-12);       // no sampled plane is better
    EXPECT_GE(fit.max_abs_dot, brute - 1.5 * kDeg);  // and it is no better than sampling can resolve
  }
}

}  // namespace
}  // namespace apo::geometry
