#include "engine/demons/finger_check.hpp"

#include <gtest/gtest.h>

#include <random>

namespace apo::demons {
namespace {

// Distance between two axis-aligned boxes (0 when they overlap), computed by hand.
double box_distance(const Eigen::AlignedBox3d& a, const Eigen::AlignedBox3d& b) {
  Eigen::Vector3d gap;
  for (int i = 0; i < 3; ++i) gap[i] = std::max({0.0, a.min()[i] - b.max()[i], b.min()[i] - a.max()[i]});
  return gap.norm();
}

bool boxes_overlap(const Eigen::AlignedBox3d& a, const Eigen::AlignedBox3d& b) {
  for (int i = 0; i < 3; ++i) {
    if (a.min()[i] > b.max()[i] || b.min()[i] > a.max()[i]) return false;
  }
  return true;
}

Grasp top_grasp() {
  Grasp g;
  g.name = "top-x";
  g.p_BG = {0, 0, 0.03};
  g.approach_B = {0, 0, -1};
  g.closing_B = {1, 0, 0};
  g.width = 0.04;
  return g;
}

//        z
//        |   [F]  object  [F]      fingers: x in +-[0.02, 0.03], y in [-0.01, 0.01], z in [0.025, 0.065]
//        |   [F]          [F]
//        +------------------ x     a 0.04 m cube obstacle placed at random around them
TEST(FingerCheck, DistanceToRandomBoxesMatchesAxisAlignedComputation) {
  const auto cube = geometry::load_polyhedron(std::string(APO_SOURCE_DIR) + "/models/cube.obj");
  const FingerGeometry fingers;
  const Grasp g = top_grasp();
  const Eigen::AlignedBox3d left(Eigen::Vector3d(-0.03, -0.01, 0.025), Eigen::Vector3d(-0.02, 0.01, 0.065));
  const Eigen::AlignedBox3d right(Eigen::Vector3d(0.02, -0.01, 0.025), Eigen::Vector3d(0.03, 0.01, 0.065));
  std::mt19937 rng(42);
  std::uniform_real_distribution<double> u(-0.12, 0.12);
  const double cap = 0.05;
  int collisions = 0, measured = 0;
  for (int i = 0; i < 300; ++i) {
    const Eigen::Vector3d t(u(rng), u(rng), u(rng));
    const Eigen::AlignedBox3d obstacle(t + Eigen::Vector3d(-0.02, -0.02, 0),
                                       t + Eigen::Vector3d(0.02, 0.02, 0.04));
    const double expected = std::min(box_distance(left, obstacle), box_distance(right, obstacle));
    const bool overlap = boxes_overlap(left, obstacle) || boxes_overlap(right, obstacle);
    if (!overlap && expected < 1e-4) continue;  // Too near touching to call.
    const std::vector<Obstacle> obstacles{{"cube", cube, Eigen::Isometry3d(Eigen::Translation3d(t))}};
    const FingerClearance f = check_fingers(g, fingers, Eigen::Isometry3d::Identity(), obstacles, cap);
    EXPECT_EQ(f.collides, overlap) << "obstacle at " << t.transpose();
    if (overlap) {
      ++collisions;
      EXPECT_EQ(f.distance, 0.0);
      EXPECT_EQ(f.obstacle, "cube");
    } else {
      ++measured;
      EXPECT_NEAR(f.distance, std::min(expected, cap), 1e-6) << "obstacle at " << t.transpose();
    }
  }
  EXPECT_GT(collisions, 5);
  EXPECT_GT(measured, 100);
}

TEST(FingerCheck, RigidMotionOfTheWholeSceneKeepsTheClearance) {
  const auto cube = geometry::load_polyhedron(std::string(APO_SOURCE_DIR) + "/models/cube.obj");
  const Grasp g = top_grasp();
  const Eigen::Isometry3d X_WB_obstacle(Eigen::Translation3d(0.065, 0.0, 0.0));  // 0.015 m right of a finger.
  std::mt19937 rng(3);
  std::uniform_real_distribution<double> u(-1, 1);
  for (int i = 0; i < 20; ++i) {
    Eigen::Isometry3d M = Eigen::Isometry3d::Identity();
    M.linear() =
        Eigen::Quaterniond(Eigen::Vector4d(u(rng), u(rng), u(rng), u(rng)).normalized()).toRotationMatrix();
    M.translation() = Eigen::Vector3d(u(rng), u(rng), u(rng));
    const std::vector<Obstacle> obstacles{{"cube", cube, M * X_WB_obstacle}};
    const FingerClearance f = check_fingers(g, FingerGeometry{}, M, obstacles);
    EXPECT_FALSE(f.collides);
    EXPECT_NEAR(f.distance, 0.015, 1e-6);
  }
}

TEST(FingerCheck, FingerBoxesSitOutsideThePads) {
  const FingerBoxes boxes = finger_boxes(top_grasp(), FingerGeometry{});
  EXPECT_NEAR(boxes.X_GF[0].translation().x(), 0.025, 1e-12);
  EXPECT_NEAR(boxes.X_GF[1].translation().x(), -0.025, 1e-12);
  EXPECT_NEAR(boxes.X_GF[0].translation().z(), -0.015, 1e-12);  // Tip 5 mm past the grasp point.
  EXPECT_TRUE(boxes.size.isApprox(Eigen::Vector3d(0.01, 0.02, 0.04)));
}

// A suction grasp on the cube's top face: the cup (r = 15 mm) and stem (60 mm) are the cylinder
// x^2 + y^2 <= 0.015^2, z in [0.041, 0.101] (1 mm of lip above the face at z = 0.04).
Grasp top_suction() {
  Grasp g;
  g.name = "suction-face-top";
  g.gripper = "cup";
  g.kind = recognition::GripperKind::kSuction;
  g.p_BG = {0, 0, 0.04};
  g.approach_B = {0, 0, -1};
  g.closing_B = {1, 0, 0};
  return g;
}

TEST(FingerCheck, TheCupAndStemAreACylinderOnTheApproachAxisAboveTheLip) {
  const auto cube = geometry::load_polyhedron(std::string(APO_SOURCE_DIR) + "/models/cube.obj");
  const SuctionCup cup;  // 15 mm radius, 60 mm stem.
  auto at = [&](double x, double z) {
    const std::vector<Obstacle> obstacles{{"cube2", cube, Eigen::Isometry3d(Eigen::Translation3d(x, 0, z))}};
    return check_cup(top_suction(), cup, Eigen::Isometry3d::Identity(), obstacles);
  };
  // Above the stem's end (0.101) by 19 mm; then its bottom at 0.09, inside the stem.
  EXPECT_FALSE(at(0.0, 0.12).collides);
  EXPECT_NEAR(at(0.0, 0.12).distance, 0.019, 1e-6);
  EXPECT_TRUE(at(0.0, 0.09).collides);
  EXPECT_EQ(at(0.0, 0.09).obstacle, "cube2");
  // Beside the stem: the obstacle's -x face 5 mm beyond the cup's rim, then 5 mm inside it.
  EXPECT_NEAR(at(0.04, 0.05).distance, 0.005, 1e-6);
  EXPECT_TRUE(at(0.03, 0.05).collides);
  // A neighbour flush with the face the cup seals on, right under the rim: the lip keeps 1 mm.
  const FingerClearance beside = at(0.03, 0.0);  // Top at z = 0.04, reaching 5 mm under the rim.
  EXPECT_FALSE(beside.collides);
  EXPECT_NEAR(beside.distance, 0.001, 1e-6);
}

TEST(FingerCheck, CheckGripperChecksTheCupOfASuctionGripperAndTheFingersOfAJaw) {
  const auto cube = geometry::load_polyhedron(std::string(APO_SOURCE_DIR) + "/models/cube.obj");
  // An obstacle 0.06 m above the cube's top: in the stem (to 0.101), clear of the fingers (to 0.065).
  const std::vector<Obstacle> obstacles{{"cube2", cube, Eigen::Isometry3d(Eigen::Translation3d(0, 0, 0.07))}};
  Gripper suction;
  suction.kind = recognition::GripperKind::kSuction;
  EXPECT_TRUE(check_gripper(top_suction(), suction, Eigen::Isometry3d::Identity(), obstacles).collides);
  const Gripper jaw;  // The default parallel jaw.
  EXPECT_FALSE(check_gripper(top_grasp(), jaw, Eigen::Isometry3d::Identity(), obstacles).collides);
}

//   [F]  object  [F]##     the cube obstacle's -x face at x = 0.027, 3 mm inside the right finger
//   [F]          [F]##     (x in [0.02, 0.03]); then 3 mm clear of it
TEST(FingerCheck, CollisionSaysHowDeepTheFingerEnters) {
  const auto cube = geometry::load_polyhedron(std::string(APO_SOURCE_DIR) + "/models/cube.obj");
  const auto at = [&](double x, double cap) {
    const std::vector<Obstacle> obstacles{
        {"wall", cube, Eigen::Isometry3d(Eigen::Translation3d(x, 0, 0.03))}};
    return check_fingers(top_grasp(), FingerGeometry{}, Eigen::Isometry3d::Identity(), obstacles, cap);
  };
  for (const double cap : {0.05, 0.0}) {
    const FingerClearance f = at(0.047, cap);
    EXPECT_TRUE(f.collides);
    EXPECT_EQ(f.obstacle, "wall");
    EXPECT_NEAR(f.depth, 0.003, 1e-4);
  }
  EXPECT_FALSE(at(0.053, 0.05).collides);
  EXPECT_EQ(at(0.053, 0.05).depth, 0.0);
  EXPECT_NEAR(at(0.053, 0.05).distance, 0.003, 1e-6);
  // A cap of 0 checks collision only: nothing is measured.
  EXPECT_EQ(at(0.053, 0.0).obstacle, "");
}

}  // namespace
}  // namespace apo::demons
