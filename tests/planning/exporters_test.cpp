#include "engine/planning/exporters.hpp"

#include <gtest/gtest.h>

#include "engine/demons/pose_value.hpp"

namespace apo::planning {
namespace {

// A cube at (0.1, 0, 0) held from the top: approach -z, closing x, grasp point 0.03 above its origin.
Program one_move() {
  Program p;
  p.name = "one";
  ProgramTask t;
  t.instance = "S-to-S#1";
  t.task_model = "S-to-S";
  t.kind = "transport";
  t.object = "cube1";
  t.observation = 1;
  t.slots["grasp"] = frames::Value::parse(
      R"({"name": "top-x", "position": [0, 0, 0.03], "approach": [0, 0, -1], "closing": [1, 0, 0], "width": 0.04})");
  const frames::Value from = demons::pose_to_value(Eigen::Isometry3d(Eigen::Translation3d(0.0, 0, 0)));
  const frames::Value to = demons::pose_to_value(Eigen::Isometry3d(Eigen::Translation3d(0.1, 0, 0)));
  t.slots["entry-configuration"] = from;
  t.commands.push_back(command_from_value(frames::Value{{"command", "move"},
                                                        {"from", from},
                                                        {"via", frames::Value::array()},
                                                        {"to", to},
                                                        {"speed", 0.123},
                                                        {"acceleration", 0.456}},
                                          "move", {}));
  t.commands.push_back(command_from_value(frames::Value{{"command", "insert"},
                                                        {"from", to},
                                                        {"direction", {0, 0, -1}},
                                                        {"to", to},
                                                        {"comply", "perpendicular"},
                                                        {"until", "goal"},
                                                        {"speed", 0.007},
                                                        {"acceleration", 0.08},
                                                        {"force-limit", 15},
                                                        {"compliance-gain", 300},
                                                        {"timeout", 9}},
                                          "insert", {}));
  p.tasks.push_back(t);
  return p;
}

TEST(Exporters, UrscriptToolPoseIsObjectPoseTimesGrasp) {
  const std::string script = export_urscript(one_move());
  // Tool frame: x = (1,0,0), z = (0,0,-1), so y = (0,-1,0): a half turn about x.
  EXPECT_NE(script.find("movel(p[0.100000, 0.000000, 0.030000, 3.141593, 0.000000, 0.000000]"),
            std::string::npos)
      << script;
  EXPECT_NE(script.find("force_mode("), std::string::npos);
  EXPECT_NE(script.find("end_force_mode()"), std::string::npos);
  EXPECT_NE(script.find("def apo_program():"), std::string::npos);
}

TEST(Exporters, UrscriptMovesWithTheCommandsOwnParameters) {
  const std::string script = export_urscript(one_move());
  EXPECT_NE(script.find("0.000000, 0.000000], a=0.456, v=0.123)\n"), std::string::npos) << script;
  // Force mode limits the complied axes to the insert's speed; the move is watched for its force limit
  // and time-out.
  EXPECT_NE(script.find(", [1, 1, 0, 0, 0, 0], [0, 0, 0, 0, 0, 0], 2, [0.007, 0.007, 0.007, 0.1, 0.1, 0.1])"),
            std::string::npos)
      << script;
  EXPECT_NE(script.find("0.000000], 15, 0.08, 0.007, 9)  # insert, compliance 300 N/m"), std::string::npos)
      << script;
  EXPECT_EQ(script.find("v=0.01)"), std::string::npos) << script;
}

TEST(Exporters, TextListsEachCommandsMotionParameters) {
  const std::string text = export_text(one_move());
  EXPECT_NE(text.find("\n      speed 0.123 m/s, acceleration 0.456 m/s^2\n"), std::string::npos) << text;
  EXPECT_NE(
      text.find("\n      speed 0.007 m/s, acceleration 0.08 m/s^2, force-limit 15 N, compliance-gain 300 "
                "N/m, timeout 9 s\n"),
      std::string::npos)
      << text;
}

TEST(Exporters, TextHasOneLinePerCommand) {
  const std::string text = export_text(one_move());
  EXPECT_NE(text.find("S-to-S#1  transport of cube1"), std::string::npos) << text;
  EXPECT_NE(text.find("  move (0.0000, 0.0000, 0.0000) m"), std::string::npos) << text;
  EXPECT_NE(text.find("to (0.1000, 0.0000, 0.0000) m rpy (0.0, 0.0, 0.0) deg"), std::string::npos) << text;
  EXPECT_NE(text.find("  insert from"), std::string::npos);
}

TEST(Exporters, JsonIsTheCanonicalForm) {
  const Program p = one_move();
  EXPECT_EQ(export_json(p), program_to_json(p).dump(2) + "\n");
}

TEST(Exporters, UrscriptNeedsAGrasp) {
  Program p = one_move();
  p.tasks[0].slots.erase("grasp");
  EXPECT_THROW(export_urscript(p), InputError);
}

// one_move() held by the suction cup on the cube's top face, with a grasp and a release command.
Program one_suction_move() {
  Program p = one_move();
  ProgramTask& t = p.tasks[0];
  t.slots["grasp"] = frames::Value::parse(
      R"({"name": "suction-face-5", "gripper": "standard-suction", "gripper-kind": "suction", "position": [0, 0, 0.04],)"
      R"( "approach": [0, 0, -1], "closing": [1, 0, 0]})");
  t.commands.insert(t.commands.begin(), command_from_value(frames::Value{{"command", "grasp"},
                                                                         {"object", "cube1"},
                                                                         {"grasp", t.slots["grasp"]},
                                                                         {"speed", 0.2},
                                                                         {"acceleration", 0.5}},
                                                           "grasp", {}));
  t.commands.push_back(Command{ReleaseCommand{"cube1"}, {}});
  return p;
}

TEST(Exporters, UrscriptSwitchesTheSuctionValveNotTheJawForASuctionGrasp) {
  const std::string script = export_urscript(one_suction_move());
  EXPECT_NE(script.find("  set_tool_digital_out(1, False)  # suction off (gripper standard-suction)\n"),
            std::string::npos)
      << script;
  EXPECT_NE(script.find("  set_tool_digital_out(1, True)  # suction on, the cup seals on cube1\n"),
            std::string::npos)
      << script;
  EXPECT_NE(script.find("  set_tool_digital_out(1, False)  # suction off, release cube1\n"),
            std::string::npos)
      << script;
  EXPECT_EQ(script.find("set_tool_digital_out(0"), std::string::npos) << script;
  // The tool sits on the face (z = 0.04 above the cube's origin), pointing down.
  EXPECT_NE(script.find("movel(p[0.000000, 0.000000, 0.040000, 3.141593, 0.000000, 0.000000]"),
            std::string::npos)
      << script;
}

TEST(Exporters, UrscriptClosesTheJawOnOutputZeroForAParallelJawGrasp) {
  Program p = one_suction_move();
  p.tasks[0].slots["grasp"] = one_move().tasks[0].slots["grasp"];
  p.tasks[0].commands[0] = command_from_value(frames::Value{{"command", "grasp"},
                                                            {"object", "cube1"},
                                                            {"grasp", p.tasks[0].slots["grasp"]},
                                                            {"speed", 0.2},
                                                            {"acceleration", 0.5}},
                                              "grasp", {});
  const std::string script = export_urscript(p);
  EXPECT_NE(script.find("  set_tool_digital_out(0, False)  # open\n"), std::string::npos) << script;
  EXPECT_NE(script.find("  set_tool_digital_out(0, True)  # close on cube1, width 0.040 m\n"),
            std::string::npos)
      << script;
  EXPECT_NE(script.find("  set_tool_digital_out(0, False)  # release cube1\n"), std::string::npos) << script;
  EXPECT_EQ(script.find("set_tool_digital_out(1"), std::string::npos) << script;
}

TEST(Exporters, TextNamesTheSuctionCupOfASuctionGrasp) {
  const std::string text = export_text(one_suction_move());
  EXPECT_NE(text.find("  grasp cube1 with suction-face-5, suction cup of standard-suction\n"),
            std::string::npos)
      << text;
}

// one_suction_move() with the jaw's grasp, taken where the cube rests in contact ("pickup": "in-place").
Program one_jaw_move_in_place() {
  Program p = one_suction_move();
  p.tasks[0].slots["grasp"] = one_move().tasks[0].slots["grasp"];
  p.tasks[0].commands[0] = command_from_value(frames::Value{{"command", "grasp"},
                                                            {"object", "cube1"},
                                                            {"grasp", p.tasks[0].slots["grasp"]},
                                                            {"pickup", "in-place"},
                                                            {"speed", 0.2},
                                                            {"acceleration", 0.5}},
                                              "grasp", {});
  return p;
}

TEST(Exporters, TextSaysAGraspInPlaceIsInPlace) {
  const std::string text = export_text(one_jaw_move_in_place());
  EXPECT_NE(text.find("  grasp cube1 in place with top-x, width 0.040 m\n"), std::string::npos) << text;
  EXPECT_EQ(export_text(one_move()).find("in place"), std::string::npos);
}

TEST(Exporters, UrscriptSaysAGraspInPlaceIsInPlace) {
  const std::string script = export_urscript(one_jaw_move_in_place());
  EXPECT_NE(script.find("  # cube1 is grasped in place, where it rests (no detach, no transport)\n"
                        "  set_tool_digital_out(0, False)  # open\n"),
            std::string::npos)
      << script;
}

}  // namespace
}  // namespace apo::planning
