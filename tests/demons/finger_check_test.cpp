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

}  // namespace
}  // namespace apo::demons
