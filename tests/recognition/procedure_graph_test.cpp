#include "engine/recognition/procedure_graph.hpp"

#include <gtest/gtest.h>

#include <map>
#include <set>
#include <string>
#include <vector>

#include "engine/core/input_error.hpp"
#include "engine/frames/knowledge_base.hpp"

namespace apo::recognition {
namespace {

using geometry::Relation;

const frames::KnowledgeBase& shipped_kb() {
  static const frames::KnowledgeBase kb = frames::KnowledgeBase::load(APO_SOURCE_DIR "/kb");
  return kb;
}

// Table I of the paper: the thirteen selected assembly transitions.
const std::set<std::string> kTableOne = {"S-to-A", "S-to-B", "A-to-B", "A-to-C", "B-to-D", "S-to-E", "A-to-E",
                                         "B-to-E", "C-to-E", "D-to-E", "C-to-F", "D-to-G", "E-to-H"};

// True when the arc's task model is a variant: it is-a another arc's task model.
bool is_variant(const ProcedureGraph& graph, const TaskArc& arc) {
  for (const TaskArc& other : graph.arcs()) {
    if (&other != &arc && arc.frame->is_a(*other.frame)) return true;
  }
  return false;
}

TEST(ProcedureGraph, ShippedKnowledgeBaseHasTheThirteenArcsOfTableOne) {
  const ProcedureGraph graph = ProcedureGraph::from_knowledge_base(shipped_kb());
  std::set<std::string> names;
  for (const TaskArc& arc : graph.arcs()) {
    if (is_variant(graph, arc)) continue;
    names.insert(arc.task_model);
    // The frame name spells the transition it holds.
    EXPECT_EQ(arc.task_model, std::string(1, geometry::relation_letter(arc.start)) + "-to-" +
                                  std::string(1, geometry::relation_letter(arc.end)));
    EXPECT_FALSE(arc.action.empty()) << arc.task_model;
  }
  EXPECT_EQ(names, kTableOne);
}

TEST(ProcedureGraph, MacrosAreThoseOfTableTwo) {
  const ProcedureGraph graph = ProcedureGraph::from_knowledge_base(shipped_kb());
  const std::map<std::string, std::string> table_two = {{"S-to-A", "move-to-contact"},
                                                        {"S-to-B", "insert-between"},
                                                        {"A-to-B", "move"},
                                                        {"A-to-C", "move-to-contact"},
                                                        {"B-to-D", "move-to-contact"},
                                                        {"S-to-E", "insert-into"},
                                                        {"A-to-E", "insert-between"},
                                                        {"B-to-E", "insert-between"},
                                                        {"C-to-E", "move"},
                                                        {"D-to-E", "move"},
                                                        {"C-to-F", "move-to-contact"},
                                                        {"D-to-G", "move-to-contact"},
                                                        {"E-to-H", "move-to-contact"}};
  for (const TaskArc& arc : graph.arcs()) {
    if (!is_variant(graph, arc)) {
      EXPECT_EQ(arc.action, table_two.at(arc.task_model));
    }
  }
}

// A variant (S-to-A-fragile is-a S-to-A) is an arc of the same transition, kept beside its model.
TEST(ProcedureGraph, AVariantIsASecondArcOfItsModelsTransition) {
  const ProcedureGraph graph = ProcedureGraph::from_knowledge_base(shipped_kb());
  std::vector<std::string> names;
  for (const TaskArc* arc : graph.between(Relation::S, Relation::A)) names.push_back(arc->task_model);
  EXPECT_EQ(names, (std::vector<std::string>{"S-to-A", "S-to-A-fragile"}));
  const TaskArc* fragile = graph.between(Relation::S, Relation::A)[1];
  EXPECT_TRUE(is_variant(graph, *fragile));
  EXPECT_EQ(fragile->action, "move-to-contact");
  EXPECT_FALSE(fragile->applies_when.always());
  EXPECT_TRUE(graph.between(Relation::S, Relation::S).empty());
}

TEST(ProcedureGraph, FiveTransitionsLeadIntoE) {
  const ProcedureGraph graph = ProcedureGraph::from_knowledge_base(shipped_kb());
  std::set<std::string> names;
  for (const TaskArc* arc : graph.into(Relation::E)) names.insert(arc->task_model);
  EXPECT_EQ(names, (std::set<std::string>{"A-to-E", "B-to-E", "C-to-E", "D-to-E", "S-to-E"}));
  EXPECT_TRUE(graph.into(Relation::I).empty());
  EXPECT_TRUE(graph.into(Relation::S).empty());  // Detach and transport models are not arcs.
}

// Counts the paths between two relations by recursion over the arcs (independent of paths()).
int count_paths(const ProcedureGraph& graph, Relation from, Relation to) {
  if (from == to) return 1;
  int count = 0;
  for (const TaskArc& arc : graph.arcs()) {
    if (arc.start == from) count += count_paths(graph, arc.end, to);
  }
  return count;
}

TEST(ProcedureGraph, PathsAreChainsOfArcsAndAllAreFound) {
  const ProcedureGraph graph = ProcedureGraph::from_knowledge_base(shipped_kb());
  for (char to : std::string("ABCDEFGH")) {
    const Relation target = *geometry::relation_from_letter(to);
    const auto paths = graph.paths(Relation::S, target);
    EXPECT_EQ(static_cast<int>(paths.size()), count_paths(graph, Relation::S, target)) << to;
    for (std::size_t p = 0; p < paths.size(); ++p) {
      const auto& path = paths[p];
      ASSERT_FALSE(path.empty());
      EXPECT_EQ(path.front()->start, Relation::S);
      EXPECT_EQ(path.back()->end, target);
      for (std::size_t i = 1; i < path.size(); ++i) EXPECT_EQ(path[i - 1]->end, path[i]->start);
      if (p > 0) {
        EXPECT_LE(paths[p - 1].size(), path.size());  // Shortest first.
      }
    }
  }
}

TEST(ProcedureGraph, SToEHasThePaperPathsDirectViaAViaBViaC) {
  const ProcedureGraph graph = ProcedureGraph::from_knowledge_base(shipped_kb());
  std::set<std::string> spelled;
  for (const auto& path : graph.paths(Relation::S, Relation::E)) {
    std::string text;
    for (const TaskArc* arc : path) text += (text.empty() ? "" : " ") + arc->task_model;
    spelled.insert(text);
  }
  EXPECT_TRUE(spelled.count("S-to-E"));
  EXPECT_TRUE(spelled.count("S-to-A A-to-E"));
  EXPECT_TRUE(spelled.count("S-to-B B-to-E"));
  EXPECT_TRUE(spelled.count("S-to-A A-to-C C-to-E"));
  EXPECT_TRUE(spelled.count("S-to-B B-to-D D-to-E"));
  EXPECT_EQ(graph.paths(Relation::S, Relation::S).size(), 0u);
  EXPECT_EQ(graph.paths(Relation::S, Relation::I).size(), 0u);
}

TEST(ProcedureGraph, ABadRelationLetterIsAnInputErrorAtItsSlot) {
  const std::string text =
      "frame: assembly-task-model\n"
      "---\n"
      "frame: S-to-Q\n"
      "is-a: assembly-task-model\n"
      "slots:\n"
      "  start-relation: S\n"
      "  end-relation: Q\n";
  const frames::KnowledgeBase kb = frames::KnowledgeBase::from_text(text, "bad.yaml");
  try {
    ProcedureGraph::from_knowledge_base(kb);
    FAIL() << "expected an InputError";
  } catch (const InputError& error) {
    EXPECT_EQ(error.where().file, "bad.yaml");
    EXPECT_EQ(error.where().line, 7);
    EXPECT_NE(std::string(error.what()).find("S-to-Q"), std::string::npos) << error.what();
  }
}

TEST(ProcedureGraph, AKnowledgeBaseWithoutAssemblyTaskModelsIsAnInputError) {
  const frames::KnowledgeBase kb = frames::KnowledgeBase::from_text("frame: thing\n", "empty.yaml");
  EXPECT_THROW(ProcedureGraph::from_knowledge_base(kb), InputError);
}

}  // namespace
}  // namespace apo::recognition
