// End-to-end tests of `apo plan`.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>

#include "tests/cli/run_apo.hpp"

namespace {

namespace fs = std::filesystem;
using apo::testing::run_apo;

const std::string kExamples = std::string(APO_SOURCE_DIR) + "/examples/";

// A scratch folder with a demonstration made of world-model texts.
class PlanScratch : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() / ("apo-plan-test-" + std::to_string(::getpid()) + "-" +
                                        ::testing::UnitTest::GetInstance()->current_test_info()->name());
    fs::create_directories(dir_);
    world(
        "warehouse.yaml",
        "  - {name: warehouse-table, model: warehouse-table, pose: {position: [1.0, 0, 0], rpy: [0, 0, 0]}}\n"
        "  - {name: cube1, model: cube, pose: {position: [0.9, 0.1, 0], rpy: [0, 0, 0]}}\n");
    world("before.yaml", kTable);
  }
  void TearDown() override { fs::remove_all(dir_); }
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
  fs::path dir_;
};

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
  const fs::path out = fs::temp_directory_path() / ("apo-plan-why-" + std::to_string(::getpid()) + ".json");
  const auto instance = run_apo({"plan", kExamples + "paper/demonstration.yaml", "--out", out.string(),
                                 "--why", "S-to-E#2.approach-configuration"});
  EXPECT_EQ(instance.exit_code, 2);
  EXPECT_FALSE(fs::exists(out));
  EXPECT_NE(instance.err.find("unknown instance 'S-to-E#2'"), std::string::npos) << instance.err;
  EXPECT_NE(instance.err.find("S-to-E#1"), std::string::npos) << instance.err;
  EXPECT_NE(instance.err.find("(did you mean S-to-E#1?)"), std::string::npos) << instance.err;
  const auto slot =
      run_apo({"plan", kExamples + "paper/demonstration.yaml", "--why", "S-to-E#1.aproach-configuration"});
  EXPECT_EQ(slot.exit_code, 2);
  EXPECT_EQ(slot.out, "");
  EXPECT_NE(slot.err.find("has no slot 'aproach-configuration'; its slots are "), std::string::npos)
      << slot.err;
  EXPECT_NE(slot.err.find("(did you mean approach-configuration?)"), std::string::npos) << slot.err;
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
  const fs::path out = fs::temp_directory_path() / ("apo-plan-out-" + std::to_string(::getpid()) + ".json");
  const auto r = run_apo({"plan", kExamples + "corner/demonstration.yaml", "--out", out.string()});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_EQ(apo::testing::read_text(out),
            apo::testing::read_text(kExamples + "corner/expected/program.json"));
  fs::remove(out);
  const std::string input = kExamples + "corner/after.yaml";
  const std::string before = apo::testing::read_text(input);
  EXPECT_EQ(run_apo({"plan", kExamples + "corner/demonstration.yaml", "--out", input}).exit_code, 2);
  EXPECT_EQ(apo::testing::read_text(input), before);
}

TEST(PlanCommand, MissingFileIsBadInput) {
  const auto r = run_apo({"plan", "/nonexistent/demonstration.yaml"});
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("/nonexistent/demonstration.yaml"), std::string::npos) << r.err;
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

TEST_F(PlanScratch, PartMissingFromTheWarehouseIsBadInput) {
  const auto r = run_apo(
      {"plan",
       demonstration(std::string(kTable) +
                     "  - {name: cube9, model: cube, pose: {position: [0, 0, 0], rpy: [0, 0, 0]}}\n")});
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("warehouse"), std::string::npos) << r.err;
}

}  // namespace
