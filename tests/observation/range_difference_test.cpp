// Tests of engine/observation/range_difference: rendered scenes with known truth (which pixel sees the
// new object), at several noise levels, and the no-change and removal cases.
#include "engine/observation/range_difference.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "engine/core/input_error.hpp"
#include "tests/observation/observation_scenes.hpp"

namespace apo::observation {
namespace {

using namespace testing;

//   camera
//     \        box (new)
//      \      ____
//       \    |    |   block (already there)
//  ______\___|____|____[__]______ table
TEST(RangeDifference, NewBoxPixelsAreFoundAtEachNoiseLevel) {
  const Camera camera = test_camera();
  const TriangleMesh table = table_mesh(), box = box_mesh(0.06, 0.04, 0.03), block = block_with_hole_mesh();
  const Eigen::Isometry3d X_WBlock = resting_pose(block, 0, 0.3, 0.10, 0.05);
  const Eigen::Isometry3d X_WBox = resting_pose(box, 0, 0.7, -0.05, 0.0);
  const RangeImage before_clean =
      render_depth(camera, {{&table, Eigen::Isometry3d::Identity()}, {&block, X_WBlock}});
  std::vector<int> hit;
  const RangeImage after_clean = render_depth(
      camera, {{&table, Eigen::Isometry3d::Identity()}, {&block, X_WBlock}, {&box, X_WBox}}, &hit);
  for (double sigma : {0.0, 0.001, 0.002}) {
    SCOPED_TRACE(sigma);
    RangeDifferenceOptions options;
    options.depth_noise_m = sigma;
    const RangeDifference difference = range_difference(add_noise(before_clean, sigma, 0.01, 1),
                                                        add_noise(after_clean, sigma, 0.01, 2), options);
    ASSERT_FALSE(difference.empty());
    // Precision and recall against the renderer's truth (object 2 is the box).
    int true_positive = 0, found = 0, truth = 0;
    for (std::size_t i = 0; i < hit.size(); ++i) {
      truth += hit[i] == 2;
      found += difference.appeared[i];
      true_positive += difference.appeared[i] && hit[i] == 2;
    }
    EXPECT_GT(truth, 200);
    EXPECT_GT(true_positive, 0.93 * truth);
    EXPECT_GT(true_positive, 0.9 * found);
    EXPECT_EQ(difference.regions.size(), 1u);
    EXPECT_NEAR(difference.regions[0].mean_decrease_m, 0.03, 0.03);
  }
}

TEST(RangeDifference, SameSceneWithFreshNoiseHasNoChange) {
  const Camera camera = test_camera();
  const TriangleMesh table = table_mesh(), box = box_mesh(0.06, 0.04, 0.03);
  const RangeImage clean = render_depth(
      camera, {{&table, Eigen::Isometry3d::Identity()}, {&box, resting_pose(box, 0, 0.2, 0, 0)}});
  for (std::uint32_t seed = 1; seed <= 4; ++seed) {
    for (double sigma : {0.0, 0.001, 0.004}) {
      RangeDifferenceOptions options;
      options.depth_noise_m = sigma;
      const RangeDifference difference = range_difference(add_noise(clean, sigma, 0.02, seed),
                                                          add_noise(clean, sigma, 0.02, seed + 100), options);
      EXPECT_TRUE(difference.empty())
          << "sigma " << sigma << " seed " << seed << ": " << difference.regions.size()
          << " regions, first of " << difference.regions[0].pixels.size();
    }
  }
}

TEST(RangeDifference, RemovedObjectIsNotAnAppearance) {
  const Camera camera = test_camera();
  const TriangleMesh table = table_mesh(), box = box_mesh(0.06, 0.04, 0.03);
  const RangeImage with_box = render_depth(
      camera, {{&table, Eigen::Isometry3d::Identity()}, {&box, resting_pose(box, 0, 0.2, 0, 0)}});
  const RangeImage without = render_depth(camera, {{&table, Eigen::Isometry3d::Identity()}});
  const RangeDifference difference = range_difference(with_box, without);
  EXPECT_TRUE(difference.empty());
  EXPECT_GT(difference.disappeared_pixels, 200);
}

TEST(RangeDifference, ImagesOfDifferentSizesAreAnInputError) {
  EXPECT_THROW(range_difference(RangeImage(10, 10, 1.0f), RangeImage(10, 11, 1.0f)), InputError);
}

TEST(RangeDifference, RegionsAreConnectedAndLargestFirst) {
  // Two separate squares of different size appear on a flat background.
  RangeImage before(40, 30, 1.0f), after = before;
  for (int v = 2; v < 10; ++v)
    for (int u = 2; u < 10; ++u) after.at(u, v) = 0.9f;
  for (int v = 15; v < 28; ++v)
    for (int u = 20; u < 35; ++u) after.at(u, v) = 0.95f;
  RangeDifferenceOptions options;
  options.window_radius = 1;
  const RangeDifference difference = range_difference(before, after, options);
  ASSERT_EQ(difference.regions.size(), 2u);
  EXPECT_EQ(difference.regions[0].pixels.size(), 13u * 15u);
  EXPECT_EQ(difference.regions[1].pixels.size(), 8u * 8u);
  EXPECT_NEAR(difference.regions[0].mean_decrease_m, 0.05, 1e-6);
  EXPECT_EQ(difference.all_pixels().size(), 13u * 15u + 64u);
}

// A wall seen from 0.4 m (top row) to 2 m (bottom row), twice with fresh noise that grows with the square
// of the depth (0.5 mm floor, 3 mm at 1 m: 12 mm at 2 m), drawn here per pixel; in the second image a
// square 30 mm nearer at 0.5 m. Told the noise at each depth, the difference is the square alone; told
// the floor alone, the far rows' noise is change too.
//   row 0    0.4 m  ............
//                   ...[##]..... the square, 30 mm nearer
//   row 119  2.0 m  ............
TEST(RangeDifference, NoiseGrowingWithDepthIsNoChangeWhenTold) {
  const int width = 160, height = 120;
  const double floor_m = 0.0005, at_1m_m = 0.003;
  std::mt19937 rng(7);
  std::normal_distribution<double> gauss;
  const auto noisy = [&](bool square) {
    RangeImage image(width, height, 0.0f);
    for (int v = 0; v < height; ++v) {
      for (int u = 0; u < width; ++u) {
        double z = 0.4 + 1.6 * v / (height - 1);
        const bool inside = square && u >= 40 && u < 60 && v >= 5 && v < 25;
        if (inside) z -= 0.03;
        const double sigma = std::hypot(floor_m, at_1m_m * z * z);
        image.at(u, v) = static_cast<float>(z + sigma * gauss(rng));
      }
    }
    return image;
  };
  const RangeImage before = noisy(false), after = noisy(true);
  RangeDifferenceOptions options;
  options.depth_noise_m = floor_m;
  options.depth_noise_at_1m_m = at_1m_m;
  const RangeDifference told = range_difference(before, after, options);
  ASSERT_EQ(told.regions.size(), 1u);
  int inside = 0;
  for (int pixel : told.regions[0].pixels) {
    const int u = pixel % width, v = pixel / width;
    inside += u >= 40 && u < 60 && v >= 5 && v < 25;
  }
  EXPECT_GT(inside, 0.95 * 400);
  EXPECT_GT(inside, 0.95 * told.regions[0].pixels.size());

  options.depth_noise_at_1m_m = 0.0;
  EXPECT_GT(range_difference(before, after, options).regions.size(), 1u);
}

}  // namespace
}  // namespace apo::observation
