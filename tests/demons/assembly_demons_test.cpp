#include "engine/demons/assembly_demons.hpp"

#include <gtest/gtest.h>

#include "engine/demons/pose_value.hpp"
#include "engine/frames/validation.hpp"
#include "tests/planning/plan_fixture.hpp"

namespace apo::demons {
namespace {

using planning::testing::plan_example;

const planning::ProgramTask& task(const planning::Program& p, const std::string& instance) {
  for (const auto& t : p.tasks) {
    if (t.instance == instance) return t;
  }
  throw std::runtime_error("no task " + instance);
}

Eigen::Vector3d dir(const frames::Value& v) { return direction_from_value(v); }
Eigen::Vector3d position(const frames::Value& v) { return pose_from_value(v).translation(); }

// The paper's castle on the table: the table top's normal is the approach; the approach configuration
// is the observed pose 3 cm up; the stick's insertion axis points up out of the block's hole.
TEST(AssemblyDemons, PaperTasksTakeTheirDirectionsFromTheContacts) {
  auto p = plan_example("paper");
  ASSERT_TRUE(p.result.found) << p.result.no_answer;
  const auto& castle = task(p.result.program, "S-to-A#1");
  EXPECT_EQ(castle.object, "castle1");
  EXPECT_TRUE(dir(castle.slots["approach-direction"]).isApprox(Eigen::Vector3d::UnitZ(), 1e-9));
  const Eigen::Vector3d goal = position(castle.slots["goal-configuration"]);
  EXPECT_TRUE(goal.isApprox(p.demonstration.observations[1].find("castle1")->X_WB.translation(), 1e-9));
  EXPECT_TRUE(
      (position(castle.slots["approach-configuration"]) - goal).isApprox(Eigen::Vector3d(0, 0, 0.03), 1e-9));
  EXPECT_DOUBLE_EQ(castle.slots["guard-distance"].get<double>(), 0.04);
  // The first task of a path enters where transport delivers it: its approach configuration.
  EXPECT_EQ(castle.slots["entry-configuration"], castle.slots["approach-configuration"]);
  const auto& stick = task(p.result.program, "S-to-E#1");
  EXPECT_TRUE(dir(stick.slots["approach-direction"]).isApprox(Eigen::Vector3d::UnitZ(), 1e-9));
  // Top grasps: the gripper approaches along the motion into the contact.
  EXPECT_TRUE(dir(castle.slots["grasp"]["approach"]).isApprox(-Eigen::Vector3d::UnitZ(), 1e-9));
}

// A path of several tasks: each task enters at the previous one's goal.
TEST(AssemblyDemons, EntryOfEachTaskIsThePreviousGoal) {
  auto p = plan_example("corner");
  ASSERT_TRUE(p.result.found) << p.result.no_answer;
  const auto& a = task(p.result.program, "S-to-A#1");
  const auto& c = task(p.result.program, "A-to-C#1");
  const auto& f = task(p.result.program, "C-to-F#1");
  EXPECT_EQ(c.slots["entry-configuration"], a.slots["goal-configuration"]);
  EXPECT_EQ(f.slots["entry-configuration"], c.slots["goal-configuration"]);
  // Each added contact's normal is perpendicular to the contacts kept: the approach of A-to-C lies in
  // the plane of the A contact.
  EXPECT_NEAR(dir(c.slots["approach-direction"]).dot(dir(a.slots["approach-direction"])), 0.0, 1e-6);
  EXPECT_NEAR(dir(f.slots["approach-direction"]).dot(dir(a.slots["approach-direction"])), 0.0, 1e-6);
  EXPECT_NEAR(dir(f.slots["approach-direction"]).dot(dir(c.slots["approach-direction"])), 0.0, 1e-6);
}

// The cube given by `mesh:` between two plates: its grasp is synthesised, and the fingers cannot close
// along x, where the plates touch it.
TEST(AssemblyDemons, MeshObjectGetsASynthesisedGraspClearOfThePlates) {
  auto p = plan_example("plates");
  ASSERT_TRUE(p.result.found) << p.result.no_answer;
  const auto& b = task(p.result.program, "A-to-B#1");
  EXPECT_TRUE(b.slots["grasp"].value("synthesised", false));
  EXPECT_LT(std::abs(dir(b.slots["grasp"]["closing"]).x()), 1e-6);
  // The lateral direction of S-to-B / A-to-B: the way the sweep lifts the cube out (up).
  EXPECT_TRUE(dir(b.slots["approach-direction"]).isApprox(Eigen::Vector3d::UnitZ(), 1e-9));
}

TEST(AssemblyDemons, DemonWithoutAnObservedTaskFailsWithASentence) {
  auto& s = planning::testing::Shipped::get();
  frames::WorkingState state(s.kb, cli::standard_demons());
  const frames::InstanceId id = state.make_instance("S-to-A");
  try {
    state.get(id, "goal-configuration");
    FAIL();
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("needs an observed task"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("goal-configuration of S-to-A#1"), std::string::npos) << e.what();
  }
}

TEST(AssemblyDemons, EveryDemonOfTheKnowledgeBaseIsRegistered) {
  auto& s = planning::testing::Shipped::get();
  const auto diagnostics = frames::check(s.kb, cli::standard_demons());
  for (const auto& d : diagnostics) EXPECT_NE(d.severity, frames::Diagnostic::Severity::kError) << d.str();
}

}  // namespace
}  // namespace apo::demons
