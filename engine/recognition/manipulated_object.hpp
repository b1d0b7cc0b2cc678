// The manipulated object of one observed task (section IV): the object that appeared between the pre and
// the post world model, or whose pose changed beyond a tolerance. None, several, or an object that
// disappeared are expected non-answers, reported as a status with a sentence that names the objects.
#pragma once

#include <Eigen/Geometry>
#include <span>
#include <string>
#include <vector>

#include "engine/geometry/angle.hpp"

namespace apo::recognition {

/// An object as recognition compares it between two world models.
struct ObjectState {
  std::string name;
  /// What the object is (an object frame's name or a mesh file's path); a different model is a different
  /// object. Two paths of the same file (the same file reached from different folders) are one model.
  std::string model;
  Eigen::Isometry3d X_WB = Eigen::Isometry3d::Identity();
};

/// How far an object may move between two observations and still count as unmoved.
struct PoseChangeTolerance {
  double position = 1e-3;                 ///< Metres.
  double angle = geometry::radians(1.0);  ///< Radians.
};

enum class ManipulatedStatus {
  kFound,        ///< Exactly one object appeared or moved: `name`.
  kNone,         ///< Nothing appeared, moved or disappeared.
  kSeveral,      ///< More than one object appeared or moved: `changed` names them.
  kDisappeared,  ///< An object of the pre world is missing from the post world: `disappeared`.
};

struct ManipulatedObject {
  ManipulatedStatus status = ManipulatedStatus::kNone;
  std::string name;       ///< The manipulated object (kFound).
  bool appeared = false;  ///< True when it is new (or another model) in the post world, false when it moved.
  /// Every object that appeared or moved, with why, in post-world order ("stick1 appeared").
  std::vector<std::string> changed;
  std::vector<std::string> reasons;  ///< One per entry of `changed`.
  std::vector<std::string> disappeared;
  /// A sentence saying what was found (for every status).
  std::string explanation;
};

/// The translation (m) and rotation angle (rad) between two poses.
struct PoseChange {
  double position = 0.0;
  double angle = 0.0;
};
PoseChange pose_change(const Eigen::Isometry3d& X_WA, const Eigen::Isometry3d& X_WB);

/// Compares the pre and post world models by object name.
ManipulatedObject find_manipulated_object(std::span<const ObjectState> pre, std::span<const ObjectState> post,
                                          const PoseChangeTolerance& tolerance = {});

}  // namespace apo::recognition
