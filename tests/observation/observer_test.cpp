// Tests of engine/observation/observer: one task at a time on rendered scenes with an environment that
// stays put, the identified part and its pose against the truth; no change, missing candidates, and bad
// images.
#include "engine/observation/observer.hpp"

#include <gtest/gtest.h>

#include "engine/core/input_error.hpp"
#include "engine/geometry/angle.hpp"
#include "tests/observation/observation_scenes.hpp"

namespace apo::observation {
namespace {

using namespace testing;

//  camera          stick (task 2)
//     \            ======
//      \   block  |  []  |      box (environment, from the start)
//  _____\_________|______|_______[____]______ table
TEST(Observer, TwoTasksOnAStillEnvironmentGiveTheRightPartsAndPoses) {
  const Camera camera = test_camera();
  const TriangleMesh table = table_mesh(), box = box_mesh(0.06, 0.04, 0.03), block = block_with_hole_mesh(),
                     stick = stick_mesh(), l = l_shape_mesh();
  const Eigen::Isometry3d I = Eigen::Isometry3d::Identity();
  const Eigen::Isometry3d X_WBox = resting_pose(box, 0, 0.3, 0.09, 0.06);
  const Eigen::Isometry3d X_WBlock = resting_pose(block, 0, -0.2, -0.03, -0.02);
  const Eigen::Isometry3d X_WStick = resting_pose(stick, 0, 0.9, -0.03, -0.02, 0.03);
  std::vector<ModelSurface> candidates = {ModelSurface("block", block), ModelSurface("stick", stick),
                                          ModelSurface("l-shape", l)};
  for (double sigma : {0.0, 0.001}) {
    SCOPED_TRACE(sigma);
    ObserverOptions options;
    options.depth_noise_m = sigma;
    const RangeImage world0 = add_noise(render_depth(camera, {{&table, I}, {&box, X_WBox}}), sigma, 0.01, 1);
    const RangeImage world1 =
        add_noise(render_depth(camera, {{&table, I}, {&box, X_WBox}, {&block, X_WBlock}}), sigma, 0.01, 2);
    const RangeImage world2 =
        add_noise(render_depth(camera, {{&table, I}, {&box, X_WBox}, {&block, X_WBlock}, {&stick, X_WStick}}),
                  sigma, 0.01, 3);

    // Task 1: the block appears on the table.
    const TaskObservation first = observe_task(camera, world0, world1, candidates, options);
    ASSERT_EQ(first.status, TaskObservation::Status::kObserved) << first.summary;
    EXPECT_EQ(first.model, 0) << first.summary;
    PoseError error = pose_error(block, first.X_WB, X_WBlock);
    EXPECT_LT(error.position_m, 0.003) << first.summary;
    EXPECT_LT(error.max_vertex_m, 0.005) << first.summary;
    EXPECT_LT(error.angle_rad, geometry::radians(2.0)) << first.summary;

    // Task 2: the stick lies across the block; the block is no longer a candidate.
    const std::vector<ModelSurface> left = {candidates[1], candidates[2]};
    const TaskObservation second = observe_task(camera, world1, world2, left, options);
    ASSERT_EQ(second.status, TaskObservation::Status::kObserved) << second.summary;
    EXPECT_EQ(second.model, 0) << second.summary;
    error = pose_error(stick, second.X_WB, X_WStick);
    EXPECT_LT(error.position_m, 0.003) << second.summary;
    EXPECT_LT(error.max_vertex_m, 0.005) << second.summary;
    EXPECT_LT(error.angle_rad, geometry::radians(2.0)) << second.summary;
  }
}

TEST(Observer, NoChangeBetweenImagesIsAStatus) {
  const Camera camera = test_camera();
  const TriangleMesh table = table_mesh(), box = box_mesh(0.06, 0.04, 0.03);
  const RangeImage clean = render_depth(
      camera, {{&table, Eigen::Isometry3d::Identity()}, {&box, resting_pose(box, 0, 0.3, 0, 0)}});
  ObserverOptions options;
  const std::vector<ModelSurface> candidates = {ModelSurface("box", box)};
  const TaskObservation observation = observe_task(camera, add_noise(clean, 0.001, 0.01, 1),
                                                   add_noise(clean, 0.001, 0.01, 2), candidates, options);
  EXPECT_EQ(observation.status, TaskObservation::Status::kNoChange);
  EXPECT_EQ(observation.model, -1);
  EXPECT_NE(observation.summary.find("nothing new"), std::string::npos);
}

TEST(Observer, NewPartThatIsNoCandidateIsUnidentified) {
  const Camera camera = test_camera();
  const TriangleMesh table = table_mesh(), box = box_mesh(0.06, 0.04, 0.03), stick = stick_mesh();
  const RangeImage before = render_depth(camera, {{&table, Eigen::Isometry3d::Identity()}});
  const RangeImage after = render_depth(
      camera, {{&table, Eigen::Isometry3d::Identity()}, {&box, resting_pose(box, 0, 0.3, 0, 0)}});
  const std::vector<ModelSurface> only_stick = {ModelSurface("stick", stick)};
  const TaskObservation observation = observe_task(camera, before, after, only_stick, {});
  EXPECT_EQ(observation.status, TaskObservation::Status::kUnidentified) << observation.summary;
  const TaskObservation none = observe_task(camera, before, after, {}, {});
  EXPECT_EQ(none.status, TaskObservation::Status::kUnidentified) << none.summary;
}

TEST(Observer, WrongSizeOrEmptyImagesAreInputErrors) {
  const Camera camera = test_camera(64, 48);
  const RangeImage good(64, 48, 0.7f);
  EXPECT_THROW(observe_task(camera, RangeImage(64, 47, 0.7f), good, {}, {}), InputError);
  EXPECT_THROW(observe_task(camera, good, RangeImage(64, 48, 0.0f), {}, {}), InputError);
  try {
    observe_task(camera, good, RangeImage(63, 48, 0.7f), {}, {});
    FAIL() << "expected InputError";
  } catch (const InputError& error) {
    EXPECT_EQ(error.message().rfind("after", 0), 0u) << error.what();
  }
}

}  // namespace
}  // namespace apo::observation
