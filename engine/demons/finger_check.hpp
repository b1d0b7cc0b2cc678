// Collision checks of the gripper's fingers against the environment with FCL: each finger is a box
// (FingerGeometry: depth along the closing direction, width across, length along the approach) whose
// inner face is the pad touching the object; its tip reaches half a finger depth beyond the grasp point
// along the approach, the rest of its length lies back towards the gripper.
// A suction grasp's cup and stem are one cylinder (check_cup). The environment objects are triangle meshes
// (FCL bounding-volume hierarchies, built once per polyhedron).
#pragma once

#include <Eigen/Geometry>
#include <array>
#include <limits>
#include <memory>
#include <span>
#include <string>

#include "engine/demons/grasp.hpp"
#include "engine/demons/parameters.hpp"
#include "engine/geometry/polyhedron.hpp"

namespace apo::demons {

/// An environment object for the finger check.
struct Obstacle {
  std::string name;
  std::shared_ptr<const geometry::Polyhedron> polyhedron;
  Eigen::Isometry3d X_WB = Eigen::Isometry3d::Identity();
};

/// The finger boxes' poses in the grasp frame G and their size (x along closing, y across, z along
/// the approach).
struct FingerBoxes {
  std::array<Eigen::Isometry3d, 2> X_GF;
  Eigen::Vector3d size;
};
FingerBoxes finger_boxes(const Grasp& grasp, const FingerGeometry& fingers);

/// The outcome of one check.
struct FingerClearance {
  bool collides = false;  ///< A finger touches or enters an obstacle.
  /// The smallest distance (m) from a finger to an obstacle, capped at `cap` (obstacles farther away by
  /// bounding box are not measured); 0 when colliding.
  double distance = std::numeric_limits<double>::infinity();
  std::string obstacle;  ///< The nearest (or colliding) obstacle, "" when none is near.
  /// When colliding, how deep (m) the shape enters `obstacle`: the largest penetration depth of FCL's
  /// contacts (each against one of the obstacle's triangles); 0 otherwise.
  double depth = 0.0;
};

/// Checks the fingers of `grasp` with the object (body B) at X_WB against `obstacles`. Distances above `cap`
/// metres are reported as `cap`; a cap of 0 checks collision only (no distance is measured), the cheap
/// check of a replay's every motion step.
FingerClearance check_fingers(const Grasp& grasp, const FingerGeometry& fingers,
                              const Eigen::Isometry3d& X_WB, std::span<const Obstacle> obstacles,
                              double cap = 0.05);

/// The suction cup's lip (m): the cylinder of check_cup() starts this far above the face, so that the cup
/// sealing on a face flush with a neighbour's is no collision.
inline constexpr double kCupLip = 0.001;

/// Checks the cup and stem of suction grasp `grasp` (a cylinder of the cup's radius and the stem's length
/// on the approach axis, from kCupLip above the face back towards the robot) with the object at X_WB
/// against `obstacles`, as check_fingers() does.
FingerClearance check_cup(const Grasp& grasp, const SuctionCup& cup, const Eigen::Isometry3d& X_WB,
                          std::span<const Obstacle> obstacles, double cap = 0.05);

/// Checks the polyhedron `body` itself (a held part) at X_WB against `obstacles`, as check_fingers() does,
/// through the same cached FCL hierarchy as the obstacles'. Touching faces count as collision: the
/// tolerant check of a part that may touch is geometry::penetrates().
FingerClearance check_body(const std::shared_ptr<const geometry::Polyhedron>& body,
                           const Eigen::Isometry3d& X_WB, std::span<const Obstacle> obstacles,
                           double cap = 0.05);

/// check_fingers() or check_cup() by the kind of `gripper`.
FingerClearance check_gripper(const Grasp& grasp, const Gripper& gripper, const Eigen::Isometry3d& X_WB,
                              std::span<const Obstacle> obstacles, double cap = 0.05);

/// What of a gripper of `kind` check_gripper() finds colliding, as messages name it: "a finger" or "the
/// suction cup".
inline const char* colliding_part(recognition::GripperKind kind) {
  return kind == recognition::GripperKind::kSuction ? "the suction cup" : "a finger";
}

}  // namespace apo::demons
