// The run environment of the assembly demons: one observed task (pre, post and warehouse world models,
// the manipulated object, the path through the procedure graph that recognition found with the object's
// configuration at every relation of it), the planning parameters, and the instances made for it. The
// frame engine hands it to every demon (WorkingState::set_environment, as a TaskEnvironment*).
//
//   ObservedTask task = observe_task(pre, post, &warehouse, graph, parameters);  // recognition
//   TaskEnvironment env{&task, &parameters};
//   InstantiationResult r = instantiate_task(state, env);                          // instantiation.hpp
#pragma once

#include <Eigen/Geometry>
#include <optional>
#include <span>
#include <string>
#include <vector>

#include "engine/demons/finger_check.hpp"
#include "engine/demons/grasp.hpp"
#include "engine/demons/parameters.hpp"
#include "engine/frames/working_state.hpp"
#include "engine/geometry/pose_correction.hpp"
#include "engine/recognition/disassembly_path.hpp"
#include "engine/recognition/manipulated_object.hpp"
#include "engine/recognition/procedure_graph.hpp"
#include "engine/recognition/task_recognition.hpp"
#include "engine/world/world.hpp"

namespace apo::demons {

/// Whether recognition found a task to instantiate.
enum class ObservedStatus {
  kFound,             ///< One manipulated object and a path of task models into its relation.
  kNoManipulated,     ///< No object, several, or one that disappeared (an expected non-answer).
  kNoPath,            ///< No chain of task models achieves the observed transition.
  kInterpenetrating,  ///< The manipulated object interpenetrates the environment (before or after).
};

/// One observed task: what recognition says about a pair of consecutive world models.
struct ObservedTask {
  ObservedStatus status = ObservedStatus::kFound;
  std::string explanation;  ///< A sentence for every status.
  const world::World* pre = nullptr;
  const world::World* post = nullptr;
  const world::World* warehouse = nullptr;  ///< Where new parts wait (may be null: then none may appear).
  recognition::ManipulatedObject manipulated;
  geometry::Relation before = geometry::Relation::S;  ///< Relation of the object in the pre world.
  geometry::Relation after = geometry::Relation::S;   ///< Observed relation in the post world.
  recognition::DisassemblyPath path;                  ///< stages[0] is the post configuration.
  std::vector<std::string> notes;                     ///< Recognition's reasoning, line by line.
  /// True when the object was already in the pre world and the path starts in its relation there, not
  /// in S (it slid while in contact): it is grasped where it is, without detach and transport, and the
  /// first task starts at its pre-world pose.
  bool in_place = false;
  /// True when the pickup pose is known: the object moved, or it appeared and the warehouse holds it.
  bool has_pickup() const;

  /// The manipulated object in the post world (kFound).
  const world::WorldObject& object() const;
  /// Where the object is picked up: its warehouse pose when it appeared, its pre-world pose when it moved.
  const world::World& pickup_world() const;
  const world::WorldObject& pickup_object() const;
  /// Number of assembly tasks (arcs of the path).
  std::size_t task_count() const { return path.arcs.size(); }
  /// The stage where assembly task `i` (assembly order) starts, and the one where it ends.
  const recognition::DisassemblyStage& start_stage(std::size_t i) const;
  const recognition::DisassemblyStage& end_stage(std::size_t i) const;
};

/// Recognises the task between `pre` and `post` by recognition::recognize() (the same recognition as
/// `apo recognize`, tolerances from `parameters`): the manipulated object, its relations before and
/// after, and the path. A non-answer is a status with a sentence, never an exception: nothing or several
/// objects changed, interpenetrating objects, no task model. A path that starts in contact (not in S) of
/// an object of the pre world is picked up in place (`in_place`). Throws apo::InputError (at the object
/// in the post world file) when an object that appeared is missing from a given warehouse world.
ObservedTask observe_task(const world::World& pre, const world::World& post, const world::World* warehouse,
                          const recognition::ProcedureGraph& graph, const PlanningParameters& parameters);

/// The observed task of a recognition already made by recognition::recognize() on `pre` and `post`
/// (what observe_task() does after recognising); the same statuses and exceptions.
ObservedTask observed_task(recognition::Recognition recognition, const world::World& pre,
                           const world::World& post, const world::World* warehouse);

/// The obstacles of a world: every object but `except`.
std::vector<Obstacle> obstacles_of(const world::World& world, const std::string& except);

/// A fitting gripper that has no candidate on an object at all, and why.
struct GripperWithout {
  std::string gripper;
  std::string why;
};

/// A grasp candidate as evaluated by choose_grasp().
struct GraspEvaluation {
  Grasp grasp;
  bool feasible = false;
  std::string why;         ///< Why infeasible, or the terms of the score.
  double score = 0.0;      ///< The evaluation function (higher is better), 0 for infeasible ones.
  double alignment = 0.0;  ///< Gripper approach . object's final motion direction, in [-1, 1].
  double clearance = 0.0;  ///< Smallest finger clearance over the checked poses (m), capped at 0.05.
  double centring = 0.0;   ///< 1 - distance of the grasp point from the centre of mass / object radius.
};

/// The grasp chosen for an object, with the evaluation of every candidate.
struct GraspChoice {
  bool found = false;
  Grasp grasp;
  std::vector<GraspEvaluation> evaluations;
  std::vector<std::size_t> tied;  ///< Indices in `evaluations` of the best score's candidates (best_grasp).
  std::string explanation;
};

/// The grasp evaluation function. Each candidate is checked with its own gripper (`grasp.gripper`, one of
/// `parameters.grippers`). A candidate is infeasible when its width is outside a parallel jaw's opening or
/// a finger, or the suction cup and its stem, collides (FCL) with the environment at any of the goal
/// configurations of the path (post world) or at the pick-up pose (the warehouse, or the pre world for a
/// part already there, such as one picked up in place; not checked when it is unknown, as for
/// `apo recognize`, which has no warehouse), or, for a part picked up in place, anywhere along the last
/// `parameters.approach_distance` of its approach to the grasp there (2 mm steps). A feasible one scores
///   0.5 * alignment + 0.3 * min(1, clearance / 0.02 m) + 0.2 * centring
/// where alignment is the cosine between the gripper's approach at the final goal and the object's
/// final motion (the opposite of the last task's approach direction `approach_W`), so that the gripper
/// pushes from behind; ties (best_grasp) go to the first candidate in order. The candidates come grouped by
/// gripper in the object frame's order of preference: only the first gripper with a feasible candidate
/// competes. When none is feasible the sentence lists every candidate's reason; with more than one gripper
/// (candidates' or `without`'s), grouped by gripper, with the reason of each gripper in `without`.
GraspChoice choose_grasp(const ObservedTask& task, const std::vector<Grasp>& candidates,
                         const Eigen::Vector3d& approach_W, const PlanningParameters& parameters,
                         const std::vector<GripperWithout>& without = {});

/// The candidates of every gripper of `grippers` (names of `parameters.grippers`, in preference order)
/// on `object`: a parallel jaw's candidate_grasps(), a suction gripper's suction_grasps() (suction.hpp),
/// each naming its gripper, grouped by gripper in that order; the grippers left without one in `without`.
struct GripperCandidates {
  std::vector<Grasp> grasps;
  std::vector<GripperWithout> without;
};
GripperCandidates gripper_candidates(const world::WorldObject& object,
                                     const std::vector<std::string>& grippers,
                                     const PlanningParameters& parameters);

/// The candidate grasps of the manipulated object: its model's `grasps`, or for an object given by
/// `mesh:` without any, synthesise_grasps(). Throws std::invalid_argument for a malformed grasp.
std::vector<Grasp> candidate_grasps(const world::WorldObject& object, const FingerGeometry& fingers);

/// Part II's correction of an observed pose (what correct_part_pose() did).
struct ObservedPoseCorrection {
  bool applied = false;
  Eigen::Isometry3d X_WB_observed = Eigen::Isometry3d::Identity();
  Eigen::Isometry3d X_WB = Eigen::Isometry3d::Identity();  ///< The pose the goals use.
  geometry::PoseCorrection correction;
  double moved = 0.0;   ///< |translation change| (m).
  double turned = 0.0;  ///< Rotation angle of the change (rad).
  std::size_t pairs = 0;

  /// A sentence in mm and degrees: what was corrected, the constrained DOF, the residuals.
  std::string sentence(const std::string& object) const;
};

/// Part II's correction, the one policy for every observed pose: the contact face pairs `pairs` of
/// `part` (found by geometry::find_contacts() or recognition) with the placed `environment` made exactly
/// coplanar by geometry::correct_pose(), changing only the DOF they constrain. `applied` is false (X_WB
/// the observed pose) when every residual lies below `threshold` (the files' own precision). It runs
/// before the interpenetration check of the pose's user: observe_capture() on fitted poses, before the
/// world models reach recognition; correct_observed_pose() on the post world of a task.
ObservedPoseCorrection correct_part_pose(const geometry::PlacedPolyhedron& part,
                                         std::span<const geometry::PlacedPolyhedron> environment,
                                         const std::vector<geometry::ContactPair>& pairs, double threshold);

/// correct_part_pose() of the manipulated object of a kFound task in its post world: its contact pairs
/// of the path's post configuration with every other post-world object, at
/// `parameters.correction_threshold`.
ObservedPoseCorrection correct_observed_pose(const ObservedTask& task, const PlanningParameters& parameters);

/// The demons' view of one task being instantiated.
struct TaskEnvironment {
  const ObservedTask* task = nullptr;
  const PlanningParameters* parameters = nullptr;
  std::string pre_file, post_file, warehouse_file;  ///< Names of the world files, for the trace.
  /// The instances made for the task (instantiation.hpp fills them); no detach and no transport (0) for
  /// a task picked up in place.
  frames::InstanceId detach = 0, transport = 0;
  std::vector<frames::InstanceId> assembly;  ///< In assembly order.
  /// The grasp held from pick-up to goal, once select-grasp has chosen it.
  std::optional<GraspChoice> grasp;
  /// The post-world pose corrected (Part II), once a goal demon has asked for it.
  std::optional<ObservedPoseCorrection> correction;
  /// Set by a demon that found no answer (no feasible grasp): instantiation reports it as a non-answer.
  std::string no_answer;

  /// The index of `instance` in `assembly`, or -1.
  int assembly_index(frames::InstanceId instance) const;
};

}  // namespace apo::demons
