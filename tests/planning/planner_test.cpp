#include "engine/planning/planner.hpp"

#include <gtest/gtest.h>

#include <cstdlib>
#include <fstream>
#include <sstream>

#include "engine/demons/finger_check.hpp"
#include "engine/demons/pose_value.hpp"
#include "engine/demons/task_environment.hpp"
#include "engine/planning/exporters.hpp"
#include "engine/planning/replay.hpp"
#include "tests/planning/plan_fixture.hpp"

namespace apo::planning {
namespace {

using testing::plan_example;
using testing::Shipped;

std::string read(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

const char* const kExamples[] = {"paper",         "corner",        "channel", "plates",
                                 "blind-hole",    "stepped-holes", "fragile", "corner-suction",
                                 "slide-to-wall", "tilted-jig",    "shelf"};

// Every example plans, its program equals the golden file exactly, and it replays. Set
// APO_UPDATE_GOLDEN=1 to rewrite the golden files after a reviewed change.
TEST(Planner, EveryExampleMatchesItsGoldenProgramAndReplays) {
  for (const char* name : kExamples) {
    SCOPED_TRACE(name);
    testing::Planned p = plan_example(name);
    ASSERT_TRUE(p.result.found) << p.result.no_answer;
    const std::string json = export_json(p.result.program);
    const std::string golden = std::string(APO_SOURCE_DIR) + "/examples/" + name + "/expected/program.json";
    if (std::getenv("APO_UPDATE_GOLDEN") != nullptr) std::ofstream(golden, std::ios::binary) << json;
    EXPECT_EQ(json, read(golden)) << "program differs from " << golden;
    const ReplayResult r = replay(p.result.program, p.demonstration, Shipped::get().parameters);
    EXPECT_TRUE(r.reproduced) << r.reason;
  }
}

// The paths of examples/README.md, in assembly order.
TEST(Planner, ExamplesFollowTheDocumentedPaths) {
  const std::map<std::string, std::vector<std::vector<std::string>>> expected{
      {"paper", {{"S-to-A"}, {"S-to-A"}, {"S-to-E"}}},
      {"corner", {{"S-to-A", "A-to-C", "C-to-F"}}},
      {"corner-suction", {{"S-to-A", "A-to-C", "C-to-F"}}},
      {"slide-to-wall", {{"A-to-C"}, {"S-to-A"}}},
      {"tilted-jig", {{"S-to-E", "E-to-H"}}},
      {"shelf", {{"S-to-A"}}},
      {"channel", {{"S-to-B", "B-to-D"}, {"S-to-B", "B-to-D", "D-to-G"}}},
      {"plates", {{"S-to-A", "A-to-B"}}},
      {"blind-hole", {{"S-to-E", "E-to-H"}}},
      {"fragile", {{"S-to-A"}, {"S-to-A-fragile"}, {"S-to-E"}, {"S-to-E"}}},
      {"stepped-holes",
       {{"S-to-A", "A-to-E"},
        {"S-to-B", "B-to-E"},
        {"S-to-A", "A-to-C", "C-to-E"},
        {"S-to-B", "B-to-D", "D-to-E"}}},
  };
  for (const auto& [name, paths] : expected) {
    SCOPED_TRACE(name);
    testing::Planned p = plan_example(name);
    ASSERT_TRUE(p.result.found) << p.result.no_answer;
    std::vector<std::vector<std::string>> got(paths.size());
    for (const ProgramTask& t : p.result.program.tasks) {
      ASSERT_GE(t.observation, 1);
      ASSERT_LE(static_cast<std::size_t>(t.observation), paths.size());
      if (t.kind == "assembly") got[static_cast<std::size_t>(t.observation - 1)].push_back(t.task_model);
    }
    EXPECT_EQ(got, paths);
  }
}

// Each observation: detach (A-to-S), transport (S-to-S), then the assembly tasks; one grasp throughout.
TEST(Planner, TasksComeInExecutionOrderWithOneGraspPerObject) {
  testing::Planned p = plan_example("channel");
  ASSERT_TRUE(p.result.found) << p.result.no_answer;
  const auto& tasks = p.result.program.tasks;
  for (std::size_t i = 0; i < tasks.size(); ++i) {
    const bool first_of_observation = i == 0 || tasks[i - 1].observation != tasks[i].observation;
    if (first_of_observation) {
      EXPECT_EQ(tasks[i].task_model, "A-to-S");
      ASSERT_LT(i + 1, tasks.size());
      EXPECT_EQ(tasks[i + 1].task_model, "S-to-S");
      EXPECT_STREQ(tasks[i].commands.front().name(), "grasp");
    }
    if (!first_of_observation) {
      EXPECT_EQ(tasks[i].slots["grasp"], tasks[i - 1].slots["grasp"]) << tasks[i].instance;
    }
    const bool last_of_observation =
        i + 1 == tasks.size() || tasks[i + 1].observation != tasks[i].observation;
    EXPECT_EQ(last_of_observation, std::string(tasks[i].commands.back().name()) == "release")
        << tasks[i].instance;
  }
}

// examples/slide-to-wall mixes both kinds: box1, on the table from the start, slid into the wall (A-to-C)
// is grasped in place at its pre-world pose, without detach or transport; cube2 then comes from the
// warehouse through them. The trace says which is which.
TEST(Planner, MixedDemonstrationPicksUpInPlaceAndFromTheWarehouse) {
  testing::Planned p = plan_example("slide-to-wall");
  ASSERT_TRUE(p.result.found) << p.result.no_answer;
  const auto& tasks = p.result.program.tasks;
  std::vector<std::string> models;
  for (const ProgramTask& t : tasks) models.push_back(t.task_model);
  EXPECT_EQ(models, (std::vector<std::string>{"A-to-C", "A-to-S", "S-to-S", "S-to-A"}));
  // box1: the grasp, in place, opens its only task, which enters where box1 rests.
  const ProgramTask& slide = tasks[0];
  EXPECT_EQ(slide.object, "box1");
  const auto* grasp = std::get_if<GraspCommand>(&slide.commands.front().motion);
  ASSERT_NE(grasp, nullptr);
  EXPECT_TRUE(grasp->in_place);
  EXPECT_EQ(grasp->grasp, slide.slots["grasp"]);
  const Eigen::Isometry3d X_WB_pre = p.demonstration.observations[0].find("box1")->X_WB;
  EXPECT_TRUE(demons::pose_from_value(slide.slots["entry-configuration"]).isApprox(X_WB_pre, 1e-9));
  const auto* first_move = std::get_if<MoveCommand>(&slide.commands[1].motion);
  ASSERT_NE(first_move, nullptr);
  EXPECT_TRUE(first_move->X_WB_from.isApprox(X_WB_pre, 1e-9));
  // The slide stays on the table: the move to the approach keeps the height.
  EXPECT_NEAR(first_move->X_WB_to.translation().z(), X_WB_pre.translation().z(), 1e-9);
  EXPECT_STREQ(slide.commands.back().name(), "release");
  // cube2: from the warehouse, as before.
  const auto* detach_grasp = std::get_if<GraspCommand>(&tasks[1].commands.front().motion);
  ASSERT_NE(detach_grasp, nullptr);
  EXPECT_FALSE(detach_grasp->in_place);
  EXPECT_EQ(detach_grasp->object, "cube2");
  bool said = false;
  for (const frames::TraceEvent& e : p.state->trace().events()) {
    said = said || e.note.find(
                       "box1 is grasped in place at A-to-C#1's entry-configuration (its pose in "
                       "before.yaml), no detach and no transport") != std::string::npos;
  }
  EXPECT_TRUE(said);
  const ReplayResult r = replay(p.result.program, p.demonstration, Shipped::get().parameters);
  EXPECT_TRUE(r.reproduced) << r.reason;
}

// examples/corner with cube1 already on the corner's floor plate, 6 cm out along x and 7 cm along y, and
// pushed from there into the corner: the path A-to-C, C-to-F from where it rests, one grasp in place
// opening the first task and one release closing the last, the second task entering at the first's goal.
TEST(Planner, PartPushedIntoACornerFromWhereItRestsIsGraspedOnceInPlace) {
  Shipped& s = Shipped::get();
  Demonstration d = s.example("corner");
  world::World pre = d.observations[1];
  pre.objects[static_cast<std::size_t>(pre.index_of("cube1"))].X_WB =
      Eigen::Translation3d(0.0, 0.01, 0.02) * Eigen::Isometry3d::Identity();
  d.observations[0] = pre;
  frames::WorkingState state(s.kb, s.model.demons(), true);
  const PlanResult r = plan_demonstration(d, state, s.parameters, s.graph);
  ASSERT_TRUE(r.found) << r.no_answer;
  ASSERT_EQ(r.program.tasks.size(), 2u);
  const ProgramTask& c = r.program.tasks[0];
  const ProgramTask& f = r.program.tasks[1];
  EXPECT_EQ(c.task_model, "A-to-C");
  EXPECT_EQ(f.task_model, "C-to-F");
  const auto* grasp = std::get_if<GraspCommand>(&c.commands.front().motion);
  ASSERT_NE(grasp, nullptr);
  EXPECT_TRUE(grasp->in_place);
  EXPECT_STREQ(f.commands.front().name(), "move");
  EXPECT_STREQ(c.commands.back().name(), "align");
  EXPECT_STREQ(f.commands.back().name(), "release");
  EXPECT_EQ(f.slots["entry-configuration"], c.slots["goal-configuration"]);
  EXPECT_EQ(f.slots["grasp"], c.slots["grasp"]);
  const ReplayResult replayed = replay(r.program, d, s.parameters);
  EXPECT_TRUE(replayed.reproduced) << replayed.reason;
}

// The walls of the stepped holes rise 0.06 m above the stick's bottom at the goal: the grasps at 0.065 m
// put the fingertips (0.005 m below the grasp point) on the wall tops, which is a collision, so the
// stick is held by an end grasp (0.07 m), and every finger keeps clear of every wall at every goal.
//
//        |F|  |F|     fingertips at 0.075 m (world)
//   _____|F|__|F|_____ walls end at 0.07 m
//   |wall|  stick |   |
TEST(Planner, SteppedHolesHoldEachStickAboveTheTallestWall) {
  testing::Planned p = plan_example("stepped-holes");
  ASSERT_TRUE(p.result.found) << p.result.no_answer;
  const demons::FingerGeometry& fingers = Shipped::get().parameters.fingers;
  for (const ProgramTask& t : p.result.program.tasks) {
    if (t.kind != "assembly") continue;
    SCOPED_TRACE(t.instance);
    const demons::Grasp g = demons::grasp_from_value(t.slots["grasp"]);
    const world::World& post = p.demonstration.observations[static_cast<std::size_t>(t.observation)];
    const Eigen::Isometry3d X_WB = demons::pose_from_value(t.slots["goal-configuration"]);
    const demons::FingerClearance c =
        demons::check_fingers(g, fingers, X_WB, demons::obstacles_of(post, t.object));
    EXPECT_FALSE(c.collides) << g.name << " touches " << c.obstacle;
    // Independently: a grasp from above has its fingertips lowest; their height against the tallest
    // wall (0.07 m).
    ASSERT_TRUE((X_WB.linear() * g.approach_B).isApprox(-Eigen::Vector3d::UnitZ(), 1e-9)) << g.name;
    const Eigen::Vector3d tip_W = X_WB * (g.p_BG + 0.5 * fingers.depth * g.approach_B);
    EXPECT_GT(tip_W.z(), 0.07 + 1e-3) << g.name;
  }
}

TEST(Planner, TransportRunsAtTheSafeHeightFromDepartureToArrival) {
  testing::Planned p = plan_example("paper");
  ASSERT_TRUE(p.result.found);
  for (std::size_t i = 0; i + 2 < p.result.program.tasks.size(); ++i) {
    const ProgramTask& detach = p.result.program.tasks[i];
    if (detach.task_model != "A-to-S") continue;
    const ProgramTask& transport = p.result.program.tasks[i + 1];
    const ProgramTask& assembly = p.result.program.tasks[i + 2];
    EXPECT_EQ(transport.slots["entry-configuration"], detach.slots["goal-configuration"]);
    EXPECT_EQ(transport.slots["goal-configuration"], assembly.slots["entry-configuration"]);
    ASSERT_EQ(transport.slots["via-configurations"].size(), 2u);
    for (const auto& via : transport.slots["via-configurations"])
      EXPECT_DOUBLE_EQ(via["position"][2].get<double>(), 0.30);
    // The detach is the paper's 1 cm up from the warehouse pose.
    const Eigen::Isometry3d entry = demons::pose_from_value(detach.slots["entry-configuration"]);
    const Eigen::Isometry3d goal = demons::pose_from_value(detach.slots["goal-configuration"]);
    EXPECT_TRUE((goal.translation() - entry.translation()).isApprox(Eigen::Vector3d(0, 0, 0.01), 1e-9));
  }
}

TEST(Planner, TraceShowsEveryDemonFiringOfTheGraspChoice) {
  testing::Planned p = plan_example("plates");
  ASSERT_TRUE(p.result.found);
  int grasp_inputs = 0;
  bool select = false;
  for (const frames::TraceEvent& e : p.state->trace().events()) {
    if (e.kind == frames::EventKind::kDemonEnter && e.demon == "select-grasp") select = true;
    if (e.kind == frames::EventKind::kInput && e.demon == "select-grasp") ++grasp_inputs;
  }
  EXPECT_TRUE(select);
  EXPECT_GT(grasp_inputs, 2);  // The candidates' count and each candidate's evaluation.
}

}  // namespace
}  // namespace apo::planning
