// Poses of the world-model files against matrices written out independently.
#include "engine/geometry/pose.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <random>
#include <stdexcept>

#include "engine/geometry/angle.hpp"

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
  const double deg = radians(1.0);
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
  EXPECT_LT((X.linear() - rz(kPi / 2)).norm(), 1e-12);
  EXPECT_THROW(pose_from_quaternion(Eigen::Vector3d::Zero(), Eigen::Vector4d(2, 0, 0, 0)),
               std::invalid_argument);
  EXPECT_THROW(pose_from_quaternion(Eigen::Vector3d::Zero(), Eigen::Vector4d(NAN, 0, 0, 1)),
               std::invalid_argument);
}

// A pose entry of `key` holding `numbers`, as a front-end makes it.
PoseEntry entry(const std::string& key, const std::vector<double>& numbers) {
  PoseEntry e;
  e.key = key;
  e.is_list = true;
  for (double x : numbers) e.numbers.emplace_back(x);
  e.seen = "[";
  for (std::size_t i = 0; i < numbers.size(); ++i)
    e.seen += (i ? ", " : "") + std::to_string(static_cast<int>(numbers[i]));
  e.seen += "]";
  return e;
}

// The key and message of the PoseSyntaxError that reading `entries` throws.
std::pair<std::string, std::string> syntax_error(const std::vector<PoseEntry>& entries) {
  try {
    read_pose(entries);
  } catch (const PoseSyntaxError& e) {
    return {e.key(), e.what()};
  }
  return {"(no error)", ""};
}

TEST(Pose, ReadPoseTakesRpyInDegreesOrAQuaternion) {
  // 90 degrees about z, written both ways, against the matrix written out.
  const Eigen::Isometry3d by_rpy = read_pose({entry("position", {1, 2, 3}), entry("rpy", {0, 0, 90})});
  const double h = std::sqrt(0.5);
  PoseEntry q = entry("quaternion", {});
  q.numbers = {h, 0.0, 0.0, h};
  const Eigen::Isometry3d by_quaternion = read_pose({entry("position", {1, 2, 3}), q});
  for (const Eigen::Isometry3d& X : {by_rpy, by_quaternion}) {
    EXPECT_LT((X.linear() - rz(kPi / 2)).norm(), 1e-12);
    EXPECT_LT((X.translation() - Eigen::Vector3d(1, 2, 3)).norm(), 1e-15);
  }
  // Neither is no rotation.
  EXPECT_LT((read_pose({entry("position", {1, 2, 3})}).linear() - Eigen::Matrix3d::Identity()).norm(), 1e-15);
}

TEST(Pose, ReadPoseNamesTheKeyAndTheValueSeen) {
  // Both rotations.
  const auto both = syntax_error(
      {entry("position", {0, 0, 0}), entry("rpy", {0, 0, 90}), entry("quaternion", {1, 0, 0, 0})});
  EXPECT_EQ(both.first, "quaternion");
  EXPECT_NE(both.second.find("both rpy and quaternion"), std::string::npos) << both.second;
  // An rpy of two numbers.
  const auto short_rpy = syntax_error({entry("position", {0, 0, 0}), entry("rpy", {0, 90})});
  EXPECT_EQ(short_rpy.first, "rpy");
  EXPECT_NE(short_rpy.second.find("rpy must be a list of 3 numbers, not 2, got [0, 90]"), std::string::npos)
      << short_rpy.second;
  // A quaternion of norm 2, an unknown key, no position, a non-number.
  EXPECT_EQ(syntax_error({entry("position", {0, 0, 0}), entry("quaternion", {2, 0, 0, 0})}).first,
            "quaternion");
  const auto unknown = syntax_error({entry("position", {0, 0, 0}), entry("ypr", {0, 0, 0})});
  EXPECT_EQ(unknown.first, "ypr");
  EXPECT_NE(unknown.second.find("unknown key 'ypr'"), std::string::npos) << unknown.second;
  EXPECT_EQ(syntax_error({entry("rpy", {0, 0, 0})}).first, "");
  PoseEntry x = entry("position", {0, 0, 0});
  x.numbers[1] = std::nullopt;
  try {
    read_pose({x});
    ADD_FAILURE() << "a non-number was read";
  } catch (const PoseSyntaxError& e) {
    EXPECT_EQ(e.key(), "position");
    EXPECT_EQ(e.element(), 1);
  }
}

// Random boxes at random poses: the transformed box is the bounds of the eight corners, computed here
// by enumerating the corners' signs (no CornerType), and it holds every point of the box.
TEST(Pose, TransformedBoxBoundsTheCornersAndEveryPointOfTheBox) {
  std::mt19937 rng(11);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  for (int trial = 0; trial < 100; ++trial) {
    const Eigen::Vector3d lo(u(rng), u(rng), u(rng));
    const Eigen::Vector3d size(0.1 + std::abs(u(rng)), 0.1 + std::abs(u(rng)), 0.1 + std::abs(u(rng)));
    const Eigen::AlignedBox3d box_B(lo, lo + size);
    const double roll = u(rng), pitch = u(rng), yaw = u(rng);
    const Eigen::Isometry3d X_AB = pose_from_rpy_degrees(Eigen::Vector3d(u(rng), u(rng), u(rng)),
                                                         Eigen::Vector3d(roll, pitch, yaw) * 180.0);
    Eigen::Vector3d min_A = Eigen::Vector3d::Constant(1e9), max_A = Eigen::Vector3d::Constant(-1e9);
    for (int sx = 0; sx < 2; ++sx)
      for (int sy = 0; sy < 2; ++sy)
        for (int sz = 0; sz < 2; ++sz) {
          const Eigen::Vector3d p_B = lo + Eigen::Vector3d(sx * size.x(), sy * size.y(), sz * size.z());
          min_A = min_A.cwiseMin(X_AB * p_B);
          max_A = max_A.cwiseMax(X_AB * p_B);
        }
    const Eigen::AlignedBox3d box_A = transformed_box(box_B, X_AB);
    EXPECT_TRUE(box_A.min().isApprox(min_A, 1e-12)) << trial;
    EXPECT_TRUE(box_A.max().isApprox(max_A, 1e-12)) << trial;
    const Eigen::Vector3d inside_B =
        lo + size.cwiseProduct(Eigen::Vector3d(0.5 + 0.5 * u(rng), 0.5 + 0.5 * u(rng), 0.5 + 0.5 * u(rng)));
    EXPECT_TRUE(box_A.contains(X_AB * inside_B)) << trial;
  }
  EXPECT_TRUE(transformed_box(Eigen::AlignedBox3d(), Eigen::Isometry3d::Identity()).isEmpty());
}

// Between two random poses: the ends are the poses, the position moves linearly, and the rotation
// turns about one axis, a fraction s of the whole angle from the start.
TEST(Pose, InterpolatedPoseMovesLinearlyAndTurnsAboutOneAxis) {
  std::mt19937 rng(12);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  for (int trial = 0; trial < 50; ++trial) {
    const Eigen::Isometry3d X_a = pose_from_rpy_degrees(Eigen::Vector3d(u(rng), u(rng), u(rng)),
                                                        Eigen::Vector3d(u(rng), u(rng), u(rng)) * 80.0);
    const Eigen::Isometry3d X_b = pose_from_rpy_degrees(Eigen::Vector3d(u(rng), u(rng), u(rng)),
                                                        Eigen::Vector3d(u(rng), u(rng), u(rng)) * 80.0);
    EXPECT_TRUE(interpolated_pose(X_a, X_b, 0.0).isApprox(X_a, 1e-9));
    EXPECT_TRUE(interpolated_pose(X_a, X_b, 1.0).isApprox(X_b, 1e-9));
    const Eigen::AngleAxisd whole(X_a.linear().transpose() * X_b.linear());
    for (const double s : {0.25, 0.5, 0.8}) {
      const Eigen::Isometry3d X = interpolated_pose(X_a, X_b, s);
      EXPECT_TRUE(
          X.translation().isApprox(X_a.translation() + s * (X_b.translation() - X_a.translation()), 1e-12));
      const Eigen::AngleAxisd part(X_a.linear().transpose() * X.linear());
      EXPECT_NEAR(part.angle(), s * whole.angle(), 1e-9) << trial;
      if (whole.angle() > 1e-3) {
        EXPECT_GT(part.axis().dot(whole.axis()), 1.0 - 1e-9) << trial;
      }
    }
  }
}

}  // namespace
}  // namespace apo::geometry
