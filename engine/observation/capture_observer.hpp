// Observing a whole capture (section IV of the paper): the range images taken in the still periods, one
// before the first task and one after each task, are observed pair by pair (observer.hpp) with the parts
// of the warehouse not yet placed as the candidates, and the initial pose estimates that would put the
// part inside the environment set aside. The environment carries over from world model to
// world model; the identified part joins it at its fitted pose under its warehouse name. Of the poses
// that the part's symmetries make indistinguishable (model_symmetry.hpp), the one nearest to its
// orientation in the warehouse is taken. Then Part II's correction (geometry::correct_pose) makes the
// part's contacts with the environment exact: its contact face pairs, found with tolerances widened to
// the sensor's noise, are made coplanar by changing only the degrees of freedom they constrain. A part
// whose fit penetrates the environment or has no contact within the noise (seen by few points, its
// fit less sure than the noise says) has its contacts looked for within the fit's own uncertainty (from
// the information of its points), and that correction is kept when it penetrates nothing and the points
// allow it (inside their 99% ellipsoid). After the hand has left, a part rests: of the fits nearly as
// good as the best, one supported by the environment is preferred (physical_support.hpp), and the
// directions the points leave uncertain are reported, with whether the contacts fixed them.
#pragma once

#include <string>
#include <vector>

#include "engine/core/progress.hpp"
#include "engine/geometry/angle.hpp"
#include "engine/geometry/contact.hpp"
#include "engine/observation/observer.hpp"
#include "engine/world/world.hpp"

namespace apo::observation {

/// A direction of the part's pose that its points leave uncertain (a bar sliding in its channel with
/// its ends hidden): the standard deviation of the fit along it, from the points' information.
struct UncertainDirection {
  bool rotation = false;  ///< A turn about axis_W, else a translation along it.
  Eigen::Vector3d axis_W = Eigen::Vector3d::UnitX();
  double sd = 0.0;  ///< Metres, or radians for a turn.
  /// Whether the contacts that Part II's correction made exact constrain it (the correction fixed it).
  bool fixed = false;
};

/// One observed task.
struct ObservedTask {
  TaskObservation observation;  ///< What observe_task saw (its X_WB is the raw fit).
  std::string object;           ///< The warehouse name of the part placed ("" when not identified).
  /// The part's pose in the world: the fit, turned by the model symmetry nearest to the warehouse's
  /// orientation of the part.
  Eigen::Isometry3d X_WB = Eigen::Isometry3d::Identity();
  int symmetries = 1;  ///< The order of the part's rotational symmetry group (1: none but the identity).
  /// The pose before Part II's correction (the symmetric fit); X_WB is the corrected one.
  Eigen::Isometry3d X_WB_fit = Eigen::Isometry3d::Identity();
  int contacts = 0;         ///< Contact face pairs found with the environment.
  int constrained_dof = 0;  ///< Degrees of freedom the correction fixed (0 when not corrected).
  bool corrected = false;   ///< Whether the correction was applied (contacts found, consistent).
  /// Whether its contacts were found only within the fit's own uncertainty (a part seen by few points
  /// fits less surely than the sensor's noise says): see observe_capture().
  bool widened = false;
  /// The contact directions (environment faces' outward normals, W) of the pairs Part II corrected.
  std::vector<Eigen::Vector3d> contact_normals_W;
  /// The directions whose standard deviation exceeds the options' thresholds, most uncertain first.
  std::vector<UncertainDirection> uncertain;
};

/// Settings of a capture's observation.
struct CaptureObserverOptions {
  /// For each task; task.depth_noise_m and task.depth_noise_at_1m_m are the sensor's noise, taken at
  /// each task's new points' depth (TaskObservation::depth_noise_m) by every tolerance below.
  ObserverOptions task;
  bool correct = true;   ///< Apply Part II's correction to each placed part.
  /// Contact tolerances of the correction (those of kb/parameters.yaml); the distance is widened to
  /// `noise_factor` times the depth noise and the angle to `min_angle_rad` at least.
  geometry::ContactTolerances contact;
  double noise_factor = 3.0;
  /// Pose estimates refined by the short ICP that penetrate the environment deeper than this (or five
  /// times the depth noise) are set aside (pose_fit.hpp, PoseFitOptions::admissible): an estimate may be
  /// off by that much, a part cannot be inside another.
  double admissible_depth_m = 0.005;
  double min_angle_rad = geometry::radians(3.0);
  /// Prefer fits that rest on the environment (physical_support.hpp, PoseFitOptions::supported).
  bool prefer_supported = true;
  /// A translation (metres) or turn (radians) of the fit whose standard deviation exceeds these is
  /// reported as uncertain (ObservedTask::uncertain).
  double uncertain_translation_m = 0.002;
  double uncertain_rotation_rad = geometry::radians(2.0);
};

/// The outcome of observing a capture.
struct CaptureObservation {
  /// The status of the last task observed: kObserved when every task was (`worlds` has one more entry
  /// than `tasks`), else that of task `failed_task` (no change, or a part no remaining candidate fits),
  /// with which `tasks` ends. Named by status_name(TaskObservation::Status).
  using Status = TaskObservation::Status;
  Status status = Status::kObserved;
  int failed_task = -1;              ///< 0-based index of the task that failed, or -1.
  std::vector<world::World> worlds;  ///< The initial world, then the world after each observed task.
  std::vector<ObservedTask> tasks;   ///< In order; the last one is the failed one when status fails.
};

/// The indices of the warehouse's objects that may be placed: those not in `initial` and not
/// supporting another warehouse object (the warehouse's table, on which the parts wait, is no part).
/// Support: the other object's lowest point within 1 mm of this one's highest, over its footprint
/// (axis-aligned boxes in the world).
std::vector<int> candidate_parts(const world::World& warehouse, const world::World& initial);

/// Observes every task of a capture: `range_images` (metres, from `camera`) in time order, the first
/// before the first task. World models are named "<name>/after-<part>". Throws InputError (message
/// starting with "range image K", no file named) when an image has not the camera's size or no return
/// at all, and when fewer than two images are given; a task with no change or an unidentified part is a
/// status. `progress` hears of each task observed ("tasks observed").
CaptureObservation observe_capture(const Camera& camera, const std::vector<RangeImage>& range_images,
                                   const world::World& warehouse, const world::World& initial,
                                   const std::string& name, const CaptureObserverOptions& options = {},
                                   const core::Progress& progress = {});

}  // namespace apo::observation
