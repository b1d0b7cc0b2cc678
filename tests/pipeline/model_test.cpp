#include "engine/pipeline/model.hpp"

#include <gtest/gtest.h>

#include <stdexcept>
#include <string>
#include <thread>

#include "engine/core/input_error.hpp"
#include "engine/frames/demon_context.hpp"
#include "engine/frames/knowledge_base.hpp"
#include "engine/pipeline/plan.hpp"
#include "engine/pipeline/run.hpp"
#include "engine/planning/exporters.hpp"
#include "engine/planning/planner.hpp"
#include "engine/recognition/parameters.hpp"
#include "engine/recognition/procedure_graph.hpp"
#include "tests/pipeline/shipped_kb.hpp"

namespace apo::pipeline {
namespace {

using testing::kPaper;
using testing::kShippedKb;

// The program of the paper's demonstration planned in a run of its own over `model`, as JSON.
std::string paper_program(const Model& model) {
  pipeline::Run run(model, true);
  const PlannedDemonstration planned = plan(run, kPaper);
  if (!planned.result->found) return "no program: " + planned.result->no_answer;
  return planning::export_json(planned.result->program);
}

TEST(Model, HoldsTheStandardDemonsTheParametersAndTheProcedureGraphOfTheKnowledgeBase) {
  const Model model = Model::load(kShippedKb);
  for (const char* demon : {"manipulated-object", "select-grasp", "copy", "sum", "kb-parameter"}) {
    EXPECT_NE(model.demons().find(demon), nullptr) << demon;
  }
  EXPECT_NE(model.kb().find("parameters"), nullptr);
  EXPECT_DOUBLE_EQ(model.parameters().approach_distance, 0.03);
  EXPECT_FALSE(model.graph().arcs().empty());
}

TEST(Model, ExtraDemonsJoinTheStandardOnesAndATakenNameIsABug) {
  const auto constant = [](frames::DemonContext&) { return frames::Value(1); };
  const Model model = Model::load(kShippedKb, {{"test-constant", {}, "a test's demon", constant}});
  EXPECT_NE(model.demons().find("test-constant"), nullptr);
  EXPECT_NE(model.demons().find("goal-pose"), nullptr);
  EXPECT_THROW(Model::load(kShippedKb, {{"goal-pose", {}, "a second goal-pose", constant}}),
               std::logic_error);
}

TEST(Model, ABadParametersFrameIsRefusedWhenTheModelLoads) {
  const testing::KbCopy copy;
  copy.edit("parameters.yaml", "contact-angle-tolerance: {value: 2,", "contact-angle-tolerance: {value: 50,");
  try {
    Model::load(copy.kb());
    FAIL() << "a 50 degree angle tolerance was accepted";
  } catch (const InputError& e) {
    EXPECT_NE(e.where().file.find("parameters.yaml"), std::string::npos) << e.what();
    EXPECT_GT(e.where().line, 0) << e.what();
  }
}

TEST(Model, AKnowledgeBaseWithoutTaskModelsLoadsAndItsGraphIsRefusedWhenAskedFor) {
  const apo::testing::ScratchFolder folder("model-objects-only");
  folder.write("kb/objects/cube.yaml", "frame: cube\nslots:\n  mesh: ../../cube.obj\n");
  const Model model = Model::load(folder / "kb");
  EXPECT_NE(model.kb().find("cube"), nullptr);
  EXPECT_DOUBLE_EQ(model.parameters().approach_distance, 0.03) << "the defaults, without frame parameters";
  EXPECT_THROW(model.graph(), InputError);
}

TEST(Model, TwoThreadsPlanningThePaperOnOneModelGiveIdenticalPrograms) {
  const Model model = Model::load(kShippedKb);
  std::string first, second;
  std::thread a([&] { first = paper_program(model); });
  std::thread b([&] { second = paper_program(model); });
  a.join();
  b.join();
  ASSERT_EQ(first.rfind("no program", 0), std::string::npos) << first;
  EXPECT_EQ(first, second);
  // And the same as a run alone, on the meshes the threads left in the cache.
  EXPECT_EQ(first, paper_program(model));
}

}  // namespace
}  // namespace apo::pipeline
