// The program's motion as the pictures read it: against the shipped examples' programs, each task's
// last key frame is where the post world has its part (for the last task of each observation), each
// task starts where the previous one left the part, and the gripper is at the part's pose times the grasp
// frame the program's grasp command writes (computed here from the JSON), holding the part from the grasp
// to the release, with the kind and opening of the knowledge base's gripper.
#include "engine/view/program_motion.hpp"

#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <fstream>
#include <map>
#include <nlohmann/json.hpp>
#include <sstream>
#include <string>

#include "engine/pipeline/model.hpp"
#include "engine/planning/demonstration.hpp"
#include "engine/planning/program.hpp"

namespace {

using nlohmann::json;

struct Example {
  apo::planning::Demonstration demonstration;
  apo::planning::Program program;
  json written;  // the program's JSON, read here
  apo::world::World start;
};

apo::pipeline::Model& model() {
  static apo::pipeline::Model m = apo::pipeline::Model::load(std::string(APO_SOURCE_DIR) + "/kb");
  return m;
}

Example example(const std::string& name) {
  const std::string folder = std::string(APO_SOURCE_DIR) + "/examples/" + name;
  Example e{apo::planning::load_demonstration(folder + "/demonstration.yaml", model().kb(), model().cache()),
            apo::planning::load_program(folder + "/expected/program.json"),
            {},
            {}};
  std::ifstream in(folder + "/expected/program.json");
  std::stringstream text;
  text << in.rdbuf();
  e.written = json::parse(text.str());
  // The scene replay starts from: the first observation and the parts waiting in the warehouse.
  e.start = e.demonstration.observations.front();
  for (const apo::world::WorldObject& o : e.demonstration.warehouse.objects)
    if (e.start.index_of(o.name) < 0) e.start.objects.push_back(o);
  return e;
}

double difference(const Eigen::Isometry3d& a, const Eigen::Isometry3d& b) {
  return (a.matrix() - b.matrix()).cwiseAbs().maxCoeff();
}

// The grasp frame G in the part's frame as a program writes the grasp: origin at `position`, z along
// `approach`, x along `closing`.
Eigen::Isometry3d grasp_frame(const json& grasp) {
  auto v3 = [](const json& a) { return Eigen::Vector3d(a[0], a[1], a[2]); };
  const Eigen::Vector3d z = v3(grasp["approach"]).normalized(), x = v3(grasp["closing"]).normalized();
  Eigen::Isometry3d X = Eigen::Isometry3d::Identity();
  X.linear().col(0) = x;
  X.linear().col(1) = z.cross(x);
  X.linear().col(2) = z;
  X.translation() = v3(grasp["position"]);
  return X;
}

// Checks every task of `name` against its demonstration and the program's JSON.
void check_example(const std::string& name) {
  const Example e = example(name);
  const auto tasks = apo::view::program_motion(e.program, e.start, model().parameters());
  ASSERT_EQ(tasks.size(), e.written["tasks"].size());
  std::map<std::string, Eigen::Isometry3d> at;  // where each part is so far
  for (const apo::world::WorldObject& o : e.start.objects) at[o.name] = o.X_WB;
  std::map<std::string, json> holding;  // the grasp each held part is held by, from the JSON
  for (std::size_t i = 0; i < tasks.size(); ++i) {
    const apo::view::TimelineTask& task = tasks[i];
    const json& written = e.written["tasks"][i];
    SCOPED_TRACE(task.instance);
    EXPECT_EQ(task.instance, written["instance"]);
    EXPECT_EQ(task.object, written["object"]);
    EXPECT_EQ(task.observation, written["observation"]);
    ASSERT_FALSE(task.keys.empty());
    EXPECT_EQ(task.keys.front().command, "start");
    EXPECT_LT(difference(task.keys.front().X_WB, at.at(task.object)), 1e-12);
    // The held flag per key, from the commands: a key for each command, more for via poses and an
    // insert's from, which do not change it.
    bool held = holding.contains(task.object);
    const json held_by = held ? holding.at(task.object) : json(nullptr);
    std::size_t k = 0;
    EXPECT_EQ(task.keys[k].held, held);
    for (const json& command : written["commands"]) {
      const std::string kind = command["command"];
      if (kind == "grasp") holding[command["object"]] = command["grasp"], held = true;
      if (kind == "release") holding.erase(command["object"].get<std::string>()), held = false;
      while (++k < task.keys.size() && task.keys[k].command != kind) EXPECT_EQ(task.keys[k].held, held);
      ASSERT_LT(k, task.keys.size()) << "no key for " << kind;
      EXPECT_EQ(task.keys[k].held, held) << kind;
    }
    EXPECT_EQ(k + 1, task.keys.size());
    // The gripper: the grasp the part is held by during the task (it takes hold in it, or held it before).
    json grasp = held_by;
    for (const json& command : written["commands"])
      if (command["command"] == "grasp" && grasp.is_null()) grasp = command["grasp"];
    ASSERT_EQ(task.gripper.has_value(), !grasp.is_null());
    if (task.gripper) {
      const bool suction = grasp.value("gripper-kind", "parallel-jaw") == "suction";
      EXPECT_EQ(task.gripper->kind, suction ? apo::recognition::GripperKind::kSuction
                                            : apo::recognition::GripperKind::kParallelJaw);
      EXPECT_EQ(task.gripper->name, grasp.value("gripper", "standard-jaw"));
      EXPECT_EQ(task.gripper->grasp, grasp["name"]);
      if (!suction) {
        EXPECT_DOUBLE_EQ(task.gripper->width, grasp["width"].get<double>());
      }
      const apo::recognition::Gripper* gripper = model().parameters().gripper(task.gripper->name);
      ASSERT_NE(gripper, nullptr);
      if (suction) {
        EXPECT_EQ(task.gripper->cup.radius, gripper->cup.radius);
      } else {
        EXPECT_EQ(task.gripper->max_opening, gripper->fingers.max_opening);
      }
      const Eigen::Isometry3d X_BG = grasp_frame(grasp);
      for (const apo::view::KeyPose& key : task.keys) {
        ASSERT_TRUE(key.X_WG.has_value()) << key.command;
        EXPECT_LT(difference(*key.X_WG, key.X_WB * X_BG), 1e-9) << key.command;
      }
    }
    at[task.object] = task.keys.back().X_WB;
    // The last task of an observation leaves its part where that observation has it.
    const bool last_of_observation = i + 1 == tasks.size() || tasks[i + 1].observation != task.observation;
    if (last_of_observation) {
      const apo::world::World& post =
          e.demonstration.observations.at(static_cast<std::size_t>(task.observation));
      const apo::world::WorldObject* part = post.find(task.object);
      ASSERT_NE(part, nullptr);
      EXPECT_LT(difference(task.keys.back().X_WB, part->X_WB), 1e-9);
    }
  }
}

TEST(ProgramMotion, ThePaperProgramsKeysEndAtThePostWorldsPosesWithTheJawAtTheGrasp) {
  check_example("paper");
}

TEST(ProgramMotion, ASuctionProgramsKeysCarryTheCupAtItsGraspFromGraspToRelease) {
  check_example("corner-suction");
}

TEST(ProgramMotion, ATaskHeldFromAnEarlierGraspKeepsItsGripperUntilItsRelease) {
  const Example e = example("paper");
  const auto tasks = apo::view::program_motion(e.program, e.start, model().parameters());
  ASSERT_GE(tasks.size(), 4u);
  // S-to-S#1 moves the castle A-to-S#1 took hold of; S-to-A#1 releases it; A-to-S#2 grasps the block.
  EXPECT_EQ(tasks[1].instance, "S-to-S#1");
  ASSERT_TRUE(tasks[1].gripper.has_value());
  EXPECT_EQ(tasks[1].gripper->grasp, "top-x");
  for (const apo::view::KeyPose& key : tasks[1].keys) EXPECT_TRUE(key.held) << key.command;
  EXPECT_FALSE(tasks[2].keys.back().held);
  EXPECT_TRUE(tasks[2].keys.back().X_WG.has_value());  // the gripper stays where it let go
  EXPECT_FALSE(tasks[3].keys.front().held);
  EXPECT_DOUBLE_EQ(tasks[3].gripper->width, 0.08);
}

}  // namespace
