// Tests of engine/observation/physical_support: hand-made cases of a box (6 x 4 x 3 cm) against a table
// (its top at z = 0): resting on it, 1 cm above it, half inside it, on a slope steeper than the friction
// angle, against a wall alone; and the cone test against V-grooves and walls drawn by hand.
#include "engine/observation/physical_support.hpp"

#include <gtest/gtest.h>

#include "engine/geometry/angle.hpp"
#include "engine/geometry/polyhedron.hpp"
#include "tests/observation/observation_scenes.hpp"

namespace apo::observation {
namespace {

using namespace testing;

Eigen::Isometry3d at(double x, double y, double z) {
  Eigen::Isometry3d X = Eigen::Isometry3d::Identity();
  X.translation() = Eigen::Vector3d(x, y, z);
  return X;
}

struct BoxAndTable {
  std::shared_ptr<const geometry::Polyhedron> box = geometry::build_polyhedron(box_mesh(0.06, 0.04, 0.03));
  std::shared_ptr<const geometry::Polyhedron> table = geometry::build_polyhedron(table_mesh());
  std::vector<geometry::PlacedPolyhedron> environment{{table.get(), Eigen::Isometry3d::Identity()}};
  std::vector<std::string> names{"table"};
  SupportOptions options;
  BoxAndTable() { options.contact.distance = 0.0015; }  // Three deviations of 0.5 mm noise.
};

//   box  [____]          box  [____]   1 cm        [_|__|_]  half inside
//   table =========      table  =========           ===|==|===
TEST(PhysicalSupport, ABoxRestingOnTheTableIsSupported) {
  const BoxAndTable s;
  const Support support = assess_support(*s.box, at(0.1, 0.05, 0.0), s.environment, s.options);
  EXPECT_EQ(support.status, Support::Status::kSupported);
  EXPECT_EQ(support.object, 0);
  EXPECT_EQ(support.contacts, 1);
  EXPECT_EQ(support.phrase(s.names), "rests on table");
  // Within the noise's tolerance above the table, it still rests.
  EXPECT_TRUE(assess_support(*s.box, at(0.1, 0.05, 0.001), s.environment, s.options).supported());
}

TEST(PhysicalSupport, ABoxOneCentimetreAboveTheTableFloatsByThatGap) {
  const BoxAndTable s;
  const Support support = assess_support(*s.box, at(0.1, 0.05, 0.010), s.environment, s.options);
  EXPECT_EQ(support.status, Support::Status::kFloating);
  EXPECT_EQ(support.object, 0);
  EXPECT_NEAR(support.distance_m, 0.010, 1e-9);
  EXPECT_EQ(support.phrase(s.names), "floats 10.0 mm above table");
  // Beside the table, nothing is below it.
  const Support beside = assess_support(*s.box, at(0.7, 0.0, 0.010), s.environment, s.options);
  EXPECT_EQ(beside.status, Support::Status::kFloating);
  EXPECT_EQ(beside.object, -1);
  EXPECT_EQ(beside.phrase(s.names), "floats with nothing below it");
}

TEST(PhysicalSupport, ABoxHalfInsideTheTablePenetratesIt) {
  const BoxAndTable s;
  const Support support = assess_support(*s.box, at(0.1, 0.05, -0.015), s.environment, s.options);
  EXPECT_EQ(support.status, Support::Status::kPenetrating);
  EXPECT_EQ(support.object, 0);
  EXPECT_FALSE(support.supported());
  EXPECT_EQ(support.phrase(s.names).rfind("penetrates table ", 0), 0u) << support.phrase(s.names);
}

//        box /
//          /  slope 20 degrees
//        /
TEST(PhysicalSupport, ABoxOnASlopeSteeperThanTheFrictionAngleCannotRest) {
  BoxAndTable s;
  Eigen::Isometry3d X_WS = Eigen::Isometry3d::Identity();
  X_WS.linear() = Eigen::AngleAxisd(geometry::radians(20.0), Eigen::Vector3d::UnitX()).toRotationMatrix();
  s.environment = {{s.table.get(), X_WS}};
  s.names = {"slope"};
  // The box lies on the slope's top face (the table's top at z = 0 in the slope's frame).
  const Eigen::Isometry3d X_WB = X_WS * at(0.1, 0.05, 0.0);
  const Support frictionless = assess_support(*s.box, X_WB, s.environment, s.options);
  EXPECT_EQ(frictionless.status, Support::Status::kUnheld);
  EXPECT_EQ(frictionless.phrase(s.names), "touches slope but cannot rest there");
  s.options.friction_angle_rad = geometry::radians(25.0);
  EXPECT_TRUE(assess_support(*s.box, X_WB, s.environment, s.options).supported());
  s.options.friction_angle_rad = geometry::radians(15.0);
  EXPECT_FALSE(assess_support(*s.box, X_WB, s.environment, s.options).supported());
}

//   wall |[box]      the box touches the wall's face only, 1 cm above the table
//        |
//   =====|========
TEST(PhysicalSupport, ABoxTouchingAWallAloneCannotRest) {
  BoxAndTable s;
  const auto wall = geometry::build_polyhedron(geometry::box_mesh({-0.02, -0.2, 0.0}, {0.0, 0.2, 0.2}));
  s.environment.push_back({wall.get(), Eigen::Isometry3d::Identity()});
  s.names.push_back("wall");
  const Support support = assess_support(*s.box, at(0.03, 0.0, 0.01), s.environment, s.options);
  EXPECT_EQ(support.status, Support::Status::kUnheld);
  EXPECT_EQ(support.object, 1);
  // In the corner of the wall and the table it rests.
  EXPECT_TRUE(assess_support(*s.box, at(0.03, 0.0, 0.0), s.environment, s.options).supported());
}

//    \  /   a V-groove of two faces 60 degrees from vertical holds; its one face alone or two upright
//     \/    walls do not; a ceiling pushes down.
TEST(PhysicalSupport, TheConeOfTheContactDirectionsMustContainUp) {
  const double s = std::sin(geometry::radians(60.0)), c = std::cos(geometry::radians(60.0));
  const Eigen::Vector3d left(s, 0, c), right(-s, 0, c);
  EXPECT_TRUE(holds_against_gravity(std::vector{left, right}, 0.0));
  EXPECT_FALSE(holds_against_gravity(std::vector{left}, 0.0));
  EXPECT_FALSE(holds_against_gravity(std::vector{Eigen::Vector3d(1, 0, 0), Eigen::Vector3d(-1, 0, 0)}, 0.0));
  EXPECT_FALSE(holds_against_gravity(std::vector{Eigen::Vector3d(0, 0, -1)}, 0.0));
  EXPECT_FALSE(holds_against_gravity(std::vector<Eigen::Vector3d>{}, 0.0));
  EXPECT_TRUE(holds_against_gravity(std::vector{Eigen::Vector3d(0, 0, 1)}, 0.0));
  // Three faces tilted 10 degrees around +z hold; their friction turns the one face up to vertical.
  const double t = geometry::radians(10.0);
  std::vector<Eigen::Vector3d> tripod;
  for (int k = 0; k < 3; ++k) {
    const double a = 2 * geometry::kPi * k / 3;
    tripod.emplace_back(std::sin(t) * std::cos(a), std::sin(t) * std::sin(a), std::cos(t));
  }
  EXPECT_TRUE(holds_against_gravity(tripod, 0.0));
  EXPECT_FALSE(holds_against_gravity(std::vector{tripod[0]}, geometry::radians(9.0)));
  EXPECT_TRUE(holds_against_gravity(std::vector{tripod[0]}, geometry::radians(11.0)));
}

}  // namespace
}  // namespace apo::observation
