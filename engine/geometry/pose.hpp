// Poses of the world-model files: a position in metres with roll, pitch, yaw in degrees about the fixed
// x, y, z axes (R = Rz(yaw) Ry(pitch) Rx(roll)), or a unit quaternion [w, x, y, z]. Inside the code a
// pose is an Eigen::Isometry3d named X_AB (frame B in frame A).
#pragma once

#include <Eigen/Geometry>

namespace apo::geometry {

/// The pose with position `p_AoBo_A` (metres) and rotation R = Rz(yaw) Ry(pitch) Rx(roll), where
/// `rpy_degrees` = (roll, pitch, yaw) in degrees.
Eigen::Isometry3d pose_from_rpy_degrees(const Eigen::Vector3d& p_AoBo_A, const Eigen::Vector3d& rpy_degrees);

/// The pose with position `p_AoBo_A` (metres) and rotation of the quaternion (w, x, y, z). The quaternion
/// is normalised; it must have a norm within 1e-3 of 1 (std::invalid_argument otherwise, as for a
/// non-finite input).
Eigen::Isometry3d pose_from_quaternion(const Eigen::Vector3d& p_AoBo_A, const Eigen::Vector4d& wxyz);

/// Roll, pitch, yaw in degrees of a rotation (the inverse of pose_from_rpy_degrees; pitch in
/// [-90, 90], and roll = 0 at the gimbal lock).
Eigen::Vector3d rpy_degrees_of(const Eigen::Matrix3d& R_AB);

}  // namespace apo::geometry
