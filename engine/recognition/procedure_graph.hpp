// The procedure graph of Ikeuchi & Suehiro (1994), Fig. 10: one node per assembly relation and one arc
// per assembly task model of the knowledge base (the frames that are is-a `assembly-task-model`, with
// slots start-relation, end-relation and action). Transport and disassembly task models (S-to-S,
// A-to-S) are not arcs. Read-only once built.
#pragma once

#include <string>
#include <vector>

#include "engine/frames/knowledge_base.hpp"
#include "engine/geometry/relation.hpp"

namespace apo::recognition {

/// One arc: an assembly task model and the transition it achieves.
struct TaskArc {
  std::string task_model;  ///< The frame's name, e.g. "S-to-A".
  geometry::Relation start = geometry::Relation::S;
  geometry::Relation end = geometry::Relation::S;
  std::string action;  ///< The motion macro named by the frame's action slot.
};

/// The directed graph of relation transitions.
class ProcedureGraph {
 public:
  /// The frame whose descendants are the arcs.
  static constexpr const char* kArcFrame = "assembly-task-model";

  /// Builds the graph from the knowledge base. Throws apo::InputError when the knowledge base has no
  /// frame `assembly-task-model`, or when a task model's start-relation or end-relation is missing or
  /// is not one relation letter (at the slot's place in its file).
  static ProcedureGraph from_knowledge_base(const frames::KnowledgeBase& kb);

  /// Builds the graph from arcs given directly (tests).
  explicit ProcedureGraph(std::vector<TaskArc> arcs);

  /// Every arc, sorted by task-model name.
  const std::vector<TaskArc>& arcs() const { return arcs_; }
  /// The arcs that end in `relation`, sorted by task-model name.
  std::vector<const TaskArc*> into(geometry::Relation relation) const;
  /// The arc from `start` to `end`, or nullptr.
  const TaskArc* find(geometry::Relation start, geometry::Relation end) const;
  /// Every path (a chain of arcs) from `from` to `to` that visits no relation twice, shortest first and
  /// then by task-model names. Empty when `from` == `to` or no path exists.
  std::vector<std::vector<const TaskArc*>> paths(geometry::Relation from, geometry::Relation to) const;

 private:
  std::vector<TaskArc> arcs_;
};

}  // namespace apo::recognition
