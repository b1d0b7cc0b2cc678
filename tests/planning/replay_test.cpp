#include "engine/planning/replay.hpp"

#include <gtest/gtest.h>

#include "engine/demons/pose_value.hpp"
#include "tests/planning/plan_fixture.hpp"

namespace apo::planning {
namespace {

using testing::plan_example;
using testing::Shipped;

// The index of the first command named `name` of the first task of model `model`.
std::pair<std::size_t, std::size_t> find_command(const Program& p, const std::string& model,
                                                 const std::string& name) {
  for (std::size_t t = 0; t < p.tasks.size(); ++t) {
    if (p.tasks[t].task_model != model) continue;
    for (std::size_t c = 0; c < p.tasks[t].commands.size(); ++c) {
      if (p.tasks[t].commands[c]["command"] == name) return {t, c};
    }
  }
  ADD_FAILURE() << "no command " << name << " in " << model;
  return {0, 0};
}

class ReplayTest : public ::testing::Test {
 protected:
  void SetUp() override {
    planned_ = plan_example("paper");
    ASSERT_TRUE(planned_.result.found);
  }
  ReplayResult run(const Program& p) { return replay(p, planned_.demonstration, Shipped::get().parameters); }
  testing::Planned planned_;
};

TEST_F(ReplayTest, PlannedProgramReproducesThePapersAssembly) {
  const ReplayResult r = run(planned_.result.program);
  EXPECT_TRUE(r.reproduced) << r.reason;
  EXPECT_TRUE(r.reason.empty());
}

//   castle  ____
//          |    |  the align target 1 cm lower puts the castle 1 cm into the table
//   table ==|====|==
TEST_F(ReplayTest, GoalMovedIntoTheTableFails) {
  Program p = planned_.result.program;
  const auto [t, c] = find_command(p, "S-to-A", "align");
  p.tasks[t].commands[c]["to"]["position"][2] = -0.01;
  const ReplayResult r = run(p);
  EXPECT_FALSE(r.reproduced);
  EXPECT_NE(r.reason.find("enters table"), std::string::npos) << r.reason;
}

TEST_F(ReplayTest, GuardedMoveAwayFromTheContactFindsNoContact) {
  Program p = planned_.result.program;
  const auto [t, c] = find_command(p, "S-to-A", "guarded-move");
  p.tasks[t].commands[c]["direction"] = {0, 0, 1};  // Wrong approach: up, away from the table.
  const ReplayResult r = run(p);
  EXPECT_FALSE(r.reproduced);
  EXPECT_NE(r.reason.find("no contact"), std::string::npos) << r.reason;
}

//        stick
//         ||      the whole approach shifted 15 mm in x: the stick comes down on the block's top
//   block |##  ##|  instead of into its hole
TEST_F(ReplayTest, InsertionBesideTheHoleRunsIntoTheBlock) {
  Program p = planned_.result.program;
  auto shift = [](frames::Value& pose) { pose["position"][0] = pose["position"][0].get<double>() + 0.015; };
  for (ProgramTask& task : p.tasks) {
    if (task.object != "stick1") continue;
    for (auto& command : task.commands) {
      if (task.task_model == "S-to-S") {
        shift(command["via"][1]);
        shift(command["to"]);
      } else if (task.task_model == "S-to-E") {
        for (const char* key : {"from", "to"}) {
          if (command.contains(key)) shift(command[key]);
        }
      }
    }
  }
  const ReplayResult r = run(p);
  EXPECT_FALSE(r.reproduced);
  EXPECT_NE(r.reason.find("enters block1"), std::string::npos) << r.reason;
}

TEST_F(ReplayTest, MotionThatDoesNotStartWhereTheObjectIsFails) {
  Program p = planned_.result.program;
  const auto [t, c] = find_command(p, "A-to-S", "move");
  p.tasks[t].commands[c]["from"]["position"][1] = 0.3;
  const ReplayResult r = run(p);
  EXPECT_FALSE(r.reproduced);
  EXPECT_NE(r.reason.find("away from where castle1 is"), std::string::npos) << r.reason;
}

TEST_F(ReplayTest, ProgramThatStopsEarlyLeavesAnObjectAway) {
  Program p = planned_.result.program;
  while (!p.tasks.empty() && p.tasks.back().observation == 3) p.tasks.pop_back();
  const ReplayResult r = run(p);
  EXPECT_FALSE(r.reproduced);
  EXPECT_NE(r.reason.find("stick1"), std::string::npos) << r.reason;
}

TEST_F(ReplayTest, UnknownCommandIsAnInputError) {
  Program p = planned_.result.program;
  p.tasks[0].commands[1]["command"] = "teleport";
  EXPECT_THROW(run(p), InputError);
}

}  // namespace
}  // namespace apo::planning
