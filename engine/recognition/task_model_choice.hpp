// Choosing among the task models that cover one transition of the procedure graph (section III.D: a
// variant of a task model is a frame that is-a it). For one recognised task:
//   1. the candidates are the arcs from its start to its end relation;
//   2. those whose `applies-when` (applicability.hpp) fails for the task are set aside, with the failed
//      condition as the reason ("not applicable: object block1 (block) is not a peg");
//   3. of those left, one that another applicable model is-a (an ancestor) is less specific and loses
//      ("less specific than S-to-E-tight");
//   4. exactly one must be left. None left is no task model for the transition (an expected non-answer);
//      two or more, of which neither is-a the other, are a tie the knowledge base must resolve:
//      apo::InputError naming both frames with file:line, never a silent pick.
// check_task_model_choices() finds, for `apo kb check`, the ties that hold for every task (two unrelated
// models with the same conditions: an error) and those that hold wherever one applies (a warning).
#pragma once

#include <string>
#include <vector>

#include "engine/frames/diagnostic.hpp"
#include "engine/frames/knowledge_base.hpp"
#include "engine/recognition/applicability.hpp"
#include "engine/recognition/procedure_graph.hpp"

namespace apo::recognition {

/// One task model that was not chosen, and why.
struct RejectedTaskModel {
  std::string task_model;
  std::string reason;  ///< "not applicable: ..." or "less specific than NAME".
};

/// The choice for one task.
struct TaskModelChoice {
  geometry::Relation start = geometry::Relation::S;
  geometry::Relation end = geometry::Relation::S;
  const TaskArc* chosen = nullptr;  ///< Null when no candidate applies.
  std::string why;                  ///< Why the chosen one applies ("no applies-when condition", ...).
  std::vector<RejectedTaskModel> rejected;  ///< The other candidates, by name.

  /// One line: "S to E: S-to-E-tight (object pin1 (pin) has ...); not S-to-E: less specific than ...".
  std::string sentence() const;
};

/// Chooses the task model for the task from `start` to `end` described by `context`. Throws
/// apo::InputError (at the first tied frame) when several applicable models are equally specific.
TaskModelChoice choose_task_model(const ProcedureGraph& graph, geometry::Relation start,
                                  geometry::Relation end, const ApplicabilityContext& context);

/// The `apo kb check` diagnostics of the choice, for two task models of one transition of which neither
/// is-a the other, at the first one's frame, naming both with file:line: an error when their conditions
/// are the same (both none, say), a warning when one's are a subset of the other's (they tie wherever
/// the narrower applies). Also an error for an applies-when that does not parse (at its key or value).
/// Empty for a knowledge base without `assembly-task-model`.
std::vector<frames::Diagnostic> check_task_model_choices(const frames::KnowledgeBase& kb);

}  // namespace apo::recognition
