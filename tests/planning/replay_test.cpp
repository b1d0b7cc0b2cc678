#include "engine/planning/replay.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <functional>
#include <limits>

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

// The castle's guarded move starts at the approach configuration 30 mm above the table: from rest at
// 0.1 m/s^2 up to 0.01 m/s it needs 0.03 / 0.01 + 0.01 / (2 * 0.1) = 3.05 s to touch.
TEST_F(ReplayTest, GuardedMoveMustMeetItsContactWithinItsTimeout) {
  Program p = planned_.result.program;
  const auto [t, c] = find_command(p, "S-to-A", "guarded-move");
  frames::Value& guarded = p.tasks[t].commands[c];
  ASSERT_EQ(guarded["speed"], 0.01);
  ASSERT_EQ(guarded["acceleration"], 0.1);
  guarded["timeout"] = 3.1;
  EXPECT_TRUE(run(p).reproduced) << run(p).reason;
  guarded["timeout"] = 3.0;
  const ReplayResult r = run(p);
  EXPECT_FALSE(r.reproduced);
  EXPECT_NE(r.reason.find("meets its contact after 30.0 mm in 3.05 s, past its timeout of 3.00 s"),
            std::string::npos)
      << r.reason;
  // Ten times slower, it needs about 30 s, past the default 5 s.
  guarded["timeout"] = 5;
  guarded["speed"] = 0.001;
  EXPECT_NE(run(p).reason.find("past its timeout of 5.00 s"), std::string::npos) << run(p).reason;
}

// The stick's insertion runs 30 mm; at 1 mm/s it takes 30 s and more, past the default 10 s.
TEST_F(ReplayTest, InsertTooSlowForItsTimeoutFails) {
  Program p = planned_.result.program;
  const auto [t, c] = find_command(p, "S-to-E", "insert");
  p.tasks[t].commands[c]["speed"] = 0.001;
  const ReplayResult r = run(p);
  EXPECT_FALSE(r.reproduced);
  EXPECT_NE(r.reason.find("past its timeout of 10.00 s"), std::string::npos) << r.reason;
}

//   castle  ____ ->    the align target 5 mm along x (still on the table): a correction that, through
//   table ==|====|==   5000 N/m, pushes 25 N, above the 20 N force limit
TEST_F(ReplayTest, AlignCorrectionPushingAboveTheForceLimitFails) {
  Program p = planned_.result.program;
  const auto [t, c] = find_command(p, "S-to-A", "align");
  frames::Value& align = p.tasks[t].commands[c];
  align["to"]["position"][0] = align["to"]["position"][0].get<double>() + 0.005;
  align["compliance-gain"] = 5000;
  const ReplayResult r = run(p);
  EXPECT_FALSE(r.reproduced);
  EXPECT_NE(r.reason.find("pushes 25 N, above its force limit of 20 N"), std::string::npos) << r.reason;
}

// Replay reads every motion parameter: one missing, zero, negative, infinite or not a number is a
// malformed program, refused at the command's place.
TEST_F(ReplayTest, MotionParameterThatIsMissingOrNotPositiveFiniteIsAnInputErrorAtTheCommand) {
  const Program planned = parse_program(program_to_json(planned_.result.program).dump(2), "program.json");
  const auto [t, c] = find_command(planned, "S-to-A", "guarded-move");
  for (const char* key : {"speed", "acceleration", "contact-force", "timeout"}) {
    for (const frames::Value& bad : {frames::Value(), frames::Value(0.0), frames::Value(-0.01),
                                     frames::Value(std::numeric_limits<double>::infinity()),
                                     frames::Value(std::nan("")), frames::Value("slow")}) {
      Program p = planned;
      if (bad.is_null()) {
        p.tasks[t].commands[c].erase(key);
      } else {
        p.tasks[t].commands[c][key] = bad;
      }
      try {
        run(p);
        ADD_FAILURE() << key << " = " << bad.dump();
      } catch (const InputError& e) {
        EXPECT_EQ(e.where().file, "program.json");
        EXPECT_EQ(e.where().line, planned.tasks[t].command_where[c].line);
        EXPECT_NE(e.message().find("'" + std::string(key) + "' must be a positive finite number"),
                  std::string::npos)
            << e.what();
      }
    }
  }
}

TEST_F(ReplayTest, UnknownCommandIsAnInputError) {
  Program p = planned_.result.program;
  p.tasks[0].commands[1]["command"] = "teleport";
  EXPECT_THROW(run(p), InputError);
}

// The InputError a replay of `p` throws at its command (t, c); the message must contain `want`.
void expect_input_error_at(const std::function<ReplayResult()>& replay_it, const Program& p, std::size_t t,
                           std::size_t c, const std::string& want) {
  try {
    const ReplayResult r = replay_it();
    ADD_FAILURE() << "no InputError (" << want << "), reproduced " << r.reproduced << ": " << r.reason;
  } catch (const InputError& e) {
    EXPECT_EQ(e.where().file, "program.json");
    EXPECT_EQ(e.where().line, p.tasks[t].command_where[c].line);
    EXPECT_NE(e.message().find(want), std::string::npos) << e.what();
  }
}

// A move to z = 1e6 took a collision check every 2 mm (5e8 of them); one of 5,000 km overflowed its
// step count (undefined behaviour: its collision check was skipped). Positions are bounded by the
// workspace and refused at the command.
TEST_F(ReplayTest, MovePositionOutsideTheWorkspaceIsAnInputErrorAtTheCommand) {
  const Program planned = parse_program(program_to_json(planned_.result.program).dump(2), "program.json");
  const auto [t, c] = find_command(planned, "A-to-S", "move");
  for (const double bad : {1e6, 5e6, -10.5, 1e300}) {
    Program p = planned;
    p.tasks[t].commands[c]["to"]["position"][2] = bad;
    expect_input_error_at([&] { return run(p); }, planned, t, c, "is outside the workspace (10 m");
    if (p.tasks[t].commands[c].contains("via") && !p.tasks[t].commands[c]["via"].empty()) {
      p = planned;
      p.tasks[t].commands[c]["via"][0]["position"][0] = bad;
      expect_input_error_at([&] { return run(p); }, planned, t, c, "via pose 1: position");
    }
  }
  Program p = planned;
  p.tasks[t].commands[c]["via"] = 5;
  expect_input_error_at([&] { return run(p); }, planned, t, c, "field 'via' must be a list of poses, got 5");
}

// max-distance 1e6, 1e308 or infinite stepped 1 mm at a time for ever; a string threw a JSON type error
// (exit 3). It must be a positive finite number within the workspace.
TEST_F(ReplayTest, GuardedMoveMaxDistanceMustBeAPositiveNumberWithinTheWorkspace) {
  const Program planned = parse_program(program_to_json(planned_.result.program).dump(2), "program.json");
  const auto [t, c] = find_command(planned, "S-to-A", "guarded-move");
  for (const frames::Value& bad :
       {frames::Value(1e6), frames::Value(1e308), frames::Value(std::numeric_limits<double>::infinity()),
        frames::Value(std::nan("")), frames::Value(10.001), frames::Value(0.0), frames::Value(-1.0),
        frames::Value("far"), frames::Value()}) {
    Program p = planned;
    if (bad.is_null()) {
      p.tasks[t].commands[c].erase("max-distance");
    } else {
      p.tasks[t].commands[c]["max-distance"] = bad;
    }
    expect_input_error_at([&] { return run(p); }, planned, t, c,
                          "'max-distance' must be a positive number of metres up to 10 (the workspace)");
  }
  Program p = planned;
  p.tasks[t].commands[c]["max-distance"] = 10.0;  // The limit itself: a long search, but allowed.
  EXPECT_TRUE(run(p).reproduced) << run(p).reason;
}

// `"object": 5` in a grasp, or a command name that is not a string, threw a JSON type error (exit 3).
TEST_F(ReplayTest, CommandFieldsOfTheWrongTypeAreInputErrorsNamingTheValue) {
  const Program planned = parse_program(program_to_json(planned_.result.program).dump(2), "program.json");
  const auto [t, c] = find_command(planned, "A-to-S", "grasp");
  Program p = planned;
  p.tasks[t].commands[c]["object"] = 5;
  expect_input_error_at([&] { return run(p); }, planned, t, c, "field 'object' must be a string, got 5");
  p = planned;
  p.tasks[t].commands[c]["command"] = 5;
  expect_input_error_at([&] { return run(p); }, planned, t, c, "field 'command' must be a string, got 5");
}

}  // namespace
}  // namespace apo::planning
