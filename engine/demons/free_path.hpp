// A collision-free path of a held part and its gripper through a world: the transport (S-to-S) from the
// departure above the warehouse to the entry configuration of the first assembly task.
//
// A pose of the part is valid when neither the part (at that pose) nor the gripper shapes of its grasp
// (finger_check.hpp) enter any other object of the world. First the paper's safe-height path (up to the
// safe height, across, down: the polyline of today's transport) is checked densely, every 2 mm and 2
// degrees as `apo replay` steps its moves: the part may touch but not enter an object by more than the
// contact tolerance (geometry::penetrates), the gripper may touch nothing (check_gripper). When it is free
// it is the answer, unchanged, and no sampling planner runs (the paper's examples cost what they did).
//
// Otherwise a path is planned with OMPL's RRTConnect, then shortcut and smoothed (PathSimplifier), then
// checked densely again as above. The planned poses keep a clearance (`planner-clearance`) from every
// object, part and gripper, measured by FCL distance on the same cached hierarchies as the finger check.
// The ends of a transport lie in near-contact by design (1 cm over the warehouse table, 3 cm out of a
// hole), so the planner starts and ends at the nearest clear poses on two straight legs: up from the
// departure (`leave_W`, straight up; up to the safe height when that leg is free, as the paper's path
// rises, so that the planned part starts in free space) and out of the entry along the first assembly task's
// approach direction (`arrive_W`, which its demon computed: the insertion axis of a tilted jig), checked
// with the tolerance only. Where the entry lacks the clearance (a peg still in a jig's collar), the part
// thus arrives along that task's own direction.
//
// The planning space is R^3 x [0, 1]: the part's position, and how far its orientation has turned along
// the one rotation (slerp) from the departure's orientation to the entry's. Why not all of SE(3): the part
// must turn by exactly that rotation, and a sampler of every orientation makes paths that flip the part
// (and the gripper under it) for nothing, which shortcutting does not always undo; one degree of rotation
// instead of three is also a smaller space to search. The fourth coordinate is stored scaled by the
// rotation angle times the part's radius, so that the metric counts the turn as the distance its far end
// moves. The bounds are the bounding box of the world's objects and both ends, 0.1 m wider on each side.
//
// Deterministic for a seed: every random source (the state sampler, the path simplifier) is seeded
// locally from `seed` (ompl::RNG::setLocalSeed), nearest neighbours are found by linear search (OMPL's
// default structure has a random source of its own), and the planner runs on one thread. OMPL's
// process-wide ompl::RNG::setSeed is not used: it takes effect only before the first random generator of
// the process, so a second plan in one process (a test, a demonstration of several parts) would not
// repeat. The search ends after `sample_budget` iterations of the planner (each one sample and the
// extension of both trees towards it) or after `time_budget` seconds, whichever comes first. The sample
// budget is what normally ends a search that finds nothing, so that the answer is the same on a fast
// machine, a loaded one or under a sanitizer; the time budget is the user's cap on the wait, and a search
// it ends can stop at a different iteration from run to run.
#pragma once

#include <Eigen/Geometry>
#include <memory>
#include <string>
#include <vector>

#include "engine/demons/finger_check.hpp"
#include "engine/demons/grasp.hpp"
#include "engine/geometry/polyhedron.hpp"

namespace apo::demons {

/// What to find a path for.
struct FreePathRequest {
  std::shared_ptr<const geometry::Polyhedron> part;
  std::string part_name;
  /// The grasp holding the part and its gripper (nullptr: the part alone is checked).
  Grasp grasp;
  const Gripper* gripper = nullptr;
  /// Every other object of the world.
  std::vector<Obstacle> obstacles;
  Eigen::Isometry3d X_W_from = Eigen::Isometry3d::Identity();  ///< The departure.
  Eigen::Isometry3d X_W_to = Eigen::Isometry3d::Identity();    ///< The entry of the first assembly task.
  Eigen::Vector3d leave_W = Eigen::Vector3d::UnitZ();          ///< Unit direction out of the departure.
  Eigen::Vector3d arrive_W = Eigen::Vector3d::UnitZ();         ///< Unit direction from the entry back out.
  double safe_height = 0.30;         ///< The paper's free-space height (m above z = 0).
  double contact_tolerance = 0.001;  ///< The part may touch an object within this (m).
  double clearance = 0.003;          ///< The planned poses keep this (m) from every object.
  unsigned sample_budget = 1000;     ///< Planner iterations it may take at most.
  double time_budget = 5.0;          ///< Seconds the planner may search at most.
  unsigned seed = 1;
};

/// The answer.
struct FreePath {
  bool found = false;
  /// True when the safe-height path collided and the sampling planner made this one.
  bool planned = false;
  /// The intermediate poses of the part (X_W_from and X_W_to excluded).
  std::vector<Eigen::Isometry3d> via;
  /// When the safe-height path collided: what it hit ("bar enters jig by 1.1 mm after 298.6 mm").
  std::string safe_height_collision;
  /// Not found: the object that blocks (the last colliding pose's), and a clause saying how it blocks
  /// ("blocked by wall3 (the last pose tried collides with it; none found within ...)").
  std::string blocked_by;
  std::string why;
  double planning_seconds = 0.0;  ///< Time in the sampling planner (0 when it did not run).
};

/// The safe-height polyline's intermediate poses: `from` raised to `height`, then `to` raised to `height`
/// (never lowered, orientation kept).
std::vector<Eigen::Isometry3d> safe_height_via(const Eigen::Isometry3d& from, const Eigen::Isometry3d& to,
                                               double height);

/// The collision-free path of `request` (see above). Not found: `blocked_by` and `why`.
FreePath free_path(const FreePathRequest& request);

/// Whether the polyline from -> via... -> to, checked every 2 mm and 2 degrees, keeps the part out of
/// every object (beyond the contact tolerance) and the gripper off every object; `what` says the first
/// collision ("<part> enters <object> by D mm after L mm of the motion", "a finger collides with <object>
/// ...") and `object` names what it hit.
bool polyline_clear(const FreePathRequest& request, const std::vector<Eigen::Isometry3d>& via,
                    std::string* what = nullptr, std::string* object = nullptr);

}  // namespace apo::demons
