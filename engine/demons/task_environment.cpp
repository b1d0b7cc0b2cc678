#include "engine/demons/task_environment.hpp"

#include <algorithm>
#include <cstdio>
#include <stdexcept>

#include "engine/frames/source_error.hpp"

namespace apo::demons {

using geometry::Relation;

namespace {

std::vector<recognition::ObjectState> states_of(const world::World& w) {
  std::vector<recognition::ObjectState> out;
  out.reserve(w.objects.size());
  for (const world::WorldObject& o : w.objects) {
    out.push_back({o.name, o.model.empty() ? "mesh:" + o.mesh_path.string() : o.model, o.X_WB});
  }
  return out;
}

std::string fixed(double x, const char* format = "%.3f") {
  char buffer[48];
  std::snprintf(buffer, sizeof buffer, format, x);
  return buffer;
}

// The relation of object `index` of `w` with the others (S when it touches none).
Relation relation_in(const world::World& w, int index, const geometry::ContactTolerances& tolerances) {
  std::vector<geometry::PlacedPolyhedron> env;
  for (int k = 0; k < static_cast<int>(w.objects.size()); ++k) {
    if (k != index) env.push_back({w.objects[k].polyhedron.get(), w.objects[k].X_WB});
  }
  const world::WorldObject& o = w.objects[static_cast<std::size_t>(index)];
  const geometry::ContactReport report =
      geometry::find_contacts({o.polyhedron.get(), o.X_WB}, env, tolerances);
  return geometry::classify(geometry::contact_normals(report.pairs), tolerances.angle).relation;
}

}  // namespace

const world::WorldObject& ObservedTask::object() const {
  const world::WorldObject* o = post->find(manipulated.name);
  if (o == nullptr) throw std::logic_error("ObservedTask: the manipulated object is not in the post world");
  return *o;
}

const world::World& ObservedTask::pickup_world() const {
  if (manipulated.appeared) {
    if (warehouse == nullptr)
      throw std::logic_error("ObservedTask: an object appeared but there is no warehouse");
    return *warehouse;
  }
  return *pre;
}

const world::WorldObject& ObservedTask::pickup_object() const {
  const world::WorldObject* o = pickup_world().find(manipulated.name);
  if (o == nullptr)
    throw std::logic_error("ObservedTask: the manipulated object is not where it is picked up");
  return *o;
}

const recognition::DisassemblyStage& ObservedTask::start_stage(std::size_t i) const {
  return path.stages.at(path.stages.size() - 1 - i);
}

const recognition::DisassemblyStage& ObservedTask::end_stage(std::size_t i) const {
  return path.stages.at(path.stages.size() - 2 - i);
}

ObservedTask observe_task(const world::World& pre, const world::World& post, const world::World* warehouse,
                          const recognition::ProcedureGraph& graph, const PlanningParameters& parameters) {
  ObservedTask task;
  task.pre = &pre;
  task.post = &post;
  task.warehouse = warehouse;
  // The manipulated object.
  const auto pre_states = states_of(pre);
  const auto post_states = states_of(post);
  task.manipulated = recognition::find_manipulated_object(pre_states, post_states, parameters.pose_change);
  if (task.manipulated.status != recognition::ManipulatedStatus::kFound) {
    task.status = ObservedStatus::kNoManipulated;
    task.explanation = task.manipulated.explanation;
    return task;
  }
  const int index = post.index_of(task.manipulated.name);
  const world::WorldObject& object = post.objects[static_cast<std::size_t>(index)];
  // Where it is picked up must be known.
  if (task.manipulated.appeared && (warehouse == nullptr || warehouse->find(object.name) == nullptr)) {
    throw InputError(object.where,
                     "object " + object.name + " appears in " + post.file.filename().string() +
                         " but the warehouse world" +
                         (warehouse ? " " + warehouse->file.filename().string() : std::string()) +
                         " has no object of that name (where it waits before it is used)");
  }
  // The relation before.
  if (!task.manipulated.appeared) {
    task.before = relation_in(pre, pre.index_of(object.name), parameters.contact);
  }
  // The path of task models, from free space into the observed relation.
  std::vector<geometry::PlacedPolyhedron> env;
  std::vector<std::string> names;
  for (int k = 0; k < static_cast<int>(post.objects.size()); ++k) {
    if (k == index) continue;
    env.push_back({post.objects[static_cast<std::size_t>(k)].polyhedron.get(),
                   post.objects[static_cast<std::size_t>(k)].X_WB});
    names.push_back(post.objects[static_cast<std::size_t>(k)].name);
  }
  recognition::DisassemblyOptions options;
  options.contact = parameters.contact;
  task.path = recognition::find_disassembly_path({object.polyhedron.get(), object.X_WB}, env, names, graph,
                                                 Relation::S, options);
  if (task.path.status == recognition::DisassemblyStatus::kInterpenetrating) {
    throw InputError(object.where, "object " + object.name + ": " + task.path.explanation);
  }
  if (!task.path.stages.empty()) task.after = task.path.stages.front().relation;
  if (task.path.status != recognition::DisassemblyStatus::kFound) {
    task.status = ObservedStatus::kNoPath;
    task.explanation = "no task model achieves the observed transition of " + object.name +
                       " into relation " + std::string(1, geometry::relation_letter(task.after)) + ": " +
                       task.path.explanation;
    return task;
  }
  if (task.path.arcs.empty()) {
    task.status = ObservedStatus::kNoPath;
    task.explanation = "object " + object.name +
                       " ends in free space (relation S, touching nothing): no assembly "
                       "task model achieves the transition from S to S";
    return task;
  }
  task.explanation = task.manipulated.explanation + "; " + task.path.explanation;
  return task;
}

std::vector<Obstacle> obstacles_of(const world::World& w, const std::string& except) {
  std::vector<Obstacle> out;
  for (const world::WorldObject& o : w.objects) {
    if (o.name != except) out.push_back({o.name, o.polyhedron, o.X_WB});
  }
  return out;
}

std::vector<Grasp> candidate_grasps(const world::WorldObject& object, const FingerGeometry& fingers) {
  std::vector<Grasp> out;
  if (object.grasps.is_array()) {
    for (const auto& g : object.grasps) out.push_back(grasp_from_value(g));
  }
  if (out.empty() && object.model.empty()) out = synthesise_grasps(*object.polyhedron, fingers);
  return out;
}

GraspChoice choose_grasp(const ObservedTask& task, const std::vector<Grasp>& candidates,
                         const Eigen::Vector3d& approach_W, const PlanningParameters& parameters) {
  GraspChoice choice;
  const world::WorldObject& object = task.object();
  const std::vector<Obstacle> post_obstacles = obstacles_of(*task.post, object.name);
  const std::vector<Obstacle> pickup_obstacles = obstacles_of(task.pickup_world(), object.name);
  const Eigen::Isometry3d X_WO_pickup = task.pickup_object().X_WB;
  const Eigen::Vector3d c_O = centre_of_mass(*object.polyhedron);
  const double radius = std::max(1e-6, 0.5 * object.polyhedron->box_B.diagonal().norm());
  const Eigen::Vector3d motion_W = -approach_W.normalized();
  const FingerGeometry& fingers = parameters.fingers;
  const GraspEvaluation* best = nullptr;
  for (const Grasp& g : candidates) {
    GraspEvaluation e;
    e.grasp = g;
    // The gripper must open that wide.
    if (g.width < fingers.min_opening || g.width > fingers.max_opening) {
      e.why = "width " + fixed(g.width) + " m outside the gripper's opening [" + fixed(fingers.min_opening) +
              ", " + fixed(fingers.max_opening) + "] m";
      choice.evaluations.push_back(std::move(e));
      continue;
    }
    // The fingers at every goal of the path and at the pick-up pose.
    double clearance = 0.05;
    std::string collision;
    for (std::size_t i = 0; i < task.task_count() && collision.empty(); ++i) {
      const FingerClearance f = check_fingers(g, fingers, task.end_stage(i).X_WO, post_obstacles);
      if (f.collides)
        collision =
            "a finger collides with " + f.obstacle + " at the goal of " + task.path.arcs[i]->task_model;
      clearance = std::min(clearance, f.distance);
    }
    if (collision.empty()) {
      const FingerClearance f = check_fingers(g, fingers, X_WO_pickup, pickup_obstacles);
      if (f.collides) collision = "a finger collides with " + f.obstacle + " at the pick-up pose";
      clearance = std::min(clearance, f.distance);
    }
    if (!collision.empty()) {
      e.why = collision;
      choice.evaluations.push_back(std::move(e));
      continue;
    }
    // The evaluation function.
    e.feasible = true;
    e.clearance = clearance;
    e.alignment = (object.X_WB.linear() * g.approach_O).dot(motion_W);
    e.centring = 1.0 - std::min(1.0, (g.p_OG - c_O).norm() / radius);
    e.score = 0.5 * e.alignment + 0.3 * std::min(1.0, clearance / 0.02) + 0.2 * e.centring;
    e.why = "score " + fixed(e.score) + " = 0.5*alignment " + fixed(e.alignment) + " + 0.3*clearance " +
            fixed(std::min(1.0, clearance / 0.02)) + " (" + fixed(clearance * 1000, "%.1f") +
            " mm) + 0.2*centring " + fixed(e.centring);
    choice.evaluations.push_back(std::move(e));
  }
  for (const GraspEvaluation& e : choice.evaluations) {
    if (e.feasible && (best == nullptr || e.score > best->score + 1e-9)) best = &e;
  }
  if (best == nullptr) {
    choice.explanation =
        "no grasp of " + object.name + " is feasible (" + std::to_string(candidates.size()) + " candidate(s)";
    for (const GraspEvaluation& e : choice.evaluations)
      choice.explanation += "; " + e.grasp.name + ": " + e.why;
    choice.explanation += ")";
    return choice;
  }
  choice.found = true;
  choice.grasp = best->grasp;
  choice.explanation = "grasp " + best->grasp.name + " of " + object.name + ": " + best->why;
  return choice;
}

int TaskEnvironment::assembly_index(frames::InstanceId instance) const {
  auto it = std::find(assembly.begin(), assembly.end(), instance);
  return it == assembly.end() ? -1 : static_cast<int>(it - assembly.begin());
}

}  // namespace apo::demons
