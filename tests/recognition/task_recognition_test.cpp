#include "engine/recognition/task_recognition.hpp"

#include <gtest/gtest.h>

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <random>
#include <set>
#include <string>
#include <vector>

#include "engine/frames/knowledge_base.hpp"
#include "engine/geometry/angle.hpp"
#include "engine/world/kb_models.hpp"
#include "engine/world/world_file.hpp"
#include "tests/support/scratch_folder.hpp"

namespace apo::recognition {
namespace {

using geometry::Relation;

struct Fixture {
  frames::KnowledgeBase kb = frames::KnowledgeBase::load(APO_SOURCE_DIR "/kb");
  ProcedureGraph graph = ProcedureGraph::from_knowledge_base(kb);
  RecognitionOptions options = RecognitionOptions::from_parameters(Parameters::from_knowledge_base(kb));
  world::ModelCache cache;
  world::ModelResolver resolver = world::kb_model_resolver(kb);

  world::World load(const std::filesystem::path& file) { return world::load_world(file, resolver, cache); }
  Recognition run(const std::string& pre, const std::string& post) {
    return recognize(load(APO_SOURCE_DIR "/examples/" + pre), load(APO_SOURCE_DIR "/examples/" + post), graph,
                     options);
  }
};

Fixture& fixture() {
  static Fixture f;
  return f;
}

std::string spelled(const Recognition& r) {
  std::string text;
  for (const RecognizedTask& task : r.tasks) text += (text.empty() ? "" : " ") + task.task_model;
  return text;
}

std::string trace(const Recognition& r) {
  std::string text = r.explanation + "\n";
  for (const std::string& note : r.notes) text += note + "\n";
  return text;
}

// Every observed task of examples/ (README.md): pre, post, manipulated object, relation after, path.
struct ExampleTask {
  const char* pre;
  const char* post;
  const char* manipulated;
  char after;
  const char* path;
};
const ExampleTask kExampleTasks[] = {
    {"paper/before.yaml", "paper/after-castle.yaml", "castle1", 'A', "S-to-A"},
    {"paper/after-castle.yaml", "paper/after-block.yaml", "block1", 'A', "S-to-A"},
    {"paper/after-block.yaml", "paper/after-stick.yaml", "stick1", 'E', "S-to-E"},
    {"corner/before.yaml", "corner/after.yaml", "cube1", 'F', "S-to-A A-to-C C-to-F"},
    {"channel/before.yaml", "channel/after-middle.yaml", "cube1", 'D', "S-to-B B-to-D"},
    {"channel/after-middle.yaml", "channel/after-end.yaml", "cube2", 'G', "S-to-B B-to-D D-to-G"},
    {"plates/before.yaml", "plates/after.yaml", "cube1", 'B', "S-to-A A-to-B"},
    {"blind-hole/before.yaml", "blind-hole/after.yaml", "stick1", 'H', "S-to-E E-to-H"},
    {"stepped-holes/before.yaml", "stepped-holes/after-1.yaml", "stick1", 'E', "S-to-A A-to-E"},
    {"stepped-holes/after-1.yaml", "stepped-holes/after-2.yaml", "stick2", 'E', "S-to-B B-to-E"},
    {"stepped-holes/after-2.yaml", "stepped-holes/after-3.yaml", "stick3", 'E', "S-to-A A-to-C C-to-E"},
    {"stepped-holes/after-3.yaml", "stepped-holes/after-4.yaml", "stick4", 'E', "S-to-B B-to-D D-to-E"},
    {"fragile/before.yaml", "fragile/after-block1.yaml", "block1", 'A', "S-to-A"},
    {"fragile/after-block1.yaml", "fragile/after-glass.yaml", "glass1", 'A', "S-to-A-fragile"},
    {"fragile/after-glass.yaml", "fragile/after-stick1.yaml", "stick1", 'E', "S-to-E"},
    {"fragile/after-stick1.yaml", "fragile/after-stick2.yaml", "stick2", 'E', "S-to-E"},
};

class ExampleTasks : public ::testing::TestWithParam<ExampleTask> {};

TEST_P(ExampleTasks, RecognisesTheManipulatedObjectRelationsAndPath) {
  const ExampleTask& example = GetParam();
  const Recognition r = fixture().run(example.pre, example.post);
  ASSERT_EQ(r.status, RecognitionStatus::kRecognized) << trace(r);
  EXPECT_EQ(r.manipulated.name, example.manipulated);
  EXPECT_TRUE(r.manipulated.appeared);
  EXPECT_EQ(r.before, Relation::S);
  EXPECT_EQ(geometry::relation_letter(r.after), example.after);
  EXPECT_EQ(spelled(r), example.path) << trace(r);
}

TEST_P(ExampleTasks, TheLastGoalIsThePostPoseAndTheTasksChain) {
  const ExampleTask& example = GetParam();
  const Recognition r = fixture().run(example.pre, example.post);
  ASSERT_EQ(r.status, RecognitionStatus::kRecognized) << trace(r);
  ASSERT_FALSE(r.tasks.empty());
  EXPECT_TRUE(r.tasks.back().X_WB_goal.isApprox(r.X_WB_post));
  EXPECT_EQ(r.tasks.front().start, Relation::S);
  EXPECT_EQ(r.tasks.back().end, r.after);
  for (std::size_t i = 0; i < r.tasks.size(); ++i) {
    const RecognizedTask& task = r.tasks[i];
    if (i > 0) {
      EXPECT_EQ(r.tasks[i - 1].end, task.start);
    }
    // Each goal is the next one moved back along the next task's approach direction (a translation).
    if (i + 1 < r.tasks.size()) {
      const RecognizedTask& next = r.tasks[i + 1];
      EXPECT_TRUE(task.X_WB_goal.translation().isApprox(
          next.X_WB_goal.translation() + next.d_W * next.distance, 1e-12));
    }
    EXPECT_NEAR(task.d_W.norm(), 1.0, 1e-12);
    EXPECT_FALSE(task.action.empty());
  }
}

INSTANTIATE_TEST_SUITE_P(Examples, ExampleTasks, ::testing::ValuesIn(kExampleTasks));

// The thirteen task models of Table I, and the shipped variant, are all used by the examples.
TEST(TaskRecognition, TheExamplesUseAllThirteenTaskModelsAndTheVariant) {
  std::set<std::string> used;
  for (const ExampleTask& example : kExampleTasks) {
    for (const RecognizedTask& task : fixture().run(example.pre, example.post).tasks)
      used.insert(task.task_model);
  }
  EXPECT_EQ(used.size(), 14u);
  EXPECT_TRUE(used.count("S-to-A-fragile"));
  EXPECT_EQ(used.size(), fixture().graph.arcs().size());
}

TEST(TaskRecognition, TheSameWorldTwiceHasNoManipulatedObject) {
  const Recognition r = fixture().run("paper/after-castle.yaml", "paper/after-castle.yaml");
  EXPECT_EQ(r.status, RecognitionStatus::kNoManipulatedObject);
  EXPECT_FALSE(r.explanation.empty());
}

TEST(TaskRecognition, TwoNewObjectsAreSeveralAndNamed) {
  const Recognition r = fixture().run("paper/before.yaml", "paper/after-block.yaml");
  EXPECT_EQ(r.status, RecognitionStatus::kSeveralManipulatedObjects);
  EXPECT_NE(r.explanation.find("castle1 appeared"), std::string::npos) << r.explanation;
  EXPECT_NE(r.explanation.find("block1 appeared"), std::string::npos) << r.explanation;
}

TEST(TaskRecognition, AnObjectTakenAwayIsADisassembly) {
  const Recognition r = fixture().run("paper/after-castle.yaml", "paper/before.yaml");
  EXPECT_EQ(r.status, RecognitionStatus::kObjectRemoved);
  EXPECT_NE(r.explanation.find("castle1"), std::string::npos);
}

// World files written for one test, in a fresh folder.
class WorldFiles : public ::testing::Test {
 protected:
  std::filesystem::path write(const std::string& name, const std::string& objects) {
    const std::filesystem::path file = dir_ / name;
    std::ofstream(file) << "world: " << name << "\nobjects:\n" << objects;
    return file;
  }
  Recognition run(const std::filesystem::path& pre, const std::filesystem::path& post) {
    return recognize(fixture().load(pre), fixture().load(post), fixture().graph, fixture().options);
  }
  const apo::testing::ScratchFolder scratch_{"recognition"};
  const std::filesystem::path& dir_ = scratch_.path();
};

const char* kTable = "  - {name: table, model: table, pose: {position: [0, 0, 0], rpy: [0, 0, 0]}}\n";

TEST_F(WorldFiles, ACastleSunkIntoTheTableIsInterpenetrating) {
  const auto pre = write("pre.yaml", kTable);
  const auto post =
      write("post.yaml", std::string(kTable) +
                             "  - {name: castle1, model: castle, pose: {position: [0, 0, -0.01], "
                             "rpy: [0, 0, 0]}}\n");
  const Recognition r = run(pre, post);
  EXPECT_EQ(r.status, RecognitionStatus::kInterpenetrating);
  EXPECT_NE(r.explanation.find("table"), std::string::npos) << r.explanation;
}

TEST_F(WorldFiles, AStickLockedBetweenTwoHoleBottomsIsIAndNoTaskModelReachesIt) {
  //   upper socket, upside down, its hole's bottom on the stick's top; the stick on the lower hole's bottom
  const std::string sockets =
      "  - {name: lower, model: socket, pose: {position: [0, 0, 0], rpy: [0, 0, 0]}}\n"
      "  - {name: upper, model: socket, pose: {position: [0, 0, 0.10], rpy: [180, 0, 0]}}\n";
  const auto pre = write("pre.yaml", sockets);
  const auto post =
      write("post.yaml",
            sockets + "  - {name: stick1, model: stick, pose: {position: [0, 0, 0.01], rpy: [0, 0, 0]}}\n");
  const Recognition r = run(pre, post);
  EXPECT_EQ(r.status, RecognitionStatus::kNoTaskModel) << trace(r);
  EXPECT_EQ(r.after, Relation::I);
  EXPECT_NE(r.explanation.find("relation I"), std::string::npos) << r.explanation;
}

TEST_F(WorldFiles, AnObjectLeftInTheAirHasNoTaskModel) {
  const auto pre = write("pre.yaml", kTable);
  const auto post = write("post.yaml", std::string(kTable) +
                                           "  - {name: cube1, model: cube, pose: {position: [0, 0, 0.2], "
                                           "rpy: [0, 0, 0]}}\n");
  const Recognition r = run(pre, post);
  EXPECT_EQ(r.status, RecognitionStatus::kNoTaskModel);
  EXPECT_EQ(r.after, Relation::S);
}

// A cube on the table moved elsewhere on it keeps relation A, which no task model of Table I moves: it is
// recognised as lifted into free space first, then set down (S-to-A), as a robot would repeat it.
TEST_F(WorldFiles, ACubeMovedElsewhereOnTheTableKeepsAAndIsLiftedAndSetDown) {
  const auto pre =
      write("pre.yaml", std::string(kTable) +
                            "  - {name: cube1, model: cube, pose: {position: [0, 0, 0], rpy: [0, 0, 0]}}\n");
  const auto post = write("post.yaml", std::string(kTable) +
                                           "  - {name: cube1, model: cube, pose: {position: [0.1, 0, 0], "
                                           "rpy: [0, 0, 0]}}\n");
  const Recognition r = run(pre, post);
  ASSERT_EQ(r.status, RecognitionStatus::kRecognized) << trace(r);
  EXPECT_FALSE(r.manipulated.appeared);
  EXPECT_EQ(r.before, Relation::A);
  EXPECT_EQ(r.after, Relation::A);
  EXPECT_TRUE(r.lifted);
  EXPECT_EQ(spelled(r), "S-to-A");
}

TEST_F(WorldFiles, ACubeSlidOnTheTableIntoTheCornerOfTwoPlatesIsAToC) {
  // A cube already on the table is pushed against a plate standing on it: A before, C after (A-to-C).
  const std::string plate =
      "  - {name: plate1, model: plate-tall, pose: {position: [0.05, 0, 0], rpy: [0, 0, 0]}}\n";
  const auto pre = write(
      "pre.yaml", std::string(kTable) + plate +
                      "  - {name: cube1, model: cube, pose: {position: [-0.1, 0, 0], rpy: [0, 0, 0]}}\n");
  const auto post = write("post.yaml", std::string(kTable) + plate +
                                           "  - {name: cube1, model: cube, pose: {position: [0.02, 0, 0], "
                                           "rpy: [0, 0, 0]}}\n");
  const Recognition r = run(pre, post);
  ASSERT_EQ(r.status, RecognitionStatus::kRecognized) << trace(r);
  EXPECT_EQ(r.before, Relation::A);
  EXPECT_EQ(r.after, Relation::C);
  EXPECT_EQ(spelled(r), "A-to-C");
}

// A cube (all faces of one area) resting on the table and pushed against a wall, the wall yawed and
// shifted at random (seeded): the table and wall contacts tie by criterion 3, and the pre world shows
// the cube on the table, so the sweep keeps the table and the task slides along it: A(table) to C.
//
//   pre:  |wall|      [c]          post:  |wall|[c]
//   ==========================     ==========================
struct CubeAgainstWall {
  std::string wall;  // The wall's world line.
  std::string pre;   // The cube where it rests before.
  std::string post;  // The cube against the wall.
};

std::string pose_line(const std::string& name, const std::string& model, const Eigen::Vector2d& p_W,
                      double yaw_deg) {
  char buffer[160];
  std::snprintf(buffer, sizeof buffer,
                "  - {name: %s, model: %s, pose: {position: [%.6f, %.6f, 0], rpy: [0, 0, %.6f]}}\n",
                name.c_str(), model.c_str(), p_W.x(), p_W.y(), yaw_deg);
  return buffer;
}

// The wall (plate-tall, its face 0.01 m from its centre) at a random yaw and shift; the cube (0.04 m)
// flush against that face after, and 0.12 m out from it, yawed a little, before.
CubeAgainstWall cube_against_wall(std::mt19937& random) {
  std::uniform_real_distribution<double> yaw(-180.0, 180.0), shift(-0.05, 0.05), along(-0.07, 0.07),
      twist(-20.0, 20.0);
  const double yaw_deg = yaw(random);
  const Eigen::Vector2d p_W_wall(shift(random), shift(random));
  const Eigen::Rotation2Dd R(geometry::radians(yaw_deg));
  const double y_post = along(random);
  const double y_pre = along(random);
  return {pose_line("wall1", "plate-tall", p_W_wall, yaw_deg),
          pose_line("cube1", "cube", p_W_wall + R * Eigen::Vector2d(0.15, y_pre), yaw_deg + twist(random)),
          pose_line("cube1", "cube", p_W_wall + R * Eigen::Vector2d(0.03, y_post), yaw_deg)};
}

TEST_F(WorldFiles, ACubeOnTheTablePushedIntoAWallSlidesAlongTheTable) {
  std::mt19937 random(12);
  for (int trial = 0; trial < 6; ++trial) {
    const CubeAgainstWall scene = cube_against_wall(random);
    const auto pre = write("pre.yaml", kTable + scene.wall + scene.pre);
    const auto post = write("post.yaml", kTable + scene.wall + scene.post);
    const Recognition r = run(pre, post);
    ASSERT_EQ(r.status, RecognitionStatus::kRecognized) << trial << "\n" << trace(r);
    EXPECT_EQ(r.before, Relation::A) << trial;
    EXPECT_EQ(r.after, Relation::C) << trial;
    EXPECT_EQ(spelled(r), "A-to-C") << trial << "\n" << trace(r);
    EXPECT_FALSE(r.lifted) << trial;
    // The start stage (the last) touches the table only: its one contact direction is +z.
    const DisassemblyStage& start = r.path.stages.back();
    ASSERT_EQ(start.classification.directions_W.size(), 1u) << trial << "\n" << trace(r);
    EXPECT_GT(start.classification.directions_W[0].normalized().z(), 0.999) << trial << "\n" << trace(r);
    // The task's motion out of C left the wall: horizontal.
    ASSERT_EQ(r.tasks.size(), 1u);
    EXPECT_NEAR(r.tasks[0].d_W.z(), 0.0, 1e-9) << trial << "\n" << trace(r);
    EXPECT_NE(trace(r).find(
                  "it keeps the contacts the object has in the pre world, normal(s) (0.000, 0.000, 1.000)"),
              std::string::npos)
        << trace(r);
  }
}

// The same cube in the same final poses arriving from the warehouse (not in the pre world) has no
// contacts before to keep: criterion 3 alone chooses, as before the preference existed.
TEST_F(WorldFiles, ACubeFromTheWarehousePutAgainstAWallKeepsItsPathOfCriterionThree) {
  std::mt19937 random(12);
  for (int trial = 0; trial < 6; ++trial) {
    const CubeAgainstWall scene = cube_against_wall(random);
    const auto pre = write("pre.yaml", kTable + scene.wall);
    const auto post = write("post.yaml", kTable + scene.wall + scene.post);
    const Recognition r = run(pre, post);
    ASSERT_EQ(r.status, RecognitionStatus::kRecognized) << trial << "\n" << trace(r);
    EXPECT_EQ(spelled(r), "S-to-A A-to-C") << trial << "\n" << trace(r);
    EXPECT_EQ(trace(r).find("pre world"), std::string::npos) << trace(r);
  }
}

// A stick standing on the table (A) is put into a block's through hole, hanging on nothing (E): no path
// of task models starts at A (the sweep leaves E straight into free space), so the stick was lifted
// first, and the path is S-to-E from free space.
//
//   pre:  |s|   [block]        post:  [bl|s|ck]
//   ======================     ======================
TEST_F(WorldFiles, AStickMovedFromTheTableIntoAHoleWasLiftedFirst) {
  const std::string block =
      "  - {name: block1, model: block, pose: {position: [0.1, 0.05, 0], rpy: [0, 0, 0]}}\n";
  const auto pre = write(
      "pre.yaml", std::string(kTable) + block +
                      "  - {name: stick1, model: stick, pose: {position: [-0.2, 0, 0], rpy: [0, 0, 0]}}\n");
  const auto post = write("post.yaml", std::string(kTable) + block +
                                           "  - {name: stick1, model: stick, pose: {position: [0.1, 0.05, "
                                           "0.01], rpy: [0, 0, 0]}}\n");
  const Recognition r = run(pre, post);
  ASSERT_EQ(r.status, RecognitionStatus::kRecognized) << trace(r);
  EXPECT_EQ(r.before, Relation::A);
  EXPECT_EQ(r.after, Relation::E);
  EXPECT_TRUE(r.lifted);
  EXPECT_EQ(spelled(r), "S-to-E");
  EXPECT_NE(r.explanation.find("lifted first"), std::string::npos) << r.explanation;
}

// The shipped variant S-to-A-fragile applies to the glass block (max-contact-force 5 N) and not to the
// block, which has no max-contact-force; each choice says why the other model was not taken.
TEST(TaskRecognition, EachTaskSaysWhichTaskModelWasChosenAndWhyNotTheOthers) {
  const Recognition block = fixture().run("fragile/before.yaml", "fragile/after-block1.yaml");
  ASSERT_EQ(block.status, RecognitionStatus::kRecognized) << trace(block);
  ASSERT_EQ(block.choices.size(), 1u);
  EXPECT_EQ(block.choices[0].chosen->task_model, "S-to-A");
  ASSERT_EQ(block.choices[0].rejected.size(), 1u);
  EXPECT_EQ(block.choices[0].rejected[0].task_model, "S-to-A-fragile");
  EXPECT_EQ(block.choices[0].rejected[0].reason,
            "not applicable: object block1 (block) has no value for slot max-contact-force");

  const Recognition glass = fixture().run("fragile/after-block1.yaml", "fragile/after-glass.yaml");
  ASSERT_EQ(glass.status, RecognitionStatus::kRecognized) << trace(glass);
  ASSERT_EQ(glass.choices.size(), 1u);
  EXPECT_EQ(glass.choices[0].chosen->task_model, "S-to-A-fragile");
  EXPECT_EQ(
      glass.choices[0].why,
      "object glass1 (glass-block) has max-contact-force 5 below 10; the most specific applicable model");
  ASSERT_EQ(glass.choices[0].rejected.size(), 1u);
  EXPECT_EQ(glass.choices[0].rejected[0].reason, "less specific than S-to-A-fragile");
  // The path the demons instantiate is the chosen one, and the reasoning says why.
  EXPECT_EQ(glass.path.arcs.at(0)->task_model, "S-to-A-fragile");
  EXPECT_NE(glass.explanation.find("through path S-to-A-fragile"), std::string::npos) << glass.explanation;
  EXPECT_NE(trace(glass).find("task 1 of glass1, task model for S to A: S-to-A-fragile"), std::string::npos)
      << trace(glass);
}

TEST(TaskRecognition, ParametersComeFromTheKnowledgeBase) {
  const RecognitionOptions& options = fixture().options;
  EXPECT_DOUBLE_EQ(options.contact.distance, 0.001);
  EXPECT_NEAR(options.contact.angle, 2.0 * 3.14159265358979323846 / 180.0, 1e-15);
  EXPECT_DOUBLE_EQ(options.contact.min_area, 1.0e-6);
  EXPECT_DOUBLE_EQ(options.pose.position, 0.001);
}

// The rules of the parameters frame are tested with their one reader (parameters_test.cpp); here, that
// recognition and its disassembly sweep take the same contact tolerances from it.
TEST(TaskRecognition, OptionsFromParametersGiveTheSweepTheSameContactTolerances) {
  Parameters parameters;
  parameters.contact = {0.002, 0.05, 0.0};
  parameters.pose_change = {0.003, 0.04};
  const RecognitionOptions options = RecognitionOptions::from_parameters(parameters);
  EXPECT_DOUBLE_EQ(options.contact.distance, 0.002);
  EXPECT_DOUBLE_EQ(options.contact.angle, 0.05);
  EXPECT_DOUBLE_EQ(options.contact.min_area, 0.0);
  EXPECT_DOUBLE_EQ(options.sweep.contact.distance, 0.002);
  EXPECT_DOUBLE_EQ(options.sweep.contact.angle, 0.05);
  EXPECT_DOUBLE_EQ(options.sweep.contact.min_area, 0.0);
  EXPECT_DOUBLE_EQ(options.pose.position, 0.003);
  EXPECT_DOUBLE_EQ(options.pose.angle, 0.04);
}

}  // namespace
}  // namespace apo::recognition
