#include "engine/planning/command.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <limits>
#include <sstream>
#include <string>

#include "engine/core/demand.hpp"

namespace apo::planning {
namespace {

using frames::Value;

const SourceLocation kWhere{"p.json", 7, 3};

// A valid command of each kind, as a planned program writes it.
Value pose(double x) {
  return Value::parse(R"({"position": [)" + std::to_string(x) +
                      R"(, 0.0, 0.0], "quaternion": [1.0, 0.0, 0.0, 0.0]})");
}
Value move() {
  return {{"command", "move"}, {"from", pose(0)}, {"via", Value::array({pose(0.05)})},
          {"to", pose(0.1)},   {"speed", 0.2},    {"acceleration", 0.5}};
}
Value guarded_move() {
  return {{"command", "guarded-move"}, {"from", pose(0)},      {"direction", {0.0, 0.0, -1.0}},
          {"until", "contact"},        {"max-distance", 0.04}, {"speed", 0.01},
          {"acceleration", 0.1},       {"contact-force", 5},   {"timeout", 5}};
}
Value align() {
  return {{"command", "align"},     {"to", pose(0)},           {"comply", Value::array({{0.0, 0.0, 1.0}})},
          {"mode", "keep-contact"}, {"speed", 0.005},          {"acceleration", 0.1},
          {"force-limit", 20},      {"compliance-gain", 1000}, {"timeout", 10}};
}
Value grasp() {
  return {
      {"command", "grasp"},
      {"object", "cube1"},
      {"grasp", Value::parse(R"({"name": "top-x", "position": [0.0, 0.0, 0.03], "approach": [0.0, 0.0, -1.0],
                                     "closing": [1.0, 0.0, 0.0], "width": 0.04})")},
      {"speed", 0.2},
      {"acceleration", 0.5}};
}

// The InputError reading `value` throws (a failure if none).
InputError error_of(const Value& value) {
  try {
    command_from_value(value, "T#1 command 2", kWhere);
  } catch (const InputError& e) {
    return e;
  }
  ADD_FAILURE() << "no InputError for " << value.dump();
  return InputError({}, "");
}

TEST(Command, EveryKindReadsIntoItsTypedFields) {
  const Command m = command_from_value(move(), "m", kWhere);
  EXPECT_STREQ(m.name(), "move");
  const auto& fields = std::get<MoveCommand>(m.motion);
  EXPECT_DOUBLE_EQ(fields.X_WB_to.translation().x(), 0.1);
  ASSERT_TRUE(fields.X_WB_via.has_value());
  EXPECT_DOUBLE_EQ(fields.X_WB_via->at(0).translation().x(), 0.05);
  EXPECT_DOUBLE_EQ(m.parameter("speed"), 0.2);
  const Command g = command_from_value(guarded_move(), "g", kWhere);
  EXPECT_EQ(std::get<GuardedMoveCommand>(g.motion).direction_W, Eigen::Vector3d(0, 0, -1));
  EXPECT_DOUBLE_EQ(std::get<GuardedMoveCommand>(g.motion).max_distance.value, 0.04);
  EXPECT_DOUBLE_EQ(g.parameter("contact-force"), 5.0);
  const Command a = command_from_value(align(), "a", kWhere);
  ASSERT_TRUE(std::get<AlignCommand>(a.motion).comply.has_value());
  EXPECT_FALSE(std::get<AlignCommand>(a.motion).comply->perpendicular);
  EXPECT_EQ(std::get<AlignCommand>(a.motion).comply->directions_W.size(), 1u);
  EXPECT_EQ(std::get<GraspCommand>(command_from_value(grasp(), "g", kWhere).motion).object, "cube1");
  const Command r = command_from_value(Value{{"command", "release"}, {"object", "cube1"}}, "r", kWhere);
  EXPECT_EQ(std::get<ReleaseCommand>(r.motion).object, "cube1");
  EXPECT_TRUE(r.parameters.empty());
}

// JSON tells 5 from 5.0: what is read is written back the same (integers stay integers, a missing
// optional field stays missing).
TEST(Command, WritingBackGivesTheSameJson) {
  for (const Value& c :
       {move(), guarded_move(), align(), grasp(), Value{{"command", "release"}, {"object", "x"}}})
    EXPECT_EQ(command_to_value(command_from_value(c, "c", kWhere)).dump(), c.dump());
  Value no_via = move();
  no_via.erase("via");
  EXPECT_EQ(command_to_value(command_from_value(no_via, "c", kWhere)).dump(), no_via.dump());
}

// Every command of every golden program reads and writes back byte for byte.
TEST(Command, EveryGoldenCommandWritesBackUnchanged) {
  int commands = 0;
  for (const auto& entry : std::filesystem::directory_iterator(std::string(APO_SOURCE_DIR) + "/examples")) {
    const std::filesystem::path golden = entry.path() / "expected" / "program.json";
    if (!std::filesystem::exists(golden)) continue;
    std::ifstream in(golden);
    const Value program = Value::parse(in);
    for (const Value& task : program["tasks"]) {
      for (const Value& c : task["commands"]) {
        EXPECT_EQ(command_to_value(command_from_value(c, "c", kWhere)).dump(2), c.dump(2)) << golden;
        ++commands;
      }
    }
  }
  EXPECT_GT(commands, 50);
}

// A grasp of a part where it rests in contact says so with "pickup": "in-place"; without it, none.
TEST(Command, GraspInPlaceReadsAndWritesBackItsPickup) {
  EXPECT_FALSE(std::get<GraspCommand>(command_from_value(grasp(), "g", kWhere).motion).in_place);
  Value c = grasp();
  c["pickup"] = "in-place";
  const Command g = command_from_value(c, "g", kWhere);
  EXPECT_TRUE(std::get<GraspCommand>(g.motion).in_place);
  EXPECT_EQ(command_to_value(g).dump(), c.dump());
}

TEST(Command, GraspPickupOtherThanInPlaceIsAnInputErrorNamingTheValue) {
  Value c = grasp();
  c["pickup"] = "warehouse";
  const InputError e = error_of(c);
  EXPECT_EQ(e.where().line, 7);
  EXPECT_NE(e.message().find("T#1 command 2 (grasp): field 'pickup' must be \"in-place\" or absent, got "
                             "\"warehouse\""),
            std::string::npos)
      << e.what();
  c["pickup"] = 1;
  EXPECT_NE(error_of(c).message().find("field 'pickup' must be a string, got 1"), std::string::npos)
      << error_of(c).what();
}

TEST(Command, UnknownCommandIsAnInputErrorNamingTheKnownOnes) {
  const InputError e = error_of(Value{{"command", "teleport"}});
  EXPECT_EQ(e.where().line, 7);
  EXPECT_EQ(e.where().column, 3);
  EXPECT_NE(e.message().find("T#1 command 2: unknown command 'teleport' (move, guarded-move, align, insert, "
                             "grasp, release)"),
            std::string::npos)
      << e.what();
  EXPECT_NE(error_of(Value{{"command", 5}}).message().find("field 'command' must be a string, got 5"),
            std::string::npos);
  EXPECT_NE(error_of(Value::array()).message().find("a command must be a map"), std::string::npos);
}

TEST(Command, UnknownKeyIsAnInputErrorSuggestingTheNearest) {
  Value c = move();
  c["speeed"] = 0.1;
  EXPECT_NE(error_of(c).message().find("T#1 command 2 (move): unknown key 'speeed'; did you mean 'speed'?"),
            std::string::npos)
      << error_of(c).what();
}

// `"object": 5`, `"max-distance": "far"` and the like threw a JSON type error (exit 3) when used.
TEST(Command, FieldsOfTheWrongTypeAreInputErrorsNamingTheFieldAndTheValue) {
  Value c = grasp();
  c["object"] = 5;
  EXPECT_NE(error_of(c).message().find("(grasp): field 'object' must be a string, got 5"), std::string::npos)
      << error_of(c).what();
  for (const Value& bad : {Value("far"), Value(0.0), Value(-1.0), Value()}) {
    c = guarded_move();
    if (bad.is_null()) {
      c.erase("max-distance");
    } else {
      c["max-distance"] = bad;
    }
    EXPECT_NE(error_of(c).message().find("'max-distance' must be a positive finite number (m), got "),
              std::string::npos)
        << error_of(c).what();
  }
  c = move();
  c["via"] = 5;
  EXPECT_NE(error_of(c).message().find("field 'via' must be a list of poses, got 5"), std::string::npos);
  c = move();
  c["to"] = "here";
  EXPECT_NE(error_of(c).message().find("field 'to'"), std::string::npos);
  c = guarded_move();
  c["direction"] = {0, 0, 0};
  EXPECT_NE(error_of(c).message().find("field 'direction' has zero length"), std::string::npos)
      << error_of(c).what();
  c = align();
  c["comply"] = 5;
  EXPECT_NE(error_of(c).message().find("field 'comply' must be \"perpendicular\" or a list of directions"),
            std::string::npos);
  c = grasp();
  c["grasp"] = "top";
  EXPECT_NE(error_of(c).message().find("field 'grasp'"), std::string::npos);
}

// Every motion parameter is read: one missing, zero, negative, infinite or not a number is refused.
TEST(Command, MotionParameterThatIsMissingOrNotPositiveFiniteIsAnInputError) {
  for (const char* key : {"speed", "acceleration", "contact-force", "timeout"}) {
    for (const Value& bad :
         {Value(), Value(0.0), Value(-0.01), Value(std::numeric_limits<double>::infinity()),
          Value(std::nan("")), Value("slow")}) {
      Value c = guarded_move();
      if (bad.is_null()) {
        c.erase(key);
      } else {
        c[key] = bad;
      }
      EXPECT_NE(error_of(c).message().find("'" + std::string(key) + "' must be a positive finite number"),
                std::string::npos)
          << error_of(c).what();
    }
  }
}

TEST(Command, AskingForAParameterTheCommandHasNotIsABug) {
  const Command r = command_from_value(Value{{"command", "release"}, {"object", "x"}}, "r", kWhere);
  EXPECT_THROW(r.parameter("speed"), InternalError);
}

}  // namespace
}  // namespace apo::planning
