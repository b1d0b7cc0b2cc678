#include "engine/planning/program.hpp"

#include <gtest/gtest.h>
#include <sys/stat.h>
#include <unistd.h>

#include <chrono>
#include <filesystem>
#include <string>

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

// One task around `command` (a JSON map) and with `observation` (JSON text), each on its own line:
// the task's map starts on line 2, the observation is on line 3, the command on line 4.
std::string one_task(const std::string& command, const std::string& observation = "1") {
  return "{\"program\": \"x\", \"tasks\": [\n"
         "  {\"instance\": \"S-to-A#1\", \"task-model\": \"S-to-A\", \"kind\": \"assembly\", \"object\": "
         "\"c\",\n"
         "   \"observation\": " +
         observation +
         ",\n"
         "   \"commands\": [" +
         command + "]}]}\n";
}

// The InputError that parsing `text` throws (a failure if none).
InputError error_of(const std::string& text) {
  try {
    parse_program(text, "p.json");
  } catch (const InputError& e) {
    return e;
  }
  ADD_FAILURE() << "no InputError for: " << text;
  return InputError({"", 0, 0}, "");
}

TEST(Program, CommandNameThatIsNotAStringIsAnInputErrorAtTheValue) {
  const InputError e = error_of(one_task("{\"command\": 5}"));
  EXPECT_EQ(e.where().file, "p.json");
  EXPECT_EQ(e.where().line, 4);
  EXPECT_EQ(e.where().column, 29);  // The 5.
  EXPECT_NE(e.message().find("field 'command' must be a string, got 5"), std::string::npos) << e.what();
}

TEST(Program, TaskFieldsOfTheWrongTypeNameTheFieldAndTheValue) {
  std::string text = one_task("{\"command\": \"release\"}");
  text.replace(text.find("\"object\": \"c\""), 13, "\"object\": 5");
  const InputError e = error_of(text);
  EXPECT_EQ(e.where().line, 2);
  EXPECT_NE(e.message().find("task S-to-A#1: field 'object' must be a string, got 5"), std::string::npos)
      << e.what();
  text.replace(text.find("\"object\": 5"), 11, "\"object\": [\"c\"]");
  EXPECT_NE(error_of(text).message().find("field 'object' must be a string, got a list"), std::string::npos);
  text.replace(text.find("\"object\": [\"c\"]"), 15, "\"object\": null");
  EXPECT_NE(error_of(text).message().find("field 'object' must be a string, got null"), std::string::npos);
}

TEST(Program, TaskWithoutObservationIsAnInputErrorAtTheTask) {
  std::string text = one_task("{\"command\": \"release\"}");
  text.replace(text.find("\"observation\": 1,"), 17, "");
  const InputError e = error_of(text);
  EXPECT_EQ(e.where().line, 2);
  EXPECT_EQ(e.where().column, 3);
  EXPECT_NE(e.message().find("task S-to-A#1: missing field 'observation'"), std::string::npos) << e.what();
}

// 4294967297 is 2^32 + 1: narrowed to int without a range check it read as observation 1.
TEST(Program, ObservationBeyondTheIntegerRangeIsRefusedNotWrappedAround) {
  for (const char* bad :
       {"4294967297", "2147483648", "-4294967295", "99999999999999999999", "1.5", "\"1\""}) {
    const InputError e = error_of(one_task("{\"command\": \"release\"}", bad));
    EXPECT_EQ(e.where().line, 3) << bad;
    EXPECT_NE(e.message().find("'observation' must be an integer from 1 to 2147483647, got "),
              std::string::npos)
        << e.what();
  }
  EXPECT_NE(error_of(one_task("{\"command\": \"release\"}", "4294967297")).message().find("got 4294967297"),
            std::string::npos);
  EXPECT_EQ(
      parse_program(one_task("{\"command\": \"release\"}", "2147483647"), "p.json").tasks[0].observation,
      2147483647);
}

TEST(Program, NonScalarMapKeyIsAnInputErrorAtTheKey) {
  const InputError e = error_of(one_task("{\"command\": \"release\", [1, 2]: 3}"));
  EXPECT_EQ(e.where().line, 4);
  EXPECT_NE(e.message().find("a map key must be a string, got a list"), std::string::npos) << e.what();
  EXPECT_NE(error_of("program: x\ntasks: []\n? {a: 1}\n: 2\n").message().find("got a map"),
            std::string::npos);
}

// yaml-cpp's own depth guard (500) makes 10^5 nested lists an InputError, not a stack overflow in the
// conversion to values, and it says so (yaml-cpp's message is "bad file").
TEST(Program, DeeplyNestedProgramIsAnInputErrorNotACrash) {
  const std::string deep = std::string(100000, '[') + std::string(100000, ']');
  const InputError e = error_of(one_task("{\"command\": \"release\", \"x\": " + deep + "}"));
  EXPECT_EQ(e.where().file, "p.json");
  EXPECT_NE(e.message().find("levels deep, the reader's limit"), std::string::npos) << e.what();
}

// A recursive alias made a cyclic node graph (unbounded recursion, a crash); nested aliases ("billion
// laughs") expand exponentially. A program is JSON: any alias is refused, at the alias.
TEST(Program, YamlAliasesAreRefusedAtTheAlias) {
  std::string recursive = one_task("{\"command\": \"release\", \"x\": &a [1, *a]}");
  const InputError e = error_of(recursive);
  EXPECT_EQ(e.where().line, 4);
  EXPECT_EQ(e.where().column, 52);  // The *a.
  EXPECT_NE(e.message().find("aliases"), std::string::npos) << e.what();
  std::string laughs = "a0: &a0 [lol, lol, lol, lol, lol, lol, lol, lol, lol, lol]\n";
  for (int i = 1; i < 30; ++i) {
    const std::string p = "a" + std::to_string(i - 1);
    laughs += "a" + std::to_string(i) + ": &a" + std::to_string(i) + " [*" + p + ", *" + p + ", *" + p +
              ", *" + p + ", *" + p + ", *" + p + ", *" + p + ", *" + p + ", *" + p + ", *" + p + "]\n";
  }
  laughs +=
      "program: x\ntasks: [{instance: t, task-model: m, kind: k, object: o, observation: 1, slots: "
      "{s: *a29}, commands: []}]\n";
  const auto start = std::chrono::steady_clock::now();
  EXPECT_EQ(error_of(laughs).where().line, 2);
  EXPECT_LT(std::chrono::steady_clock::now() - start, std::chrono::seconds(2));
  // An anchor alone (never aliased) is harmless.
  EXPECT_NO_THROW(parse_program(one_task("&c {\"command\": \"release\"}"), "p.json"));
  // Nor is a '*' that is not an alias (the alias check runs only on a text that has one).
  EXPECT_EQ(parse_program(one_task("{\"command\": \"release\", \"note\": \"a*b\"}"), "p.json")
                .tasks[0]
                .commands[0]["note"],
            "a*b");
}

// JSON has no infinite or not-a-number value: a plain `inf` or `nan` in YAML stays a string, so that no
// non-finite number reaches the replay's arithmetic.
TEST(Program, PlainInfAndNanAreStringsNotNumbers) {
  const Program p = parse_program(
      one_task("{\"command\": \"guarded-move\", \"max-distance\": inf, \"speed\": nan}"), "p.json");
  EXPECT_EQ(p.tasks[0].commands[0]["max-distance"], "inf");
  EXPECT_EQ(p.tasks[0].commands[0]["speed"], "nan");
  EXPECT_EQ(parse_program(one_task("{\"command\": \"x\", \"d\": 1e308}"), "p.json").tasks[0].commands[0]["d"],
            1e308);
}

TEST(Program, ProgramPathThatIsNotARegularFileIsAClearInputError) {
  namespace fs = std::filesystem;
  const fs::path dir = fs::temp_directory_path() / ("apo-program-dir-" + std::to_string(::getpid()));
  fs::create_directory(dir);
  try {
    load_program(dir.string());
    ADD_FAILURE();
  } catch (const InputError& e) {
    EXPECT_EQ(e.where().file, dir.string());
    EXPECT_NE(e.message().find("is a directory"), std::string::npos) << e.what();
  }
  const fs::path fifo = dir / "fifo";
  ASSERT_EQ(::mkfifo(fifo.c_str(), 0600), 0);
  try {
    load_program(fifo.string());  // A FIFO with no writer would block a plain read forever.
    ADD_FAILURE();
  } catch (const InputError& e) {
    EXPECT_NE(e.message().find("not a regular file"), std::string::npos) << e.what();
  }
  fs::remove_all(dir);
  EXPECT_THROW(load_program("/dev/zero"), InputError);
}

}  // namespace
}  // namespace apo::planning
