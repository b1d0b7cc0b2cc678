// Tests of engine/observation/model_identification: among four candidates (box, L-shape, block with a
// hole, stick), the one placed at a seeded random resting pose is identified at 0 and 1 mm noise; and
// the free-space violation is near zero at the true pose and large at a wrong one.
#include "engine/observation/model_identification.hpp"

#include <gtest/gtest.h>

#include <random>

#include "engine/geometry/angle.hpp"
#include "engine/observation/range_difference.hpp"
#include "tests/observation/observation_scenes.hpp"

namespace apo::observation {
namespace {

using namespace testing;

std::vector<TriangleMesh> meshes() {
  return {box_mesh(0.06, 0.04, 0.03), l_shape_mesh(), block_with_hole_mesh(), stick_mesh()};
}
const char* const kNames[] = {"box", "l-shape", "block", "stick"};

std::vector<ModelSurface> surfaces(const std::vector<TriangleMesh>& all) {
  std::vector<ModelSurface> models;
  for (std::size_t i = 0; i < all.size(); ++i) models.emplace_back(kNames[i], all[i]);
  return models;
}

TEST(ModelIdentification, PlacedModelIsIdentifiedAmongFourCandidates) {
  const Camera camera = test_camera();
  const TriangleMesh table = table_mesh();
  const std::vector<TriangleMesh> all = meshes();
  const std::vector<ModelSurface> models = surfaces(all);
  std::mt19937 random(31);
  std::uniform_real_distribution<double> yaw(-kPi, kPi), place(-0.08, 0.08);
  std::uniform_int_distribution<int> face(0, 5);
  for (std::size_t placed = 0; placed < all.size(); ++placed) {
    for (double sigma : {0.0, 0.001}) {
      for (int trial = 0; trial < 2; ++trial) {
        // The block lies with its hole up or down (the paper's block is placed hole up).
        const int down = placed == 2 ? 0 : face(random);
        const Eigen::Isometry3d X_WB =
            resting_pose(all[placed], down, yaw(random), place(random), place(random));
        SCOPED_TRACE(::testing::Message() << kNames[placed] << " sigma " << sigma << " trial " << trial);
        const RangeImage before = add_noise(render_depth(camera, {{&table, Eigen::Isometry3d::Identity()}}),
                                            sigma, 0.01, 3 + trial);
        const RangeImage after =
            add_noise(render_depth(camera, {{&table, Eigen::Isometry3d::Identity()}, {&all[placed], X_WB}}),
                      sigma, 0.01, 50 + trial);
        RangeDifferenceOptions difference_options;
        difference_options.depth_noise_m = sigma;
        const auto points =
            back_project(camera, after, range_difference(before, after, difference_options).all_pixels());
        PlaneSegmentationOptions plane_options;
        plane_options.distance_tolerance_m = std::max(0.003, 2.5 * sigma);
        const auto regions = segment_planes(points.points_W, camera.X_WC.translation(), plane_options);
        IdentificationOptions options;
        options.fit.depth_noise_m = sigma;
        const Identification identification =
            identify(models, points.points_W, regions, camera, after, options);
        ::testing::Message scores;
        for (const auto& c : identification.candidates)
          scores << c.model << " inliers " << c.fit.inlier_fraction << " violation " << c.violation
                 << " cost " << c.fit.cost << " score " << c.score << "; ";
        ASSERT_EQ(identification.status, Identification::Status::kIdentified) << scores;
        EXPECT_EQ(identification.best, static_cast<int>(placed)) << scores;
        const PoseError error =
            pose_error(all[placed], identification.candidates[identification.best].fit.X_WB, X_WB);
        EXPECT_LT(error.position_m, 0.003) << scores;
        EXPECT_LT(error.max_vertex_m, 0.005) << scores;
        EXPECT_LT(error.angle_rad, geometry::radians(2.0)) << scores;
      }
    }
  }
}

TEST(ModelIdentification, FreeSpaceViolationIsSmallAtTheTruePoseAndLargeWhenShifted) {
  const Camera camera = test_camera();
  const TriangleMesh table = table_mesh(), box = box_mesh(0.06, 0.04, 0.03);
  const ModelSurface model("box", box);
  const Eigen::Isometry3d X_WB = resting_pose(box, 0, 0.5, 0.01, 0.02);
  const RangeImage after = render_depth(camera, {{&table, Eigen::Isometry3d::Identity()}, {&box, X_WB}});
  EXPECT_LT(free_space_violation(model, X_WB, camera, after, 0.005), 0.08);
  Eigen::Isometry3d shifted = X_WB;
  shifted.translation().x() += 0.05;
  EXPECT_GT(free_space_violation(model, shifted, camera, after, 0.005), 0.5);
}

// The candidates are fitted by as many threads as asked; each fit is the candidate's own, and the best
// is chosen in the order of the models, so the count of threads changes nothing, bit for bit.
TEST(ModelIdentification, ThreadCountDoesNotChangeTheResult) {
  const Camera camera = test_camera();
  const TriangleMesh table = table_mesh();
  const std::vector<TriangleMesh> all = meshes();
  const std::vector<ModelSurface> models = surfaces(all);
  const Eigen::Isometry3d I = Eigen::Isometry3d::Identity();
  const Eigen::Isometry3d X_WB = resting_pose(all[1], 2, 0.7, 0.02, -0.03);
  const RangeImage before = add_noise(render_depth(camera, {{&table, I}}), 0.001, 0.01, 7);
  const RangeImage after = add_noise(render_depth(camera, {{&table, I}, {&all[1], X_WB}}), 0.001, 0.01, 8);
  RangeDifferenceOptions difference_options;
  difference_options.depth_noise_m = 0.001;
  const auto points =
      back_project(camera, after, range_difference(before, after, difference_options).all_pixels());
  PlaneSegmentationOptions plane_options;
  plane_options.distance_tolerance_m = 0.003;
  const auto regions = segment_planes(points.points_W, camera.X_WC.translation(), plane_options);
  IdentificationOptions options;
  options.fit.depth_noise_m = 0.001;
  options.threads = 1;
  const Identification one = identify(models, points.points_W, regions, camera, after, options);
  ASSERT_EQ(one.status, Identification::Status::kIdentified);
  for (int threads : {2, 3, 8}) {
    SCOPED_TRACE(::testing::Message() << threads << " threads");
    options.threads = threads;
    const Identification many = identify(models, points.points_W, regions, camera, after, options);
    EXPECT_EQ(many.status, one.status);
    EXPECT_EQ(many.best, one.best);
    ASSERT_EQ(many.candidates.size(), one.candidates.size());
    for (std::size_t i = 0; i < one.candidates.size(); ++i) {
      EXPECT_EQ(many.candidates[i].model, one.candidates[i].model);
      EXPECT_TRUE(many.candidates[i].fit.X_WB.isApprox(one.candidates[i].fit.X_WB, 0.0));
      EXPECT_EQ(many.candidates[i].fit.cost, one.candidates[i].fit.cost);
      EXPECT_EQ(many.candidates[i].violation, one.candidates[i].violation);
      EXPECT_EQ(many.candidates[i].score, one.candidates[i].score);
    }
  }
}

TEST(ModelIdentification, NoCandidateIsAStatus) {
  const Camera camera = test_camera(32, 24);
  const Identification identification = identify({}, {}, {}, camera, RangeImage(32, 24, 1.0f));
  EXPECT_EQ(identification.status, Identification::Status::kNoCandidate);
  EXPECT_EQ(identification.best, -1);
}

}  // namespace
}  // namespace apo::observation
