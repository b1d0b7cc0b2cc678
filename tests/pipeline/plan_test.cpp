#include "engine/pipeline/plan.hpp"

#include <gtest/gtest.h>

#include <exception>
#include <fstream>
#include <sstream>
#include <stdexcept>
#include <string>

#include "engine/core/input_error.hpp"
#include "engine/frames/demon_context.hpp"
#include "engine/pipeline/model.hpp"
#include "engine/pipeline/run.hpp"
#include "engine/planning/demonstration.hpp"
#include "engine/planning/exporters.hpp"
#include "engine/planning/planner.hpp"
#include "tests/pipeline/shipped_kb.hpp"

namespace apo::pipeline {
namespace {

using testing::kPaper;

// The slot every assembly task reads, and its demon as the shipped kb/tasks/task-model.yaml names it.
constexpr const char* kApproachDemon = "if-needed: kb-parameter\n    args: {name: approach-distance}";

// Makes the approach-distance of every task of `copy` filled by demon `demon`.
void fill_approach_with(const testing::KbCopy& copy, const std::string& demon) {
  copy.edit("tasks/task-model.yaml", kApproachDemon, "if-needed: " + demon);
}

TEST(Plan, ThePaperDemonstrationGivesTheShippedProgram) {
  const Model model = Model::load(testing::kShippedKb);
  pipeline::Run run(model);
  const PlannedDemonstration planned = plan(run, kPaper);
  ASSERT_TRUE(planned.result->found) << planned.result->no_answer;
  EXPECT_EQ(planned.demonstration->name, "castle-block-stick");
  std::stringstream expected;
  expected << std::ifstream(APO_SOURCE_DIR "/examples/paper/expected/program.json").rdbuf();
  EXPECT_EQ(planning::export_json(planned.result->program), expected.str());
}

// A bug in a demon (here a logic_error) is ours, not the user's: it must not come out as InputError,
// which the command would report as bad input (exit 2) at a frame file's position.
TEST(Plan, ADemonThatThrowsALogicErrorFailsAsABugNotAsBadInput) {
  const testing::KbCopy copy;
  fill_approach_with(copy, "test-bug");
  const Model model = Model::load(
      copy.kb(), {{"test-bug", {}, "a demon with a bug", [](frames::DemonContext&) -> frames::Value {
                     throw std::logic_error("test-bug: an invariant of ours broke");
                   }}});
  pipeline::Run run(model);
  try {
    plan(run, kPaper);
    FAIL() << "the demon's logic_error was swallowed";
  } catch (const InputError& e) {
    FAIL() << "a demon's bug was reported as bad input: " << e.what();
  } catch (const std::exception& e) {
    EXPECT_NE(std::string(e.what()).find("an invariant of ours broke"), std::string::npos) << e.what();
  }
}

// A demon given bad data throws InputError at the data's file:line; that place reaches the caller.
TEST(Plan, ADemonGivenBadDataFailsAtTheDataFileAndLine) {
  const testing::KbCopy copy;
  fill_approach_with(copy, "test-bad-data");
  const Model model = Model::load(
      copy.kb(),
      {{"test-bad-data", {}, "a demon that reads bad data", [](frames::DemonContext&) -> frames::Value {
          throw InputError({"grasps.yaml", 7, 3}, "test-bad-data: width must be positive, got -1");
        }}});
  pipeline::Run run(model);
  try {
    plan(run, kPaper);
    FAIL() << "the demon's InputError was swallowed";
  } catch (const InputError& e) {
    EXPECT_EQ(e.where().file, "grasps.yaml") << e.what();
    EXPECT_EQ(e.where().line, 7) << e.what();
    EXPECT_EQ(e.where().column, 3) << e.what();
    EXPECT_NE(std::string(e.what()).find("width must be positive"), std::string::npos) << e.what();
  }
}

TEST(Plan, AMissingDemonstrationFileIsBadInputNamingIt) {
  const Model model = Model::load(testing::kShippedKb);
  pipeline::Run run(model);
  try {
    plan(run, "no-such-folder/demonstration.yaml");
    FAIL() << "a missing file was planned";
  } catch (const InputError& e) {
    EXPECT_NE(e.where().file.find("no-such-folder/demonstration.yaml"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace apo::pipeline
