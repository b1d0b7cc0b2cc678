#include "engine/demons/pose_value.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <random>
#include <stdexcept>

namespace apo::demons {
namespace {

TEST(PoseValue, RandomPosesRoundTripWithinRounding) {
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  for (int i = 0; i < 200; ++i) {
    Eigen::Isometry3d X = Eigen::Isometry3d::Identity();
    X.linear() =
        Eigen::Quaterniond(Eigen::Vector4d(u(rng), u(rng), u(rng), u(rng)).normalized()).toRotationMatrix();
    X.translation() = Eigen::Vector3d(u(rng), u(rng), u(rng));
    const frames::Value v = pose_to_value(X);
    const Eigen::Isometry3d Y = pose_from_value(v);
    EXPECT_LT((X.translation() - Y.translation()).norm(), 1e-8);
    EXPECT_LT((X.linear() - Y.linear()).norm(), 1e-7);
    EXPECT_GE(v["quaternion"][0].get<double>(), 0.0);  // One sign for the quaternion.
  }
}

TEST(PoseValue, IdentityIsExact) {
  const frames::Value v = pose_to_value(Eigen::Isometry3d(Eigen::Translation3d(0.1, 0.05, 0.03)));
  EXPECT_EQ(v.dump(), R"({"position":[0.1,0.05,0.03],"quaternion":[1.0,0.0,0.0,0.0]})");
}

TEST(PoseValue, MalformedPosesAreRejected) {
  EXPECT_THROW(pose_from_value(frames::Value{{"position", {0, 0}}, {"quaternion", {1, 0, 0, 0}}}),
               InputError);
  EXPECT_THROW(pose_from_value(frames::Value{{"position", {0, 0, 0}}, {"quaternion", {2, 0, 0, 0}}}),
               InputError);
  EXPECT_THROW(pose_from_value(frames::Value("pose")), InputError);
  EXPECT_THROW(direction_from_value(frames::Value::array({0, 0, 0})), InputError);
  EXPECT_THROW(direction_from_value(frames::Value::array({0, "x", 0})), InputError);
}

// The grammar of world files: {position, rpy} in degrees as well as {position, quaternion}.
TEST(PoseValue, RpyAndQuaternionAreTheSamePose) {
  const frames::Value by_rpy = frames::Value::parse(R"({"position": [0.1, 0.2, 0.3], "rpy": [90, 0, 0]})");
  const double h = std::sqrt(0.5);
  const frames::Value by_quaternion{{"position", {0.1, 0.2, 0.3}}, {"quaternion", {h, h, 0.0, 0.0}}};
  const Eigen::Isometry3d X = pose_from_value(by_rpy), Y = pose_from_value(by_quaternion);
  // 90 degrees about x takes y to z.
  EXPECT_LT((X.linear() * Eigen::Vector3d::UnitY() - Eigen::Vector3d::UnitZ()).norm(), 1e-12);
  EXPECT_LT((X.linear() - Y.linear()).norm(), 1e-12);
  EXPECT_LT((X.translation() - Eigen::Vector3d(0.1, 0.2, 0.3)).norm(), 1e-15);
}

// The message of the InputError that reading `json` as a pose throws.
std::string pose_error(const char* json) {
  try {
    pose_from_value(frames::Value::parse(json), "goal");
  } catch (const InputError& e) {
    return e.what();
  }
  return "(no error)";
}

TEST(PoseValue, BothRotationsOrAShortRpyAreRejectedNamingKeyAndValue) {
  const std::string both =
      pose_error(R"({"position": [0, 0, 0], "rpy": [0, 0, 0], "quaternion": [1, 0, 0, 0]})");
  EXPECT_NE(both.find("goal: pose has both rpy and quaternion"), std::string::npos) << both;
  const std::string short_rpy = pose_error(R"({"position": [0, 0, 0], "rpy": [0, 90]})");
  EXPECT_NE(short_rpy.find("goal: rpy must be a list of 3 numbers, not 2, got [0,90]"), std::string::npos)
      << short_rpy;
  const std::string unknown = pose_error(R"({"position": [0, 0, 0], "orientation": [0, 0, 0]})");
  EXPECT_NE(unknown.find("unknown key 'orientation'"), std::string::npos) << unknown;
}

TEST(PoseValue, DirectionsAreNormalised) {
  const Eigen::Vector3d d = direction_from_value(direction_to_value(Eigen::Vector3d(0, 3, 4)));
  EXPECT_NEAR(d.y(), 0.6, 1e-9);
  EXPECT_NEAR(d.z(), 0.8, 1e-9);
  EXPECT_EQ(rounded(-1e-12), 0.0);
  EXPECT_FALSE(std::signbit(rounded(-1e-12)));
}

}  // namespace
}  // namespace apo::demons
