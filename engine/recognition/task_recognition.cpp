#include "engine/recognition/task_recognition.hpp"

#include <algorithm>

#include "engine/world/placed_environment.hpp"

namespace apo::recognition {

using geometry::Relation;

namespace {

std::string letter(Relation relation) { return std::string(1, geometry::relation_letter(relation)); }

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

Recognition recognize(const world::World& pre, const world::World& post, const ProcedureGraph& graph,
                      const RecognitionOptions& options) {
  Recognition result;
  DisassemblyOptions sweep = options.sweep;
  sweep.contact = options.contact;

  // The manipulated object.
  const std::vector<ObjectState> pre_states = states_of(pre), post_states = states_of(post);
  result.manipulated = find_manipulated_object(pre_states, post_states, options.pose);
  result.notes.push_back(result.manipulated.explanation);
  switch (result.manipulated.status) {
    case ManipulatedStatus::kFound:
      break;
    case ManipulatedStatus::kNone:
      result.status = RecognitionStatus::kNoManipulatedObject;
      result.explanation = result.manipulated.explanation;
      return result;
    case ManipulatedStatus::kSeveral:
      result.status = RecognitionStatus::kSeveralManipulatedObjects;
      result.explanation = result.manipulated.explanation;
      return result;
    case ManipulatedStatus::kDisappeared:
      result.status = RecognitionStatus::kObjectRemoved;
      result.explanation = result.manipulated.explanation;
      return result;
  }
  const std::string& name = result.manipulated.name;
  const int post_index = post.index_of(name);
  const world::WorldObject& object = post.objects[static_cast<std::size_t>(post_index)];
  result.X_WO_post = object.X_WB;

  // The relation before: S for a new object, else its relation in the pre world.
  if (!result.manipulated.appeared) {
    const int pre_index = pre.index_of(name);
    const world::WorldObject& before = pre.objects[static_cast<std::size_t>(pre_index)];
    result.X_WO_pre = before.X_WB;
    const world::PlacedEnvironment environment = world::placed_environment(pre, name);
    const DisassemblyPath at_rest =
        find_disassembly_path({before.polyhedron.get(), before.X_WB}, environment.placed, environment.names,
                              graph, Relation::S, sweep);
    if (at_rest.status == DisassemblyStatus::kInterpenetrating) {
      result.status = RecognitionStatus::kInterpenetrating;
      result.explanation = name + " in the pre world: " + at_rest.explanation;
      return result;
    }
    result.before = at_rest.stages.empty() ? Relation::S : at_rest.stages.front().relation;
  }

  // The relation after, and the path into it from the relation before.
  const world::PlacedEnvironment environment = world::placed_environment(post, name);
  result.contact_with = environment.names;
  DisassemblyPath path = find_disassembly_path({object.polyhedron.get(), object.X_WB}, environment.placed,
                                               environment.names, graph, result.before, sweep);
  for (const std::string& note : path.notes) result.notes.push_back(note);
  // No path from the relation before, but the object may have been lifted out of it first.
  if (path.status == DisassemblyStatus::kMissedStart && result.before != Relation::S) {
    result.notes.push_back("no path starts at " + letter(result.before) +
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
    result.status = RecognitionStatus::kInterpenetrating;
    result.explanation = name + ": " + path.explanation;
    return result;
  }
  const DisassemblyStage& observed = path.stages.front();
  result.after = observed.relation;
  result.after_classification = observed.classification;
  result.contacts_after = observed.contacts;
  const std::string transition = letter(result.before) + " to " + letter(result.after);
  if (path.status != DisassemblyStatus::kFound) {
    result.status = RecognitionStatus::kNoTaskModel;
    result.explanation = name + " went from " + transition + ": " + path.explanation;
    return result;
  }
  if (path.arcs.empty()) {
    result.status = RecognitionStatus::kNoTaskModel;
    result.explanation =
        result.after == Relation::S
            ? name + " ends in free space (relation S): no assembly task model ends there"
            : name + " keeps relation " + letter(result.after) +
                  ": it was moved elsewhere, which is a detach and a transport, not an assembly task model";
    return result;
  }

  // The task model of each task, among those of its transition.
  const std::size_t n = path.stages.size();
  const frames::KnowledgeBase* kb = graph.knowledge_base();
  auto frame_of = [&](const world::WorldObject& o) {
    return kb == nullptr || o.model.empty() ? nullptr : kb->find(o.model);
  };
  std::string names;
  for (std::size_t i = 0; i < path.arcs.size(); ++i) {
    ApplicabilityContext context;
    context.object = name;
    context.object_frame = frame_of(object);
    context.observed_before = result.before;
    context.observed_after = result.after;
    for (const geometry::ContactPair& pair : path.stages[n - 2 - i].contacts) {
      const world::WorldObject* touched =
          post.find(environment.names[static_cast<std::size_t>(pair.environment)]);
      if (touched == nullptr) continue;
      const bool listed = std::any_of(context.touching.begin(), context.touching.end(),
                                      [&](const auto& t) { return t.first == touched->name; });
      if (!listed) context.touching.emplace_back(touched->name, frame_of(*touched));
    }
    TaskModelChoice choice = choose_task_model(graph, path.arcs[i]->start, path.arcs[i]->end, context);
    result.notes.push_back("task " + std::to_string(i + 1) + " of " + name + ", task model for " +
                           choice.sentence());
    if (choice.chosen == nullptr) {
      result.status = RecognitionStatus::kNoTaskModel;
      result.explanation =
          name + " went from " + transition + ": no task model for its task from " + choice.sentence();
      return result;
    }
    path.arcs[i] = choice.chosen;
    names += (names.empty() ? "" : ", ") + choice.chosen->task_model;
    result.choices.push_back(std::move(choice));
  }
  path.explanation = "path " + names;

  // The tasks in assembly order, each with the configuration where its end relation holds.
  for (std::size_t i = 0; i < path.arcs.size(); ++i) {
    const TaskArc* arc = path.arcs[i];
    const DisassemblyStage& goal = path.stages[n - 2 - i];
    RecognizedTask task;
    task.task_model = arc->task_model;
    task.start = arc->start;
    task.end = arc->end;
    task.action = arc->action;
    task.X_WO_goal = goal.X_WO;
    task.d_W = goal.d_W;
    task.distance = goal.distance;
    task.contact_directions_W = goal.classification.directions_W;
    task.reason = goal.reason;
    result.tasks.push_back(std::move(task));
  }
  result.explanation = name + " went from " + transition + (result.lifted ? " (lifted first)" : "") +
                       " through " + path.explanation;
  result.path = std::move(path);
  return result;
}

}  // namespace apo::recognition
