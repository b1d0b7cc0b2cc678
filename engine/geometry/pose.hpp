// Poses as users write them (world-model files, pose slot values, `--set`): a position in metres with roll,
// pitch, yaw in degrees about the fixed x, y, z axes (R = Rz(yaw) Ry(pitch) Rx(roll)), or a unit quaternion
// [w, x, y, z]. read_pose() is the one reader of that grammar; the YAML and slot-value front-ends only turn
// their nodes into PoseEntry and place its errors. Inside the code a pose is an Eigen::Isometry3d named
// X_AB (frame B in frame A).
#pragma once

#include <Eigen/Geometry>
#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

namespace apo::geometry {

/// The pose with position `p_AoBo_A` (metres) and rotation R = Rz(yaw) Ry(pitch) Rx(roll), where
/// `rpy_degrees` = (roll, pitch, yaw) in degrees.
Eigen::Isometry3d pose_from_rpy_degrees(const Eigen::Vector3d& p_AoBo_A, const Eigen::Vector3d& rpy_degrees);

/// The pose with position `p_AoBo_A` (metres) and rotation of the quaternion (w, x, y, z). The quaternion
/// is normalised; it must have a norm within 1e-3 of 1 (std::invalid_argument otherwise, as for a
/// non-finite input).
Eigen::Isometry3d pose_from_quaternion(const Eigen::Vector3d& p_AoBo_A, const Eigen::Vector4d& wxyz);

/// One key of a pose as written, before it is read.
struct PoseEntry {
  std::string key;                             ///< "position", "rpy", "quaternion", or whatever was written.
  bool is_list = false;                        ///< Whether the value is a list.
  std::vector<std::optional<double>> numbers;  ///< One per list element; nullopt for one that is no number.
  std::string seen;                            ///< The value as written, for messages.
};

/// Why a pose as written is not one. key() is the key at fault ("" for the pose as a whole), element() the
/// list element at fault (-1 for the whole value); what() names the value seen.
class PoseSyntaxError : public std::invalid_argument {
 public:
  PoseSyntaxError(std::string key, int element, const std::string& message)
      : std::invalid_argument(message), key_(std::move(key)), element_(element) {}
  const std::string& key() const { return key_; }
  int element() const { return element_; }

 private:
  std::string key_;
  int element_;
};

/// The keys a pose may have, as a sentence for messages: "position, and rpy or quaternion".
inline constexpr const char* kPoseKeys =
    "position [x, y, z] (m), and rpy [roll, pitch, yaw] (deg) or quaternion [w, x, y, z]";

/// Reads a pose written as {position: [x, y, z], rpy: [roll, pitch, yaw]} or {position: [x, y, z],
/// quaternion: [w, x, y, z]}: position is required, rpy and quaternion exclusive (neither is no
/// rotation), each a list of finite numbers of its length, the quaternion of norm within 1e-3 of 1.
/// Throws PoseSyntaxError naming the key (an unknown one, a missing position, both rpy and quaternion,
/// a wrong length, a non-number, a non-unit quaternion) and the value seen.
Eigen::Isometry3d read_pose(const std::vector<PoseEntry>& entries);

/// Roll, pitch, yaw in degrees of a rotation (the inverse of pose_from_rpy_degrees; pitch in
/// [-90, 90], and roll = 0 at the gimbal lock).
Eigen::Vector3d rpy_degrees_of(const Eigen::Matrix3d& R_AB);

/// The pose a fraction `s` (0 at X_A_from, 1 at X_A_to) of the way between two poses: the position
/// linearly, the rotation by spherical interpolation (the shorter way), as a move interpolates them.
Eigen::Isometry3d interpolated_pose(const Eigen::Isometry3d& X_A_from, const Eigen::Isometry3d& X_A_to,
                                    double s);

/// The axis-aligned box, in frame A, of the box `box_B` (in frame B) placed at X_AB: the bounds of its
/// eight corners. Empty for an empty box.
Eigen::AlignedBox3d transformed_box(const Eigen::AlignedBox3d& box_B, const Eigen::Isometry3d& X_AB);

}  // namespace apo::geometry
