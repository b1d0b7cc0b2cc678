#include "engine/recognition/task_model_choice.hpp"

#include <algorithm>
#include <map>

#include "engine/core/input_error.hpp"

namespace apo::recognition {

using geometry::Relation;

namespace {

// "NAME (file:line)".
std::string named_at(const TaskArc& arc) {
  if (arc.frame == nullptr) return arc.task_model;
  const SourceLocation& at = arc.frame->where();
  return arc.task_model + " (" + SourceLocation{at.file, at.line, 0}.str() + ")";
}

// True when `a` is-a `b` (and is not `b`): `a` is more specific.
bool more_specific(const TaskArc& a, const TaskArc& b) {
  return a.frame != nullptr && b.frame != nullptr && a.frame != b.frame && a.frame->is_a(*b.frame);
}

// True when every atom of `small` is one of `large`'s: whenever `large`'s model applies, so does
// `small`'s.
bool subset(const std::vector<std::string>& small, const std::vector<std::string>& large) {
  return std::includes(large.begin(), large.end(), small.begin(), small.end());
}

}  // namespace

std::string TaskModelChoice::sentence() const {
  std::string out = geometry::relation_name(start) + " to " + geometry::relation_name(end) + ": ";
  out += chosen != nullptr ? chosen->task_model + " (" + why + ")" : std::string("no task model applies");
  for (const RejectedTaskModel& r : rejected) out += "; not " + r.task_model + ": " + r.reason;
  return out;
}

TaskModelChoice choose_task_model(const ProcedureGraph& graph, Relation start, Relation end,
                                  const ApplicabilityContext& context) {
  TaskModelChoice choice;
  choice.start = start;
  choice.end = end;
  const std::vector<const TaskArc*> candidates = graph.between(start, end);

  // The candidates whose conditions hold.
  std::vector<const TaskArc*> applicable;
  std::map<const TaskArc*, std::string> reasons;
  for (const TaskArc* arc : candidates) {
    std::string why;
    if (arc->applies_when.holds(context, &why)) {
      applicable.push_back(arc);
    } else {
      why = "not applicable: " + why;
    }
    reasons[arc] = why;
  }

  // The most specific: no other applicable model is-a it.
  std::vector<const TaskArc*> best;
  for (const TaskArc* arc : applicable) {
    const auto beaten = std::find_if(applicable.begin(), applicable.end(),
                                     [&](const TaskArc* other) { return more_specific(*other, *arc); });
    if (beaten == applicable.end()) best.push_back(arc);
  }
  if (best.size() > 1) {
    std::string names;
    for (std::size_t i = 0; i < best.size(); ++i)
      names += (i == 0 ? "" : i + 1 == best.size() ? " and " : ", ") + named_at(*best[i]);
    const SourceLocation where = best.front()->frame ? best.front()->frame->where() : SourceLocation{};
    throw InputError(where,
                     "task models " + names + " all apply to " + context.object + "'s task from " +
                         geometry::relation_name(start) + " to " + geometry::relation_name(end) +
                         " and neither is-a the other, so none is the most specific: make one "
                         "is-a the other, or give them applies-when conditions that exclude each other");
  }
  if (!best.empty()) {
    choice.chosen = best.front();
    choice.why = reasons[choice.chosen];
    if (candidates.size() == 1)
      choice.why = "the only task model from " + geometry::relation_name(start) + " to " +
                   geometry::relation_name(end) +
                   (choice.chosen->applies_when.always() ? "" : "; " + choice.why);
    else if (applicable.size() > 1)
      choice.why += "; the most specific applicable model";
  }

  // Every other candidate, with its reason.
  for (const TaskArc* arc : candidates) {
    if (arc == choice.chosen) continue;
    const bool applies = std::find(applicable.begin(), applicable.end(), arc) != applicable.end();
    choice.rejected.push_back(
        {arc->task_model, applies ? "less specific than " + choice.chosen->task_model : reasons[arc]});
  }
  return choice;
}

std::vector<frames::Diagnostic> check_task_model_choices(const frames::KnowledgeBase& kb) {
  std::vector<frames::Diagnostic> out;
  const frames::Frame* root = kb.find(ProcedureGraph::kArcFrame);
  if (root == nullptr) return out;

  // The arcs, each parsed alone so that every bad condition is reported.
  std::vector<TaskArc> arcs;
  for (const frames::Frame* frame : kb.descendants(*root)) {
    if (frame->static_value("end-relation") == nullptr && frame->static_value("start-relation") == nullptr)
      continue;
    try {
      Applicability::of(*frame, kb);
    } catch (const InputError& e) {
      out.push_back({frames::Diagnostic::Severity::kError, e.where(), e.message()});
      continue;
    }
    // A bad relation letter is the schema check's to report; such a frame is no arc to compare.
    try {
      arcs.push_back(ProcedureGraph::arc_of(*frame, kb));
    } catch (const InputError&) {
      continue;
    }
  }
  std::sort(arcs.begin(), arcs.end(),
            [](const TaskArc& a, const TaskArc& b) { return a.task_model < b.task_model; });

  // Two unrelated models of one transition that apply together whenever one of them does.
  for (std::size_t i = 0; i < arcs.size(); ++i) {
    for (std::size_t j = i + 1; j < arcs.size(); ++j) {
      const TaskArc& a = arcs[i];
      const TaskArc& b = arcs[j];
      if (a.start != b.start || a.end != b.end || more_specific(a, b) || more_specific(b, a)) continue;
      const auto& atoms_a = a.applies_when.atoms();
      const auto& atoms_b = b.applies_when.atoms();
      if (!subset(atoms_a, atoms_b) && !subset(atoms_b, atoms_a)) continue;
      const std::string both = "task models " + named_at(a) + " and " + named_at(b) + " both achieve " +
                               geometry::relation_name(a.start) + " to " + geometry::relation_name(a.end);
      const std::string fix =
          "make one is-a the other, or give them applies-when conditions that exclude each other";
      if (atoms_a == atoms_b) {
        // Equally applicable and equally specific: no task of the transition could be chosen.
        out.push_back({frames::Diagnostic::Severity::kError, a.frame->where(),
                       both +
                           " with the same applies-when conditions, and neither is-a the other: "
                           "recognition could not choose between them (" +
                           fix + ")"});
      } else {
        // One applies wherever the other does: a tie for the tasks where the narrower one applies.
        const TaskArc& wide = subset(atoms_a, atoms_b) ? a : b;
        const TaskArc& narrow = &wide == &a ? b : a;
        out.push_back({frames::Diagnostic::Severity::kWarning, a.frame->where(),
                       both + ", neither is-a the other, and " + wide.task_model + " applies wherever " +
                           narrow.task_model +
                           " does: recognition will refuse to choose for an object where " +
                           narrow.task_model + " applies (" + fix + ")"});
      }
    }
  }
  return out;
}

}  // namespace apo::recognition
