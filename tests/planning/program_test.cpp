#include "engine/planning/program.hpp"

#include <gtest/gtest.h>
#include <sys/resource.h>
#include <sys/stat.h>
#include <unistd.h>

#include <filesystem>
#include <string>

#include "tests/support/sanitizer.hpp"
#include "tests/support/scratch_folder.hpp"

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
  t.commands.push_back(command_from_value(
      frames::Value::parse(R"({"command": "guarded-move", "from": {"position": [0.0, 0.0, 0.03], "quaternion":
        [1.0, 0.0, 0.0, 0.0]}, "direction": [0.0, 0.0, -1.0], "max-distance": 0.04, "speed": 0.01,
        "acceleration": 0.1, "contact-force": 5, "timeout": 5})"),
      "guarded", {}));
  t.commands.push_back(Command{ReleaseCommand{"cube1"}, {}});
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
  std::string text = one_task("{\"command\": \"release\", \"object\": \"c\"}");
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
  std::string text = one_task("{\"command\": \"release\", \"object\": \"c\"}");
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
    const InputError e = error_of(one_task("{\"command\": \"release\", \"object\": \"c\"}", bad));
    EXPECT_EQ(e.where().line, 3) << bad;
    EXPECT_NE(e.message().find("'observation' must be an integer from 1 to 2147483647, got "),
              std::string::npos)
        << e.what();
  }
  EXPECT_NE(error_of(one_task("{\"command\": \"release\", \"object\": \"c\"}", "4294967297"))
                .message()
                .find("got 4294967297"),
            std::string::npos);
  EXPECT_EQ(parse_program(one_task("{\"command\": \"release\", \"object\": \"c\"}", "2147483647"), "p.json")
                .tasks[0]
                .observation,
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
  EXPECT_EQ(error_of(laughs).where().line, 2);
  // An anchor alone (never aliased) is harmless.
  EXPECT_NO_THROW(parse_program(one_task("&c {\"command\": \"release\", \"object\": \"c\"}"), "p.json"));
  // Nor is a '*' that is not an alias (the alias check runs only on a text that has one).
  const Program p = parse_program(one_task("{\"command\": \"release\", \"object\": \"a*b\"}"), "p.json");
  EXPECT_EQ(std::get<ReleaseCommand>(p.tasks[0].commands[0].motion).object, "a*b");
}

// A guarded move whose max-distance is `max_distance` (YAML or JSON text).
std::string guarded_move(const std::string& max_distance) {
  return "{\"command\": \"guarded-move\", \"from\": {\"position\": [0, 0, 0.03], \"quaternion\": [1, 0, 0, "
         "0]}, "
         "\"direction\": [0, 0, -1], \"max-distance\": " +
         max_distance + ", \"speed\": 0.01, \"acceleration\": 0.1, \"contact-force\": 5, \"timeout\": 5}";
}

// JSON has no infinite or not-a-number value: a plain `inf` or `nan` in YAML stays a string, so that no
// non-finite number reaches the replay's arithmetic; a number is refused where a string is read.
TEST(Program, PlainInfAndNanAreStringsNotNumbers) {
  for (const char* bad : {"inf", "nan", ".inf"}) {
    const InputError e = error_of(one_task(guarded_move(bad)));
    EXPECT_EQ(e.where().line, 4) << bad;
    EXPECT_NE(e.message().find("'max-distance' must be a positive finite number (m), got \"" +
                               std::string(bad) + "\""),
              std::string::npos)
        << e.what();
  }
  const Program p = parse_program(one_task(guarded_move("1e308")), "p.json");
  EXPECT_EQ(std::get<GuardedMoveCommand>(p.tasks[0].commands[0].motion).max_distance.value, 1e308);
}

// The commands are read when the program is: an unknown one is refused at its place.
TEST(Program, UnknownCommandIsAnInputErrorAtTheCommand) {
  const InputError e = error_of(one_task("{\"command\": \"teleport\"}"));
  EXPECT_EQ(e.where().line, 4);
  EXPECT_EQ(e.where().column, 17);  // The command's map.
  EXPECT_NE(e.message().find("S-to-A#1 command 1: unknown command 'teleport'"), std::string::npos)
      << e.what();
  const InputError far = error_of(one_task(guarded_move("\"far\"")));
  EXPECT_NE(far.message().find("'max-distance' must be a positive finite number (m), got \"far\""),
            std::string::npos)
      << far.what();
}

// A grasp command holding by suction: the gripper and its kind come back as written, and a grasp with
// a gripper but no kind, or a kind no gripper has, is refused at the command.
const char* const kSuctionGrasp =
    R"({"command": "grasp", "object": "c", "grasp": {"name": "suction-face-1", "gripper": "standard-suction",)"
    R"( "gripper-kind": "suction", "position": [0.02, 0.0, 0.02], "approach": [-1.0, 0.0, 0.0],)"
    R"( "closing": [0.0, 0.0, -1.0], "synthesised": true}, "speed": 0.2, "acceleration": 0.5})";

TEST(Program, SuctionGraspRoundTripsWithItsGripper) {
  const Program p = parse_program(one_task(kSuctionGrasp), "p.json");
  ASSERT_EQ(p.tasks.size(), 1u);
  const frames::Value json = program_to_json(p);
  EXPECT_EQ(program_to_json(parse_program(json.dump(2), "q.json")), json);
  const frames::Value& grasp = json["tasks"][0]["commands"][0]["grasp"];
  EXPECT_EQ(grasp["gripper"], "standard-suction");
  EXPECT_EQ(grasp["gripper-kind"], "suction");
  EXPECT_FALSE(grasp.contains("width"));
}

TEST(Program, GraspWithAGripperButNoKindOrAnUnknownKindIsRefusedAtTheCommand) {
  std::string no_kind = kSuctionGrasp;
  no_kind.replace(no_kind.find(R"( "gripper-kind": "suction",)"),
                  std::string(R"( "gripper-kind": "suction",)").size(), "");
  const InputError e = error_of(one_task(no_kind));
  EXPECT_EQ(e.where().line, 4);
  EXPECT_NE(e.message().find("'gripper' and 'gripper-kind' go together"), std::string::npos) << e.message();
  std::string magnet = kSuctionGrasp;
  magnet.replace(magnet.find("\"suction\","), std::string("\"suction\",").size(), "\"magnet\",");
  const InputError m = error_of(one_task(magnet));
  EXPECT_EQ(m.where().line, 4);
  EXPECT_NE(m.message().find("'gripper-kind' must be parallel-jaw or suction, got \"magnet\""),
            std::string::npos)
      << m.message();
}

// The same program written in block YAML reads as its JSON does (a program in YAML stays supported).
TEST(Program, YamlProgramReadsLikeItsJson) {
  const std::string yaml =
      "program: x\n"
      "tasks:\n"
      "  - instance: S-to-A#1\n"
      "    task-model: S-to-A\n"
      "    kind: assembly\n"
      "    object: c\n"
      "    observation: 1\n"
      "    slots: {label: '0.5', distance: 0.03}\n"
      "    commands:\n"
      "      - {command: release, object: c}\n";
  const Program p = parse_program(yaml, "p.yaml");
  const Program q = parse_program(program_to_json(p).dump(2), "p.json");
  EXPECT_EQ(program_to_json(p), program_to_json(q));
  EXPECT_TRUE(p.tasks[0].slots["label"].is_string());
  EXPECT_EQ(p.tasks[0].command_where[0].line, 10);
  EXPECT_EQ(p.tasks[0].command_where[0].column, 9);
  EXPECT_EQ(q.tasks[0].where.line, 4);  // dump(2) puts the task's '{' on line 4.
}

// Found by program_fuzz: a YAML task without `commands` (or a program without `tasks`) asked yaml-cpp
// for the type of an absent key's node, which throws YAML::InvalidNode (an exit 3), instead of naming
// the missing field.
TEST(Program, YamlProgramWithoutCommandsOrTasksNamesTheMissingField) {
  const std::string task =
      "program: x\ntasks:\n  - {instance: t, task-model: m, kind: k, object: o, "
      "observation: 1, slots: {}}\n";
  EXPECT_NE(error_of(task).message().find("commands"), std::string::npos) << error_of(task).what();
  EXPECT_NE(error_of("program: x\n").message().find("tasks"), std::string::npos)
      << error_of("program: x\n").what();
}

// Line and column of a JSON error come from the byte offset of the error.
TEST(Program, JsonErrorIsPlacedAtItsByte) {
  const InputError e = error_of("{\"program\": \"x\",\n  \"tasks\": [}\n");
  EXPECT_EQ(e.where().line, 2);
  EXPECT_EQ(e.where().column, 13);  // The '}'.
  EXPECT_NE(e.message().find("syntax error"), std::string::npos) << e.what();
  EXPECT_EQ(e.message().find("[json.exception"), std::string::npos) << e.what();
}

// Found by program_fuzz: a ',' after a program's closing brace is not JSON, and yaml-cpp 0.7's event
// parser, run over every document to look for aliases (the text has a '*'), reported an empty document
// at the ',' forever. Only the first document is read, as YAML::Load does; Load also ignores the ','
// (as it did for such a text without a '*'), so the program reads as if it were not there.
TEST(Program, StrayCommaAfterTheProgramIsNoHang) {
  const Program p = parse_program("{\"program\": \"x*\", \"tasks\": []},\n", "p.json");
  EXPECT_EQ(p.name, "x*");
}

// A program over 1 MB must be JSON: yaml-cpp would take 30 times its size.
TEST(Program, LargeProgramThatIsNotJsonIsRefusedWithoutYaml) {
  std::string text = "program: x\ntasks: []\n# " + std::string(2 << 20, 'x') + "\n";
  const InputError e = error_of(text);
  EXPECT_NE(e.message().find("a program over 1 MB must be JSON"), std::string::npos)
      << e.message().substr(0, 200);
}

// The peak resident memory of this process, in bytes (Linux reports kilobytes).
long peak_memory_bytes() {
  struct rusage usage {};
  getrusage(RUSAGE_SELF, &usage);
  return usage.ru_maxrss * 1024L;
}

// A 17 MB program took 1.4 GB and 10 s through YAML::Load (about 30 times its size, then the values);
// the JSON reader reads each task as it ends and takes about 3 times the text. (Not under
// AddressSanitizer, whose shadow memory and quarantine are in the resident size.)
TEST(Program, LargeJsonProgramReadsInMemoryProportionalToIt) {
  if (apo::testing::kAddressSanitizer)
    GTEST_SKIP() << "resident memory is not the program's under AddressSanitizer";
  std::string text = "{\"program\": \"big\", \"tasks\": [\n";
  const std::string task =
      "  {\"instance\": \"S-to-A#1\", \"task-model\": \"S-to-A\", \"kind\": \"assembly\", \"object\": \"c\", "
      "\"observation\": 1, \"slots\": {\"approach-distance\": 0.03, \"action\": \"move-to-contact\"}, "
      "\"commands\": [" +
      guarded_move("0.04") + ", {\"command\": \"release\", \"object\": \"c\"}]}";
  const std::size_t tasks = (17u << 20) / task.size();
  for (std::size_t i = 0; i < tasks; ++i) text += (i ? ",\n" : "") + task;
  text += "]}\n";
  const long before = peak_memory_bytes();
  const Program p = parse_program(text, "big.json");
  ASSERT_EQ(p.tasks.size(), tasks);
  EXPECT_EQ(p.tasks.back().command_where[1].line, static_cast<int>(tasks) + 1);
  const double grown = static_cast<double>(peak_memory_bytes() - before);
  EXPECT_LT(grown, 6.0 * static_cast<double>(text.size()))
      << grown / 1e6 << " MB for " << text.size() / 1e6 << " MB";
}

TEST(Program, ProgramPathThatIsNotARegularFileIsAClearInputError) {
  const apo::testing::ScratchFolder scratch("program");
  const std::filesystem::path& dir = scratch.path();
  try {
    load_program(dir.string());
    ADD_FAILURE();
  } catch (const InputError& e) {
    EXPECT_EQ(e.where().file, dir.string());
    EXPECT_NE(e.message().find("is a directory"), std::string::npos) << e.what();
  }
  const std::filesystem::path fifo = dir / "fifo";
  ASSERT_EQ(::mkfifo(fifo.c_str(), 0600), 0);
  try {
    load_program(fifo.string());  // A FIFO with no writer would block a plain read forever.
    ADD_FAILURE();
  } catch (const InputError& e) {
    EXPECT_NE(e.message().find("not a regular file"), std::string::npos) << e.what();
  }
  EXPECT_THROW(load_program("/dev/zero"), InputError);
}

}  // namespace
}  // namespace apo::planning
