// The procedure graph of Ikeuchi & Suehiro (1994), Fig. 10: one node per assembly relation and one arc
// per assembly task model of the knowledge base (the frames that are is-a `assembly-task-model`, with
// slots start-relation, end-relation and action). Transport and disassembly task models (S-to-S,
// A-to-S) are not arcs. Several task models may cover one transition (a variant is-a the general model,
// or one with an `applies-when` condition, applicability.hpp): the graph keeps them all, and which one a
// recognised task uses is chosen by choose_task_model() (task_model_choice.hpp), never by name order.
// Read-only once built.
#pragma once

#include <string>
#include <vector>

#include "engine/frames/knowledge_base.hpp"
#include "engine/geometry/relation.hpp"
#include "engine/recognition/applicability.hpp"

namespace apo::recognition {

/// One arc: an assembly task model and the transition it achieves.
struct TaskArc {
  std::string task_model;  ///< The frame's name, e.g. "S-to-A".
  geometry::Relation start = geometry::Relation::S;
  geometry::Relation end = geometry::Relation::S;
  std::string action;  ///< The motion macro named by the frame's action slot.
  /// The task model's frame (null for arcs given directly, in tests): its is-a order decides which of
  /// several applicable models is the most specific.
  const frames::Frame* frame = nullptr;
  Applicability applies_when;  ///< When the model applies (always, for arcs given directly).
};

/// The directed graph of relation transitions.
class ProcedureGraph {
 public:
  /// The frame whose descendants are the arcs.
  static constexpr const char* kArcFrame = "assembly-task-model";

  /// Builds the graph from the knowledge base. Throws apo::InputError when the knowledge base has no
  /// frame `assembly-task-model`, or when a task model's start-relation or end-relation is missing or
  /// is not one relation letter (at the slot's place in its file).
  /// Also throws (at the key or value) for a bad `applies-when` condition. The graph keeps a pointer
  /// to `kb`, which must outlive it.
  static ProcedureGraph from_knowledge_base(const frames::KnowledgeBase& kb);

  /// The arc of one task model `frame` (a descendant of kArcFrame that names its relations), with the
  /// same exceptions as from_knowledge_base().
  static TaskArc arc_of(const frames::Frame& frame, const frames::KnowledgeBase& kb);

  /// Builds the graph from arcs given directly (tests).
  explicit ProcedureGraph(std::vector<TaskArc> arcs);

  /// Every arc, sorted by task-model name.
  const std::vector<TaskArc>& arcs() const { return arcs_; }
  /// The arcs that end in `relation`, sorted by task-model name.
  std::vector<const TaskArc*> into(geometry::Relation relation) const;
  /// Every arc from `start` to `end` (the task models that cover the transition), sorted by name.
  std::vector<const TaskArc*> between(geometry::Relation start, geometry::Relation end) const;
  /// The first arc from `start` to `end` by name, or nullptr: whether the transition has an arc at
  /// all. Which task model a task uses is choose_task_model()'s answer, not this one.
  const TaskArc* find(geometry::Relation start, geometry::Relation end) const;
  /// Every path (a chain of arcs) from `from` to `to` that visits no relation twice, shortest first and
  /// then by task-model names; a transition with several task models gives one path per model. Empty
  /// when `from` == `to` or no path exists.
  std::vector<std::vector<const TaskArc*>> paths(geometry::Relation from, geometry::Relation to) const;

  /// The knowledge base the graph was built from (null for arcs given directly): where recognition
  /// finds the object frames that `applies-when` conditions read.
  const frames::KnowledgeBase* knowledge_base() const { return kb_; }

 private:
  std::vector<TaskArc> arcs_;
  const frames::KnowledgeBase* kb_ = nullptr;
};

}  // namespace apo::recognition
