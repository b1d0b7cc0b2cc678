#include "engine/recognition/detail/interpenetration.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <random>
#include <stdexcept>
#include <vector>

#include "engine/frames/knowledge_base.hpp"
#include "engine/world/kb_models.hpp"
#include "engine/world/world_file.hpp"

namespace apo::recognition::detail {
namespace {

// The paper's last task done: the stick stands in the block's hole, the block on the castle, the castle on
// the table. The stick touches the hole's four walls and the hole's floor... or reaches into the block.
//
//        | |        stick1 (its sides touch the hole's walls)
//     ___| |___
//    |   | |   |    block1
//    |___|_|___|
//    |  castle |
struct PaperScene {
  frames::KnowledgeBase kb = frames::KnowledgeBase::load(APO_SOURCE_DIR "/kb");
  world::ModelCache cache;
  world::World world = world::load_world(APO_SOURCE_DIR "/examples/paper/after-stick.yaml",
                                         world::kb_model_resolver(kb), cache);
  const world::WorldObject& stick = *world.find("stick1");
  std::vector<geometry::PlacedPolyhedron> environment;
  std::vector<std::string> names;

  PaperScene() {
    for (const auto& o : world.objects) {
      if (o.name == stick.name) continue;
      environment.push_back({o.polyhedron.get(), o.X_WB});
      names.push_back(o.name);
    }
  }
  // The environment object the stick at X_WB reaches into ("" for none), the scene moved by X_M.
  std::string reached(const Eigen::Isometry3d& X_WB,
                      const Eigen::Isometry3d& X_M = Eigen::Isometry3d::Identity(),
                      std::vector<std::size_t> candidates = {}) const {
    std::vector<geometry::PlacedPolyhedron> moved = environment;
    for (auto& e : moved) e.X_WB = X_M * e.X_WB;
    const InterpenetrationChecker checker(*stick.polyhedron, moved, 0.001);
    const int i = checker.penetrated(X_M * X_WB, candidates);
    return i < 0 ? "" : names.at(static_cast<std::size_t>(i));
  }
};

const PaperScene& scene() {
  static const PaperScene s;
  return s;
}

Eigen::Isometry3d shifted(const Eigen::Isometry3d& X_WB, double dx, double dy, double dz) {
  return Eigen::Translation3d(dx, dy, dz) * X_WB;
}

TEST(Interpenetration, StickTouchingTheHoleWallsIsNotPenetrating) {
  EXPECT_EQ(scene().reached(scene().stick.X_WB), "");
}

TEST(Interpenetration, SidewaysIntoTheWallBeyondTheToleranceReachesTheBlock) {
  const auto& X = scene().stick.X_WB;
  EXPECT_EQ(scene().reached(shifted(X, 0.003, 0, 0)), "block1");
  EXPECT_EQ(scene().reached(shifted(X, 0, -0.003, 0)), "block1");
  // Within the 1 mm tolerance it is contact.
  EXPECT_EQ(scene().reached(shifted(X, 0.0005, 0, 0)), "");
  // Lifted along the hole's axis it slides, touching only.
  EXPECT_EQ(scene().reached(shifted(X, 0, 0, 0.01)), "");
}

TEST(Interpenetration, OnlyTheCandidatesAreTested) {
  const auto& s = scene();
  const auto block =
      static_cast<std::size_t>(std::find(s.names.begin(), s.names.end(), "block1") - s.names.begin());
  const auto table =
      static_cast<std::size_t>(std::find(s.names.begin(), s.names.end(), "table") - s.names.begin());
  ASSERT_LT(block, s.names.size());
  ASSERT_LT(table, s.names.size());
  const auto X = shifted(s.stick.X_WB, 0.003, 0, 0);
  EXPECT_EQ(s.reached(X, Eigen::Isometry3d::Identity(), {table}), "");
  EXPECT_EQ(s.reached(X, Eigen::Isometry3d::Identity(), {block}), "block1");
}

TEST(Interpenetration, ARigidMotionOfTheWholeSceneChangesNothingSeededRandom) {
  std::mt19937 rng(4);
  std::uniform_real_distribution<double> angle(-3.14159, 3.14159), offset(-0.5, 0.5);
  const auto& X = scene().stick.X_WB;
  for (int n = 0; n < 5; ++n) {
    const Eigen::Isometry3d X_M =
        Eigen::Translation3d(offset(rng), offset(rng), offset(rng)) *
        Eigen::AngleAxisd(angle(rng), Eigen::Vector3d(offset(rng), offset(rng), 1).normalized());
    EXPECT_EQ(scene().reached(X, X_M), "") << n;
    EXPECT_EQ(scene().reached(shifted(X, 0.003, 0, 0), X_M), "block1") << n;
  }
}

TEST(Interpenetration, ToleranceMustBePositive) {
  const auto& s = scene();
  EXPECT_THROW(InterpenetrationChecker(*s.stick.polyhedron, s.environment, 0.0), std::invalid_argument);
}

}  // namespace
}  // namespace apo::recognition::detail
