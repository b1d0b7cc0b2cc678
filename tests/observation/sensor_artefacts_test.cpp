// Tests of sensor_artefacts, each artefact against an independent computation or a statistical property
// with a fixed seed: noise whose sample deviation scales with the square of the depth, quantisation of
// depth and of disparity, grazing dropouts against the angle computed from the plane's normal, dark
// dropouts, flying pixels only on depth edges and between the two depths, the projector's shadow
// against a segment-box test computed here, perturbed intrinsics within their bound; and that the
// simulator's range images carry them and repeat for a seed.
#include "engine/observation/sensor_artefacts.hpp"

#include <gtest/gtest.h>

#include <cmath>

#include "engine/geometry/angle.hpp"
#include "engine/geometry/box_mesh.hpp"
#include "engine/observation/sensor_simulator.hpp"
#include "tests/observation/observation_scenes.hpp"

namespace apo::observation {
namespace {

// A camera of `width` x `height` pixels and focal length `f` (pixels), 1 m above z = 0 looking straight
// down (its z along the world's -z, its x along the world's x).
Camera looking_down(int width, int height, double f) {
  return testing::look_at(width, height, f, Eigen::Vector3d(0, 0, 1), Eigen::Vector3d::Zero());
}

// The images of a synthetic view of the given depth: grey 100, head-on, lit by the projector.
struct SyntheticView {
  Image<float> depth, shade, incidence;
  Image<std::uint8_t> shadowed;
  explicit SyntheticView(const Image<float>& d)
      : depth(d),
        shade(d.width, d.height, 100.0f),
        incidence(d.width, d.height, 1.0f),
        shadowed(d.width, d.height, 0) {}
  ArtefactInputs inputs(double fx = 500) const { return {&depth, &shade, &incidence, &shadowed, fx}; }
};

// The sample mean and standard deviation of the depth error.
std::pair<double, double> error_statistics(const Image<float>& sensed, double z) {
  double sum = 0, sum2 = 0;
  for (const float p : sensed.pixels) {
    sum += p - z;
    sum2 += (p - z) * (p - z);
  }
  const double n = static_cast<double>(sensed.pixels.size()), mean = sum / n;
  return {mean, std::sqrt(sum2 / n - mean * mean)};
}

TEST(SensorArtefacts, AllAreOffByDefaultAndLeaveTheDepthAsItWas) {
  const SensorArtefacts none;
  EXPECT_FALSE(none.any());
  Image<float> depth(40, 30, 0.7f);
  depth.at(3, 4) = 0;
  depth.at(10, 10) = 0.3f;  // An edge, which makes no flying pixel unless asked.
  const SyntheticView view(depth);
  std::mt19937_64 rng(1);
  EXPECT_EQ(apply_depth_artefacts(view.inputs(), none, rng), depth);
}

TEST(SensorArtefacts, NoiseDeviationGrowsWithTheSquareOfTheDepth) {
  SensorArtefacts a;
  a.noise_at_1m = 0.002;
  std::mt19937_64 rng(3);
  // 40 000 samples at each depth: the sample deviation is within 1.5% of k z^2 (its own error is 0.35%).
  const auto [mean_near, sigma_near] = error_statistics(
      apply_depth_artefacts(SyntheticView(Image<float>(200, 200, 0.5f)).inputs(), a, rng), 0.5);
  const auto [mean_far, sigma_far] = error_statistics(
      apply_depth_artefacts(SyntheticView(Image<float>(200, 200, 1.5f)).inputs(), a, rng), 1.5);
  EXPECT_NEAR(sigma_near, 0.002 * 0.25, 0.015 * 0.002 * 0.25);
  EXPECT_NEAR(sigma_far, 0.002 * 2.25, 0.015 * 0.002 * 2.25);
  EXPECT_NEAR(sigma_far / sigma_near, 9.0, 0.3);
  EXPECT_NEAR(mean_near, 0, 4 * 0.0005 / 200);
  EXPECT_NEAR(mean_far, 0, 4 * 0.0045 / 200);
}

TEST(SensorArtefacts, DepthStepRoundsToTheNearestMultiple) {
  std::mt19937 random(4);
  std::uniform_real_distribution<float> z(0.3f, 1.2f);
  Image<float> depth(50, 40);
  for (float& p : depth.pixels) p = z(random);
  SensorArtefacts a;
  a.depth_step = 0.002;
  std::mt19937_64 rng(1);
  const Image<float> sensed = apply_depth_artefacts(SyntheticView(depth).inputs(), a, rng);
  for (std::size_t i = 0; i < depth.pixels.size(); ++i) {
    const double steps = sensed.pixels[i] / 0.002;
    EXPECT_NEAR(steps, std::round(steps), 1e-3) << i;
    EXPECT_LE(std::abs(sensed.pixels[i] - depth.pixels[i]), 0.001 + 1e-6) << i;
  }
}

// Stereo and structured light measure the disparity fx * b / z; quantising it makes depth steps that grow
// as z^2 / (fx * b).
TEST(SensorArtefacts, DisparityStepRoundsTheDisparityToItsStep) {
  std::mt19937 random(5);
  std::uniform_real_distribution<float> z(0.3f, 1.5f);
  Image<float> depth(50, 40);
  for (float& p : depth.pixels) p = z(random);
  SensorArtefacts a;
  a.projector_baseline = 0.075;
  a.disparity_step = 0.125;
  const double fx = 550;
  std::mt19937_64 rng(1);
  const Image<float> sensed = apply_depth_artefacts(SyntheticView(depth).inputs(fx), a, rng);
  double largest_change = 0;
  for (std::size_t i = 0; i < depth.pixels.size(); ++i) {
    const double disparity = fx * 0.075 / sensed.pixels[i], true_disparity = fx * 0.075 / depth.pixels[i];
    EXPECT_NEAR(disparity / 0.125, std::round(disparity / 0.125), 1e-3) << i;
    EXPECT_LE(std::abs(disparity - true_disparity), 0.0625 + 1e-4) << i;
    largest_change =
        std::max(largest_change, static_cast<double>(std::abs(sensed.pixels[i] - depth.pixels[i])));
  }
  // At 1.5 m half a step of disparity is 0.0625 * z^2 / (fx b) = 3.4 mm.
  EXPECT_GT(largest_change, 0.002);
}

// A camera 1 m above a table, looking down with a 90 degree field of view: the angle between a pixel's
// ray and the table's normal grows from 0 at the centre to 55 degrees at the corners.
//        camera
//        / | \        ray at angle theta to the normal (0, 0, 1)
//  =====+==+==+=====  table z = 0
TEST(SensorArtefacts, GrazingDropoutRemovesExactlyThePixelsBeyondTheAngle) {
  const Camera camera = looking_down(80, 60, 40);
  const TriangleMesh table = geometry::box_mesh({-5, -5, -0.05}, {5, 5, 0});
  SensorOptions options;
  options.camera = camera;
  const RayCastDevice device;
  const View view = render_view(device, {{"table", &table, Eigen::Isometry3d::Identity(), 0.6}}, options);
  SensorArtefacts a;
  a.grazing_degrees = 35;
  std::mt19937_64 rng(1);
  const Image<float> sensed =
      apply_depth_artefacts({&view.depth, &view.shade, &view.incidence, &view.shadowed, camera.fx}, a, rng);
  int kept = 0, dropped = 0;
  for (int v = 0; v < camera.height; ++v) {
    for (int u = 0; u < camera.width; ++u) {
      const Eigen::Vector3d ray = camera.ray_C(u, v);
      const double angle = geometry::degrees(std::acos(1 / ray.norm()));  // The normal is C's -z.
      ASSERT_GT(view.depth.at(u, v), 0);
      if (std::abs(angle - 35) < 0.01) continue;
      if (angle < 35) {
        EXPECT_EQ(sensed.at(u, v), view.depth.at(u, v)) << u << " " << v;
        ++kept;
      } else {
        EXPECT_EQ(sensed.at(u, v), 0) << u << " " << v;
        ++dropped;
      }
    }
  }
  EXPECT_GT(kept, 500);
  EXPECT_GT(dropped, 500);
}

TEST(SensorArtefacts, DarkDropoutRemovesExactlyThePixelsBelowTheLevel) {
  SyntheticView view(Image<float>(64, 8, 0.6f));
  for (int v = 0; v < 8; ++v) {
    for (int u = 0; u < 64; ++u) view.shade.at(u, v) = 4.0f * u + 0.5f * v;
  }
  SensorArtefacts a;
  a.dark_level = 60;
  std::mt19937_64 rng(1);
  const Image<float> sensed = apply_depth_artefacts(view.inputs(), a, rng);
  for (std::size_t i = 0; i < sensed.pixels.size(); ++i) {
    EXPECT_EQ(sensed.pixels[i], view.shade.pixels[i] < 60 ? 0.0f : 0.6f) << i;
  }
}

// A square 0.5 m away in front of a wall 0.8 m away: the pixels on either side of its outline see a mix.
TEST(SensorArtefacts, FlyingPixelsLieOnlyOnDepthEdgesBetweenTheTwoDepths) {
  Image<float> depth(60, 50, 0.8f);
  for (int v = 15; v < 35; ++v) {
    for (int u = 20; u < 45; ++u) depth.at(u, v) = 0.5f;
  }
  depth.at(0, 0) = 0;  // No return: no edge with it.
  SensorArtefacts a;
  a.flying_jump = 0.05;
  std::mt19937_64 rng(7);
  const Image<float> sensed = apply_depth_artefacts(SyntheticView(depth).inputs(), a, rng);
  int edge = 0, flying = 0;
  for (int v = 0; v < depth.height; ++v) {
    for (int u = 0; u < depth.width; ++u) {
      // On an edge when a 4-neighbour with a return is more than 5 cm nearer or farther.
      bool on_edge = false;
      const int du[4] = {1, -1, 0, 0}, dv[4] = {0, 0, 1, -1};
      for (int k = 0; k < 4; ++k) {
        const int un = u + du[k], vn = v + dv[k];
        if (un < 0 || vn < 0 || un >= depth.width || vn >= depth.height) continue;
        on_edge = on_edge || (depth.at(un, vn) > 0 && depth.at(u, v) > 0 &&
                              std::abs(depth.at(un, vn) - depth.at(u, v)) > 0.05);
      }
      edge += on_edge;
      if (!on_edge) {
        EXPECT_EQ(sensed.at(u, v), depth.at(u, v)) << u << " " << v;
        continue;
      }
      EXPECT_GE(sensed.at(u, v), 0.5f) << u << " " << v;
      EXPECT_LE(sensed.at(u, v), 0.8f) << u << " " << v;
      flying += sensed.at(u, v) != depth.at(u, v);
    }
  }
  EXPECT_EQ(edge, (25 * 20 - 23 * 18) + (2 * 25 + 2 * 20));  // Both sides of the square's outline.
  EXPECT_GT(flying, edge * 9 / 10);
}

// The camera 1 m above a table looking down, the projector 0.3 m along C's x (W's x); a box 20 cm high
// casts the projector's shadow on the table, on the side away from the projector.
//   camera   projector
//      *-------*
//          /        the table point P is hidden when the segment projector-P passes through the box
//     [box]  /
//  ====###==P==== table z = 0  (### shadow)
TEST(SensorArtefacts, ShadowPixelsAreThoseTheProjectorCannotSee) {
  const Camera camera = looking_down(160, 120, 200);
  const Eigen::Vector3d box_min(-0.08, -0.05, 0), box_max(0.02, 0.06, 0.2);
  const TriangleMesh table = geometry::box_mesh({-5, -5, -0.05}, {5, 5, 0});
  const TriangleMesh box = geometry::box_mesh(box_min, box_max);
  SensorOptions options;
  options.camera = camera;
  options.artefacts.projector_baseline = 0.3;
  const RayCastDevice device;
  const View view = render_view(device,
                                {{"table", &table, Eigen::Isometry3d::Identity(), 0.6},
                                 {"box", &box, Eigen::Isometry3d::Identity(), 0.8}},
                                options);
  const Eigen::Vector3d p_WP(0.3, 0, 1);
  // Whether the segment from the projector to p_W passes through the box grown by `margin` (slab test),
  // ending 2 mm before p_W (so that p_W's own face, grown, does not count).
  const auto blocked = [&](const Eigen::Vector3d& p_W, double margin) {
    const Eigen::Vector3d d = p_W - p_WP;
    double t0 = 0, t1 = 1 - 0.002 / d.norm();
    for (int k = 0; k < 3; ++k) {
      const double lo = box_min[k] - margin, hi = box_max[k] + margin;
      if (std::abs(d[k]) < 1e-12) {
        if (p_WP[k] < lo || p_WP[k] > hi) return false;
        continue;
      }
      double a = (lo - p_WP[k]) / d[k], b = (hi - p_WP[k]) / d[k];
      if (a > b) std::swap(a, b);
      t0 = std::max(t0, a);
      t1 = std::min(t1, b);
    }
    return t0 < t1;
  };
  SensorArtefacts a = options.artefacts;
  std::mt19937_64 rng(1);
  const Image<float> sensed =
      apply_depth_artefacts({&view.depth, &view.shade, &view.incidence, &view.shadowed, camera.fx}, a, rng);
  int shadow = 0, lit = 0;
  for (int v = 0; v < camera.height; ++v) {
    for (int u = 0; u < camera.width; ++u) {
      ASSERT_GT(view.depth.at(u, v), 0);
      const Eigen::Vector3d p_W = camera.X_WC * camera.backproject_C(u, v, view.depth.at(u, v));
      // Near the shadow's outline (within 0.3 mm of the box's edges) either answer is right.
      const bool hidden = blocked(p_W, -0.0003), visible = !blocked(p_W, 0.0003);
      if (hidden == visible) continue;
      EXPECT_EQ(view.shadowed.at(u, v), hidden ? 1 : 0) << u << " " << v;
      EXPECT_EQ(sensed.at(u, v), hidden ? 0.0f : view.depth.at(u, v)) << u << " " << v;
      (hidden ? shadow : lit) += 1;
    }
  }
  EXPECT_GT(shadow, 150);
  EXPECT_GT(lit, 5000);
}

TEST(SensorArtefacts, PerturbedIntrinsicsStayWithinTheErrorAndRepeatForASeed) {
  Camera nominal;
  nominal.X_WC.translation() = Eigen::Vector3d(0.1, 0.2, 0.3);
  const Camera same = perturbed_intrinsics(nominal, 0, 5);
  EXPECT_EQ(same.fx, nominal.fx);
  EXPECT_EQ(same.cx, nominal.cx);
  for (std::uint64_t seed = 1; seed <= 20; ++seed) {
    const Camera c = perturbed_intrinsics(nominal, 0.01, seed);
    EXPECT_LE(std::abs(c.fx / nominal.fx - 1), 0.01);
    EXPECT_LE(std::abs(c.fy / nominal.fy - 1), 0.01);
    EXPECT_LE(std::abs(c.cx - nominal.cx), 0.01 * nominal.width);
    EXPECT_LE(std::abs(c.cy - nominal.cy), 0.01 * nominal.height);
    EXPECT_NE(c.fx, nominal.fx);
    EXPECT_NE(c.cy, nominal.cy);
    EXPECT_EQ(c.width, nominal.width);
    EXPECT_EQ(c.X_WC.matrix(), nominal.X_WC.matrix());
    EXPECT_EQ(perturbed_intrinsics(nominal, 0.01, seed).fx, c.fx);
    EXPECT_NE(perturbed_intrinsics(nominal, 0.01, seed + 100).fx, c.fx);
  }
}

// The simulator's range image carries the artefacts (here the dark surfaces' dropouts), repeats for a
// seed, and without artefacts is what it always was.
TEST(SensorArtefacts, SimulatedRangeImagesCarryTheArtefactsAndRepeat) {
  const Camera camera = looking_down(64, 48, 80);
  const TriangleMesh table = geometry::box_mesh({-5, -5, -0.05}, {5, 5, 0});
  const TriangleMesh box = geometry::box_mesh({-0.1, -0.1, 0}, {0.1, 0.1, 0.05});
  SensorOptions options;
  options.camera = camera;
  options.dropout = 0;
  const Scene scene = {{"table", &table, Eigen::Isometry3d::Identity(), 0.2},
                       {"box", &box, Eigen::Isometry3d::Identity(), 0.9}};
  const RayCastDevice device;
  const View view = render_view(device, scene, options);
  std::mt19937_64 plain_rng(3);
  const DepthImage plain = sense_depth(view, options, plain_rng);
  options.artefacts.dark_level = 100;  // The table (albedo 0.2) is below, the box above.
  options.artefacts.noise_at_1m = 0.001;
  std::mt19937_64 rng_a(3), rng_b(3);
  const DepthImage a = sense_depth(view, options, rng_a), b = sense_depth(view, options, rng_b);
  EXPECT_EQ(a, b);
  int box_pixels = 0;
  for (std::size_t i = 0; i < a.pixels.size(); ++i) {
    if (view.object.pixels[i] == 0) {
      EXPECT_EQ(a.pixels[i], 0) << i;
    } else if (view.object.pixels[i] == 1) {
      EXPECT_GT(a.pixels[i], 0) << i;
      ++box_pixels;
    }
    EXPECT_NEAR(plain.pixels[i] * options.depth_scale, view.depth.pixels[i], 0.51 * options.depth_scale);
  }
  EXPECT_GT(box_pixels, 100);
  EXPECT_NE(a, plain);
}

}  // namespace
}  // namespace apo::observation
