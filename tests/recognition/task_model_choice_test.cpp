#include "engine/recognition/task_model_choice.hpp"

#include <gtest/gtest.h>

#include <string>
#include <vector>

#include "engine/core/input_error.hpp"
#include "tests/recognition/test_kb.hpp"

namespace apo::recognition {
namespace {

using geometry::Relation;

using testing::from_texts;

// The root of the arcs, two object classes, and the general S-to-E; `more` adds task models.
frames::KnowledgeBase kb_with(const std::string& more) {
  return from_texts({
      {"root.yaml",
       "frame: assembly-task-model\n"
       "slots:\n"
       "  start-relation: {type: string}\n"
       "  end-relation: {type: string}\n"
       "  applies-when: {type: map}\n"
       "  approach-distance: {type: length, default: 0.03}\n"
       "---\n"
       "frame: S-to-E\n"
       "is-a: assembly-task-model\n"
       "slots: {start-relation: S, end-relation: E, action: insert-into}\n"
       "---\n"
       "frame: S-to-A\n"
       "is-a: assembly-task-model\n"
       "slots: {start-relation: S, end-relation: A, action: move-to-contact}\n"},
      {"objects.yaml",
       "frame: peg\n"
       "---\n"
       "frame: block\n"},
      {"more.yaml", more},
  });
}

ApplicabilityContext object(const frames::KnowledgeBase& kb, const std::string& frame) {
  ApplicabilityContext c;
  c.object = frame + "1";
  c.object_frame = kb.find(frame);
  return c;
}

const char* const kDeep =
    "frame: S-to-E-deep\n"
    "is-a: S-to-E\n"
    "slots: {approach-distance: 0.05}\n";

const char* const kForPegs =
    "frame: S-to-E-peg\n"
    "is-a: S-to-E\n"
    "slots:\n"
    "  applies-when: {value: {object-is-a: peg}}\n";

// The S-to-E-deep: no condition, and it is-a S-to-E, so it wins although its name sorts after.
TEST(TaskModelChoice, TheMostSpecificApplicableModelWins) {
  const frames::KnowledgeBase kb = kb_with(kDeep);
  const ProcedureGraph graph = ProcedureGraph::from_knowledge_base(kb);
  const TaskModelChoice choice = choose_task_model(graph, Relation::S, Relation::E, object(kb, "block"));
  ASSERT_NE(choice.chosen, nullptr);
  EXPECT_EQ(choice.chosen->task_model, "S-to-E-deep");
  EXPECT_EQ(choice.why, "no applies-when condition; the most specific applicable model");
  ASSERT_EQ(choice.rejected.size(), 1u);
  EXPECT_EQ(choice.rejected[0].task_model, "S-to-E");
  EXPECT_EQ(choice.rejected[0].reason, "less specific than S-to-E-deep");
  EXPECT_EQ(
      choice.sentence(),
      "S to E: S-to-E-deep (no applies-when condition; the most specific applicable model); not S-to-E: "
      "less specific than S-to-E-deep");
}

TEST(TaskModelChoice, AVariantWhoseConditionFailsLeavesTheGeneralModel) {
  const frames::KnowledgeBase kb = kb_with(kForPegs);
  const ProcedureGraph graph = ProcedureGraph::from_knowledge_base(kb);
  const TaskModelChoice for_block = choose_task_model(graph, Relation::S, Relation::E, object(kb, "block"));
  ASSERT_NE(for_block.chosen, nullptr);
  EXPECT_EQ(for_block.chosen->task_model, "S-to-E");
  ASSERT_EQ(for_block.rejected.size(), 1u);
  EXPECT_EQ(for_block.rejected[0].reason, "not applicable: object block1 (block) is not a peg");
  const TaskModelChoice for_peg = choose_task_model(graph, Relation::S, Relation::E, object(kb, "peg"));
  EXPECT_EQ(for_peg.chosen->task_model, "S-to-E-peg");
  EXPECT_EQ(for_peg.why, "object peg1 (peg) is a peg; the most specific applicable model");
}

TEST(TaskModelChoice, TheOnlyModelOfATransitionSaysSo) {
  const frames::KnowledgeBase kb = kb_with(kForPegs);
  const ProcedureGraph graph = ProcedureGraph::from_knowledge_base(kb);
  const TaskModelChoice choice = choose_task_model(graph, Relation::S, Relation::A, object(kb, "block"));
  EXPECT_EQ(choice.chosen->task_model, "S-to-A");
  EXPECT_EQ(choice.why, "the only task model from S to A");
  EXPECT_TRUE(choice.rejected.empty());
}

TEST(TaskModelChoice, NoApplicableModelChoosesNone) {
  const frames::KnowledgeBase kb = kb_with(
      "frame: A-to-E-peg\n"
      "is-a: assembly-task-model\n"
      "slots:\n"
      "  start-relation: A\n"
      "  end-relation: E\n"
      "  applies-when: {value: {object-is-a: peg}}\n");
  const ProcedureGraph graph = ProcedureGraph::from_knowledge_base(kb);
  const TaskModelChoice choice = choose_task_model(graph, Relation::A, Relation::E, object(kb, "block"));
  EXPECT_EQ(choice.chosen, nullptr);
  ASSERT_EQ(choice.rejected.size(), 1u);
  EXPECT_EQ(
      choice.sentence(),
      "A to E: no task model applies; not A-to-E-peg: not applicable: object block1 (block) is not a peg");
}

// Two unrelated models that both apply: never a silent pick.
TEST(TaskModelChoice, TwoApplicableModelsOfWhichNeitherIsATheOtherAreAnInputError) {
  const frames::KnowledgeBase kb = kb_with(
      "frame: S-to-E-twin\n"
      "is-a: assembly-task-model\n"
      "slots: {start-relation: S, end-relation: E, action: insert-into}\n");
  const ProcedureGraph graph = ProcedureGraph::from_knowledge_base(kb);
  try {
    choose_task_model(graph, Relation::S, Relation::E, object(kb, "block"));
    FAIL() << "expected an InputError";
  } catch (const InputError& e) {
    EXPECT_EQ(e.where().file, "root.yaml");
    EXPECT_EQ(e.where().line, 8);
    EXPECT_NE(e.message().find("task models S-to-E (root.yaml:8) and S-to-E-twin (more.yaml:1) all apply to "
                               "block1's task from S to E"),
              std::string::npos)
        << e.message();
  }
}

TEST(CheckTaskModelChoices, AVariantThatIsAItsModelIsNoError) {
  EXPECT_TRUE(check_task_model_choices(kb_with(kDeep)).empty());
  EXPECT_TRUE(check_task_model_choices(kb_with(kForPegs)).empty());
}

TEST(CheckTaskModelChoices, UnrelatedModelsThatApplyTogetherAreReportedNamingBoth) {
  // The same conditions (none).
  auto diagnostics =
      check_task_model_choices(kb_with("frame: S-to-E-twin\n"
                                       "is-a: assembly-task-model\n"
                                       "slots: {start-relation: S, end-relation: E}\n"));
  ASSERT_EQ(diagnostics.size(), 1u);
  EXPECT_EQ(diagnostics[0].severity, frames::Diagnostic::Severity::kError);
  EXPECT_EQ(diagnostics[0].where.file, "root.yaml");
  EXPECT_EQ(diagnostics[0].where.line, 8);
  EXPECT_NE(diagnostics[0].message.find("task models S-to-E (root.yaml:8) and S-to-E-twin (more.yaml:1) both "
                                        "achieve S to E with the same applies-when conditions"),
            std::string::npos)
      << diagnostics[0].message;
  // One with a condition, the other without: wherever the first applies, both do (a warning).
  diagnostics =
      check_task_model_choices(kb_with("frame: S-to-E-peg\n"
                                       "is-a: assembly-task-model\n"
                                       "slots:\n"
                                       "  start-relation: S\n"
                                       "  end-relation: E\n"
                                       "  applies-when: {value: {object-is-a: peg}}\n"));
  ASSERT_EQ(diagnostics.size(), 1u);
  EXPECT_EQ(diagnostics[0].severity, frames::Diagnostic::Severity::kWarning);
  EXPECT_NE(diagnostics[0].message.find("S-to-E applies wherever S-to-E-peg does: recognition will refuse to "
                                        "choose for an object where S-to-E-peg applies"),
            std::string::npos)
      << diagnostics[0].message;
}

TEST(CheckTaskModelChoices, UnrelatedModelsWithDifferentConditionsAreNoError) {
  EXPECT_TRUE(check_task_model_choices(kb_with("frame: A-to-E-peg\n"
                                               "is-a: assembly-task-model\n"
                                               "slots:\n"
                                               "  start-relation: A\n"
                                               "  end-relation: E\n"
                                               "  applies-when: {value: {object-is-a: peg}}\n"
                                               "---\n"
                                               "frame: A-to-E-block\n"
                                               "is-a: assembly-task-model\n"
                                               "slots:\n"
                                               "  start-relation: A\n"
                                               "  end-relation: E\n"
                                               "  applies-when: {value: {object-is-a: block}}\n"))
                  .empty());
}

TEST(CheckTaskModelChoices, ABadConditionIsAnErrorAndTheOthersAreStillChecked) {
  const auto diagnostics =
      check_task_model_choices(kb_with("frame: S-to-E-x\n"
                                       "is-a: S-to-E\n"
                                       "slots:\n"
                                       "  applies-when: {value: {object-is-a: pegg}}\n"
                                       "---\n"
                                       "frame: S-to-A-x\n"
                                       "is-a: S-to-A\n"
                                       "slots:\n"
                                       "  applies-when: {value: {objct-is-a: peg}}\n"));
  ASSERT_EQ(diagnostics.size(), 2u);
  std::string all;
  for (const frames::Diagnostic& d : diagnostics) {
    EXPECT_EQ(d.where.file, "more.yaml");
    all += d.message + "\n";
  }
  EXPECT_NE(
      all.find("task model S-to-E-x: applies-when object-is-a names no frame of the knowledge base: 'pegg'"),
      std::string::npos)
      << all;
  EXPECT_NE(all.find("task model S-to-A-x: applies-when has no condition 'objct-is-a'"), std::string::npos)
      << all;
}

TEST(CheckTaskModelChoices, TheShippedKnowledgeBaseHasNoTie) {
  EXPECT_TRUE(check_task_model_choices(frames::KnowledgeBase::load(APO_SOURCE_DIR "/kb")).empty());
}

}  // namespace
}  // namespace apo::recognition
