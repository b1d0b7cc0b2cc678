#include "engine/demons/assembly_demons.hpp"

#include <gtest/gtest.h>

#include <numbers>

#include "engine/demons/instantiation.hpp"
#include "engine/demons/pose_value.hpp"
#include "engine/demons/task_environment.hpp"
#include "engine/frames/validation.hpp"
#include "engine/planning/replay.hpp"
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

// A part picked up in place (examples/slide-to-wall's box1, slid on the table into a wall) enters its
// first task where it rests in the pre world, and the trace says where that pose came from.
TEST(AssemblyDemons, FirstTaskOfAPartPickedUpInPlaceEntersAtItsPreWorldPose) {
  auto p = plan_example("slide-to-wall");
  ASSERT_TRUE(p.result.found) << p.result.no_answer;
  const auto& slide = task(p.result.program, "A-to-C#1");
  EXPECT_TRUE(pose_from_value(slide.slots["entry-configuration"])
                  .isApprox(p.demonstration.observations[0].find("box1")->X_WB, 1e-9));
  EXPECT_NE(slide.slots["entry-configuration"], slide.slots["approach-configuration"]);
  bool said = false;
  for (const frames::TraceEvent& e : p.state->trace().events()) {
    if (e.kind != frames::EventKind::kInput || e.demon != "entry-pose") continue;
    said = said || e.note ==
                       "world model before.yaml, object box1 (picked up in place: the path starts in "
                       "relation A, where it is)";
  }
  EXPECT_TRUE(said);
}

// slide-to-wall with a 0.04 m cube for box1: its table and wall contacts have equal areas, and the sweep
// keeps the table, where the cube rests in the pre world (engine/recognition/disassembly_path.hpp), so
// the path starts there: no note that the first move leaves the resting contacts, and it replays.
TEST(AssemblyDemons, CubeInPlaceWithEqualContactAreasStartsOnTheTableWhereItRests) {
  auto& s = planning::testing::Shipped::get();
  planning::Demonstration d = s.example("slide-to-wall");
  world::WorldObject cube = *d.observations[2].find("cube2");
  cube.name = "box1";
  cube.X_WB = Eigen::Translation3d(0.08, 0.03, 0) * Eigen::Isometry3d::Identity();
  d.observations[0].objects[static_cast<std::size_t>(d.observations[0].index_of("box1"))] = cube;
  cube.X_WB = Eigen::Translation3d(-0.08, 0, 0) * Eigen::Isometry3d::Identity();
  d.observations[1].objects[static_cast<std::size_t>(d.observations[1].index_of("box1"))] = cube;
  d.observations.resize(2);
  d.observation_files.resize(2);
  frames::WorkingState state(s.kb, s.model.demons(), true);
  const planning::PlanResult r = planning::plan_demonstration(d, state, s.parameters, s.graph);
  ASSERT_TRUE(r.found) << r.no_answer;
  bool in_place = false, leaves = false;
  for (const frames::TraceEvent& e : state.trace().events()) {
    if (e.kind != frames::EventKind::kInput || e.demon != "entry-pose") continue;
    in_place = in_place || e.note ==
                               "world model before.yaml, object box1 (picked up in place: the path starts "
                               "in relation A, where it is)";
    leaves = leaves || e.note.find("are not those the path starts with") != std::string::npos;
  }
  EXPECT_TRUE(in_place);
  EXPECT_FALSE(leaves);
  EXPECT_TRUE(planning::replay(r.program, d, s.parameters).reproduced);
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
  frames::WorkingState state(s.kb, s.model.demons());
  const frames::InstanceId id = state.make_instance("S-to-A");
  try {
    state.get(id, "goal-configuration");
    FAIL();
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("needs an observed task"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("goal-configuration of S-to-A#1"), std::string::npos) << e.what();
  }
}

// Part II. The paper's stick observed in block1's hole 0.6 mm off along x and tilted 0.3 degree about y
// (a noisy observation: the stick fits the hole exactly). The goal configuration must be the pose at
// which the four wall pairs are coplanar, with the observed depth and yaw kept, and the trace must say
// what was corrected.
//
//        0.09   0.11   (hole walls in x, world)
//          |  /  |     observed: leaning 0.3 deg, origin 0.6 mm towards +x
//          | /   |     corrected: upright, origin at x = 0.10, same height
TEST(AssemblyDemons, GoalOfANoisyStickIsCorrectedOntoTheHoleWallsAtTheObservedDepth) {
  auto& s = planning::testing::Shipped::get();
  const planning::Demonstration d = s.example("paper");
  const world::World& pre = d.observations[2];
  world::World post = d.observations[3];
  world::WorldObject& stick = post.objects[static_cast<std::size_t>(post.index_of("stick1"))];
  const Eigen::Isometry3d X_WB_true = stick.X_WB;
  const Eigen::Isometry3d X_WB_observed =
      Eigen::Translation3d(0.0006, 0, 0) * X_WB_true *
      Eigen::AngleAxisd(0.3 * std::numbers::pi / 180.0, Eigen::Vector3d::UnitY());
  stick.X_WB = X_WB_observed;

  // Recognised and instantiated as apo plan does.
  const ObservedTask observed = observe_task(pre, post, &d.warehouse, s.graph, s.parameters);
  ASSERT_EQ(observed.status, ObservedStatus::kFound) << observed.explanation;
  frames::WorkingState state(s.kb, s.model.demons(), true);
  TaskEnvironment env;
  env.task = &observed;
  env.parameters = &s.parameters;
  const InstantiationResult made = instantiate_task(state, env);
  ASSERT_TRUE(made.found) << made.no_answer;
  const frames::InstanceId insert = env.assembly.back();
  const Eigen::Isometry3d X_WB = pose_from_value(state.get(insert, "goal-configuration"));
  state.set_environment({});

  // Independently: every vertex of the stick on the walls' planes x in {0.09, 0.11}, y in {0.04, 0.06}
  // (block1 at (0.1, 0.05) with its 0.02 m hole), or strictly between them.
  const Eigen::Vector3d p_hole(0.1, 0.05, 0);
  for (const Eigen::Vector3d& v_B : stick.polyhedron->mesh.vertices_B) {
    const Eigen::Vector3d v_W = X_WB * v_B - p_hole;
    EXPECT_NEAR(std::abs(v_W.x()), 0.01, 1e-6) << v_W.transpose();
    EXPECT_NEAR(std::abs(v_W.y()), 0.01, 1e-6) << v_W.transpose();
  }
  // Upright, the yaw as observed (zero), at the observed depth.
  EXPECT_LT(Eigen::AngleAxisd(X_WB.linear() * X_WB_true.linear().transpose()).angle(), 1e-6);
  EXPECT_NEAR(X_WB.translation().z(), X_WB_observed.translation().z(), 1e-9);
  EXPECT_GT(std::abs(X_WB_observed.translation().x() - 0.1), 5e-4);  // The observation was off.

  // The trace shows the correction in mm and degrees.
  bool said = false;
  for (const frames::TraceEvent& e : state.trace().events()) {
    if (e.kind != frames::EventKind::kInput || e.demon != "goal-pose") continue;
    said = said || (e.note.find("Part II correction of stick1 from 4 contact pair(s): moved 0.600 mm") !=
                        std::string::npos &&
                    e.note.find("turned 0.300 deg") != std::string::npos);
  }
  EXPECT_TRUE(said);
}

// The examples' poses are exact: the correction is below the files' float precision and not applied, and
// the trace says so.
TEST(AssemblyDemons, ExactObservationIsLeftAsObserved) {
  auto p = plan_example("paper");
  ASSERT_TRUE(p.result.found) << p.result.no_answer;
  const auto& stick = task(p.result.program, "S-to-E#1");
  EXPECT_EQ(stick.slots["goal-configuration"],
            pose_to_value(p.demonstration.observations[3].find("stick1")->X_WB));
  int none = 0;
  for (const frames::TraceEvent& e : p.state->trace().events()) {
    if (e.kind == frames::EventKind::kInput && e.note.find("Part II correction of stick1: none") == 0) ++none;
  }
  EXPECT_GE(none, 1);
}

// B's constraint axis (two opposite walls) has no sign of its own: it comes out with its largest
// component positive, whatever order the geometry lists the faces in. Both stepped holes with opposite
// walls at -x and +x give +x.
TEST(AssemblyDemons, ConstraintAxisOfBHasACanonicalSign) {
  auto p = plan_example("stepped-holes");
  ASSERT_TRUE(p.result.found) << p.result.no_answer;
  int seen = 0;
  for (const planning::ProgramTask& t : p.result.program.tasks) {
    if (t.slots["start-relation"] != "B" && t.slots["end-relation"] != "B") continue;
    if (!t.slots.contains("constraint-direction")) continue;
    EXPECT_TRUE(dir(t.slots["constraint-direction"]).isApprox(Eigen::Vector3d::UnitX(), 1e-9)) << t.instance;
    ++seen;
  }
  EXPECT_GE(seen, 3);  // S-to-B#1, B-to-E#1, S-to-B#2 (and B-to-D#1 when it names one).
}

TEST(AssemblyDemons, EveryDemonOfTheKnowledgeBaseIsRegistered) {
  auto& s = planning::testing::Shipped::get();
  const auto diagnostics = frames::check(s.kb, s.model.demons());
  for (const auto& d : diagnostics) EXPECT_NE(d.severity, frames::Diagnostic::Severity::kError) << d.str();
}

}  // namespace
}  // namespace apo::demons
