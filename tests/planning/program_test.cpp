#include "engine/planning/program.hpp"

#include <gtest/gtest.h>

namespace apo::planning {
namespace {

Program sample() {
  Program p;
  p.name = "demo";
  ProgramTask t;
  t.instance = "S-to-A#1";
  t.task_model = "S-to-A";
  t.kind = "assembly";
  t.object = "cube1";
  t.observation = 1;
  t.slots = frames::Value{{"approach-distance", 0.03}, {"action", "move-to-contact"}, {"label", "0.5"}};
  t.commands.push_back(
      frames::Value{{"command", "guarded-move"}, {"direction", {0, 0, -1}}, {"max-distance", 0.04}});
  t.commands.push_back(frames::Value{{"command", "release"}, {"object", "cube1"}});
  p.tasks.push_back(t);
  return p;
}

TEST(Program, JsonTextRoundTripsThroughTheParser) {
  const Program p = sample();
  const frames::Value json = program_to_json(p);
  const Program q = parse_program(json.dump(2), "p.json");
  EXPECT_EQ(program_to_json(q), json);  // Numbers stay numbers, the quoted "0.5" stays a string.
  ASSERT_EQ(q.tasks.size(), 1u);
  EXPECT_EQ(q.tasks[0].command_where.size(), 2u);
  EXPECT_EQ(q.tasks[0].command_where[0].file, "p.json");
  EXPECT_GT(q.tasks[0].command_where[1].line, q.tasks[0].command_where[0].line);
}

TEST(Program, SyntaxErrorHasLineAndColumn) {
  try {
    parse_program("{\"program\": \"x\",\n \"tasks\": [}\n", "bad.json");
    FAIL();
  } catch (const InputError& e) {
    EXPECT_EQ(e.where().file, "bad.json");
    EXPECT_EQ(e.where().line, 2);
  }
}

TEST(Program, MissingFieldsAreNamed) {
  EXPECT_THROW(parse_program("{\"tasks\": []}", "a.json"), InputError);
  try {
    parse_program(
        "{\"program\": \"x\", \"tasks\": [{\"instance\": \"S-to-A#1\", \"task-model\": \"S-to-A\", \"kind\": "
        "\"assembly\", \"object\": \"c\", \"observation\": 0, \"commands\": []}]}",
        "b.json");
    FAIL();
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("observation"), std::string::npos);
  }
  EXPECT_THROW(load_program("/nonexistent/program.json"), InputError);
}

}  // namespace
}  // namespace apo::planning
