// Tests of engine/observation/silhouette: the nearest-mask-pixel map against a brute-force search on
// seeded random masks; which points the camera saw through on a rendered scene (the tests' own
// ray-triangle renderer, not the project's Embree caster), and where it had no return; and the pose fit of a
// box whose side faces the camera sees edge-on, placed along them by its silhouette, on seeded noisy
// renderings.
//
//        camera (0, -0.45, 0.55), image x = world x
//            .
//             .      +---------+   box square to the axes: its +-x faces are edge-on,
//              .     |   box   |   only the top and the -y face return points
//   ------------.----+---------+------------ table z = 0
#include "engine/observation/silhouette.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <random>

#include "engine/observation/plane_segmentation.hpp"
#include "engine/observation/pose_fit.hpp"
#include "engine/observation/range_difference.hpp"
#include "tests/observation/observation_scenes.hpp"

namespace apo::observation {
namespace {

using namespace testing;

TEST(Silhouette, NearestMaskPixelAgreesWithBruteForce) {
  std::mt19937 random(7);
  const int width = 64, height = 48;
  Camera camera = test_camera(width, height);
  const RangeImage after(width, height, 1.0f);
  for (int trial = 0; trial < 20; ++trial) {
    // A few random discs and single pixels.
    std::vector<std::uint8_t> mask(static_cast<std::size_t>(width) * height, 0);
    std::uniform_int_distribution<int> u_of(0, width - 1), v_of(0, height - 1), radius_of(0, 5),
        count_of(1, 4);
    const int blobs = count_of(random);
    for (int b = 0; b < blobs; ++b) {
      const int cu = u_of(random), cv = v_of(random), r = radius_of(random);
      for (int v = 0; v < height; ++v)
        for (int u = 0; u < width; ++u)
          if ((u - cu) * (u - cu) + (v - cv) * (v - cv) <= r * r)
            mask[static_cast<std::size_t>(v) * width + u] = 1;
    }
    const Silhouette silhouette(camera, after, mask, 0.005, 8);
    int exact = 0, pixels = 0;
    for (int v = 0; v < height; ++v) {
      for (int u = 0; u < width; ++u) {
        const int nearest = silhouette.nearest_mask_pixel(u, v);
        ASSERT_GE(nearest, 0);
        ASSERT_TRUE(mask[static_cast<std::size_t>(nearest)]);
        // The brute-force nearest distance from the map's pixel (u, v clamped into the map).
        double best = 1e18;
        for (int i = 0; i < width * height; ++i) {
          if (!mask[static_cast<std::size_t>(i)]) continue;
          best = std::min(best, std::hypot(i % width - u, i / width - v));
        }
        // Pixels within the margin of the mask are inside the map (others are clamped into it).
        if (best > 8.0) continue;
        const double found = std::hypot(nearest % width - u, nearest / width - v);
        if (found < best + 1e-9) ++exact;
        ++pixels;
        EXPECT_LE(found, best + 1.0) << "trial " << trial << " pixel " << u << "," << v;
      }
    }
    EXPECT_GT(exact, 0.9 * pixels) << "trial " << trial;
  }
}

TEST(Silhouette, EmptyMaskHasNoNearestPixelAndSeesNothingThrough) {
  const Camera camera = test_camera(32, 24);
  const RangeImage after(32, 24, 2.0f);
  const Silhouette silhouette(camera, after, std::vector<std::uint8_t>(32 * 24, 0), 0.005);
  EXPECT_EQ(silhouette.nearest_mask_pixel(3, 4), -1);
  // A point in front of everything the camera saw is seen through; with no mask its target is itself.
  const Eigen::Vector3d p_W = back_project(camera, 10, 10, 0.5);
  Eigen::Vector3d target_W;
  EXPECT_TRUE(silhouette.seen_through(p_W, &target_W));
  EXPECT_LT((target_W - p_W).norm(), 1e-12);
}

// The table and a box at (x, y) on it, rendered before and after the box was put there.
struct BoxScene {
  Camera camera = test_camera();
  TriangleMesh table = table_mesh();
  TriangleMesh box = box_mesh(0.06, 0.04, 0.03);
  Eigen::Isometry3d X_WB = Eigen::Isometry3d::Identity();
  RangeImage before, after;
  RangeDifference difference;
};

BoxScene box_scene(double x, double y, double sigma, std::uint32_t seed) {
  BoxScene scene;
  scene.X_WB.translation() = Eigen::Vector3d(x, y, 0);
  const Eigen::Isometry3d I = Eigen::Isometry3d::Identity();
  scene.before = add_noise(render_depth(scene.camera, {{&scene.table, I}}), sigma, 0.002, seed);
  scene.after = add_noise(render_depth(scene.camera, {{&scene.table, I}, {&scene.box, scene.X_WB}}), sigma,
                          0.002, seed + 1);
  RangeDifferenceOptions options;
  options.depth_noise_m = sigma;
  scene.difference = range_difference(scene.before, scene.after, options);
  return scene;
}

TEST(Silhouette, PointsBeyondThePartAreSeenThroughAndHiddenOnesAreNot) {
  const BoxScene scene = box_scene(0.01, 0.02, 0.0, 1);
  const Silhouette silhouette(scene.camera, scene.after, scene.difference.appeared, 0.005);
  // The box's top face, 4 mm in from its edges: on the part, not seen through.
  for (double u = -0.026; u <= 0.026; u += 0.004) {
    for (double v = -0.016; v <= 0.016; v += 0.004) {
      EXPECT_FALSE(silhouette.seen_through(scene.X_WB * Eigen::Vector3d(u, v, 0.03))) << u << " " << v;
    }
  }
  // The same face moved 20 mm along +x (the camera's x): its far part hangs over the table, seen through;
  // each pull is a mask pixel's ray at the point's depth.
  int through = 0;
  for (double v = -0.016; v <= 0.016; v += 0.004) {
    const Eigen::Vector3d p_W = scene.X_WB * Eigen::Vector3d(0.045, v, 0.03);
    Eigen::Vector3d target_W;
    if (!silhouette.seen_through(p_W, &target_W)) continue;
    ++through;
    const Eigen::Vector3d at = project(scene.camera, target_W);
    EXPECT_NEAR(at.z(), project(scene.camera, p_W).z(), 1e-9);
    EXPECT_TRUE(
        silhouette.in_mask(static_cast<int>(std::lround(at.x())), static_cast<int>(std::lround(at.y()))));
    // The pull goes back towards the box (-x), by about the 15 mm of overhang.
    EXPECT_LT((target_W - p_W).x(), -0.010);
    EXPECT_GT((target_W - p_W).x(), -0.020);
  }
  EXPECT_EQ(through, 9);
  // Under the table below the box, and behind the camera: hidden or out of view, never seen through.
  EXPECT_FALSE(silhouette.seen_through(scene.X_WB * Eigen::Vector3d(0.0, 0.0, -0.02)));
  EXPECT_FALSE(silhouette.seen_through(scene.camera.X_WC * Eigen::Vector3d(0.0, 0.0, -0.1)));
}

// A pixel beyond the part with no return after the task: a dropout when the camera saw something there
// before (not seen through: the part may be there), empty space when it saw nothing before either (seen
// through, given the image before; the after image alone cannot tell).
TEST(Silhouette, NoReturnBeforeNorAfterIsSeenThroughAndADropoutIsNot) {
  BoxScene scene = box_scene(0.01, 0.02, 0.0, 1);
  // The box's top face moved 20 mm along +x: its far points hang over the table.
  const Eigen::Vector3d p_W = scene.X_WB * Eigen::Vector3d(0.045, 0.0, 0.03);
  const Eigen::Vector3d at = project(scene.camera, p_W);
  const std::size_t pixel = static_cast<std::size_t>(std::lround(at.y())) * scene.camera.width +
                            static_cast<std::size_t>(std::lround(at.x()));
  ASSERT_FALSE(scene.difference.appeared[pixel]);
  ASSERT_TRUE(Silhouette(scene.camera, scene.after, scene.difference.appeared, 0.005).seen_through(p_W));
  // No return after the task only: a dropout, with or without the image before.
  scene.after.pixels[pixel] = 0.0f;
  EXPECT_FALSE(Silhouette(scene.camera, scene.after, scene.difference.appeared, 0.005).seen_through(p_W));
  EXPECT_FALSE(Silhouette(scene.camera, scene.before, scene.after, scene.difference.appeared, 0.005)
                   .seen_through(p_W));
  // No return before either: nothing there; the pull still goes back to the box's mask.
  scene.before.pixels[pixel] = std::numeric_limits<float>::infinity();
  const Silhouette both(scene.camera, scene.before, scene.after, scene.difference.appeared, 0.005);
  Eigen::Vector3d target_W;
  EXPECT_TRUE(both.seen_through(p_W, &target_W));
  EXPECT_LT((target_W - p_W).x(), -0.010);
  EXPECT_FALSE(Silhouette(scene.camera, scene.after, scene.difference.appeared, 0.005).seen_through(p_W));
  // A point on the part itself stays unseen-through.
  EXPECT_FALSE(both.seen_through(scene.X_WB * Eigen::Vector3d(0.0, 0.0, 0.03)));
}

// A flying pixel (kUnknown) says nothing: a point beyond the part projecting onto it is not seen
// through, and the pixel is no mask pixel, nor anyone's nearest.
TEST(Silhouette, AnUnknownPixelIsNeitherSeenThroughNorInTheMask) {
  BoxScene scene = box_scene(0.01, 0.02, 0.0, 1);
  const Eigen::Vector3d p_W = scene.X_WB * Eigen::Vector3d(0.045, 0.0, 0.03);
  const Eigen::Vector3d at = project(scene.camera, p_W);
  const int u = static_cast<int>(std::lround(at.x())), v = static_cast<int>(std::lround(at.y()));
  const std::size_t pixel = static_cast<std::size_t>(v) * scene.camera.width + static_cast<std::size_t>(u);
  ASSERT_TRUE(Silhouette(scene.camera, scene.after, scene.difference.appeared, 0.005).seen_through(p_W));
  std::vector<std::uint8_t> appeared = scene.difference.appeared;
  appeared[pixel] = Silhouette::kUnknown;
  const Silhouette unknown(scene.camera, scene.after, appeared, 0.005);
  EXPECT_FALSE(unknown.seen_through(p_W));
  EXPECT_FALSE(unknown.in_mask(u, v));
  EXPECT_NE(unknown.nearest_mask_pixel(u, v), static_cast<int>(pixel));
  // A mask pixel made unknown leaves the mask too.
  const std::size_t on_part = static_cast<std::size_t>(scene.difference.regions[0].pixels[0]);
  appeared[on_part] = Silhouette::kUnknown;
  const int pu = static_cast<int>(on_part % scene.camera.width),
            pv = static_cast<int>(on_part / scene.camera.width);
  EXPECT_FALSE(Silhouette(scene.camera, scene.after, appeared, 0.005).in_mask(pu, pv));
  EXPECT_TRUE(Silhouette(scene.camera, scene.after, scene.difference.appeared, 0.005).in_mask(pu, pv));
}

TEST(Silhouette, PlacesABoxWhoseSideFacesAreSeenEdgeOn) {
  // Seeded random positions and noise; the box square to the camera's x axis, which only its
  // silhouette fixes (about 2.3 mm a pixel here).
  std::mt19937 random(31);
  std::uniform_real_distribution<double> place(-0.05, 0.05);
  const ModelSurface model("box", box_mesh(0.06, 0.04, 0.03));
  double worst = 0.0;
  for (int trial = 0; trial < 6; ++trial) {
    const double sigma = 0.001;
    const BoxScene scene = box_scene(place(random), place(random), sigma, 40 + 2 * trial);
    const std::vector<Eigen::Vector3d> points_W =
        back_project(scene.camera, scene.after, scene.difference.all_pixels()).points_W;
    PlaneSegmentationOptions plane_options;
    plane_options.distance_tolerance_m = 2.5 * sigma;
    const auto regions = segment_planes(points_W, scene.camera.X_WC.translation(), plane_options);
    PoseFitOptions options;
    options.depth_noise_m = sigma;
    const Silhouette silhouette(scene.camera, scene.after, scene.difference.appeared, 0.005);
    const PoseFit fit =
        fit_pose(model, points_W, regions, scene.camera.X_WC.translation(), options, &silhouette);
    ASSERT_GT(fit.hypotheses, 0);
    // Modulo the box's symmetries, the vertices' worst displacement.
    const PoseError error = pose_error(scene.box, fit.X_WB, scene.X_WB);
    worst = std::max(worst, error.max_vertex_m);
    // Along the camera's x (edge-on faces) within half a pixel's footprint at the box: the silhouette
    // is known to a pixel, and each of the two outlines to half of one.
    const double pixel_m = project(scene.camera, scene.X_WB.translation()).z() / scene.camera.fx;
    EXPECT_LT(std::abs((fit.X_WB.translation() - scene.X_WB.translation()).x()), 0.5 * pixel_m)
        << "trial " << trial;
    EXPECT_LT(error.max_vertex_m, 0.0015) << "trial " << trial;
    EXPECT_LT(fit.silhouette_cost, 0.05) << "trial " << trial;
  }
  RecordProperty("worst_vertex_error_um", static_cast<int>(worst * 1e6));
}

}  // namespace
}  // namespace apo::observation
