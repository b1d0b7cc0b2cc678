#include "engine/planning/replay.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <functional>
#include <limits>
#include <tuple>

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
      if (p.tasks[t].commands[c].name() == name) return {t, c};
    }
  }
  ADD_FAILURE() << "no command " << name << " in " << model;
  return {0, 0};
}

// Sets motion parameter `key` of `c` (a number written as a floating-point one).
void set_parameter(Command& c, const std::string& key, double value) {
  for (auto& [k, n] : c.parameters) {
    if (k == key) n = Number{value, std::nullopt};
  }
}

// The InputError that reading the JSON of `planned` throws once `change` has edited its command (t, c).
InputError read_error(const Program& planned, std::size_t t, std::size_t c,
                      const std::function<void(frames::Value&)>& change) {
  frames::Value json = program_to_json(planned);
  change(json["tasks"][t]["commands"][c]);
  try {
    parse_program(json.dump(2), "program.json");
  } catch (const InputError& e) {
    return e;
  }
  ADD_FAILURE() << "no InputError for " << json["tasks"][t]["commands"][c].dump();
  return InputError({}, "");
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
  std::get<AlignCommand>(p.tasks[t].commands[c].motion).X_WB_to.translation().z() = -0.01;
  const ReplayResult r = run(p);
  EXPECT_FALSE(r.reproduced);
  EXPECT_NE(r.reason.find("enters table"), std::string::npos) << r.reason;
}

TEST_F(ReplayTest, GuardedMoveAwayFromTheContactFindsNoContact) {
  Program p = planned_.result.program;
  const auto [t, c] = find_command(p, "S-to-A", "guarded-move");
  // Wrong approach: up, away from the table.
  std::get<GuardedMoveCommand>(p.tasks[t].commands[c].motion).direction_W = Eigen::Vector3d::UnitZ();
  const ReplayResult r = run(p);
  EXPECT_FALSE(r.reproduced);
  EXPECT_NE(r.reason.find("no contact"), std::string::npos) << r.reason;
}

//        stick
//         ||      the whole approach shifted 15 mm in x: the stick comes down on the block's top
//   block |##  ##|  instead of into its hole
TEST_F(ReplayTest, InsertionBesideTheHoleRunsIntoTheBlock) {
  Program p = planned_.result.program;
  auto shift = [](Eigen::Isometry3d& X_WB) { X_WB.translation().x() += 0.015; };
  for (ProgramTask& task : p.tasks) {
    if (task.object != "stick1") continue;
    for (Command& command : task.commands) {
      auto* move = std::get_if<MoveCommand>(&command.motion);
      if (task.task_model == "S-to-S" && move != nullptr) {
        shift(move->X_WB_via->at(1));
        shift(move->X_WB_to);
      } else if (task.task_model == "S-to-E") {
        if (move != nullptr) shift(move->X_WB_from), shift(move->X_WB_to);
        if (auto* align = std::get_if<AlignCommand>(&command.motion)) shift(align->X_WB_to);
        if (auto* insert = std::get_if<InsertCommand>(&command.motion))
          shift(insert->X_WB_from), shift(insert->X_WB_to);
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
  std::get<MoveCommand>(p.tasks[t].commands[c].motion).X_WB_from.translation().y() = 0.3;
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
  Command& guarded = p.tasks[t].commands[c];
  ASSERT_EQ(guarded.parameter("speed"), 0.01);
  ASSERT_EQ(guarded.parameter("acceleration"), 0.1);
  set_parameter(guarded, "timeout", 3.1);
  EXPECT_TRUE(run(p).reproduced) << run(p).reason;
  set_parameter(guarded, "timeout", 3.0);
  const ReplayResult r = run(p);
  EXPECT_FALSE(r.reproduced);
  EXPECT_NE(r.reason.find("meets its contact after 30.0 mm in 3.05 s, past its timeout of 3.00 s"),
            std::string::npos)
      << r.reason;
  // Ten times slower, it needs about 30 s, past the default 5 s.
  set_parameter(guarded, "timeout", 5);
  set_parameter(guarded, "speed", 0.001);
  EXPECT_NE(run(p).reason.find("past its timeout of 5.00 s"), std::string::npos) << run(p).reason;
}

// The stick's insertion runs 30 mm; at 1 mm/s it takes 30 s and more, past the default 10 s.
TEST_F(ReplayTest, InsertTooSlowForItsTimeoutFails) {
  Program p = planned_.result.program;
  const auto [t, c] = find_command(p, "S-to-E", "insert");
  set_parameter(p.tasks[t].commands[c], "speed", 0.001);
  const ReplayResult r = run(p);
  EXPECT_FALSE(r.reproduced);
  EXPECT_NE(r.reason.find("past its timeout of 10.00 s"), std::string::npos) << r.reason;
}

//   castle  ____ ->    the align target 5 mm along x (still on the table): a correction that, through
//   table ==|====|==   5000 N/m, pushes 25 N, above the 20 N force limit
TEST_F(ReplayTest, AlignCorrectionPushingAboveTheForceLimitFails) {
  Program p = planned_.result.program;
  const auto [t, c] = find_command(p, "S-to-A", "align");
  std::get<AlignCommand>(p.tasks[t].commands[c].motion).X_WB_to.translation().x() += 0.005;
  set_parameter(p.tasks[t].commands[c], "compliance-gain", 5000);
  const ReplayResult r = run(p);
  EXPECT_FALSE(r.reproduced);
  EXPECT_NE(r.reason.find("pushes 25 N, above its force limit of 20 N"), std::string::npos) << r.reason;
}

// A program's commands are read when the program is (command.hpp): a motion parameter that is missing
// or not positive and finite, an unknown command or a field of the wrong type is refused at the
// command's place, before any replay.
TEST_F(ReplayTest, MalformedCommandIsAnInputErrorAtTheCommandWhenTheProgramIsRead) {
  const Program planned = parse_program(program_to_json(planned_.result.program).dump(2), "program.json");
  std::size_t t = 0, c = 0;  // Not a structured binding: lambdas below capture them.
  std::tie(t, c) = find_command(planned, "S-to-A", "guarded-move");
  const auto expect_at_command = [&](const InputError& e, const std::string& want) {
    EXPECT_EQ(e.where().file, "program.json");
    EXPECT_EQ(e.where().line, planned.tasks[t].command_where[c].line);
    EXPECT_NE(e.message().find(want), std::string::npos) << e.what();
  };
  for (const char* key : {"speed", "acceleration", "contact-force", "timeout"}) {
    for (const frames::Value& bad :
         {frames::Value(), frames::Value(0.0), frames::Value(-0.01), frames::Value("slow")}) {
      expect_at_command(read_error(planned, t, c,
                                   [&](frames::Value& command) {
                                     if (bad.is_null()) {
                                       command.erase(key);
                                     } else {
                                       command[key] = bad;
                                     }
                                   }),
                        "'" + std::string(key) + "' must be a positive finite number");
    }
  }
  expect_at_command(
      read_error(planned, t, c, [](frames::Value& command) { command["command"] = "teleport"; }),
      "unknown command 'teleport'");
  // A command name of the wrong type is placed at the value itself: "command" follows "acceleration".
  const InputError name = read_error(planned, t, c, [](frames::Value& command) { command["command"] = 5; });
  EXPECT_EQ(name.where().line, planned.tasks[t].command_where[c].line + 2);
  EXPECT_NE(name.message().find("field 'command' must be a string, got 5"), std::string::npos) << name.what();
  expect_at_command(
      read_error(planned, t, c, [](frames::Value& command) { command["max-distance"] = "far"; }),
      "'max-distance' must be a positive finite number (m), got \"far\"");
  const auto [gt, gc] = find_command(planned, "A-to-S", "grasp");
  const InputError object =
      read_error(planned, gt, gc, [](frames::Value& command) { command["object"] = 5; });
  EXPECT_EQ(object.where().line, planned.tasks[gt].command_where[gc].line);
  EXPECT_NE(object.message().find("field 'object' must be a string, got 5"), std::string::npos)
      << object.what();
  const auto [mt, mc] = find_command(planned, "A-to-S", "move");
  const InputError via = read_error(planned, mt, mc, [](frames::Value& command) { command["via"] = 5; });
  EXPECT_NE(via.message().find("field 'via' must be a list of poses, got 5"), std::string::npos)
      << via.what();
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
  for (const double bad : {1e6, 5e6, -10.5, 1e300, std::numeric_limits<double>::infinity()}) {
    Program p = planned;
    auto& move = std::get<MoveCommand>(p.tasks[t].commands[c].motion);
    move.X_WB_to.translation().z() = bad;
    expect_input_error_at([&] { return run(p); }, planned, t, c, "is outside the workspace (10 m");
    if (move.X_WB_via && !move.X_WB_via->empty()) {
      p = planned;
      std::get<MoveCommand>(p.tasks[t].commands[c].motion).X_WB_via->front().translation().x() = bad;
      expect_input_error_at([&] { return run(p); }, planned, t, c, "via pose 1: position");
    }
  }
}

// max-distance 1e6, 1e308 or infinite stepped 1 mm at a time for ever. The reader refuses one that is not
// a positive finite number; the replay one beyond its workspace.
TEST_F(ReplayTest, GuardedMoveMaxDistanceMustBeWithinTheWorkspace) {
  const Program planned = parse_program(program_to_json(planned_.result.program).dump(2), "program.json");
  std::size_t t = 0, c = 0;  // Not a structured binding: lambdas below capture them.
  std::tie(t, c) = find_command(planned, "S-to-A", "guarded-move");
  for (const double bad : {1e6, 1e308, std::numeric_limits<double>::infinity(), std::nan(""), 10.001}) {
    Program p = planned;
    std::get<GuardedMoveCommand>(p.tasks[t].commands[c].motion).max_distance = Number{bad, std::nullopt};
    expect_input_error_at([&] { return run(p); }, planned, t, c,
                          "'max-distance' must be a positive number of metres up to 10 (the workspace)");
  }
  for (const frames::Value& bad :
       {frames::Value(1e308), frames::Value(0.0), frames::Value(-1.0), frames::Value()}) {
    try {
      Program p = parse_program(
          [&] {
            frames::Value json = program_to_json(planned);
            frames::Value& command = json["tasks"][t]["commands"][c];
            if (bad.is_null()) {
              command.erase("max-distance");
            } else {
              command["max-distance"] = bad;
            }
            return json.dump(2);
          }(),
          "program.json");
      expect_input_error_at([&] { return run(p); }, planned, t, c, "up to 10 (the workspace)");
    } catch (const InputError& e) {
      EXPECT_FALSE(bad == frames::Value(1e308)) << e.what();
      EXPECT_NE(e.message().find("'max-distance' must be a positive finite number (m)"), std::string::npos)
          << e.what();
    }
  }
  Program p = planned;
  // The limit itself: a long search, but allowed.
  std::get<GuardedMoveCommand>(p.tasks[t].commands[c].motion).max_distance = Number{10.0, std::nullopt};
  EXPECT_TRUE(run(p).reproduced) << run(p).reason;
}

// The castle (grasp top-x: fingers 10 mm thick beside its +-x faces, from 5 mm under the grasp point at
// z = 45 mm to 20 mm above its 60 mm top) carried along the move's straight stretch at 0.3 m, past a
// 10 mm cube hung over the middle of that stretch. Seen along the motion:
//
//          [o]           the obstacle: 5 mm above the castle, in the top 15 mm of the +x finger
//     |F|  [F]           (and 8 mm off its centre across), then 20 mm higher, 5 mm above the finger
//     |F|_______|F|
//     |F|castle |F|
//     |F|       |F|
//       |_______|
//
// The held part never comes near the obstacle: only sweeping the gripper along the motion finds it.
class GripperSweepTest : public ReplayTest {
 protected:
  // The program replayed with a 10 mm cube (z from 0 to 10 mm in its frame) at X_W, in the scene from
  // the start (it waits in the warehouse).
  ReplayResult run_with_obstacle(const Eigen::Isometry3d& X_W) {
    Demonstration d = planned_.demonstration;
    world::WorldObject obstacle;
    obstacle.name = "lamp";
    obstacle.polyhedron = geometry::load_polyhedron(std::string(APO_SOURCE_DIR) + "/models/cube.obj", 0.25);
    obstacle.X_WB = X_W;
    d.warehouse.objects.push_back(obstacle);
    return replay(planned_.result.program, d, Shipped::get().parameters);
  }
  // The same with the cube at p_B in the castle's frame halfway along the stretch.
  ReplayResult run_with_obstacle(const Eigen::Vector3d& p_B) {
    const auto [t, c] = find_command(planned_.result.program, "S-to-S", "move");
    const auto& via = *std::get<MoveCommand>(planned_.result.program.tasks[t].commands[c].motion).X_WB_via;
    Eigen::Isometry3d X_WB_mid = via[0];
    X_WB_mid.translation() = 0.5 * (via[0].translation() + via[1].translation());
    stretch_ = (via[1].translation() - via[0].translation()).norm();
    return run_with_obstacle(X_WB_mid * Eigen::Translation3d(p_B));
  }
  double stretch_ = 0.0;  // The stretch's length (m).
};

TEST_F(GripperSweepTest, ObstacleThatMissesThePartButHitsAFingerRefusesTheMove) {
  // The finger's centre is at x = 55 mm; the cube's lower face 65 mm up.
  const ReplayResult r = run_with_obstacle({0.055, -0.008, 0.065});
  ASSERT_FALSE(r.reproduced);
  const std::string head = "S-to-S#1 command 1 (move): a finger of grasp top-x collides with lamp by ";
  ASSERT_EQ(r.reason.substr(0, head.size()), head) << r.reason;
  double depth = 0, travelled = 0;
  ASSERT_EQ(
      std::sscanf(r.reason.c_str() + head.size(), "%lf mm after %lf mm of the motion", &depth, &travelled), 2)
      << r.reason;
  // Found at the first 2 mm step inside, before the stretch's middle where the two are centred.
  EXPECT_GT(depth, 0.0) << r.reason;
  EXPECT_LE(depth, 2.1) << r.reason;
  EXPECT_LT(travelled, 500 * stretch_) << r.reason;
  EXPECT_GT(travelled, 500 * stretch_ - 25) << r.reason;
}

TEST_F(GripperSweepTest, ObstacleClearOfTheFingersLetsTheProgramReplay) {
  const ReplayResult r = run_with_obstacle({0.055, -0.008, 0.085});
  EXPECT_TRUE(r.reproduced) << r.reason;
}

//      |F|_______|F|          the castle's guarded move comes down 30 mm onto the table; a cube beside its
//      |F|castle |F|          +x finger (3 mm into its outer face, 7 mm off the castle's side), 15 to 25 mm
//      |F|       |F|[o]       under the finger's tip: the finger meets it after 15 mm, before the castle
//  ======|_______|==========  touches the table
TEST_F(GripperSweepTest, GuardedMoveChecksTheFingersOnTheWayToItsContact) {
  const auto [t, c] = find_command(planned_.result.program, "S-to-A", "guarded-move");
  const auto& guarded = std::get<GuardedMoveCommand>(planned_.result.program.tasks[t].commands[c].motion);
  const ReplayResult r = run_with_obstacle(guarded.X_WB_from * Eigen::Translation3d(0.062, 0.0, 0.015));
  ASSERT_FALSE(r.reproduced);
  EXPECT_NE(
      r.reason.find("S-to-A#1 command 2 (guarded-move): a finger of grasp top-x collides with lamp by "),
      std::string::npos)
      << r.reason;
  EXPECT_NE(r.reason.find(" after 16.0 mm of the motion"), std::string::npos) << r.reason;
}

// The same sweep with the suction cup: corner-suction's cube (x, y in +-20 mm, z in [0, 40 mm]) held by
// its +x face (the cup's cylinder, r = 15 mm, on the axis y = 0, z = 20 mm, from x = 21 to 81 mm), lifted
// 0.29 m to the transport height into a 10 mm cube hung in the stem (x from 45 to 55 mm), then one 4 mm
// beyond the stem's end (x from 85 to 95 mm). Seen from the side, at the top of the lift:
//
//    ______
//   |      |=====[o]===|     [o]      the stem runs into the first obstacle near the top of the lift;
//   |cube1 |  stem     |              the transport then heads off along -x, away from both
//   |______|
class SuctionSweepTest : public GripperSweepTest {
 protected:
  void SetUp() override {
    planned_ = plan_example("corner-suction");
    ASSERT_TRUE(planned_.result.found);
  }
  // The replay with the obstacle at p_B in the cube's frame at the top of the lift.
  ReplayResult run_with_obstacle_at_the_top(const Eigen::Vector3d& p_B) {
    const auto [t, c] = find_command(planned_.result.program, "S-to-S", "move");
    const auto& via = *std::get<MoveCommand>(planned_.result.program.tasks[t].commands[c].motion).X_WB_via;
    return run_with_obstacle(via[0] * Eigen::Translation3d(p_B));
  }
};

TEST_F(SuctionSweepTest, ObstacleThatMissesThePartButHitsTheSuctionStemRefusesTheMove) {
  const ReplayResult r = run_with_obstacle_at_the_top({0.05, 0.0, 0.015});
  ASSERT_FALSE(r.reproduced);
  EXPECT_NE(r.reason.find("S-to-S#1 command 1 (move): the suction cup of grasp suction-face-1 collides with "
                          "lamp by "),
            std::string::npos)
      << r.reason;
  EXPECT_NE(r.reason.find(" mm of the motion"), std::string::npos) << r.reason;
  const ReplayResult clear = run_with_obstacle_at_the_top({0.09, 0.0, 0.015});
  EXPECT_TRUE(clear.reproduced) << clear.reason;
}

// examples/slide-to-wall: box1 (the 0.08 m block) grasped in place by top-y (fingers 10 mm thick beside
// its +-y faces, from 5 mm under the grasp point at z = 30 mm upwards) where it rests on the table, then
// slid into the wall. A 10 mm cube standing in the pre world 2 mm off its +y face, 30 to 40 mm up, in
// the +y finger but not touching box1: the pick-up in place must find it. Seen along x:
//
//     |F|[o]     the obstacle in the finger, beside box1's top edge
//    ___|F|
//   box1 |
class InPlaceReplayTest : public ReplayTest {
 protected:
  void SetUp() override {
    planned_ = plan_example("slide-to-wall");
    ASSERT_TRUE(planned_.result.found) << planned_.result.no_answer;
  }
  // The program replayed with a 10 mm cube at p_B in box1's pre-world frame, standing there in every
  // observation.
  ReplayResult run_with_obstacle_beside_box1(const Eigen::Vector3d& p_B) {
    Demonstration d = planned_.demonstration;
    world::WorldObject obstacle;
    obstacle.name = "lamp";
    obstacle.polyhedron = geometry::load_polyhedron(std::string(APO_SOURCE_DIR) + "/models/cube.obj", 0.25);
    obstacle.X_WB = d.observations[0].find("box1")->X_WB * Eigen::Translation3d(p_B);
    for (world::World& w : d.observations) w.objects.push_back(obstacle);
    return replay(planned_.result.program, d, Shipped::get().parameters);
  }
};

TEST_F(InPlaceReplayTest, GripperIsCheckedAgainstThePreWorldWhereItTakesHoldInPlace) {
  const ReplayResult r = run_with_obstacle_beside_box1({0.0, 0.047, 0.03});
  ASSERT_FALSE(r.reproduced);
  EXPECT_NE(r.reason.find("A-to-C#1 command 1 (grasp): a finger of grasp top-y collides with lamp where it "
                          "takes hold in place"),
            std::string::npos)
      << r.reason;
  // 20 mm further out along y it is clear of the finger, and the slide along -x leaves it behind.
  const ReplayResult clear = run_with_obstacle_beside_box1({0.0, 0.067, 0.03});
  EXPECT_TRUE(clear.reproduced) << clear.reason;
}

// cube2 waits in the warehouse: a grasp "in place" of it is not what the robot would do there.
TEST_F(InPlaceReplayTest, GraspInPlaceOfAPartStillInTheWarehouseFails) {
  Program p = planned_.result.program;
  const auto [t, c] = find_command(p, "A-to-S", "grasp");
  std::get<GraspCommand>(p.tasks[t].commands[c].motion).in_place = true;
  const ReplayResult r = run(p);
  ASSERT_FALSE(r.reproduced);
  EXPECT_NE(r.reason.find("A-to-S#1 command 1 (grasp): cube2 is to be grasped in place, but it still waits "
                          "in the warehouse"),
            std::string::npos)
      << r.reason;
}

}  // namespace
}  // namespace apo::planning
