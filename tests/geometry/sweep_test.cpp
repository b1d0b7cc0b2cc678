// Tests of engine/geometry/sweep: the disassembly sweep of section IV.D on hand-built contact sets (a stick
// in through holes with walls of equal and of different heights, a peg in a blind hole, a box on a table),
// blocked directions, seeded random walls against an independent event count, invariants (a rigid motion
// of the whole scene, the order of the contacts) and bad input.
#include "engine/geometry/sweep.hpp"

#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <algorithm>
#include <random>
#include <set>
#include <stdexcept>
#include <vector>

namespace apo::geometry {
namespace {

using Eigen::Vector3d;
using Path = std::vector<Relation>;

// A rectangle with the given corner and two edge vectors.
std::vector<Vector3d> rectangle(const Vector3d& corner, const Vector3d& u, const Vector3d& v) {
  return {corner, corner + u, corner + u + v, corner + v};
}

// One wall of a square hole of half-width `a` centred on the z axis, its environment face spanning
// z in [0, wall_top] and the stick's face z in [stick_bottom, stick_bottom + stick_length]. `side` is the
// wall's outward normal (towards the stick): +x for the wall at x = -a, and so on.
SweepContact hole_wall(const Vector3d& side, double a, double wall_top, double stick_bottom,
                       double stick_length) {
  const Vector3d along = Vector3d::UnitZ().cross(side);  // horizontal, in the wall
  const Vector3d base = -a * side - a * along;
  SweepContact c;
  c.normal_W = side;
  c.environment_face_W = rectangle(base, 2 * a * along, wall_top * Vector3d::UnitZ());
  c.manipulated_face_W =
      rectangle(base + stick_bottom * Vector3d::UnitZ(), 2 * a * along, stick_length * Vector3d::UnitZ());
  return c;
}

const Vector3d kSides[] = {{1, 0, 0}, {-1, 0, 0}, {0, 1, 0}, {0, -1, 0}};

//   A square stick through a block whose four walls all end at z = 0.05: pulled up, the stick leaves all
//   four walls at once, E -> S (the paper's S-to-E observation).
//        |  |
//     +--|  |--+ z = 0.05
//     |  |  |  |
//     +--|  |--+ z = 0
//        |__|   stick from z = -0.02
TEST(Sweep, StickInThroughHoleWithEvenWallsGoesStraightFromEToS) {
  std::vector<SweepContact> contacts;
  for (const auto& side : kSides) contacts.push_back(hole_wall(side, 0.01, 0.05, -0.02, 0.10));
  const SweepResult r = disassembly_sweep(contacts, Vector3d::UnitZ());
  ASSERT_EQ(r.status, SweepStatus::kFree);
  EXPECT_EQ(relation_path(r), (Path{Relation::E, Relation::S}));
  ASSERT_EQ(r.stages.size(), 2u);
  EXPECT_EQ(r.stages[0].begins_at, 0.0);
  EXPECT_EQ(r.stages[0].active_contacts, (std::vector<int>{0, 1, 2, 3}));
  // The stick's bottom (z = -0.02) passes the walls' top (z = 0.05) after 0.07 m.
  EXPECT_NEAR(r.stages[1].begins_at, 0.07, 1e-12);
  EXPECT_TRUE(r.stages[1].active_contacts.empty());
}

//   Walls of four different heights: the stick leaves them one by one, E -> D -> C -> A -> S.
//   wall +x (at x = -a) 0.08, +y 0.06, -y 0.04, -x 0.02 high.
TEST(Sweep, StickInHoleWithFourWallHeightsPassesDCAndA) {
  const double tops[] = {0.08, 0.02, 0.06, 0.04};
  std::vector<SweepContact> contacts;
  for (int i = 0; i < 4; ++i) contacts.push_back(hole_wall(kSides[i], 0.01, tops[i], 0.0, 0.10));
  const SweepResult r = disassembly_sweep(contacts, Vector3d::UnitZ());
  ASSERT_EQ(r.status, SweepStatus::kFree);
  EXPECT_EQ(relation_path(r), (Path{Relation::E, Relation::D, Relation::C, Relation::A, Relation::S}));
  ASSERT_EQ(r.stages.size(), 5u);
  EXPECT_NEAR(r.stages[1].begins_at, 0.02, 1e-12);
  EXPECT_NEAR(r.stages[2].begins_at, 0.04, 1e-12);
  EXPECT_NEAR(r.stages[3].begins_at, 0.06, 1e-12);
  EXPECT_NEAR(r.stages[4].begins_at, 0.08, 1e-12);
  EXPECT_EQ(r.stages[3].active_contacts, (std::vector<int>{0}));  // the tallest wall, +x
}

//   Two adjacent walls low, two high: E -> C -> S. Two opposite walls low: E -> B -> S.
TEST(Sweep, PairsOfWallHeightsGiveCOrB) {
  {
    const double tops[] = {0.05, 0.03, 0.05, 0.03};  // +x, +y high
    std::vector<SweepContact> contacts;
    for (int i = 0; i < 4; ++i) contacts.push_back(hole_wall(kSides[i], 0.01, tops[i], 0.0, 0.10));
    EXPECT_EQ(relation_path(disassembly_sweep(contacts, Vector3d::UnitZ())),
              (Path{Relation::E, Relation::C, Relation::S}));
  }
  {
    const double tops[] = {0.05, 0.05, 0.03, 0.03};  // +x, -x high
    std::vector<SweepContact> contacts;
    for (int i = 0; i < 4; ++i) contacts.push_back(hole_wall(kSides[i], 0.01, tops[i], 0.0, 0.10));
    EXPECT_EQ(relation_path(disassembly_sweep(contacts, Vector3d::UnitZ())),
              (Path{Relation::E, Relation::B, Relation::S}));
  }
}

//   A peg at the bottom of a blind hole: the floor detaches at once (0+), then the walls slide: H -> E -> S.
TEST(Sweep, PegInBlindHoleDetachesFromTheFloorAtOnce) {
  std::vector<SweepContact> contacts;
  for (const auto& side : kSides) contacts.push_back(hole_wall(side, 0.01, 0.03, 0.0, 0.05));
  SweepContact floor;
  floor.normal_W = Vector3d::UnitZ();
  floor.environment_face_W = rectangle({-0.01, -0.01, 0}, {0.02, 0, 0}, {0, 0.02, 0});
  floor.manipulated_face_W = floor.environment_face_W;
  contacts.push_back(floor);
  const SweepResult r = disassembly_sweep(contacts, Vector3d::UnitZ());
  ASSERT_EQ(r.status, SweepStatus::kFree);
  EXPECT_EQ(relation_path(r), (Path{Relation::H, Relation::E, Relation::S}));
  ASSERT_EQ(r.stages.size(), 3u);
  EXPECT_EQ(r.stages[1].begins_at, 0.0);
  EXPECT_EQ(r.stages[1].active_contacts, (std::vector<int>{0, 1, 2, 3}));
  EXPECT_NEAR(r.stages[2].begins_at, 0.03, 1e-12);
}

//   A box on a table lifted straight up: A -> S at once. Pushed down: blocked by the table.
TEST(Sweep, BoxOnTableLiftsOffAtOnceAndCannotGoDown) {
  SweepContact table;
  table.normal_W = Vector3d::UnitZ();
  table.environment_face_W = rectangle({0, 0, 0}, {0.1, 0, 0}, {0, 0.1, 0});
  table.manipulated_face_W = rectangle({0.02, 0.02, 0}, {0.03, 0, 0}, {0, 0.03, 0});
  const std::vector<SweepContact> contacts = {table};
  const SweepResult up = disassembly_sweep(contacts, Vector3d::UnitZ());
  EXPECT_EQ(relation_path(up), (Path{Relation::A, Relation::S}));
  EXPECT_EQ(up.stages.back().begins_at, 0.0);
  const SweepResult down = disassembly_sweep(contacts, -Vector3d::UnitZ());
  EXPECT_EQ(down.status, SweepStatus::kBlocked);
  EXPECT_EQ(down.blocking_contacts, (std::vector<int>{0}));
  EXPECT_TRUE(down.stages.empty());
  // Sliding along the table, 0.05 m of the box's face is left on it along +x: A until x passes 0.1.
  const SweepResult slide = disassembly_sweep(contacts, Vector3d::UnitX());
  EXPECT_EQ(relation_path(slide), (Path{Relation::A, Relation::S}));
  EXPECT_NEAR(slide.stages.back().begins_at, 0.1 - 0.02, 1e-12);
}

TEST(Sweep, NoContactsIsJustS) {
  const SweepResult r = disassembly_sweep({}, Vector3d::UnitZ());
  EXPECT_EQ(r.status, SweepStatus::kFree);
  EXPECT_EQ(relation_path(r), (Path{Relation::S}));
}

//   A direction a hair (within the tolerance) from a wall still slides on it.
TEST(Sweep, DirectionWithinToleranceOfTheWallsSlides) {
  std::vector<SweepContact> contacts;
  for (const auto& side : kSides) contacts.push_back(hole_wall(side, 0.01, 0.05, 0.0, 0.10));
  const Vector3d d = Eigen::AngleAxisd(0.5 * kDefaultAngleTolerance, Vector3d::UnitY()) * Vector3d::UnitZ();
  const SweepResult r = disassembly_sweep(contacts, d);
  ASSERT_EQ(r.status, SweepStatus::kFree);
  // Tilted towards +x, the stick's face on the +-y walls runs 2 a sin(1 deg) = 0.35 mm further along d:
  // the +-x walls go first (E -> B -> S); with a distance tolerance of 1 mm it is one event (E -> S).
  EXPECT_EQ(relation_path(r), (Path{Relation::E, Relation::B, Relation::S}));
  EXPECT_EQ(relation_path(disassembly_sweep(contacts, d, kDefaultAngleTolerance, 1e-3)),
            (Path{Relation::E, Relation::S}));
  // Tilted well past the tolerance, the wall it runs into blocks it.
  const Vector3d steep = Eigen::AngleAxisd(0.2, Vector3d::UnitY()) * Vector3d::UnitZ();
  const SweepResult blocked = disassembly_sweep(contacts, steep);
  EXPECT_EQ(blocked.status, SweepStatus::kBlocked);
  EXPECT_EQ(blocked.blocking_contacts.size(), 1u);
}

// Seeded random walls: the number of stages is one more than the number of distinct wall heights (an
// independent count), each stage begins at a height, the relations come from the surviving walls, and a
// rigid motion of the scene or a shuffle of the contacts changes nothing but the indices.
TEST(Sweep, RandomWallHeightsGiveOneStagePerDistinctHeight) {
  std::mt19937 rng(31);
  std::uniform_int_distribution<int> height_step(1, 4);
  for (int trial = 0; trial < 200; ++trial) {
    double tops[4];
    std::set<double> distinct;
    for (int i = 0; i < 4; ++i) distinct.insert(tops[i] = 0.01 * height_step(rng));
    std::vector<SweepContact> contacts;
    for (int i = 0; i < 4; ++i) contacts.push_back(hole_wall(kSides[i], 0.01, tops[i], 0.0, 0.10));
    const SweepResult r = disassembly_sweep(contacts, Vector3d::UnitZ());
    ASSERT_EQ(r.status, SweepStatus::kFree);
    ASSERT_EQ(r.stages.size(), distinct.size() + 1);
    EXPECT_EQ(r.stages.front().relation, Relation::E);
    EXPECT_EQ(r.stages.back().relation, Relation::S);
    std::size_t k = 1;
    for (double h : distinct) {
      EXPECT_NEAR(r.stages[k].begins_at, h, 1e-12);
      // The walls still held are exactly those taller than h.
      std::vector<int> expected;
      for (int i = 0; i < 4; ++i) {
        if (tops[i] > h + 1e-9) expected.push_back(i);
      }
      EXPECT_EQ(r.stages[k].active_contacts, expected);
      ++k;
    }

    // A rigid motion of the whole scene, and a shuffle of the contacts.
    std::normal_distribution<double> g;
    const Eigen::Isometry3d X_W2W = Eigen::Translation3d(g(rng), g(rng), g(rng)) *
                                    Eigen::Quaterniond(g(rng), g(rng), g(rng), g(rng)).normalized();
    std::vector<int> order = {0, 1, 2, 3};
    std::shuffle(order.begin(), order.end(), rng);
    std::vector<SweepContact> moved;
    for (int i : order) {
      SweepContact c = contacts[static_cast<std::size_t>(i)];
      c.normal_W = X_W2W.linear() * c.normal_W;
      for (auto& p : c.manipulated_face_W) p = X_W2W * p;
      for (auto& p : c.environment_face_W) p = X_W2W * p;
      moved.push_back(c);
    }
    const SweepResult m = disassembly_sweep(moved, X_W2W.linear() * Vector3d::UnitZ());
    ASSERT_EQ(m.stages.size(), r.stages.size());
    for (std::size_t s = 0; s < r.stages.size(); ++s) {
      EXPECT_EQ(m.stages[s].relation, r.stages[s].relation);
      EXPECT_NEAR(m.stages[s].begins_at, r.stages[s].begins_at, 1e-9);
      std::vector<int> mapped;
      for (int i : m.stages[s].active_contacts) mapped.push_back(order[static_cast<std::size_t>(i)]);
      std::sort(mapped.begin(), mapped.end());
      EXPECT_EQ(mapped, r.stages[s].active_contacts);
    }
  }
}

TEST(Sweep, BadInputIsAnError) {
  std::vector<SweepContact> contacts = {hole_wall(kSides[0], 0.01, 0.05, 0.0, 0.1)};
  EXPECT_THROW(disassembly_sweep(contacts, Vector3d::Zero()), std::invalid_argument);
  EXPECT_THROW(disassembly_sweep(contacts, Vector3d(NAN, 0, 1)), std::invalid_argument);
  EXPECT_THROW(disassembly_sweep(contacts, Vector3d::UnitZ(), -1.0), std::invalid_argument);
  contacts[0].normal_W = Vector3d::Zero();
  EXPECT_THROW(disassembly_sweep(contacts, Vector3d::UnitZ()), std::invalid_argument);
  contacts[0] = hole_wall(kSides[0], 0.01, 0.05, 0.0, 0.1);
  contacts[0].manipulated_face_W.clear();
  EXPECT_THROW(disassembly_sweep(contacts, Vector3d::UnitZ()), std::invalid_argument);
  contacts[0] = hole_wall(kSides[0], 0.01, 0.05, 0.0, 0.1);
  contacts[0].environment_face_W[1].x() = INFINITY;
  EXPECT_THROW(disassembly_sweep(contacts, Vector3d::UnitZ()), std::invalid_argument);
}

}  // namespace
}  // namespace apo::geometry
