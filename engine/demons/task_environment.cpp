#include "engine/demons/task_environment.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <stdexcept>

#include "engine/core/demand.hpp"
#include "engine/core/input_error.hpp"
#include "engine/core/number_text.hpp"
#include "engine/demons/suction.hpp"
#include "engine/frames/frame_loader.hpp"
#include "engine/geometry/angle.hpp"
#include "engine/recognition/task_recognition.hpp"
#include "engine/world/placed_environment.hpp"

namespace apo::demons {

using geometry::Relation;

namespace {}  // namespace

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

bool ObservedTask::has_pickup() const {
  if (!manipulated.appeared) return true;
  return warehouse != nullptr && warehouse->find(manipulated.name) != nullptr;
}

ObservedTask observe_task(const world::World& pre, const world::World& post, const world::World* warehouse,
                          const recognition::ProcedureGraph& graph, const PlanningParameters& parameters) {
  // The one recognition, with the planning tolerances.
  recognition::RecognitionOptions options;
  options.contact = parameters.contact;
  options.pose = parameters.pose_change;
  options.sweep.contact = parameters.contact;
  return observed_task(recognition::recognize(pre, post, graph, options), pre, post, warehouse);
}

ObservedTask observed_task(recognition::Recognition r, const world::World& pre, const world::World& post,
                           const world::World* warehouse) {
  ObservedTask task;
  task.pre = &pre;
  task.post = &post;
  task.warehouse = warehouse;
  task.manipulated = r.manipulated;
  task.before = r.before;
  task.after = r.after;
  task.explanation = r.explanation;
  task.notes = std::move(r.notes);
  switch (r.status) {
    case recognition::RecognitionStatus::kRecognized:
      break;
    case recognition::RecognitionStatus::kNoManipulatedObject:
    case recognition::RecognitionStatus::kSeveralManipulatedObjects:
    case recognition::RecognitionStatus::kObjectRemoved:
      task.status = ObservedStatus::kNoManipulated;
      return task;
    case recognition::RecognitionStatus::kInterpenetrating:
      task.status = ObservedStatus::kInterpenetrating;
      return task;
    case recognition::RecognitionStatus::kNoTaskModel:
      task.status = ObservedStatus::kNoPath;
      return task;
  }
  // Where it is picked up must be known.
  const world::WorldObject& object = task.object();
  if (task.manipulated.appeared && warehouse != nullptr && warehouse->find(object.name) == nullptr) {
    throw InputError(object.where, "object " + object.name + " appears in " + post.file.filename().string() +
                                       " but the warehouse world " + warehouse->file.filename().string() +
                                       " has no object of that name (where it waits before it is used)");
  }
  // A part already on the work table whose path starts in contact is grasped where it is.
  const Relation start = r.tasks.front().start;
  if (start != Relation::S) {
    // A part that appeared has relation S before, and recognition starts its path there.
    APO_DEMAND(!task.manipulated.appeared, "recognition gave a path from relation " +
                                               geometry::relation_name(start) + " for " + object.name +
                                               ", which appeared (its relation before is S)");
    task.in_place = true;
    task.notes.push_back(object.name + " starts in relation " + geometry::relation_name(start) + " in " +
                         pre.file.filename().string() +
                         " and the path starts there: picked up in place, no detach and no transport");
  }
  task.path = std::move(r.path);
  return task;
}

ObservedPoseCorrection correct_part_pose(const geometry::PlacedPolyhedron& part,
                                         std::span<const geometry::PlacedPolyhedron> environment,
                                         const std::vector<geometry::ContactPair>& pairs, double threshold) {
  ObservedPoseCorrection out;
  out.X_WB_observed = part.X_WB;
  out.X_WB = part.X_WB;
  out.pairs = pairs.size();
  out.correction = geometry::correct_pose(part, environment, pairs);
  // Applied only above the files' own precision.
  if (out.correction.max_residual_before < threshold) return out;
  out.applied = true;
  out.X_WB = out.correction.X_WB;
  out.moved = (out.X_WB.translation() - out.X_WB_observed.translation()).norm();
  out.turned = Eigen::AngleAxisd(out.X_WB.linear() * out.X_WB_observed.linear().transpose()).angle();
  return out;
}

ObservedPoseCorrection correct_observed_pose(const ObservedTask& task, const PlanningParameters& parameters) {
  const world::WorldObject& object = task.object();
  // The environment as recognition placed it: every other post-world object, in order.
  const world::PlacedEnvironment environment = world::placed_environment(*task.post, object.name);
  return correct_part_pose({object.polyhedron.get(), object.X_WB}, environment.placed,
                           task.path.stages.front().contacts, parameters.correction_threshold);
}

std::string ObservedPoseCorrection::sentence(const std::string& object) const {
  const std::string residuals =
      "largest residual " + core::formatted(correction.max_residual_before * 1000, "%.4f") + " before, " +
      core::formatted(correction.max_residual_after * 1000, "%.6f") + " after (mm or mrad)";
  if (!applied) {
    return "Part II correction of " + object + ": none, its " + std::to_string(pairs) +
           " contact pair(s) are coplanar within the threshold (" + residuals + ")";
  }
  const Eigen::Vector3d dp = X_WB.translation() - X_WB_observed.translation();
  return "Part II correction of " + object + " from " + std::to_string(pairs) + " contact pair(s): moved " +
         core::formatted(moved * 1000, "%.3f") + " mm (" + core::formatted(dp.x() * 1000, "%.3f") + ", " +
         core::formatted(dp.y() * 1000, "%.3f") + ", " + core::formatted(dp.z() * 1000, "%.3f") +
         "), turned " + core::formatted(geometry::degrees(turned), "%.3f") + " deg; constrained DOF " +
         std::to_string(correction.rotation_dof) + " rotation + " +
         std::to_string(correction.translation_dof) + " translation; " + residuals +
         (correction.status == geometry::PoseCorrectionStatus::kInconsistent
              ? "; the contacts are inconsistent, least-squares compromise"
              : "");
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
    // Each grasp read at its own place in the object frame.
    for (std::size_t i = 0; i < object.grasps.size(); ++i) {
      const SourceLocation& list = object.grasps_where;
      try {
        out.push_back(grasp_from_value(
            object.grasps[i], list.file.empty() ? list : frames::locate_within(list, {std::to_string(i)})));
      } catch (const InputError& e) {
        throw e.with_context("in grasp " + std::to_string(i + 1) + " of object " + object.name + " (model " +
                             object.model + ")");
      }
    }
  }
  if (out.empty() && object.model.empty()) out = synthesise_grasps(*object.polyhedron, fingers);
  return out;
}

GripperCandidates gripper_candidates(const world::WorldObject& object,
                                     const std::vector<std::string>& grippers,
                                     const PlanningParameters& parameters) {
  GripperCandidates out;
  for (const std::string& name : grippers) {
    const Gripper* gripper = parameters.gripper(name);
    APO_DEMAND(gripper != nullptr,
               "object_grippers gave gripper " + name + ", which the parameters do not have");
    std::vector<Grasp> grasps;
    std::string why_none = "no candidate grasp";
    if (gripper->kind == recognition::GripperKind::kSuction) {
      SuctionCandidates suction = suction_grasps(*object.polyhedron, *gripper);
      grasps = std::move(suction.grasps);
      why_none = suction.why_none;
    } else {
      grasps = candidate_grasps(object, gripper->fingers);
      for (Grasp& g : grasps) g.gripper = gripper->name;
    }
    if (grasps.empty()) out.without.push_back({gripper->name, why_none});
    out.grasps.insert(out.grasps.end(), grasps.begin(), grasps.end());
  }
  return out;
}

GraspChoice choose_grasp(const ObservedTask& task, const std::vector<Grasp>& candidates,
                         const Eigen::Vector3d& approach_W, const PlanningParameters& parameters,
                         const std::vector<GripperWithout>& without) {
  GraspChoice choice;
  const world::WorldObject& object = task.object();
  const std::vector<Obstacle> post_obstacles = obstacles_of(*task.post, object.name);
  const bool pickup = task.has_pickup();
  const std::vector<Obstacle> pickup_obstacles =
      pickup ? obstacles_of(task.pickup_world(), object.name) : std::vector<Obstacle>{};
  const Eigen::Isometry3d X_WB_pickup = pickup ? task.pickup_object().X_WB : Eigen::Isometry3d::Identity();
  const Eigen::Vector3d c_B = centre_of_mass(*object.polyhedron);
  const double radius = std::max(1e-6, 0.5 * object.polyhedron->box_B.diagonal().norm());
  const Eigen::Vector3d motion_W = -approach_W.normalized();
  const GraspEvaluation* best = nullptr;
  for (const Grasp& g : candidates) {
    GraspEvaluation e;
    e.grasp = g;
    const Gripper* gripper = parameters.gripper(g.gripper);
    APO_DEMAND(gripper != nullptr && gripper->kind == g.kind,
               "grasp " + g.name + " names gripper " + g.gripper + ", which the parameters do not have");
    const bool suction = gripper->kind == recognition::GripperKind::kSuction;
    const char* part = colliding_part(gripper->kind);
    // The gripper must open that wide.
    const FingerGeometry& fingers = gripper->fingers;
    if (!suction && (g.width < fingers.min_opening || g.width > fingers.max_opening)) {
      e.why = "width " + core::formatted(g.width, "%.3f") + " m outside the gripper's opening [" +
              core::formatted(fingers.min_opening, "%.3f") + ", " +
              core::formatted(fingers.max_opening, "%.3f") + "] m";
      choice.evaluations.push_back(std::move(e));
      continue;
    }
    // The fingers or the cup at every goal of the path and at the pick-up pose.
    double clearance = 0.05;
    std::string collision;
    for (std::size_t i = 0; i < task.task_count() && collision.empty(); ++i) {
      const FingerClearance f = check_gripper(g, *gripper, task.end_stage(i).X_WB, post_obstacles);
      if (f.collides)
        collision = std::string(part) + " collides with " + f.obstacle + " at the goal of " +
                    task.path.arcs[i]->task_model;
      clearance = std::min(clearance, f.distance);
    }
    if (collision.empty() && pickup) {
      const FingerClearance f = check_gripper(g, *gripper, X_WB_pickup, pickup_obstacles);
      if (f.collides)
        collision = std::string(part) + " collides with " + f.obstacle + " at the pick-up pose" +
                    (task.in_place ? " in place (pre world)" : "");
      clearance = std::min(clearance, f.distance);
    }
    // Picked up among the work table's objects, the gripper must also come in: its last
    // approach-distance along its approach to the grasp, in 2 mm steps, collision only.
    if (collision.empty() && task.in_place) {
      const Eigen::Vector3d a_W = (X_WB_pickup.linear() * g.approach_B).normalized();
      const double length = parameters.approach_distance;
      const int steps = std::max(1, static_cast<int>(std::ceil(length / 0.002)));
      for (int s = 1; s <= steps && collision.empty(); ++s) {
        const double back = length * s / steps;
        const FingerClearance f = check_gripper(g, *gripper, Eigen::Translation3d(-a_W * back) * X_WB_pickup,
                                                pickup_obstacles, 0.0);
        if (f.collides)
          collision = std::string(part) + " collides with " + f.obstacle +
                      " on its approach to the pick-up in place, " + core::formatted(back * 1000, "%.0f") +
                      " mm before the grasp";
      }
    }
    if (!collision.empty()) {
      e.why = collision;
      choice.evaluations.push_back(std::move(e));
      continue;
    }
    // The evaluation function.
    e.feasible = true;
    e.clearance = clearance;
    e.alignment = (object.X_WB.linear() * g.approach_B).dot(motion_W);
    e.centring = 1.0 - std::min(1.0, (g.p_BG - c_B).norm() / radius);
    e.score = 0.5 * e.alignment + 0.3 * std::min(1.0, clearance / 0.02) + 0.2 * e.centring;
    e.why = "score " + core::formatted(e.score, "%.3f") + " = 0.5*alignment " +
            core::formatted(e.alignment, "%.3f") + " + 0.3*clearance " +
            core::formatted(std::min(1.0, clearance / 0.02), "%.3f") + " (" +
            core::formatted(clearance * 1000, "%.1f") + " mm) + 0.2*centring " +
            core::formatted(e.centring, "%.3f");
    choice.evaluations.push_back(std::move(e));
  }
  // The grippers in the order of the candidates (the object frame's preference): the first with a
  // feasible candidate holds the object; the best of its candidates is chosen.
  std::vector<std::string> grippers;
  for (const Grasp& g : candidates) {
    if (std::find(grippers.begin(), grippers.end(), g.gripper) == grippers.end())
      grippers.push_back(g.gripper);
  }
  std::string holder;
  for (const std::string& name : grippers) {
    const bool holds =
        std::any_of(choice.evaluations.begin(), choice.evaluations.end(),
                    [&](const GraspEvaluation& e) { return e.feasible && e.grasp.gripper == name; });
    if (holds) {
      holder = name;
      break;
    }
  }
  std::vector<std::optional<double>> scores;
  for (const GraspEvaluation& e : choice.evaluations)
    scores.push_back(e.feasible && e.grasp.gripper == holder ? std::optional(e.score) : std::nullopt);
  const BestGrasp chosen = best_grasp(scores);
  if (chosen.best >= 0) best = &choice.evaluations[static_cast<std::size_t>(chosen.best)];
  choice.tied = chosen.tied;
  if (best == nullptr) {
    choice.explanation = "no grasp of " + object.name + " is feasible";
    // One gripper: its candidates as before grippers were frames; several: each gripper's reasons.
    const bool one = grippers.size() + without.size() <= 1;
    auto reasons = [&](const std::string& name) {
      std::size_t count = 0;
      std::string out;
      for (const GraspEvaluation& e : choice.evaluations) {
        if (e.grasp.gripper != name) continue;
        ++count;
        out += "; " + e.grasp.name + ": " + e.why;
      }
      return std::to_string(count) + " candidate(s)" + out;
    };
    if (one && without.empty()) {
      choice.explanation +=
          " (" + (grippers.empty() ? std::string("0 candidate(s)") : reasons(grippers.front())) + ")";
    } else {
      std::string groups;
      for (const std::string& name : grippers)
        groups += std::string(groups.empty() ? "" : "; ") + "with " + name + " (" + reasons(name) + ")";
      for (const GripperWithout& w : without)
        groups += std::string(groups.empty() ? "" : "; ") + "with " + w.gripper + " (" + w.why + ")";
      choice.explanation += ": " + groups;
    }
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
