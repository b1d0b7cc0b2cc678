#include "engine/recognition/task_recognition.hpp"

#include <algorithm>

#include "engine/world/placed_environment.hpp"

namespace apo::recognition {

using geometry::Relation;

namespace {

// The objects of a world as recognition compares them.
std::vector<ObjectState> states_of(const world::World& world) {
  std::vector<ObjectState> states;
  for (const world::WorldObject& object : world.objects) {
    states.push_back(
        {object.name, object.model.empty() ? object.mesh_path.string() : object.model, object.X_WB});
  }
  return states;
}

}  // namespace

RecognitionOptions RecognitionOptions::from_parameters(const Parameters& parameters) {
  RecognitionOptions options;
  options.contact = parameters.contact;
  options.pose = parameters.pose_change;
  options.sweep.contact = parameters.contact;
  return options;
}

const char* status_name(RecognitionStatus status) {
  switch (status) {
    case RecognitionStatus::kRecognized:
      return "recognized";
    case RecognitionStatus::kNoManipulatedObject:
      return "no-manipulated-object";
    case RecognitionStatus::kSeveralManipulatedObjects:
      return "several-manipulated-objects";
    case RecognitionStatus::kObjectRemoved:
      return "object-removed";
    case RecognitionStatus::kInterpenetrating:
      return "interpenetrating";
    case RecognitionStatus::kNoTaskModel:
      return "no-task-model";
  }
  return "?";
}

namespace {

// Ends `result` with `status` and `explanation`; returns false, for `return fail(...)` in the steps.
bool fail(Recognition& result, RecognitionStatus status, std::string explanation) {
  result.status = status;
  result.explanation = std::move(explanation);
  return false;
}

// Step 1: the manipulated object, the one whose pose or presence changed. False when there is none.
bool find_manipulated(Recognition& result, const world::World& pre, const world::World& post,
                      const RecognitionOptions& options) {
  result.manipulated = find_manipulated_object(states_of(pre), states_of(post), options.pose);
  result.notes.push_back(result.manipulated.explanation);
  switch (result.manipulated.status) {
    case ManipulatedStatus::kFound:
      return true;
    case ManipulatedStatus::kNone:
      return fail(result, RecognitionStatus::kNoManipulatedObject, result.manipulated.explanation);
    case ManipulatedStatus::kSeveral:
      return fail(result, RecognitionStatus::kSeveralManipulatedObjects, result.manipulated.explanation);
    case ManipulatedStatus::kDisappeared:
      return fail(result, RecognitionStatus::kObjectRemoved, result.manipulated.explanation);
  }
  return true;
}

// Step 2: the relation before, S for a new object, else its relation at rest in the pre world. False
// when it interpenetrates there.
bool find_relation_before(Recognition& result, const world::World& pre, const ProcedureGraph& graph,
                          const DisassemblyOptions& sweep) {
  if (result.manipulated.appeared) return true;
  const std::string& name = result.manipulated.name;
  const int pre_index = pre.index_of(name);
  const world::WorldObject& before = pre.objects[static_cast<std::size_t>(pre_index)];
  result.X_WB_pre = before.X_WB;
  const world::PlacedEnvironment environment = world::placed_environment(pre, name);
  const DisassemblyPath at_rest =
      find_disassembly_path({before.polyhedron.get(), before.X_WB}, environment.placed, environment.names,
                            graph, Relation::S, sweep);
  if (at_rest.status == DisassemblyStatus::kInterpenetrating) {
    return fail(result, RecognitionStatus::kInterpenetrating,
                name + " in the pre world: " + at_rest.explanation);
  }
  result.before = at_rest.stages.empty() ? Relation::S : at_rest.stages.front().relation;
  if (!at_rest.stages.empty()) result.before_classification = at_rest.stages.front().classification;
  return true;
}

// Step 3: the relation after, and the path into it from the relation before (or, when none starts
// there, from the object lifted into free space first). False when no path leads to a task model.
bool find_path_after(Recognition& result, DisassemblyPath& path, const world::WorldObject& object,
                     const world::PlacedEnvironment& environment, const ProcedureGraph& graph,
                     const DisassemblyOptions& sweep) {
  const std::string& name = result.manipulated.name;
  result.contact_with = environment.names;
  // A part that was in the pre world: the path keeps the contacts it had there where the sweep may
  // choose (a slide along the table, not a set-down against the wall, for a cube).
  DisassemblyOptions keeping = sweep;
  if (!result.manipulated.appeared) {
    keeping.pre_contact_directions_W = result.before_classification.directions_W;
  }
  path = find_disassembly_path({object.polyhedron.get(), object.X_WB}, environment.placed, environment.names,
                               graph, result.before, keeping);
  for (const std::string& note : path.notes) result.notes.push_back(note);
  // No path from the relation before, but the object may have been lifted out of it first. So too for
  // an object that rested on one face and rests on one again elsewhere (A kept: put down somewhere else
  // on the table), which no task model of Table I moves: it is detached, carried and set down (S-to-A).
  const bool moved_on_one_face = path.status == DisassemblyStatus::kFound && path.arcs.empty() &&
                                 result.before == Relation::A && path.stages.front().relation == Relation::A;
  if ((path.status == DisassemblyStatus::kMissedStart && result.before != Relation::S) || moved_on_one_face) {
    result.notes.push_back(moved_on_one_face
                               ? name +
                                     " rests on one face before and after (A) but was moved elsewhere: "
                                     "trying it lifted (detached) into free space first"
                               : "no path starts at " + geometry::relation_name(result.before) +
                                     ": trying the object lifted (detached) into free space first");
    DisassemblyPath lifted = find_disassembly_path({object.polyhedron.get(), object.X_WB}, environment.placed,
                                                   environment.names, graph, Relation::S, sweep);
    for (const std::string& note : lifted.notes) result.notes.push_back(note);
    if (lifted.status == DisassemblyStatus::kFound && !lifted.arcs.empty()) {
      path = std::move(lifted);
      result.lifted = true;
    }
  }
  if (path.status == DisassemblyStatus::kInterpenetrating) {
    return fail(result, RecognitionStatus::kInterpenetrating, name + ": " + path.explanation);
  }
  const DisassemblyStage& observed = path.stages.front();
  result.after = observed.relation;
  result.after_classification = observed.classification;
  result.contacts_after = observed.contacts;
  const std::string transition =
      geometry::relation_name(result.before) + " to " + geometry::relation_name(result.after);
  if (path.status != DisassemblyStatus::kFound) {
    return fail(result, RecognitionStatus::kNoTaskModel,
                name + " went from " + transition + ": " + path.explanation);
  }
  if (path.arcs.empty()) {
    return fail(
        result, RecognitionStatus::kNoTaskModel,
        result.after == Relation::S
            ? name + " ends in free space (relation S): no assembly task model ends there"
            : name + " keeps relation " + geometry::relation_name(result.after) +
                  ": it was moved elsewhere, which is a detach and a transport, not an assembly task model");
  }
  return true;
}

// What task `i` of the path knows for choosing its task model: the object, the observed transition and
// the objects it touches at the task's goal.
ApplicabilityContext applicability_context(const Recognition& result, const DisassemblyPath& path,
                                           std::size_t i, const world::World& post,
                                           const world::PlacedEnvironment& environment,
                                           const frames::KnowledgeBase* kb) {
  auto frame_of = [&](const world::WorldObject& o) {
    return kb == nullptr || o.model.empty() ? nullptr : kb->find(o.model);
  };
  ApplicabilityContext context;
  context.object = result.manipulated.name;
  context.object_frame = frame_of(*post.find(result.manipulated.name));
  context.observed_before = result.before;
  context.observed_after = result.after;
  for (const geometry::ContactPair& pair : path.stages[path.stages.size() - 2 - i].contacts) {
    const world::WorldObject* touched =
        post.find(environment.names[static_cast<std::size_t>(pair.environment)]);
    if (touched == nullptr) continue;
    const bool listed = std::any_of(context.touching.begin(), context.touching.end(),
                                    [&](const auto& t) { return t.first == touched->name; });
    if (!listed) context.touching.emplace_back(touched->name, frame_of(*touched));
  }
  return context;
}

// Step 4: the task model of each task, among those of its transition. False when a task has none.
bool choose_task_models(Recognition& result, DisassemblyPath& path, const world::World& post,
                        const world::PlacedEnvironment& environment, const ProcedureGraph& graph) {
  const std::string& name = result.manipulated.name;
  std::string names;
  for (std::size_t i = 0; i < path.arcs.size(); ++i) {
    const ApplicabilityContext context =
        applicability_context(result, path, i, post, environment, graph.knowledge_base());
    TaskModelChoice choice = choose_task_model(graph, path.arcs[i]->start, path.arcs[i]->end, context);
    result.notes.push_back("task " + std::to_string(i + 1) + " of " + name + ", task model for " +
                           choice.sentence());
    if (choice.chosen == nullptr) {
      return fail(result, RecognitionStatus::kNoTaskModel,
                  name + " went from " + geometry::relation_name(result.before) + " to " +
                      geometry::relation_name(result.after) + ": no task model for its task from " +
                      choice.sentence());
    }
    path.arcs[i] = choice.chosen;
    names += (names.empty() ? "" : ", ") + choice.chosen->task_model;
    result.choices.push_back(std::move(choice));
  }
  path.explanation = "path " + names;
  return true;
}

// Step 5: the tasks in assembly order, each with the configuration where its end relation holds.
void list_tasks(Recognition& result, DisassemblyPath path) {
  const std::size_t n = path.stages.size();
  for (std::size_t i = 0; i < path.arcs.size(); ++i) {
    const TaskArc* arc = path.arcs[i];
    const DisassemblyStage& goal = path.stages[n - 2 - i];
    RecognizedTask task;
    task.task_model = arc->task_model;
    task.start = arc->start;
    task.end = arc->end;
    task.action = arc->action;
    task.X_WB_goal = goal.X_WB;
    task.d_W = goal.d_W;
    task.distance = goal.distance;
    task.contact_directions_W = goal.classification.directions_W;
    task.reason = goal.reason;
    result.tasks.push_back(std::move(task));
  }
  result.explanation = result.manipulated.name + " went from " + geometry::relation_name(result.before) +
                       " to " + geometry::relation_name(result.after) +
                       (result.lifted ? " (lifted first)" : "") + " through " + path.explanation;
  result.path = std::move(path);
}

}  // namespace

Recognition recognize(const world::World& pre, const world::World& post, const ProcedureGraph& graph,
                      const RecognitionOptions& options) {
  Recognition result;
  DisassemblyOptions sweep = options.sweep;
  sweep.contact = options.contact;
  if (!find_manipulated(result, pre, post, options)) return result;
  const int post_index = post.index_of(result.manipulated.name);
  const world::WorldObject& object = post.objects[static_cast<std::size_t>(post_index)];
  result.X_WB_post = object.X_WB;
  if (!find_relation_before(result, pre, graph, sweep)) return result;
  const world::PlacedEnvironment environment = world::placed_environment(post, result.manipulated.name);
  DisassemblyPath path;
  if (!find_path_after(result, path, object, environment, graph, sweep)) return result;
  if (!choose_task_models(result, path, post, environment, graph)) return result;
  list_tasks(result, std::move(path));
  return result;
}

}  // namespace apo::recognition
