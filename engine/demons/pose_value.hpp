// Poses, directions and grasps as slot values of the frame engine (engine/frames/value.hpp): a pose is
// written {"position": [x, y, z], "quaternion": [w, x, y, z]} in metres, and read in the grammar of world
// files too (rpy in degrees instead of the quaternion: geometry::read_pose), a direction is [x, y, z]
// (unit), both in the world frame W. Numbers are rounded to 1e-9 (a nanometre) so that programs print the
// same on every machine.
#pragma once

#include <Eigen/Geometry>
#include <string>

#include "engine/core/input_error.hpp"
#include "engine/frames/value.hpp"

namespace apo::demons {

/// `x` rounded to 1e-9, with -0 made 0.
double rounded(double x);

/// The pose X_WB as a slot value.
frames::Value pose_to_value(const Eigen::Isometry3d& X_WB);

/// A pose slot value back to X_WB: {position, rpy} (degrees) or {position, quaternion}, read by
/// geometry::read_pose, the reader of world files' poses. Throws apo::InputError at `where` (where the value
/// is written), naming `what`, the key and the value seen, for a value that is not a pose: an unknown or
/// missing key, both rpy and quaternion, a list of the wrong length or with a non-number, a quaternion whose
/// norm is not within 1e-3 of 1.
Eigen::Isometry3d pose_from_value(const frames::Value& value, const std::string& what = "pose",
                                  const SourceLocation& where = {});

/// The direction d_W as a slot value (normalised first).
frames::Value direction_to_value(const Eigen::Vector3d& d_W);

/// A direction slot value back to a unit vector. Throws apo::InputError at `where` for a value that is not
/// three finite numbers of non-zero length.
Eigen::Vector3d direction_from_value(const frames::Value& value, const std::string& what = "direction",
                                     const SourceLocation& where = {});

/// Roll, pitch, yaw in degrees of a pose's rotation, for printing.
Eigen::Vector3d rpy_degrees(const Eigen::Isometry3d& X_WB);

}  // namespace apo::demons
