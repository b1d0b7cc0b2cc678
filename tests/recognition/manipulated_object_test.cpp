#include "engine/recognition/manipulated_object.hpp"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <random>
#include <vector>

#include "tests/support/scratch_folder.hpp"

namespace apo::recognition {
namespace {

Eigen::Isometry3d at(double x, double y, double z, double yaw = 0.0) {
  Eigen::Isometry3d X = Eigen::Isometry3d::Identity();
  X.translate(Eigen::Vector3d(x, y, z));
  X.rotate(Eigen::AngleAxisd(yaw, Eigen::Vector3d::UnitZ()));
  return X;
}

TEST(ManipulatedObject, AnObjectThatAppearedIsManipulated) {
  const std::vector<ObjectState> pre = {{"table", "table", at(0, 0, 0)}};
  const std::vector<ObjectState> post = {{"table", "table", at(0, 0, 0)},
                                         {"castle1", "castle", at(0.1, 0, 0)}};
  const ManipulatedObject m = find_manipulated_object(pre, post);
  EXPECT_EQ(m.status, ManipulatedStatus::kFound);
  EXPECT_EQ(m.name, "castle1");
  EXPECT_TRUE(m.appeared);
}

TEST(ManipulatedObject, AMoveBeyondTheToleranceIsAManipulation) {
  const std::vector<ObjectState> pre = {{"table", "table", at(0, 0, 0)}, {"cube", "cube", at(0.1, 0, 0)}};
  const std::vector<ObjectState> post = {{"table", "table", at(0, 0, 0)},
                                         {"cube", "cube", at(0.1, 0.002, 0)}};
  const ManipulatedObject m = find_manipulated_object(pre, post);
  EXPECT_EQ(m.status, ManipulatedStatus::kFound);
  EXPECT_EQ(m.name, "cube");
  EXPECT_FALSE(m.appeared);
  EXPECT_NE(m.explanation.find("moved by 2.0 mm"), std::string::npos) << m.explanation;
}

TEST(ManipulatedObject, ARotationBeyondTheToleranceIsAManipulation) {
  const std::vector<ObjectState> pre = {{"cube", "cube", at(0.1, 0, 0)}};
  const std::vector<ObjectState> post = {{"cube", "cube", at(0.1, 0, 0, 2.0 * 3.14159265358979 / 180)}};
  EXPECT_EQ(find_manipulated_object(pre, post).status, ManipulatedStatus::kFound);
}

TEST(ManipulatedObject, NothingChangedIsNone) {
  const std::vector<ObjectState> pre = {{"table", "table", at(0, 0, 0)}, {"cube", "cube", at(0.1, 0, 0)}};
  const std::vector<ObjectState> post = {{"table", "table", at(0, 0, 0)},
                                         {"cube", "cube", at(0.1, 0.0005, 0)}};
  const ManipulatedObject m = find_manipulated_object(pre, post);
  EXPECT_EQ(m.status, ManipulatedStatus::kNone);
  EXPECT_FALSE(m.explanation.empty());
}

TEST(ManipulatedObject, TwoChangesAreSeveralAndBothAreNamed) {
  const std::vector<ObjectState> pre = {{"table", "table", at(0, 0, 0)}, {"cube", "cube", at(0.1, 0, 0)}};
  const std::vector<ObjectState> post = {
      {"table", "table", at(0, 0, 0)}, {"cube", "cube", at(0.2, 0, 0)}, {"stick1", "stick", at(0, 0.2, 0)}};
  const ManipulatedObject m = find_manipulated_object(pre, post);
  EXPECT_EQ(m.status, ManipulatedStatus::kSeveral);
  EXPECT_NE(m.explanation.find("cube moved"), std::string::npos) << m.explanation;
  EXPECT_NE(m.explanation.find("stick1 appeared"), std::string::npos) << m.explanation;
}

TEST(ManipulatedObject, AnObjectThatDisappearedIsADisassembly) {
  const std::vector<ObjectState> pre = {{"table", "table", at(0, 0, 0)}, {"cube", "cube", at(0.1, 0, 0)}};
  const std::vector<ObjectState> post = {{"table", "table", at(0, 0, 0)}};
  const ManipulatedObject m = find_manipulated_object(pre, post);
  EXPECT_EQ(m.status, ManipulatedStatus::kDisappeared);
  EXPECT_NE(m.explanation.find("cube"), std::string::npos);
}

TEST(ManipulatedObject, AnotherModelUnderTheSameNameIsNew) {
  const std::vector<ObjectState> pre = {{"part", "cube", at(0.1, 0, 0)}};
  const std::vector<ObjectState> post = {{"part", "stick", at(0.1, 0, 0)}};
  const ManipulatedObject m = find_manipulated_object(pre, post);
  EXPECT_EQ(m.status, ManipulatedStatus::kFound);
  EXPECT_TRUE(m.appeared);
}

// Seeded random scenes: the one object moved beyond tolerance is found, whatever the others do within it.
TEST(ManipulatedObject, RandomScenesFindTheOneMovedObject) {
  std::mt19937 random(20261213);
  std::uniform_real_distribution<double> coordinate(-0.5, 0.5), unit(-1.0, 1.0), angle(-3.0, 3.0);
  const PoseChangeTolerance tolerance;
  for (int trial = 0; trial < 200; ++trial) {
    std::vector<ObjectState> pre, post;
    const int count = 2 + trial % 6;
    const int moved = trial % count;
    for (int i = 0; i < count; ++i) {
      const Eigen::Isometry3d X =
          at(coordinate(random), coordinate(random), coordinate(random), angle(random));
      pre.push_back({"object" + std::to_string(i), "model", X});
      // Jitter within a third of the tolerance, or a move of 2 to 50 tolerances for the moved one.
      Eigen::Vector3d jitter(unit(random), unit(random), unit(random));
      jitter = jitter.normalized() * (i == moved ? tolerance.position * (2.0 + 48.0 * std::abs(unit(random)))
                                                 : tolerance.position / 3.0);
      post.push_back({pre.back().name, "model", Eigen::Translation3d(jitter) * X});
    }
    const ManipulatedObject m = find_manipulated_object(pre, post, tolerance);
    ASSERT_EQ(m.status, ManipulatedStatus::kFound) << "trial " << trial << ": " << m.explanation;
    EXPECT_EQ(m.name, "object" + std::to_string(moved));
    // The pose change measured agrees with the jitter applied.
    const PoseChange change =
        pose_change(pre[static_cast<std::size_t>(moved)].X_WB, post[static_cast<std::size_t>(moved)].X_WB);
    EXPECT_GT(change.position, tolerance.position);
    EXPECT_NEAR(change.angle, 0.0, 1e-9);
  }
}

// The user's pre world in scenes/box-on-table/ and an observed post world in obs/ name the table's mesh
// by two relative paths of one file:
//   DIR/scenes/meshes/table.obj     <- scenes/box-on-table/../meshes/table.obj and obs/../scenes/meshes/...
//   DIR/scenes/meshes/other.obj        (a copy: the same bytes, another file)
TEST(ManipulatedObject, OneMeshFileReachedFromTwoFoldersIsOneModel) {
  namespace fs = std::filesystem;
  const apo::testing::ScratchFolder scratch("identity");
  const fs::path& dir = scratch.path();
  fs::create_directories(dir / "scenes" / "meshes");
  fs::create_directories(dir / "scenes" / "box-on-table");
  fs::create_directories(dir / "obs");
  std::ofstream(dir / "scenes" / "meshes" / "table.obj") << "v 0 0 0\n";
  std::ofstream(dir / "scenes" / "meshes" / "other.obj") << "v 0 0 0\n";
  const std::string from_scene = (dir / "scenes/box-on-table/../meshes/table.obj").string();
  const std::string from_obs = (dir / "obs/../scenes/meshes/table.obj").string();
  const std::string copy = (dir / "scenes/meshes/other.obj").string();

  const std::vector<ObjectState> pre = {{"table", from_scene, at(0, 0, 0)}};
  const std::vector<ObjectState> post = {{"table", from_obs, at(0, 0, 0)}, {"box", "box", at(0, 0, 0.1)}};
  const ManipulatedObject m = find_manipulated_object(pre, post);
  EXPECT_EQ(m.status, ManipulatedStatus::kFound) << m.explanation;
  EXPECT_EQ(m.name, "box");

  // Another file is another model, even with the same content.
  const std::vector<ObjectState> replaced = {{"table", copy, at(0, 0, 0)}, {"box", "box", at(0, 0, 0.1)}};
  const ManipulatedObject r = find_manipulated_object(pre, replaced);
  EXPECT_EQ(r.status, ManipulatedStatus::kSeveral);
  EXPECT_NE(r.explanation.find("table changed from"), std::string::npos) << r.explanation;
}

}  // namespace
}  // namespace apo::recognition
