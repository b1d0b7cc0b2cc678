// End-to-end tests of `apo plan`.
#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <random>

#include "engine/geometry/angle.hpp"
#include "tests/cli/kb_copy.hpp"
#include "tests/cli/run_apo.hpp"
#include "tests/support/scratch_folder.hpp"

namespace {

namespace fs = std::filesystem;
using apo::testing::run_apo;

const std::string kExamples = std::string(APO_SOURCE_DIR) + "/examples/";

// A scratch folder with a demonstration made of world-model texts.
class PlanScratch : public ::testing::Test {
 protected:
  void SetUp() override {
    world(
        "warehouse.yaml",
        "  - {name: warehouse-table, model: warehouse-table, pose: {position: [1.0, 0, 0], rpy: [0, 0, 0]}}\n"
        "  - {name: cube1, model: cube, pose: {position: [0.9, 0.1, 0], rpy: [0, 0, 0]}}\n");
    world("before.yaml", kTable);
  }
  void world(const std::string& name, const std::string& objects) {
    std::ofstream(dir_ / name) << "world: " << name << "\nobjects:\n" << objects;
  }
  std::string demonstration(const std::string& after) {
    world("after.yaml", after);
    std::ofstream(dir_ / "demo.yaml")
        << "demonstration: scratch\nwarehouse: warehouse.yaml\nobservations: [before.yaml, after.yaml]\n";
    return (dir_ / "demo.yaml").string();
  }
  static constexpr const char* kTable =
      "  - {name: table, model: table, pose: {position: [0, 0, 0], rpy: [0, 0, 0]}}\n";
  const apo::testing::ScratchFolder scratch_{"plan-test"};
  const fs::path dir_ = scratch_.path();
};

// The name of the running test, for its scratch copy of the knowledge base.
std::string test_name() { return ::testing::UnitTest::GetInstance()->current_test_info()->name(); }

// A copy of the shipped knowledge base to edit.
class PlanKbCopy : public ::testing::Test {
 protected:
  // Replaces the first `from` in kb file `name` by `to`; returns where `from` was (line, column from 1).
  std::pair<int, int> edit(const std::string& name, const std::string& from, const std::string& to) {
    const std::pair<int, int> at = copy_.edit(name, from, to);
    EXPECT_NE(at.first, 0) << from;
    return at;
  }
  apo::testing::RunResult plan(const std::string& format) {
    return run_apo(
        {"plan", kExamples + "paper/demonstration.yaml", "--kb", (dir_ / "kb").string(), "--format", format});
  }
  const apo::testing::ShippedKbCopy copy_{"plan-" + test_name()};
  const fs::path dir_ = copy_.root;
};

// The speeds, forces and time-outs the URScript always used are the shipped defaults.
TEST(PlanCommand, DefaultMotionParametersAreTheFormerUrscriptSpeeds) {
  const auto ur = run_apo({"plan", kExamples + "paper/demonstration.yaml", "--format", "urscript"});
  ASSERT_EQ(ur.exit_code, 0) << ur.err;
  EXPECT_NE(ur.out.find(", a=0.5, v=0.2)\n"), std::string::npos) << ur.out;
  EXPECT_NE(ur.out.find("], 10, 0.1, 0.01, 5)  # at most 0.040 m"), std::string::npos) << ur.out;
  EXPECT_NE(ur.out.find(", 2, [0.01, 0.01, 0.01, 0.1, 0.1, 0.1])\n"), std::string::npos) << ur.out;
  EXPECT_NE(ur.out.find("], 20, 0.1, 0.01, 10)  # insert, compliance 500 N/m"), std::string::npos) << ur.out;
}

// Issue 10, point 4: a macro step's `speed: 0.005` reaches the JSON, text and URScript programs.
TEST_F(PlanKbCopy, MacroStepSpeedReachesEveryFormat) {
  edit("macros.yaml", "against: approach-direction, until: contact,",
       "against: approach-direction, until: contact, speed: 0.005,");
  const auto json = plan("json");
  ASSERT_EQ(json.exit_code, 0) << json.err;
  int guarded = 0;
  const auto program = nlohmann::json::parse(json.out);
  for (const auto& task : program["tasks"]) {
    for (const auto& c : task["commands"]) {
      if (c["command"] == "guarded-move") {
        ++guarded;
        EXPECT_EQ(c["speed"], 0.005);
      } else if (c["command"] == "move") {
        EXPECT_EQ(c["speed"], 0.2);
      }
    }
  }
  EXPECT_EQ(guarded, 2);  // The castle and the block (move-to-contact); the stick is inserted.
  const auto text = plan("text");
  ASSERT_EQ(text.exit_code, 0) << text.err;
  EXPECT_NE(text.out.find("speed 0.005 m/s, acceleration 0.1 m/s^2, contact-force 10 N, timeout 5 s"),
            std::string::npos)
      << text.out;
  const auto ur = plan("urscript");
  ASSERT_EQ(ur.exit_code, 0) << ur.err;
  EXPECT_NE(ur.out.find("], 10, 0.1, 0.005, 5)  # at most 0.040 m"), std::string::npos) << ur.out;
}

// A task model that sets a parameter slot overrides kb/parameters.yaml for its tasks only.
TEST_F(PlanKbCopy, TaskModelSlotOverridesTheParameter) {
  edit("tasks/S-to-E.yaml", "  action: insert-into\n", "  action: insert-into\n  compliant-speed: 0.004\n");
  const auto json = plan("json");
  ASSERT_EQ(json.exit_code, 0) << json.err;
  const auto program = nlohmann::json::parse(json.out);
  int compliant = 0;
  for (const auto& task : program["tasks"]) {
    for (const auto& c : task["commands"]) {
      if (c["command"] != "align" && c["command"] != "insert") continue;
      EXPECT_EQ(c["speed"], task["task-model"] == "S-to-E" ? 0.004 : 0.01) << task["instance"];
      compliant += task["task-model"] == "S-to-E" ? 1 : 0;
    }
  }
  EXPECT_EQ(compliant, 2);  // The stick's align and insert.
  // 30 mm at 4 mm/s: 7.5 s, within the 10 s time-out.
  const fs::path program_file = dir_ / "program.json";
  std::ofstream(program_file) << json.out;
  const auto r = run_apo({"replay", program_file.string(), kExamples + "paper/demonstration.yaml", "--kb",
                          (dir_ / "kb").string()});
  EXPECT_EQ(r.exit_code, 0) << r.out << r.err;
}

TEST_F(PlanKbCopy, MisspeltStepKeyIsBadInputAtItsPlaceWithASuggestion) {
  const auto [line, column] = edit("macros.yaml", "until: contact,\n", "untill: contact,\n");
  const auto r = plan("json");
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_TRUE(r.out.empty()) << r.out;
  EXPECT_NE(r.err.find("macros.yaml:" + std::to_string(line) + ":" + std::to_string(column) + ":"),
            std::string::npos)
      << r.err;
  EXPECT_NE(r.err.find("unknown key 'untill'; did you mean 'until'?"), std::string::npos) << r.err;
}

// `apo kb check` refuses the same misspelt step key, at its place, before any plan runs.
TEST_F(PlanKbCopy, KbCheckRefusesAMisspeltStepKey) {
  ASSERT_EQ(run_apo({"kb", "check", "--kb", (dir_ / "kb").string()}).exit_code, 0);
  const auto [line, column] =
      edit("macros.yaml", "max-distance: guard-distance}", "max-distance: guard-distance, sped: 0.005}");
  const int sped_column = column + static_cast<int>(std::string("max-distance: guard-distance, ").size());
  const auto r = run_apo({"kb", "check", "--kb", (dir_ / "kb").string()});
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(
      r.err.find(
          "macros.yaml:" + std::to_string(line) + ":" + std::to_string(sped_column) +
          ": step 2 of macro move-to-contact (guarded-move): unknown key 'sped'; did you mean 'speed'?"),
      std::string::npos)
      << r.err;
}

TEST(PlanCommand, PaperDemonstrationGivesItsGoldenProgram) {
  const auto r = run_apo({"plan", kExamples + "paper/demonstration.yaml"});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_EQ(r.out, apo::testing::read_text(kExamples + "paper/expected/program.json"));
  const auto program = nlohmann::json::parse(r.out);
  EXPECT_EQ(program["program"], "castle-block-stick");
  EXPECT_EQ(program["tasks"].size(), 9u);  // Three parts: detach, transport, one assembly task each.
}

TEST(PlanCommand, TextAndUrscriptFormats) {
  const auto text = run_apo({"plan", kExamples + "paper/demonstration.yaml", "--format", "text"});
  ASSERT_EQ(text.exit_code, 0) << text.err;
  EXPECT_NE(text.out.find("S-to-E#1  assembly of stick1"), std::string::npos) << text.out;
  const auto ur = run_apo({"plan", kExamples + "paper/demonstration.yaml", "--format", "urscript"});
  ASSERT_EQ(ur.exit_code, 0) << ur.err;
  EXPECT_NE(ur.out.find("movel(p["), std::string::npos);
  EXPECT_NE(ur.out.find("apo_guarded_move("), std::string::npos);
  EXPECT_NE(ur.out.find("force_mode("), std::string::npos);
  EXPECT_EQ(run_apo({"plan", kExamples + "paper/demonstration.yaml", "--format", "pdf"}).exit_code, 2);
}

TEST(PlanCommand, TraceShowsTheDemonsFiring) {
  const auto r = run_apo({"plan", kExamples + "paper/demonstration.yaml", "--trace"});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_NE(r.err.find("select-grasp"), std::string::npos);
  EXPECT_NE(r.err.find("insertion-axis"), std::string::npos);
  EXPECT_NE(r.err.find("grasp top-x"), std::string::npos);
}

// --why from the task frames the plan made: the chain on standard error, the program as without it.
TEST(PlanCommand, WhyExplainsASlotOfThePlannedTasks) {
  const auto r =
      run_apo({"plan", kExamples + "paper/demonstration.yaml", "--why", "S-to-E#1.approach-configuration"});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_EQ(r.out, apo::testing::read_text(kExamples + "paper/expected/program.json"));
  EXPECT_EQ(r.err.rfind("S-to-E#1.approach-configuration = ", 0), 0u) << r.err;
  EXPECT_NE(r.err.find("computed by demon offset-along"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("\n  S-to-E#1.approach-direction = "), std::string::npos) << r.err;
  // The goal comes from the world model after the stick's task.
  EXPECT_NE(r.err.find("after-stick.yaml"), std::string::npos) << r.err;
  const auto j =
      run_apo({"plan", kExamples + "paper/demonstration.yaml", "--json", "--why", "S-to-E#1.grasp"});
  ASSERT_EQ(j.exit_code, 0) << j.err;
  const auto chain = nlohmann::json::parse(j.err);
  EXPECT_EQ(chain["instance"], "S-to-E#1");
  EXPECT_EQ(chain["slot"], "grasp");
}

// A name the plan did not make exits 2 listing the instances (or slots), and writes no program.
TEST(PlanCommand, WhyOfAnUnknownInstanceOrSlotExitsTwoAndWritesNothing) {
  const apo::testing::ScratchFolder scratch("plan-why");
  const fs::path out = scratch / "program.json";
  const auto instance = run_apo({"plan", kExamples + "paper/demonstration.yaml", "--out", out.string(),
                                 "--why", "S-to-E#2.approach-configuration"});
  EXPECT_EQ(instance.exit_code, 2);
  EXPECT_FALSE(fs::exists(out));
  EXPECT_NE(instance.err.find("unknown instance 'S-to-E#2'"), std::string::npos) << instance.err;
  EXPECT_NE(instance.err.find("S-to-E#1"), std::string::npos) << instance.err;
  EXPECT_NE(instance.err.find("; did you mean S-to-S#2, S-to-A#2 or S-to-E#1?"), std::string::npos)
      << instance.err;
  const auto slot =
      run_apo({"plan", kExamples + "paper/demonstration.yaml", "--why", "S-to-E#1.aproach-configuration"});
  EXPECT_EQ(slot.exit_code, 2);
  EXPECT_EQ(slot.out, "");
  EXPECT_NE(slot.err.find("has no slot 'aproach-configuration'; its slots are "), std::string::npos)
      << slot.err;
  EXPECT_NE(slot.err.find("; did you mean approach-configuration?"), std::string::npos) << slot.err;
}

// A failed plan keeps its failure text; --why of a task it never reached says why the run stopped.
TEST_F(PlanScratch, WhyAfterAFailedPlanSaysWhereItStopped) {
  const std::string demo = demonstration(kTable);
  const auto plain = run_apo({"plan", demo});
  ASSERT_EQ(plain.exit_code, 1) << plain.err;
  const auto why = run_apo({"plan", demo, "--why", "S-to-A#1.grasp"});
  EXPECT_EQ(why.exit_code, 2);
  EXPECT_EQ(why.out, "");
  EXPECT_NE(why.err.find("planning stopped: " +
                         plain.out.substr(std::string("no program: ").size(),
                                          plain.out.size() - 1 - std::string("no program: ").size())),
            std::string::npos)
      << why.err << plain.out;
}

TEST(PlanCommand, OutWritesTheFileAndNeverOverAnInput) {
  const apo::testing::ScratchFolder scratch("plan-out");
  const fs::path out = scratch / "program.json";
  const auto r = run_apo({"plan", kExamples + "corner/demonstration.yaml", "--out", out.string()});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_EQ(apo::testing::read_text(out),
            apo::testing::read_text(kExamples + "corner/expected/program.json"));
  const std::string input = kExamples + "corner/after.yaml";
  const std::string before = apo::testing::read_text(input);
  EXPECT_EQ(run_apo({"plan", kExamples + "corner/demonstration.yaml", "--out", input}).exit_code, 2);
  EXPECT_EQ(apo::testing::read_text(input), before);
}

// A copy of the shipped kb/ to which a test adds task models.
class KbCopy : public ::testing::Test {
 protected:
  void add_task_model(const std::string& name, const std::string& text) { copy_.add_task_model(name, text); }
  std::string kb() const { return copy_.kb(); }
  const apo::testing::ShippedKbCopy copy_{"plan-variant-" + test_name()};
  const fs::path root_ = copy_.root;
};

// The program's task of `model`, or null.
const nlohmann::json* task_of(const nlohmann::json& program, const std::string& model) {
  for (const nlohmann::json& task : program["tasks"]) {
    if (task["task-model"] == model) return &task;
  }
  return nullptr;
}

// The variant: S-to-E-deep is-a S-to-E and wins for the stick although its name sorts after.
TEST_F(KbCopy, AVariantTaskModelIsUsedAndTheTraceSaysWhy) {
  add_task_model("S-to-E-deep", "frame: S-to-E-deep\nis-a: S-to-E\nslots:\n  approach-distance: 0.05\n");
  const auto r = run_apo({"plan", kExamples + "paper/demonstration.yaml", "--kb", kb(), "--trace"});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const nlohmann::json program = nlohmann::json::parse(r.out);
  EXPECT_EQ(task_of(program, "S-to-E"), nullptr) << r.out;
  const nlohmann::json* deep = task_of(program, "S-to-E-deep");
  ASSERT_NE(deep, nullptr) << r.out;
  EXPECT_EQ((*deep)["object"], "stick1");
  EXPECT_EQ((*deep)["slots"]["approach-distance"], 0.05);
  EXPECT_NEAR((*deep)["slots"]["guard-distance"].get<double>(), 0.06, 1e-12);
  EXPECT_NE(r.err.find("task model for S to E: S-to-E-deep (no applies-when condition; the most specific "
                       "applicable model); not S-to-E: less specific than S-to-E-deep"),
            std::string::npos)
      << r.err;
}

// A variant for blocks changes the block's task and leaves every other task as the golden program has it.
TEST_F(KbCopy, AConditionalVariantChangesTheProgramOnlyForTheObjectsItAppliesTo) {
  add_task_model("S-to-A-block",
                 "frame: S-to-A-block\nis-a: S-to-A\nslots:\n"
                 "  applies-when: {value: {object-is-a: block}}\n  approach-distance: 0.05\n");
  const auto r = run_apo({"plan", kExamples + "paper/demonstration.yaml", "--kb", kb(), "--trace"});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const nlohmann::json program = nlohmann::json::parse(r.out);
  const nlohmann::json golden =
      nlohmann::json::parse(apo::testing::read_text(kExamples + "paper/expected/program.json"));
  ASSERT_EQ(program["tasks"].size(), golden["tasks"].size());
  int variants = 0;
  for (std::size_t i = 0; i < golden["tasks"].size(); ++i) {
    const nlohmann::json& task = program["tasks"][i];
    if (task["object"] != "block1") {
      EXPECT_EQ(task, golden["tasks"][i]) << "task " << i << " of " << task["object"] << " changed";
    } else if (task["kind"] == "assembly") {
      // The block's insertion starts 5 cm above its goal; its transport ends there.
      ++variants;
      EXPECT_EQ(task["task-model"], "S-to-A-block");
      EXPECT_EQ(golden["tasks"][i]["task-model"], "S-to-A");
      EXPECT_EQ(task["slots"]["approach-distance"], 0.05);
      EXPECT_NE(task["commands"], golden["tasks"][i]["commands"]);
    }
  }
  EXPECT_EQ(variants, 1);
  EXPECT_NE(r.err.find("not S-to-A-block: not applicable: object castle1 (castle) is not a block"),
            std::string::npos)
      << r.err;
}

// Two task models of one transition, both applicable, neither is-a the other: bad input, never a pick.
TEST_F(KbCopy, TwoEquallySpecificApplicableTaskModelsAreBadInputNamingBoth) {
  add_task_model(
      "S-to-E-twin",
      "frame: S-to-E-twin\nis-a: assembly-task-model\nslots:\n  start-relation: S\n"
      "  end-relation: E\n  action: insert-into\n  approach-direction: {if-needed: insertion-axis}\n");
  const auto r = run_apo({"plan", kExamples + "paper/demonstration.yaml", "--kb", kb()});
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_EQ(r.out, "");
  const std::string tasks = (root_ / "kb" / "tasks").string();
  EXPECT_EQ(r.err.rfind(tasks + "/S-to-E.yaml:1:8: task models S-to-E (" + tasks +
                            "/S-to-E.yaml:1) and S-to-E-twin (" + tasks +
                            "/S-to-E-twin.yaml:1) all apply to stick1's task from S to E",
                        0),
            0u)
      << r.err;
}

// The shipped variant for fragile parts: the glass block is put down at 2 mm/s and stops at 2 N, the
// plain block at the defaults (10 mm/s, 10 N).
TEST(PlanCommand, FragileDemonstrationPutsTheGlassBlockDownGentlyAndTheBlockAsUsual) {
  const auto r = run_apo({"plan", kExamples + "fragile/demonstration.yaml"});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_EQ(r.out, apo::testing::read_text(kExamples + "fragile/expected/program.json"));
  const nlohmann::json program = nlohmann::json::parse(r.out);
  const nlohmann::json* gentle = task_of(program, "S-to-A-fragile");
  const nlohmann::json* general = task_of(program, "S-to-A");
  ASSERT_NE(gentle, nullptr);
  ASSERT_NE(general, nullptr);
  EXPECT_EQ((*gentle)["object"], "glass1");
  EXPECT_EQ((*general)["object"], "block1");
  // The guarded move of each (the second command of move-to-contact).
  const nlohmann::json& soft = (*gentle)["commands"][1];
  const nlohmann::json& usual = (*general)["commands"][1];
  ASSERT_EQ(soft["command"], "guarded-move");
  ASSERT_EQ(usual["command"], "guarded-move");
  EXPECT_EQ(soft["speed"], 0.002);
  EXPECT_EQ(soft["contact-force"], 2);
  EXPECT_EQ(usual["speed"], 0.01);
  EXPECT_EQ(usual["contact-force"], 10);
}

TEST(PlanCommand, MissingFileIsBadInput) {
  const auto r = run_apo({"plan", "/nonexistent/demonstration.yaml"});
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("/nonexistent/demonstration.yaml"), std::string::npos) << r.err;
}

// Issue 14: a demonstration name that is not UTF-8 reached the JSON program and made it exit 3. A
// demonstration is YAML, which is UTF-8 text: it is refused at the byte (exit 2), whatever the format.
TEST_F(PlanScratch, ANameThatIsNotUtf8IsBadInputAtItsByte) {
  demonstration(std::string(kTable) +
                "  - {name: cube1, model: cube, pose: {position: [0, 0, 0], rpy: [0, 0, 0]}}\n");
  const std::string demo = scratch_
                               .write("bad-name.yaml",
                                      "demonstration: scr\xff"
                                      "atch\nwarehouse: warehouse.yaml\n"
                                      "observations: [before.yaml, after.yaml]\n")
                               .string();
  const auto r = run_apo({"plan", demo});
  EXPECT_EQ(r.exit_code, 2) << r.err;
  EXPECT_NE(r.err.find(demo + ":1:19: byte \\xff is not UTF-8"), std::string::npos) << r.err;
  EXPECT_EQ(r.out, "");
  EXPECT_EQ(run_apo({"plan", demo, "--format", "text"}).exit_code, 2);
}

TEST_F(PlanScratch, UnknownObjectModelIsBadInputAtItsPlace) {
  const auto r = run_apo(
      {"plan", demonstration(
                   std::string(kTable) +
                   "  - {name: cube1, model: dodecahedron, pose: {position: [0, 0, 0], rpy: [0, 0, 0]}}\n")});
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("after.yaml:4:"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("dodecahedron"), std::string::npos) << r.err;
}

// Interpenetrating objects are a sound input without an answer, as for `apo recognize`: exit 1, said.
TEST_F(PlanScratch, InterpenetratingObjectsExitOneAsRecognizeDoes) {
  const std::string demo =
      demonstration(std::string(kTable) +
                    "  - {name: cube1, model: cube, pose: {position: [0, 0, -0.01], rpy: [0, 0, 0]}}\n");
  const auto r = run_apo({"plan", demo});
  EXPECT_EQ(r.exit_code, 1) << r.err;
  EXPECT_NE(r.out.find("observation 1"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("reaches into table"), std::string::npos) << r.out;
  const auto recognized =
      run_apo({"recognize", (dir_ / "before.yaml").string(), (dir_ / "after.yaml").string()});
  EXPECT_EQ(recognized.exit_code, 1) << recognized.err;
  EXPECT_NE(recognized.out.find("reaches into table"), std::string::npos) << recognized.out;
}

TEST_F(PlanScratch, NoManipulatedObjectIsNoAnswer) {
  const auto r = run_apo({"plan", demonstration(kTable)});
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_NE(r.out.find("observation 1"), std::string::npos) << r.out;
  const auto j = run_apo({"plan", demonstration(kTable), "--json"});
  EXPECT_EQ(j.exit_code, 1);
  EXPECT_EQ(nlohmann::json::parse(j.out)["planned"], false);
}

TEST_F(PlanScratch, ObjectLeftInFreeSpaceIsAnUnachievableTransition) {
  const auto r = run_apo(
      {"plan",
       demonstration(std::string(kTable) +
                     "  - {name: cube1, model: cube, pose: {position: [0, 0, 0.2], rpy: [0, 0, 0]}}\n")});
  EXPECT_EQ(r.exit_code, 1) << r.err;
  EXPECT_NE(r.out.find("no assembly task model"), std::string::npos) << r.out;
}

// box1 (the 0.08 m block) on the table, to be slid into wall1 (A to C), but boxed in where it rests by
// four cubes 5 mm off its sides: every finger lands in one at the pick-up in place, so there is no
// program, and the sentence gives each grasp's reason.
TEST_F(PlanScratch, PartBoxedInWhereItRestsHasNoGraspInPlace) {
  const std::string fixed =
      std::string(kTable) +
      "  - {name: wall1, model: plate-tall, pose: {position: [-0.11, 0, 0], rpy: [0, 0, 0]}}\n"
      "  - {name: post1, model: cube, pose: {position: [0.145, 0.03, 0], rpy: [0, 0, 0]}}\n"
      "  - {name: post2, model: cube, pose: {position: [0.015, 0.03, 0], rpy: [0, 0, 0]}}\n"
      "  - {name: post3, model: cube, pose: {position: [0.08, 0.095, 0], rpy: [0, 0, 0]}}\n"
      "  - {name: post4, model: cube, pose: {position: [0.08, -0.035, 0], rpy: [0, 0, 0]}}\n";
  world("before.yaml",
        fixed + "  - {name: box1, model: block, pose: {position: [0.08, 0.03, 0], rpy: [0, 0, 0]}}\n");
  const auto r = run_apo({"plan", demonstration(fixed + "  - {name: box1, model: block, pose: {position: "
                                                        "[-0.06, 0, 0], rpy: [0, 0, 0]}}\n")});
  EXPECT_EQ(r.exit_code, 1) << r.err;
  EXPECT_NE(
      r.out.find("no program: observation 1 (after.yaml): no grasp of box1 is feasible (3 candidate(s); "
                 "top-x: a finger collides with wall1 at the goal of A-to-C; top-y: a finger collides "
                 "with post3 at the pick-up pose in place (pre world); side-x: a finger collides with "
                 "post3 at the pick-up pose in place (pre world))"),
      std::string::npos)
      << r.out;
}

// The cube of examples/corner-suction given by its mesh alone, no object frame to name its grippers:
// in the tall corner no jaw fits beside it, so the suction gripper of the knowledge base holds it, as
// the cube's frame (which lists both) does in the example.
TEST_F(PlanScratch, PartGivenByItsMeshAloneMayBeHeldByEveryGripperOfTheCell) {
  const std::string cube = std::string(APO_SOURCE_DIR) + "/models/cube.obj";
  world("warehouse.yaml",
        "  - {name: warehouse-table, model: warehouse-table, pose: {position: [1.0, 0, 0], rpy: [0, 0, 0]}}\n"
        "  - {name: cube1, mesh: " +
            cube + ", pose: {position: [0.9, 0.1, 0], rpy: [0, 0, 0]}}\n");
  const std::string corner =
      std::string(kTable) +
      "  - {name: corner1, model: corner-tall, pose: {position: [-0.1, -0.1, 0], rpy: [0, 0, 0]}}\n";
  world("before.yaml", corner);
  const auto r = run_apo({"plan",
                          demonstration(corner + "  - {name: cube1, mesh: " + cube +
                                        ", pose: {position: [-0.06, -0.06, 0.02], rpy: [0, 0, 0]}}\n"),
                          "--format", "json"});
  ASSERT_EQ(r.exit_code, 0) << r.out << r.err;
  const nlohmann::json program = nlohmann::json::parse(r.out);
  bool suction = false;
  for (const nlohmann::json& task : program["tasks"]) {
    for (const nlohmann::json& c : task["commands"]) {
      if (c["command"] == "grasp") suction = c["grasp"].value("gripper", std::string()) == "standard-suction";
    }
  }
  EXPECT_TRUE(suction) << r.out;
  // And the same program replays with the gripper swept along it.
  const fs::path written = dir_ / "program.json";
  std::ofstream(written) << r.out;
  const auto replay = run_apo({"replay", written.string(), (dir_ / "demo.yaml").string()});
  EXPECT_EQ(replay.exit_code, 0) << replay.out << replay.err;
}

// box1 rests on the table, and is put down elsewhere on it, turned: it keeps relation A, which no task
// model of Table I moves, so it is detached where it rests, carried and set down (S-to-A), and the
// program replays.
TEST_F(PlanScratch, PartPutDownElsewhereOnTheTableIsDetachedCarriedAndSetDown) {
  world("before.yaml",
        std::string(kTable) +
            "  - {name: box1, model: block, pose: {position: [0.1, 0.1, 0], rpy: [0, 0, 0]}}\n");
  const std::string demo =
      demonstration(std::string(kTable) +
                    "  - {name: box1, model: block, pose: {position: [-0.1, 0.05, 0], rpy: [0, 0, 30]}}\n");
  const auto recognized =
      run_apo({"recognize", (dir_ / "before.yaml").string(), (dir_ / "after.yaml").string(), "--json"});
  ASSERT_EQ(recognized.exit_code, 0) << recognized.out << recognized.err;
  const nlohmann::json r = nlohmann::json::parse(recognized.out);
  EXPECT_EQ(r["before"], "A");
  EXPECT_EQ(r["after"], "A");
  EXPECT_EQ(r["tasks"], nlohmann::json::array({"S-to-A"}));
  const auto planned = run_apo({"plan", demo, "--format", "json"});
  ASSERT_EQ(planned.exit_code, 0) << planned.out << planned.err;
  const nlohmann::json program = nlohmann::json::parse(planned.out);
  std::vector<std::string> models;
  for (const nlohmann::json& task : program["tasks"]) models.push_back(task["task-model"]);
  EXPECT_EQ(models, (std::vector<std::string>{"A-to-S", "S-to-S", "S-to-A"}));
  const fs::path written = dir_ / "program.json";
  std::ofstream(written) << planned.out;
  const auto replay = run_apo({"replay", written.string(), demo});
  EXPECT_EQ(replay.exit_code, 0) << replay.out << replay.err;
}

TEST_F(PlanScratch, PartMissingFromTheWarehouseIsBadInput) {
  const auto r = run_apo(
      {"plan",
       demonstration(std::string(kTable) +
                     "  - {name: cube9, model: cube, pose: {position: [0, 0, 0], rpy: [0, 0, 0]}}\n")});
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("warehouse"), std::string::npos) << r.err;
}

// A cube (all faces of one area) resting on the table, pushed into a wall at a random yaw and shift
// (seeded): the program grasps it where it rests and slides it along the table into the wall (its
// first move keeps z), and replay reproduces the demonstration.
TEST_F(PlanScratch, ACubePushedIntoAWallIsSlidAlongTheTableAndReplays) {
  std::mt19937 random(7);
  std::uniform_real_distribution<double> yaw(-180.0, 180.0), shift(-0.05, 0.05), along(-0.06, 0.06);
  auto line = [](const char* name, const char* model, const Eigen::Vector2d& p_W, double yaw_deg) {
    char buffer[160];
    std::snprintf(buffer, sizeof buffer,
                  "  - {name: %s, model: %s, pose: {position: [%.6f, %.6f, 0], rpy: [0, 0, %.6f]}}\n", name,
                  model, p_W.x(), p_W.y(), yaw_deg);
    return std::string(buffer);
  };
  for (int trial = 0; trial < 3; ++trial) {
    const double yaw_deg = yaw(random);
    const Eigen::Vector2d p_W_wall(shift(random), shift(random));
    const Eigen::Rotation2Dd R(apo::geometry::radians(yaw_deg));
    const std::string fixed = std::string(kTable) + line("wall1", "plate-tall", p_W_wall, yaw_deg);
    // The wall's face is 0.01 m from its centre, the cube 0.04 m: flush after, 0.15 m out before.
    world("before.yaml",
          fixed + line("cube5", "cube", p_W_wall + R * Eigen::Vector2d(0.15, along(random)), yaw_deg));
    const auto r =
        run_apo({"plan",
                 demonstration(fixed + line("cube5", "cube",
                                            p_W_wall + R * Eigen::Vector2d(0.03, along(random)), yaw_deg)),
                 "--format", "json"});
    ASSERT_EQ(r.exit_code, 0) << trial << "\n" << r.out << r.err;
    const nlohmann::json program = nlohmann::json::parse(r.out);
    ASSERT_EQ(program["tasks"].size(), 1u) << r.out;
    const nlohmann::json& task = program["tasks"][0];
    EXPECT_EQ(task["task-model"], "A-to-C") << r.out;
    const auto move = std::find_if(task["commands"].begin(), task["commands"].end(),
                                   [](const nlohmann::json& c) { return c["command"] == "move"; });
    ASSERT_NE(move, task["commands"].end()) << r.out;
    EXPECT_NEAR((*move)["from"]["position"][2].get<double>(), 0.0, 1e-9) << (*move).dump();
    EXPECT_NEAR((*move)["to"]["position"][2].get<double>(), 0.0, 1e-9) << (*move).dump();
    const fs::path written = dir_ / "program.json";
    std::ofstream(written) << r.out;
    const auto replay = run_apo({"replay", written.string(), (dir_ / "demo.yaml").string()});
    EXPECT_EQ(replay.exit_code, 0) << trial << "\n" << replay.out << replay.err;
  }
}

}  // namespace
