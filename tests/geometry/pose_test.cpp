// Poses of the world-model files against matrices written out independently.
#include "engine/geometry/pose.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <random>
#include <stdexcept>

namespace apo::geometry {
namespace {

Eigen::Matrix3d rx(double a) {
  Eigen::Matrix3d m;
  m << 1, 0, 0, 0, std::cos(a), -std::sin(a), 0, std::sin(a), std::cos(a);
  return m;
}
Eigen::Matrix3d ry(double a) {
  Eigen::Matrix3d m;
  m << std::cos(a), 0, std::sin(a), 0, 1, 0, -std::sin(a), 0, std::cos(a);
  return m;
}
Eigen::Matrix3d rz(double a) {
  Eigen::Matrix3d m;
  m << std::cos(a), -std::sin(a), 0, std::sin(a), std::cos(a), 0, 0, 0, 1;
  return m;
}

TEST(Pose, RpyIsYawPitchRollAboutFixedAxes) {
  std::mt19937 rng(3);
  std::uniform_real_distribution<double> angle(-180.0, 180.0);
  const double deg = std::numbers::pi / 180.0;
  for (int i = 0; i < 100; ++i) {
    const Eigen::Vector3d rpy(angle(rng), angle(rng) / 2.0, angle(rng));
    const Eigen::Vector3d p(angle(rng), angle(rng), angle(rng));
    const Eigen::Isometry3d X = pose_from_rpy_degrees(p, rpy);
    const Eigen::Matrix3d expected = rz(rpy.z() * deg) * ry(rpy.y() * deg) * rx(rpy.x() * deg);
    EXPECT_LT((X.linear() - expected).norm(), 1e-12);
    EXPECT_EQ(X.translation(), p);
    // Back to degrees and again to the same rotation.
    const Eigen::Vector3d back = rpy_degrees_of(X.linear());
    EXPECT_LT((pose_from_rpy_degrees(p, back).linear() - expected).norm(), 1e-9);
  }
}

TEST(Pose, YawOfNinetyTurnsXIntoY) {
  const Eigen::Isometry3d X = pose_from_rpy_degrees(Eigen::Vector3d::Zero(), Eigen::Vector3d(0, 0, 90));
  EXPECT_LT((X.linear() * Eigen::Vector3d::UnitX() - Eigen::Vector3d::UnitY()).norm(), 1e-15);
}

TEST(Pose, GimbalLockKeepsTheRotation) {
  const Eigen::Matrix3d R =
      pose_from_rpy_degrees(Eigen::Vector3d::Zero(), Eigen::Vector3d(30, 90, 10)).linear();
  const Eigen::Vector3d rpy = rpy_degrees_of(R);
  EXPECT_LT((pose_from_rpy_degrees(Eigen::Vector3d::Zero(), rpy).linear() - R).norm(), 1e-9);
}

TEST(Pose, QuaternionIsWxyz) {
  // 90 degrees about z: w = cos 45, z = sin 45.
  const double h = std::sqrt(0.5);
  const Eigen::Isometry3d X = pose_from_quaternion(Eigen::Vector3d(1, 2, 3), Eigen::Vector4d(h, 0, 0, h));
  EXPECT_LT((X.linear() - rz(std::numbers::pi / 2)).norm(), 1e-12);
  EXPECT_THROW(pose_from_quaternion(Eigen::Vector3d::Zero(), Eigen::Vector4d(2, 0, 0, 0)),
               std::invalid_argument);
  EXPECT_THROW(pose_from_quaternion(Eigen::Vector3d::Zero(), Eigen::Vector4d(NAN, 0, 0, 1)),
               std::invalid_argument);
}

}  // namespace
}  // namespace apo::geometry
