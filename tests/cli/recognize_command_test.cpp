// End-to-end tests of `apo recognize`: the golden recognition results of examples/, the JSON contract,
// and the exit status with its message for every kind of bad or answerless input.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <regex>
#include <set>
#include <sstream>
#include <string>
#include <vector>

#include "tests/cli/kb_copy.hpp"
#include "tests/cli/run_apo.hpp"
#include "tests/support/scratch_folder.hpp"
#include "tests/support/stated_sphere_view.hpp"
#include "tests/support/svg_reader.hpp"

namespace {

using apo::testing::run_apo;
using nlohmann::json;
namespace fs = std::filesystem;

const std::string kExamples = APO_SOURCE_DIR "/examples/";

// Each observed task of examples/: the folder, the world before and the world after.
struct ExampleTask {
  const char* folder;
  const char* pre;
  const char* post;
};
const ExampleTask kTasks[] = {
    {"paper", "before", "after-castle"},
    {"paper", "after-castle", "after-block"},
    {"paper", "after-block", "after-stick"},
    {"corner", "before", "after"},
    {"corner-suction", "before", "after"},
    {"channel", "before", "after-middle"},
    {"channel", "after-middle", "after-end"},
    {"plates", "before", "after"},
    {"blind-hole", "before", "after"},
    {"stepped-holes", "before", "after-1"},
    {"stepped-holes", "after-1", "after-2"},
    {"stepped-holes", "after-2", "after-3"},
    {"stepped-holes", "after-3", "after-4"},
    {"fragile", "before", "after-block1"},
    {"fragile", "after-block1", "after-glass"},
    {"fragile", "after-glass", "after-stick1"},
    {"fragile", "after-stick1", "after-stick2"},
    {"tilted-jig", "before", "after"},
    {"shelf", "before", "after"},
};

class Golden : public ::testing::TestWithParam<ExampleTask> {};

TEST_P(Golden, RecognitionMatchesTheExpectedResult) {
  const ExampleTask& task = GetParam();
  const std::string dir = kExamples + task.folder + "/";
  const auto result = run_apo({"recognize", dir + task.pre + ".yaml", dir + task.post + ".yaml", "--json"});
  ASSERT_EQ(result.exit_code, 0) << result.err;
  const fs::path golden = dir + "expected/recognize-" + task.post + ".json";
  ASSERT_TRUE(fs::exists(golden)) << golden;
  EXPECT_EQ(json::parse(result.out), json::parse(apo::testing::read_text(golden)))
      << "regenerate with examples/regenerate-recognition.sh if the change is intended";
}

INSTANTIATE_TEST_SUITE_P(Examples, Golden, ::testing::ValuesIn(kTasks));
// A part slid on the work table into a wall (in contact from the start), then a part from the warehouse.
const ExampleTask kSlideTasks[] = {{"slide-to-wall", "before", "after-slide"},
                                   {"slide-to-wall", "after-slide", "after-cube"}};
INSTANTIATE_TEST_SUITE_P(SlideToWall, Golden, ::testing::ValuesIn(kSlideTasks));

TEST(RecognizeCommand, JsonHasTheContractKeys) {
  const auto result = run_apo(
      {"recognize", kExamples + "paper/after-block.yaml", kExamples + "paper/after-stick.yaml", "--json"});
  ASSERT_EQ(result.exit_code, 0) << result.err;
  const json out = json::parse(result.out);
  EXPECT_EQ(out["manipulated"], "stick1");
  EXPECT_EQ(out["before"], "S");
  EXPECT_EQ(out["after"], "E");
  EXPECT_EQ(out["tasks"], json::array({"S-to-E"}));
  EXPECT_EQ(out["path"][0]["action"], "insert-into");
  EXPECT_EQ(out["path"][0]["approach-direction"], json::array({0.0, 0.0, 1.0}));
  // The instantiated task frames: one per task of the path, slots filled by the demons.
  ASSERT_EQ(out["instances"].size(), 1u) << out.dump(2);
  const json& frame = out["instances"][0];
  EXPECT_EQ(frame["instance"], "S-to-E#1");
  EXPECT_EQ(frame["task-model"], "S-to-E");
  EXPECT_EQ(frame["slots"]["manipulated-object"], "stick1");
  EXPECT_EQ(frame["slots"]["approach-direction"], json::array({0.0, 0.0, 1.0}));
  EXPECT_EQ(frame["slots"]["goal-configuration"]["position"], json::array({0.1, 0.05, 0.07}));
  EXPECT_TRUE(frame["slots"]["grasp"].contains("name")) << frame.dump(2);
}

// The instances are those apo plan makes for the same task (one recognition, the same demons).
TEST(RecognizeCommand, InstancesAgreeWithThePlannedProgram) {
  const auto recognized =
      run_apo({"recognize", kExamples + "corner/before.yaml", kExamples + "corner/after.yaml", "--json"});
  ASSERT_EQ(recognized.exit_code, 0) << recognized.err;
  const json instances = json::parse(recognized.out)["instances"];
  const json program = json::parse(apo::testing::read_text(kExamples + "corner/expected/program.json"));
  std::vector<std::string> names;
  for (const json& frame : instances) {
    names.push_back(frame["instance"]);
    for (const json& task : program["tasks"]) {
      if (task["instance"] != frame["instance"]) continue;
      for (const char* slot : {"goal-configuration", "approach-direction", "approach-configuration", "grasp"})
        EXPECT_EQ(frame["slots"][slot], task["slots"][slot]) << frame["instance"] << " " << slot;
    }
  }
  EXPECT_EQ(names, (std::vector<std::string>{"S-to-A#1", "A-to-C#1", "C-to-F#1"}));
}

TEST(RecognizeCommand, TextNamesThePathAndTraceShowsWhy) {
  const auto result = run_apo({"recognize", kExamples + "stepped-holes/after-3.yaml",
                               kExamples + "stepped-holes/after-4.yaml", "--trace"});
  ASSERT_EQ(result.exit_code, 0) << result.err;
  EXPECT_NE(result.out.find("manipulated: stick4"), std::string::npos) << result.out;
  EXPECT_NE(result.out.find("path: S-to-B, B-to-D, D-to-E"), std::string::npos) << result.out;
  EXPECT_NE(result.out.find("task frames:"), std::string::npos) << result.out;
  // The reasoning and the demons' firing stream to standard error.
  EXPECT_NE(result.err.find("chosen:"), std::string::npos) << result.err;
  EXPECT_NE(result.err.find("select-grasp"), std::string::npos) << result.err;
}

// Which task model each task uses, and why each other model of its transition was not chosen.
TEST(RecognizeCommand, ChoicesSayWhichTaskModelWasChosenAndWhyNotTheOthers) {
  const std::string dir = kExamples + "fragile/";
  const auto glass = run_apo({"recognize", dir + "after-block1.yaml", dir + "after-glass.yaml", "--json"});
  ASSERT_EQ(glass.exit_code, 0) << glass.err;
  const json out = json::parse(glass.out);
  EXPECT_EQ(out["tasks"], json::array({"S-to-A-fragile"}));
  EXPECT_EQ(out["choices"], json::parse(R"([{"chosen": "S-to-A-fragile",
      "why": "object glass1 (glass-block) has max-contact-force 5 below 10; the most specific applicable model",
      "rejected": [{"task-model": "S-to-A", "reason": "less specific than S-to-A-fragile"}]}])"));
  EXPECT_EQ(out["instances"][0]["instance"], "S-to-A-fragile#1");
  EXPECT_EQ(out["instances"][0]["slots"]["contact-force"], 2);

  const auto block = run_apo({"recognize", dir + "before.yaml", dir + "after-block1.yaml"});
  ASSERT_EQ(block.exit_code, 0) << block.err;
  EXPECT_NE(block.out.find("path: S-to-A\n"), std::string::npos) << block.out;
  EXPECT_NE(
      block.out.find("     chosen: no applies-when condition\n"
                     "     not S-to-A-fragile: not applicable: object block1 (block) has no value for slot "
                     "max-contact-force\n"),
      std::string::npos)
      << block.out;
  // A transition with one task model prints no choice.
  const auto stick = run_apo({"recognize", dir + "after-glass.yaml", dir + "after-stick1.yaml", "--json"});
  ASSERT_EQ(stick.exit_code, 0) << stick.err;
  EXPECT_EQ(json::parse(stick.out)["choices"][0]["why"], "the only task model from S to E");
}

TEST(RecognizeCommand, NothingChangedExitsOneWithASentence) {
  const auto result = run_apo(
      {"recognize", kExamples + "paper/after-castle.yaml", kExamples + "paper/after-castle.yaml", "--json"});
  EXPECT_EQ(result.exit_code, 1);
  const json out = json::parse(result.out);
  EXPECT_EQ(out["status"], "no-manipulated-object");
  EXPECT_TRUE(out["manipulated"].is_null());
  EXPECT_FALSE(out["reason"].get<std::string>().empty());
}

TEST(RecognizeCommand, SeveralChangedObjectsExitOneNamingThem) {
  const auto result =
      run_apo({"recognize", kExamples + "paper/before.yaml", kExamples + "paper/after-block.yaml"});
  EXPECT_EQ(result.exit_code, 1);
  EXPECT_NE(result.out.find("castle1 appeared"), std::string::npos) << result.out;
  EXPECT_NE(result.out.find("block1 appeared"), std::string::npos) << result.out;
}

TEST(RecognizeCommand, AMissingFileExitsTwoNamingIt) {
  const auto result =
      run_apo({"recognize", kExamples + "paper/before.yaml", kExamples + "paper/no-such.yaml"});
  EXPECT_EQ(result.exit_code, 2);
  EXPECT_NE(result.err.find("no-such.yaml"), std::string::npos) << result.err;
}

class Files : public ::testing::Test {
 protected:
  std::string write(const std::string& name, const std::string& text) {
    return scratch_.write(name, text).string();
  }
  const apo::testing::ScratchFolder scratch_{"recognize"};
  const fs::path dir_ = scratch_.path();
};

const std::string kTableWorld =
    "world: w\nobjects:\n  - {name: table, model: table, pose: {position: [0, 0, 0], rpy: [0, 0, 0]}}\n";

TEST_F(Files, AnUnknownModelExitsTwoAtItsLine) {
  const std::string pre = write("pre.yaml", kTableWorld);
  const std::string post = write(
      "post.yaml",
      kTableWorld + "  - {name: x, model: no-such-model, pose: {position: [0, 0, 0], rpy: [0, 0, 0]}}\n");
  const auto result = run_apo({"recognize", pre, post});
  EXPECT_EQ(result.exit_code, 2);
  EXPECT_NE(result.err.find("post.yaml:4"), std::string::npos) << result.err;
}

TEST_F(Files, AMalformedPoseExitsTwoAtItsLine) {
  const std::string pre = write("pre.yaml", kTableWorld);
  const std::string post = write(
      "post.yaml", kTableWorld + "  - {name: c, model: castle, pose: {position: [0, 0], rpy: [0, 0, 0]}}\n");
  const auto result = run_apo({"recognize", pre, post});
  EXPECT_EQ(result.exit_code, 2);
  EXPECT_NE(result.err.find("post.yaml:4"), std::string::npos) << result.err;
}

TEST_F(Files, InterpenetratingObjectsExitOneSayingSo) {
  const std::string pre = write("pre.yaml", kTableWorld);
  const std::string post =
      write("post.yaml",
            kTableWorld + "  - {name: c, model: castle, pose: {position: [0, 0, -0.02], rpy: [0, 0, 0]}}\n");
  const auto result = run_apo({"recognize", pre, post, "--json"});
  EXPECT_EQ(result.exit_code, 1);
  EXPECT_EQ(json::parse(result.out)["status"], "interpenetrating");
  EXPECT_NE(result.err.find("table"), std::string::npos) << result.err;
}

TEST_F(Files, AnUnachievableTransitionExitsOne) {
  // A stick locked between the bottoms of two blind holes: relation I, which no task model reaches.
  const std::string sockets =
      "world: w\nobjects:\n"
      "  - {name: lower, model: socket, pose: {position: [0, 0, 0], rpy: [0, 0, 0]}}\n"
      "  - {name: upper, model: socket, pose: {position: [0, 0, 0.10], rpy: [180, 0, 0]}}\n";
  const std::string pre = write("pre.yaml", sockets);
  const std::string post = write(
      "post.yaml", sockets + "  - {name: s, model: stick, pose: {position: [0, 0, 0.01], rpy: [0, 0, 0]}}\n");
  const auto result = run_apo({"recognize", pre, post, "--json"});
  EXPECT_EQ(result.exit_code, 1);
  const json out = json::parse(result.out);
  EXPECT_EQ(out["status"], "no-task-model");
  EXPECT_EQ(out["after"], "I");
  EXPECT_EQ(out["tasks"], json::array());
}

// --why from the instances recognize made: the chain on standard error, the result on standard output as
// without it.
TEST(RecognizeCommand, WhyExplainsASlotOfTheInstantiatedTasks) {
  const std::string pre = kExamples + "stepped-holes/after-3.yaml",
                    post = kExamples + "stepped-holes/after-4.yaml";
  const auto plain = run_apo({"recognize", pre, post});
  ASSERT_EQ(plain.exit_code, 0) << plain.err;
  const auto text = run_apo({"recognize", pre, post, "--why", "D-to-E#1.approach-configuration"});
  ASSERT_EQ(text.exit_code, 0) << text.err;
  EXPECT_EQ(text.out, plain.out);
  EXPECT_EQ(text.err.rfind("D-to-E#1.approach-configuration = ", 0), 0u) << text.err;
  EXPECT_NE(text.err.find("computed by demon offset-along"), std::string::npos) << text.err;
  EXPECT_NE(text.err.find("\n  D-to-E#1.goal-configuration = "), std::string::npos) << text.err;
  // With --json, one JSON line per name.
  const auto machine = run_apo({"recognize", pre, post, "--json", "--why", "D-to-E#1.approach-configuration",
                                "--why", "S-to-B#1.grasp"});
  ASSERT_EQ(machine.exit_code, 0) << machine.err;
  std::istringstream lines(machine.err);
  std::string line;
  std::vector<json> chains;
  while (std::getline(lines, line)) chains.push_back(json::parse(line));
  ASSERT_EQ(chains.size(), 2u) << machine.err;
  EXPECT_EQ(chains[0]["instance"], "D-to-E#1");
  EXPECT_EQ(chains[0]["slot"], "approach-configuration");
  EXPECT_FALSE(chains[0]["uses"].empty());
  EXPECT_EQ(chains[1]["slot"], "grasp");
  EXPECT_EQ(chains[1]["source"], "demon");
}

// A name that the run did not make exits 2, lists what exists with the nearest, and prints no result.
TEST(RecognizeCommand, WhyOfAnUnknownInstanceOrSlotExitsTwoListingWhatExists) {
  const std::string pre = kExamples + "stepped-holes/after-3.yaml",
                    post = kExamples + "stepped-holes/after-4.yaml";
  const auto instance = run_apo({"recognize", pre, post, "--why", "D-to-E#2.grasp"});
  EXPECT_EQ(instance.exit_code, 2);
  EXPECT_EQ(instance.out, "");
  EXPECT_NE(instance.err.find("unknown instance 'D-to-E#2'"), std::string::npos) << instance.err;
  EXPECT_NE(instance.err.find("S-to-B#1, B-to-D#1, D-to-E#1; did you mean D-to-E#1?"), std::string::npos)
      << instance.err;
  const auto slot = run_apo({"recognize", pre, post, "--why", "D-to-E#1.aproach-configuration"});
  EXPECT_EQ(slot.exit_code, 2);
  EXPECT_EQ(slot.out, "");
  EXPECT_NE(slot.err.find("has no slot 'aproach-configuration'"), std::string::npos) << slot.err;
  EXPECT_NE(slot.err.find("approach-direction"), std::string::npos) << slot.err;
  EXPECT_NE(slot.err.find("; did you mean approach-configuration?"), std::string::npos) << slot.err;
  const auto malformed = run_apo({"recognize", pre, post, "--why", "D-to-E.grasp"});
  EXPECT_EQ(malformed.exit_code, 2);
  EXPECT_NE(malformed.err.find("expected INSTANCE.SLOT"), std::string::npos) << malformed.err;
  EXPECT_NE(malformed.err.find("did you mean D-to-E#1?"), std::string::npos) << malformed.err;
}

// Without a task there are no instances: --why says so (and why), exit 2; the failure's text is as without.
TEST(RecognizeCommand, WhyWithoutATaskSaysTheRunMadeNoInstances) {
  const std::string world = kExamples + "paper/before.yaml";
  const auto plain = run_apo({"recognize", world, world});
  ASSERT_EQ(plain.exit_code, 1);
  const auto why = run_apo({"recognize", world, world, "--why", "S-to-A#1.grasp"});
  EXPECT_EQ(why.exit_code, 2);
  EXPECT_EQ(why.out, "");
  EXPECT_NE(why.err.find("the run made no instances; no task: "), std::string::npos) << why.err;
}

// A cube on a table: its top grasps across x and across y score the same, and the trace says which was
// taken and by what rule (the first listed in kb/objects/cube.yaml).
TEST_F(Files, TiedGraspsAreReportedWithTheRuleThatBrokeTheTie) {
  const std::string pre = write("pre.yaml", kTableWorld);
  const std::string post = write(
      "post.yaml", kTableWorld + "  - {name: c, model: cube, pose: {position: [0, 0, 0], rpy: [0, 0, 0]}}\n");
  const auto result = run_apo({"recognize", pre, post, "--json", "--trace"});
  ASSERT_EQ(result.exit_code, 0) << result.err;
  EXPECT_EQ(json::parse(result.out)["instances"][0]["slots"]["grasp"]["name"], "top-x") << result.out;
  const std::regex tie(
      R"(grasps top-x and top-y tie at (\d\.\d{3}); top-x chosen by the rule 'first in candidate order')");
  std::smatch m;
  ASSERT_TRUE(std::regex_search(result.err, m, tie)) << result.err;
  // The score tied at is the one each grasp's evaluation reports.
  EXPECT_NE(result.err.find("grasp top-x: score " + m[1].str()), std::string::npos) << result.err;
  EXPECT_NE(result.err.find("grasp top-y: score " + m[1].str()), std::string::npos) << result.err;
}

// Issue 11, point 1: the parameters frame has one reader, so one knowledge base is accepted or refused the
// same way (exit code and message) by every command that reads it: recognize (which once read it twice,
// by two rule sets), plan, contacts and classify.
struct ParametersEdit {
  const char* name;
  const char* from;
  const char* to;
  int exit_code;     // of every command
  const char* said;  // in every command's error ("" when accepted)
};

class EveryCommandReadsParametersAlike : public ::testing::TestWithParam<ParametersEdit> {};

TEST_P(EveryCommandReadsParametersAlike, OneKnowledgeBaseOneVerdict) {
  const ParametersEdit& edit = GetParam();
  const apo::testing::ShippedKbCopy copy(std::string("parameters-") + edit.name);
  const auto [line, column] = copy.edit("parameters.yaml", edit.from, edit.to);
  ASSERT_GT(line, 0) << edit.from;
  const std::string kb = copy.kb();
  const std::vector<std::pair<std::string, apo::testing::RunResult>> runs = {
      {"recognize",
       run_apo({"recognize", kExamples + "corner/before.yaml", kExamples + "corner/after.yaml", "--kb", kb})},
      {"plan", run_apo({"plan", kExamples + "corner/demonstration.yaml", "--kb", kb})},
      {"contacts", run_apo({"contacts", kExamples + "corner/after.yaml", "--kb", kb})},
      {"classify", run_apo({"classify", "--kb", kb}, "1 0 0; -1 0 0\n")},
  };
  // The value's place: just after the `{value: ` of the edited slot.
  const std::size_t value_column =
      static_cast<std::size_t>(column) + std::string(edit.to).find("{value: ") + 8;
  const std::string where =
      kb + "/parameters.yaml:" + std::to_string(line) + ":" + std::to_string(value_column) + ": ";
  for (const auto& [command, run] : runs) {
    EXPECT_EQ(run.exit_code, edit.exit_code) << command << ": " << run.err;
    if (edit.exit_code == 2) {
      EXPECT_EQ(run.err, runs.front().second.err) << command;
      EXPECT_NE(run.err.find(where), std::string::npos) << command << ": " << run.err;
      EXPECT_NE(run.err.find(edit.said), std::string::npos) << command << ": " << run.err;
      EXPECT_TRUE(run.out.empty()) << command << ": " << run.out;
    }
  }
}

INSTANTIATE_TEST_SUITE_P(
    RecognizeCommand, EveryCommandReadsParametersAlike,
    ::testing::Values(
        ParametersEdit{"ZeroMinArea", "contact-min-area: {value: 1.0e-6", "contact-min-area: {value: 0", 0,
                       ""},
        ParametersEdit{
            "NegativeAngleTolerance", "contact-angle-tolerance: {value: 2,",
            "contact-angle-tolerance: {value: -2,", 2,
            "slot 'contact-angle-tolerance' must be a finite number above 0 and below 45 (deg), got -2"},
        ParametersEdit{"NegativeDistanceTolerance", "contact-distance-tolerance: {value: 0.001",
                       "contact-distance-tolerance: {value: -0.001", 2,
                       "slot 'contact-distance-tolerance' must be a finite number above 0 (m), got -0.001"}),
    [](const ::testing::TestParamInfo<ParametersEdit>& param) { return std::string(param.param.name); });

// --svg: the spheres of the relation before (unless S) and after, and the procedure graph with exactly
// the recognised path's arcs highlighted.
TEST(RecognizeCommand, SvgHasTheSphereAfterAndTheGraphWithThePathHighlighted) {
  const apo::testing::ScratchFolder scratch("recognize-svg");
  const std::string svg = (scratch / "channel.svg").string();
  const auto r = run_apo({"recognize", kExamples + "channel/after-middle.yaml",
                          kExamples + "channel/after-end.yaml", "--json", "--svg", svg});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const json j = json::parse(r.out);
  ASSERT_EQ(j["before"], "S");
  const auto root = apo::testing::parse_xml(apo::testing::read_text(svg));
  const auto spheres = root.with_class("gaussian-sphere");
  ASSERT_EQ(spheres.size(), 1u);  // S before: no sphere of it
  EXPECT_EQ(spheres.front()->attribute("data-relation"), j["after"].get<std::string>());
  // One point per contact group of the relation after, at the projections of the path's last
  // contact directions (one per group).
  const json& last = j["path"].back()["contact-directions"];
  const auto points = spheres.front()->with_class("contact-normal");
  ASSERT_EQ(points.size(), last.size());
  const apo::testing::StatedSphereView view(*spheres.front());
  for (std::size_t i = 0; i < points.size(); ++i) {
    const Eigen::Vector2d p = view.project(Eigen::Vector3d(last[i][0], last[i][1], last[i][2]));
    EXPECT_NEAR(points[i]->number("cx"), p.x(), 0.01) << i;
    EXPECT_NEAR(points[i]->number("cy"), p.y(), 0.01) << i;
  }
  const auto graphs = root.with_class("procedure-graph");
  ASSERT_EQ(graphs.size(), 1u);
  EXPECT_EQ(graphs.front()->with_class("task-model-arc").size(), 14u);  // the shipped assembly arcs
  std::set<std::string> highlighted, path;
  for (const auto* e : graphs.front()->with_class("highlighted")) highlighted.insert(e->attribute("id"));
  for (const json& t : j["tasks"]) path.insert("arc-" + t.get<std::string>());
  EXPECT_EQ(highlighted, path);
  EXPECT_EQ(path.size(), 3u);
}

TEST_F(Files, SvgOfAMovedObjectShowsItsRelationBeforeToo) {
  const std::string pre =
      write("pre.yaml",
            kTableWorld + "  - {name: c, model: castle, pose: {position: [0, 0, 0], rpy: [0, 0, 0]}}\n");
  const std::string post =
      write("post.yaml",
            kTableWorld + "  - {name: c, model: castle, pose: {position: [0.1, 0, 0], rpy: [0, 0, 0]}}\n");
  const std::string svg = (dir_ / "moved.svg").string();
  const auto r = run_apo({"recognize", pre, post, "--json", "--svg", svg});
  const json j = json::parse(r.out);
  ASSERT_EQ(j["before"], "A") << r.out << r.err;
  const auto root = apo::testing::parse_xml(apo::testing::read_text(svg));
  const auto spheres = root.with_class("gaussian-sphere");
  ASSERT_EQ(spheres.size(), 2u);
  EXPECT_EQ(spheres[0]->attribute("data-relation"), "A");
  EXPECT_EQ(spheres[1]->attribute("data-relation"), j["after"].get<std::string>());
  EXPECT_EQ(spheres[0]->with_class("contact-normal").size(), 1u);
}

TEST_F(Files, SvgToAnUnwritablePathExitsTwoWithNothingPrinted) {
  const auto r =
      run_apo({"recognize", kExamples + "blind-hole/before.yaml", kExamples + "blind-hole/after.yaml",
               "--svg", (dir_ / "missing" / "x.svg").string()});
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_EQ(r.out, "");
  EXPECT_NE(r.err.find("missing"), std::string::npos) << r.err;
  EXPECT_FALSE(fs::exists(dir_ / "missing"));
}

}  // namespace
