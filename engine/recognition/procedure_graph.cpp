#include "engine/recognition/procedure_graph.hpp"

#include <algorithm>
#include <functional>
#include <set>

#include "engine/core/input_error.hpp"

namespace apo::recognition {

using geometry::Relation;

namespace {

// The relation written in slot `slot` of `frame`, as a letter.
Relation relation_slot(const frames::Frame& frame, const char* slot) {
  const frames::Value* value = frame.static_value(slot);
  const frames::EffectiveSlot* effective = frame.slot(slot);
  SourceLocation where = frame.where();
  if (effective != nullptr && effective->first != nullptr) where = effective->first->where;
  if (value == nullptr || !value->is_string() || value->get<std::string>().size() != 1) {
    throw InputError(where, "task model " + frame.name() + ": slot " + slot +
                                " must be one relation letter (S, A, ..., I), found " +
                                (value == nullptr ? std::string("nothing") : value->dump()));
  }
  const auto relation = geometry::relation_from_letter(value->get<std::string>()[0]);
  if (!relation) {
    throw InputError(where, "task model " + frame.name() + ": slot " + slot +
                                " names no relation: " + value->get<std::string>());
  }
  return *relation;
}

}  // namespace

ProcedureGraph ProcedureGraph::from_knowledge_base(const frames::KnowledgeBase& kb) {
  const frames::Frame* root = kb.find(kArcFrame);
  if (root == nullptr) {
    throw InputError(
        SourceLocation{kb.files().empty() ? std::string("<knowledge base>") : kb.files().front()},
        std::string("the knowledge base has no frame ") + kArcFrame + ": the procedure graph has no arcs");
  }
  std::vector<TaskArc> arcs;
  for (const frames::Frame* frame : kb.descendants(*root)) {
    // Abstract intermediate frames (no end relation written anywhere) are not arcs.
    if (frame->static_value("end-relation") == nullptr && frame->static_value("start-relation") == nullptr) {
      continue;
    }
    arcs.push_back(arc_of(*frame, kb));
  }
  ProcedureGraph graph(std::move(arcs));
  graph.kb_ = &kb;
  return graph;
}

TaskArc ProcedureGraph::arc_of(const frames::Frame& frame, const frames::KnowledgeBase& kb) {
  TaskArc arc;
  arc.task_model = frame.name();
  arc.start = relation_slot(frame, "start-relation");
  arc.end = relation_slot(frame, "end-relation");
  const frames::Value* action = frame.static_value("action");
  if (action != nullptr && action->is_string()) arc.action = action->get<std::string>();
  arc.frame = &frame;
  arc.applies_when = Applicability::of(frame, kb);
  return arc;
}

ProcedureGraph::ProcedureGraph(std::vector<TaskArc> arcs) : arcs_(std::move(arcs)) {
  std::sort(arcs_.begin(), arcs_.end(),
            [](const TaskArc& a, const TaskArc& b) { return a.task_model < b.task_model; });
}

std::vector<const TaskArc*> ProcedureGraph::into(Relation relation) const {
  std::vector<const TaskArc*> result;
  for (const TaskArc& arc : arcs_) {
    if (arc.end == relation) result.push_back(&arc);
  }
  return result;
}

std::vector<const TaskArc*> ProcedureGraph::between(Relation start, Relation end) const {
  std::vector<const TaskArc*> result;
  for (const TaskArc& arc : arcs_) {
    if (arc.start == start && arc.end == end) result.push_back(&arc);
  }
  return result;
}

const TaskArc* ProcedureGraph::find(Relation start, Relation end) const {
  for (const TaskArc& arc : arcs_) {
    if (arc.start == start && arc.end == end) return &arc;
  }
  return nullptr;
}

std::vector<std::vector<const TaskArc*>> ProcedureGraph::paths(Relation from, Relation to) const {
  std::vector<std::vector<const TaskArc*>> result;
  if (from == to) return result;
  // Depth-first search over simple paths from `from`.
  std::vector<const TaskArc*> current;
  std::set<Relation> visited{from};
  std::function<void(Relation)> extend = [&](Relation at) {
    for (const TaskArc& arc : arcs_) {
      if (arc.start != at || visited.count(arc.end) != 0) continue;
      current.push_back(&arc);
      if (arc.end == to) {
        result.push_back(current);
      } else {
        visited.insert(arc.end);
        extend(arc.end);
        visited.erase(arc.end);
      }
      current.pop_back();
    }
  };
  extend(from);
  // Shortest first, then by names.
  std::stable_sort(result.begin(), result.end(), [](const auto& a, const auto& b) {
    if (a.size() != b.size()) return a.size() < b.size();
    for (std::size_t i = 0; i < a.size(); ++i) {
      if (a[i]->task_model != b[i]->task_model) return a[i]->task_model < b[i]->task_model;
    }
    return false;
  });
  return result;
}

}  // namespace apo::recognition
