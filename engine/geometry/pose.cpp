#include "engine/geometry/pose.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "engine/geometry/angle.hpp"

namespace apo::geometry {

namespace {
constexpr double kDegree = radians(1.0);
}  // namespace

Eigen::Isometry3d pose_from_rpy_degrees(const Eigen::Vector3d& p_AoBo_A, const Eigen::Vector3d& rpy_degrees) {
  if (!p_AoBo_A.allFinite() || !rpy_degrees.allFinite()) {
    throw std::invalid_argument("pose with a non-finite number");
  }
  const Eigen::Vector3d rpy = rpy_degrees * kDegree;
  Eigen::Isometry3d X_AB = Eigen::Isometry3d::Identity();
  X_AB.linear() = (Eigen::AngleAxisd(rpy.z(), Eigen::Vector3d::UnitZ()) *
                   Eigen::AngleAxisd(rpy.y(), Eigen::Vector3d::UnitY()) *
                   Eigen::AngleAxisd(rpy.x(), Eigen::Vector3d::UnitX()))
                      .toRotationMatrix();
  X_AB.translation() = p_AoBo_A;
  return X_AB;
}

Eigen::Isometry3d pose_from_quaternion(const Eigen::Vector3d& p_AoBo_A, const Eigen::Vector4d& wxyz) {
  if (!p_AoBo_A.allFinite() || !wxyz.allFinite())
    throw std::invalid_argument("pose with a non-finite number");
  const double norm = wxyz.norm();
  if (std::abs(norm - 1.0) > 1e-3) {
    throw std::invalid_argument("quaternion of norm " + std::to_string(norm) + ", not 1");
  }
  const Eigen::Quaterniond q(wxyz[0] / norm, wxyz[1] / norm, wxyz[2] / norm, wxyz[3] / norm);
  Eigen::Isometry3d X_AB = Eigen::Isometry3d::Identity();
  X_AB.linear() = q.toRotationMatrix();
  X_AB.translation() = p_AoBo_A;
  return X_AB;
}

namespace {

// The `count` numbers of `entry`, or PoseSyntaxError naming it.
Eigen::VectorXd entry_numbers(const PoseEntry& entry, int count) {
  const std::string list = "a list of " + std::to_string(count) + " numbers";
  if (!entry.is_list || static_cast<int>(entry.numbers.size()) != count) {
    throw PoseSyntaxError(entry.key, -1,
                          entry.key + " must be " + list +
                              (entry.is_list ? ", not " + std::to_string(entry.numbers.size()) : "") +
                              ", got " + entry.seen);
  }
  Eigen::VectorXd out(count);
  for (int i = 0; i < count; ++i) {
    const std::optional<double>& x = entry.numbers[static_cast<std::size_t>(i)];
    if (!x || !std::isfinite(*x)) {
      throw PoseSyntaxError(
          entry.key, i,
          entry.key + " element " + std::to_string(i + 1) + " must be a finite number, got " + entry.seen);
    }
    out[i] = *x;
  }
  return out;
}

}  // namespace

Eigen::Isometry3d read_pose(const std::vector<PoseEntry>& entries) {
  // Each key once, and only the known ones.
  const PoseEntry *position = nullptr, *rpy = nullptr, *quaternion = nullptr;
  for (const PoseEntry& e : entries) {
    const PoseEntry** slot = e.key == "position"     ? &position
                             : e.key == "rpy"        ? &rpy
                             : e.key == "quaternion" ? &quaternion
                                                     : nullptr;
    if (slot == nullptr) {
      throw PoseSyntaxError(e.key, -1, "unknown key '" + e.key + "' in pose (expected " + kPoseKeys + ")");
    }
    if (*slot != nullptr) throw PoseSyntaxError(e.key, -1, "pose has '" + e.key + "' twice");
    *slot = &e;
  }
  if (position == nullptr) {
    throw PoseSyntaxError("", -1, std::string("pose has no position (expected ") + kPoseKeys + ")");
  }
  if (rpy != nullptr && quaternion != nullptr) {
    throw PoseSyntaxError("quaternion", -1,
                          "pose has both rpy and quaternion; give one (rpy " + rpy->seen + ", quaternion " +
                              quaternion->seen + ")");
  }
  // The position, then the rotation in the form given.
  const Eigen::Vector3d p = entry_numbers(*position, 3);
  if (quaternion != nullptr) {
    const Eigen::Vector4d wxyz = entry_numbers(*quaternion, 4);
    if (std::abs(wxyz.norm() - 1.0) > 1e-3) {
      throw PoseSyntaxError("quaternion", -1,
                            "bad quaternion " + quaternion->seen + ": not of unit norm (norm " +
                                std::to_string(wxyz.norm()) + ")");
    }
    return pose_from_quaternion(p, wxyz);
  }
  const Eigen::Vector3d angles =
      rpy != nullptr ? Eigen::Vector3d(entry_numbers(*rpy, 3)) : Eigen::Vector3d::Zero();
  return pose_from_rpy_degrees(p, angles);
}

Eigen::Vector3d rpy_degrees_of(const Eigen::Matrix3d& R_AB) {
  // R = Rz(y) Ry(p) Rx(r): R(2,0) = -sin(p), R(0,0) = cos(p) cos(y), R(1,0) = cos(p) sin(y),
  // R(2,1) = cos(p) sin(r), R(2,2) = cos(p) cos(r).
  const double cos_pitch = std::hypot(R_AB(0, 0), R_AB(1, 0));
  const double pitch = std::atan2(-R_AB(2, 0), cos_pitch);
  double roll = 0.0, yaw = 0.0;
  if (cos_pitch > 1e-9) {
    roll = std::atan2(R_AB(2, 1), R_AB(2, 2));
    yaw = std::atan2(R_AB(1, 0), R_AB(0, 0));
  } else {
    // Gimbal lock: only yaw - roll (or yaw + roll) is defined; put it all in yaw.
    yaw = std::atan2(-R_AB(0, 1), R_AB(1, 1));
  }
  return Eigen::Vector3d(roll, pitch, yaw) / kDegree;
}

Eigen::Isometry3d interpolated_pose(const Eigen::Isometry3d& X_A_from, const Eigen::Isometry3d& X_A_to,
                                    double s) {
  const Eigen::Quaterniond q_from(X_A_from.rotation()), q_to(X_A_to.rotation());
  Eigen::Isometry3d X = Eigen::Isometry3d::Identity();
  X.linear() = q_from.slerp(s, q_to).toRotationMatrix();
  X.translation() = (1.0 - s) * X_A_from.translation() + s * X_A_to.translation();
  return X;
}

Eigen::AlignedBox3d transformed_box(const Eigen::AlignedBox3d& box_B, const Eigen::Isometry3d& X_AB) {
  Eigen::AlignedBox3d box_A;
  if (box_B.isEmpty()) return box_A;
  for (int k = 0; k < 8; ++k)
    box_A.extend(X_AB * box_B.corner(static_cast<Eigen::AlignedBox3d::CornerType>(k)));
  return box_A;
}

}  // namespace apo::geometry
