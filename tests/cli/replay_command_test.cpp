// End-to-end tests of `apo replay`.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>

#include "tests/cli/run_apo.hpp"
#include "tests/support/scratch_folder.hpp"

namespace {

namespace fs = std::filesystem;
using apo::testing::run_apo;

const std::string kExamples = std::string(APO_SOURCE_DIR) + "/examples/";

TEST(ReplayCommand, EveryGoldenProgramReproducesItsDemonstration) {
  for (const char* name : {"paper", "corner", "channel", "plates", "blind-hole", "stepped-holes", "fragile",
                           "corner-suction", "slide-to-wall", "tilted-jig", "shelf"}) {
    const auto r = run_apo({"replay", kExamples + name + "/expected/program.json",
                            kExamples + name + "/demonstration.yaml", "--json"});
    EXPECT_EQ(r.exit_code, 0) << name << ": " << r.out << r.err;
    EXPECT_EQ(nlohmann::json::parse(r.out)["reproduced"], true) << name;
  }
}

TEST(ReplayCommand, TamperedProgramFailsWithAReason) {
  auto program = nlohmann::json::parse(apo::testing::read_text(kExamples + "paper/expected/program.json"));
  // The castle's goal 2 cm down, into the table.
  for (auto& task : program["tasks"]) {
    if (task["task-model"] != "S-to-A" || task["object"] != "castle1") continue;
    for (auto& command : task["commands"]) {
      if (command["command"] == "align") command["to"]["position"][2] = -0.005;
    }
  }
  const apo::testing::ScratchFolder scratch("replay");
  const fs::path file = scratch.write("program.json", program.dump(2));
  const auto r = run_apo({"replay", file.string(), kExamples + "paper/demonstration.yaml", "--json"});
  EXPECT_EQ(r.exit_code, 1) << r.err;
  const auto out = nlohmann::json::parse(r.out);
  EXPECT_EQ(out["reproduced"], false);
  EXPECT_NE(out["reason"].get<std::string>().find("enters table"), std::string::npos) << out["reason"];
}

TEST(ReplayCommand, ProgramOfAnotherDemonstrationDoesNotReproduce) {
  const auto r =
      run_apo({"replay", kExamples + "corner/expected/program.json", kExamples + "paper/demonstration.yaml"});
  EXPECT_EQ(r.exit_code, 1) << r.err;
  EXPECT_NE(r.out.find("not reproduced: "), std::string::npos) << r.out;
}

TEST(ReplayCommand, MalformedProgramIsBadInputWithItsPlace) {
  const apo::testing::ScratchFolder scratch("replay-bad");
  const fs::path file =
      scratch.write("program.json", "{\"program\": \"x\",\n \"tasks\": [{\"instance\": 3}]}\n");
  const auto r = run_apo({"replay", file.string(), kExamples + "paper/demonstration.yaml"});
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find(file.filename().string() + ":2:"), std::string::npos) << r.err;
  EXPECT_EQ(run_apo({"replay", "/nonexistent.json", kExamples + "paper/demonstration.yaml"}).exit_code, 2);
}

// A malformed command is refused before any motion: exit 2, the message at the command's (or the
// value's) file:line:column, naming the field and the value seen, and nothing on stdout.
TEST(ReplayCommand, CommandFieldOfTheWrongTypeIsBadInputAtFileLineColumn) {
  const apo::testing::ScratchFolder scratch("replay-type");
  const fs::path file = scratch / "program.json";
  const std::string head =
      "{\"program\": \"x\", \"tasks\": [\n"
      " {\"instance\": \"A-to-S#1\", \"task-model\": \"A-to-S\", \"kind\": \"transport\", \"object\": "
      "\"castle1\", \"observation\": 1,\n"
      "  \"commands\": [{\"command\": ";
  // The grasp's object is a number: the replay refuses it at the command (line 3, column 16).
  std::ofstream(file) << head << "\"grasp\", \"object\": 5, \"speed\": 0.1, \"acceleration\": 0.1}]}]}\n";
  auto r = run_apo({"replay", file.string(), kExamples + "paper/demonstration.yaml"});
  EXPECT_EQ(r.exit_code, 2) << r.err;
  EXPECT_NE(r.err.find(file.string() + ":3:16"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("field 'object' must be a string, got 5"), std::string::npos) << r.err;
  EXPECT_EQ(r.out, "");
  // The command's name is a number: the reader refuses it at the value (line 3, column 28).
  std::ofstream(file) << head << "5}]}]}\n";
  r = run_apo({"replay", file.string(), kExamples + "paper/demonstration.yaml"});
  EXPECT_EQ(r.exit_code, 2) << r.err;
  EXPECT_NE(r.err.find(file.string() + ":3:28"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("field 'command' must be a string, got 5"), std::string::npos) << r.err;
}

// A directory or the zero device as PROGRAM is a clear exit 2, not a misleading parse error or an
// out-of-memory abort.
TEST(ReplayCommand, ProgramThatIsNotARegularFileIsBadInput) {
  auto r = run_apo({"replay", kExamples + "paper", kExamples + "paper/demonstration.yaml"});
  EXPECT_EQ(r.exit_code, 2) << r.err;
  EXPECT_NE(r.err.find("is a directory"), std::string::npos) << r.err;
  r = run_apo({"replay", "/dev/zero", kExamples + "paper/demonstration.yaml"});
  EXPECT_EQ(r.exit_code, 2) << r.err;
  EXPECT_NE(r.err.find("not a regular file"), std::string::npos) << r.err;
}

// The suction example's program with its gripper renamed: a gripper the knowledge base lacks is bad input
// at the task that names it (its map, line 4 column 5 of the golden file's layout), and nothing is
// replayed; a gripper said to be of the wrong kind likewise.
TEST(ReplayCommand, GraspNamingAnUnknownGripperIsBadInputAtFileLineColumn) {
  const apo::testing::ScratchFolder scratch("replay-gripper");
  std::string text = apo::testing::read_text(kExamples + "corner-suction/expected/program.json");
  ASSERT_EQ(text.find("    {\n      \"commands\""), text.find("\n    {") + 1);  // The first task at 4:5.
  for (std::size_t at = text.find("\"standard-suction\""); at != std::string::npos;
       at = text.find("\"standard-suction\"", at))
    text.replace(at, std::string("\"standard-suction\"").size(), "\"standard-vacuum\"");
  const fs::path file = scratch.write("program.json", text);
  const auto r = run_apo({"replay", file.string(), kExamples + "corner-suction/demonstration.yaml"});
  EXPECT_EQ(r.exit_code, 2) << r.err;
  EXPECT_EQ(r.out, "");
  EXPECT_NE(r.err.find(file.string() + ":4:5: task A-to-S#1: grasp suction-face-1 names gripper "
                                       "'standard-vacuum', which the knowledge base does not have (its "
                                       "grippers: standard-jaw, standard-suction)"),
            std::string::npos)
      << r.err;
  std::string jaw = apo::testing::read_text(kExamples + "corner-suction/expected/program.json");
  for (std::size_t at = jaw.find("\"gripper-kind\": \"suction\""); at != std::string::npos;
       at = jaw.find("\"gripper-kind\": \"suction\"", at))
    jaw.replace(at, std::string("\"gripper-kind\": \"suction\"").size(),
                "\"gripper-kind\": \"parallel-jaw\", \"width\": 0.04");
  const fs::path kind = scratch.write("kind.json", jaw);
  const auto k = run_apo({"replay", kind.string(), kExamples + "corner-suction/demonstration.yaml"});
  EXPECT_EQ(k.exit_code, 2) << k.err;
  EXPECT_NE(
      k.err.find(kind.string() + ":4:5: task A-to-S#1: grasp suction-face-1 says gripper standard-suction "
                                 "is parallel-jaw, but the knowledge base's is suction"),
      std::string::npos)
      << k.err;
}

// The suction example with a second cube waiting 1 cm beyond cube1's +x face in the warehouse: the cup
// and stem on that face would be in it when the grasp takes hold, so the golden program does not replay.
TEST(ReplayCommand, TheCupIsCheckedWhereTheGraspTakesHold) {
  const apo::testing::ScratchFolder scratch("replay-pickup");
  for (const char* file : {"demonstration.yaml", "before.yaml", "after.yaml"})
    scratch.write(file, apo::testing::read_text(kExamples + "corner-suction/" + file));
  scratch.write("warehouse.yaml",
                apo::testing::read_text(kExamples + "corner-suction/warehouse.yaml") +
                    "  - {name: cube2, model: cube, pose: {position: [0.95, 0.1, 0], rpy: [0, 0, 0]}}\n");
  const auto r = run_apo({"replay", kExamples + "corner-suction/expected/program.json",
                          (scratch.path() / "demonstration.yaml").string(), "--json"});
  EXPECT_EQ(r.exit_code, 1) << r.err;
  const auto out = nlohmann::json::parse(r.out);
  EXPECT_EQ(out["reproduced"], false);
  EXPECT_NE(
      out["reason"].get<std::string>().find(
          "A-to-S#1 command 1 (grasp): the suction cup of grasp suction-face-1 collides with cube2 where it "
          "takes hold"),
      std::string::npos)
      << out["reason"];
}

}  // namespace
