// Tests of sensor_simulator: depth and shading against analytic values for a box on a table seen from
// above, noise and dropout statistics, still periods constant up to noise, reproducible seeds, and the
// structure and truth of a simulated demonstration.
#include "engine/observation/sensor_simulator.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <random>

#include "engine/geometry/angle.hpp"
#include "tests/observation/simulated_scene.hpp"

namespace apo::observation {
namespace {

using namespace testing;

// A camera 1 m above the world origin looking straight down: C's x along W's x, C's y along -y.
Camera camera_looking_down(int width, int height) {
  Camera camera;
  camera.width = width;
  camera.height = height;
  camera.fx = camera.fy = 2.0 * width;
  camera.cx = 0.5 * (width - 1);
  camera.cy = 0.5 * (height - 1);
  camera.X_WC.linear() = Eigen::Vector3d(1, -1, -1).asDiagonal();
  camera.X_WC.translation() = Eigen::Vector3d(0, 0, 1);
  return camera;
}

const TriangleMesh kTable = geometry::box_mesh({-1, -1, -0.05}, {1, 1, 0});  // Top face at z = 0.

//        camera (z = 1), looking down
//              |
//         +---------+  block top at z = h
//  =======+=========+======= table top at z = 0
TEST(SensorSimulator, DepthAndShadingOfBoxOnTableMatchAnalyticValues) {
  std::mt19937 rng(5);
  std::uniform_real_distribution<double> u(-1, 1);
  const RayCastDevice device;
  SensorOptions options;
  options.camera = camera_looking_down(120, 90);
  for (int trial = 0; trial < 5; ++trial) {
    // A block of random size, position and yaw standing on the table.
    const Eigen::Vector3d half(0.04 + 0.03 * u(rng), 0.04 + 0.03 * u(rng), 0.05 + 0.04 * u(rng));
    const TriangleMesh block =
        geometry::box_mesh({-half.x(), -half.y(), 0}, {half.x(), half.y(), 2 * half.z()});
    const Eigen::Isometry3d X_WB = at(0.1 * u(rng), 0.1 * u(rng), 0, geometry::kPi * u(rng));
    const Scene scene = {{"table", &kTable, Eigen::Isometry3d::Identity(), 0.6},
                         {"block", &block, X_WB, 0.8}};
    const View view = render_view(device, scene, options);
    const double h = 2 * half.z(), margin = 0.002;
    int top = 0, table = 0;
    for (int v = 0; v < view.depth.height; ++v) {
      for (int uu = 0; uu < view.depth.width; ++uu) {
        // Where the pixel's ray meets the planes z = h and z = 0, in the block's frame.
        const Eigen::Vector3d d_W = options.camera.X_WC.linear() * options.camera.ray_C(uu, v);
        const Eigen::Vector3d p_WC = options.camera.X_WC.translation();
        const Eigen::Vector3d at_top = X_WB.inverse() * (p_WC + ((h - p_WC.z()) / d_W.z()) * d_W);
        const Eigen::Vector3d at_floor = X_WB.inverse() * (p_WC - (p_WC.z() / d_W.z()) * d_W);
        const bool inside_top =
            std::abs(at_top.x()) < half.x() - margin && std::abs(at_top.y()) < half.y() - margin;
        // Clear of the block: both ends beyond the same side of its footprint.
        bool clear = false;
        for (int k = 0; k < 2; ++k) {
          clear = clear || (at_top[k] > half[k] + margin && at_floor[k] > half[k] + margin) ||
                  (at_top[k] < -half[k] - margin && at_floor[k] < -half[k] - margin);
        }
        if (inside_top) {
          ++top;
          EXPECT_NEAR(view.depth.at(uu, v), 1 - h, 1e-5);
          EXPECT_EQ(view.object.at(uu, v), 1);
          EXPECT_NEAR(view.shade.at(uu, v),
                      255 * 0.8 * (options.ambient + (1 - options.ambient) * options.light_W.z()), 1e-3);
        } else if (clear) {
          ++table;
          EXPECT_NEAR(view.depth.at(uu, v), 1.0, 1e-5);
          EXPECT_EQ(view.object.at(uu, v), 0);
          EXPECT_NEAR(view.shade.at(uu, v),
                      255 * 0.6 * (options.ambient + (1 - options.ambient) * options.light_W.z()), 1e-3);
        }
      }
    }
    EXPECT_GT(top, 100);
    EXPECT_GT(table, 3000);
    // Without noise or dropouts the depth image is the view's depth quantised by depth_scale.
    SensorOptions exact = options;
    exact.dropout = 0;
    std::mt19937_64 noise(1);
    const DepthImage image = sense_depth(view, exact, noise);
    for (std::size_t i = 0; i < image.pixels.size(); ++i) {
      EXPECT_NEAR(image.pixels[i] * exact.depth_scale, view.depth.pixels[i], 0.51 * exact.depth_scale);
    }
  }
}

TEST(SensorSimulator, DepthNoiseAndDropoutsHaveTheRequestedStatistics) {
  const RayCastDevice device;
  SensorOptions options;
  options.camera = camera_looking_down(160, 120);
  options.depth_noise = 0.001;
  options.dropout = 0.05;
  const View view = render_view(device, {{"table", &kTable, Eigen::Isometry3d::Identity(), 0.6}}, options);
  std::mt19937_64 rng(9);
  const DepthImage image = sense_depth(view, options, rng);
  double sum = 0, sum2 = 0;
  int returns = 0;
  for (std::size_t i = 0; i < image.pixels.size(); ++i) {
    if (image.pixels[i] == 0) continue;
    const double error = image.pixels[i] * options.depth_scale - view.depth.pixels[i];
    sum += error;
    sum2 += error * error;
    ++returns;
  }
  const double n = static_cast<double>(image.pixels.size());
  const double mean = sum / returns, sigma = std::sqrt(sum2 / returns - mean * mean);
  EXPECT_NEAR(mean, 0, 5e-5);
  EXPECT_NEAR(sigma, 0.001, 0.00005);
  EXPECT_NEAR(1 - returns / n, 0.05, 0.005);
}

TEST(SensorSimulator, BrightnessGainAndNoiseAreApplied) {
  View view{Image<float>(100, 100), Image<float>(100, 100, 100.0f), Image<int>(100, 100, 0), {}, {}};
  SensorOptions options;
  options.brightness_noise = 0;
  std::mt19937_64 rng(1);
  EXPECT_EQ(sense_brightness(view, 1.1, options, rng), GreyImage(100, 100, 110));
  options.brightness_noise = 3;
  const GreyImage noisy = sense_brightness(view, 1.0, options, rng);
  double sum = 0, sum2 = 0;
  for (const std::uint8_t p : noisy.pixels) {
    sum += p - 100.0;
    sum2 += (p - 100.0) * (p - 100.0);
  }
  EXPECT_NEAR(sum / 1e4, 0, 0.15);
  EXPECT_NEAR(std::sqrt(sum2 / 1e4), 3.0 * std::sqrt(1 + 1 / (12 * 9.0)), 0.15);  // Rounding adds 1/12.
}

// A demonstration of one task: a block is carried onto the table.
struct OneTask {
  TriangleMesh block = geometry::box_mesh({-0.03, -0.03, 0}, {0.03, 0.03, 0.06});
  std::vector<Scene> worlds;
  std::vector<TaskMotion> tasks;
  SensorOptions options;

  OneTask() {
    options.camera = oblique_camera(96, 72, Eigen::Vector3d::Zero(), 0.8);
    const Eigen::Isometry3d X_WB_goal = at(0.02, 0.03, 0, 0.4);
    worlds = {{{"table", &kTable, Eigen::Isometry3d::Identity(), 0.6}},
              {{"table", &kTable, Eigen::Isometry3d::Identity(), 0.6}, {"block", &block, X_WB_goal, 0.8}}};
    tasks = {{"block", start_outside_view(options.camera, block, X_WB_goal)}};
  }
};

TEST(SensorSimulator, DemonstrationHasStillPeriodsTaskAndDepthImages) {
  OneTask demo;
  const SimulatedCapture capture = simulate_capture(demo.worlds, demo.tasks, demo.options);
  const SensorOptions& o = demo.options;
  const int task_frames = o.enter_frames + o.carry_frames + o.leave_frames;
  ASSERT_EQ(capture.brightness.size(), static_cast<std::size_t>(2 * o.still_frames + task_frames));
  ASSERT_EQ(capture.depth.size(), 2u);
  ASSERT_EQ(capture.tasks.size(), 1u);
  const SimulatedTask& task = capture.tasks[0];
  EXPECT_EQ(task.begin, o.still_frames);
  EXPECT_EQ(task.end, o.still_frames + task_frames - 1);
  // The visible motion lies within the task, and the depth images within the still periods.
  EXPECT_GE(task.first_motion, task.begin);
  EXPECT_LT(task.first_motion, task.last_motion);
  EXPECT_LE(task.last_motion, task.end);
  EXPECT_LT(capture.depth[0].frame, task.begin);
  EXPECT_GT(capture.depth[1].frame, task.end);
  for (const GreyImage& frame : capture.brightness) {
    EXPECT_EQ(frame.width, 96);
    EXPECT_EQ(frame.height, 72);
  }
  // The range images before and after differ where the block now stands (and by its height there).
  int nearer = 0;
  for (std::size_t i = 0; i < capture.depth[0].image.pixels.size(); ++i) {
    const int before = capture.depth[0].image.pixels[i], after = capture.depth[1].image.pixels[i];
    if (before > 0 && after > 0 && before - after > 0.01 / o.depth_scale) ++nearer;
  }
  EXPECT_GT(nearer, 20);
  // Without noise, the block in the final depth image is where render_view puts it.
  const RayCastDevice device;
  const View after = render_view(device, demo.worlds[1], o);
  int block_pixels = 0;
  for (const int id : after.object.pixels) block_pixels += id == 1;
  EXPECT_NEAR(nearer, block_pixels, 0.1 * block_pixels + 5);
}

TEST(SensorSimulator, StillFramesAreConstantUpToNoiseAndFlicker) {
  OneTask demo;
  demo.options.brightness_noise = 2;
  demo.options.flicker = 0.04;
  const SimulatedCapture capture = simulate_capture(demo.worlds, demo.tasks, demo.options);
  const GreyImage& reference = capture.brightness[0];
  for (int f = 1; f < demo.options.still_frames; ++f) {
    const GreyImage& frame = capture.brightness[static_cast<std::size_t>(f)];
    // Take away the frame's global gain; what is left is noise of about 2 grey levels.
    double sum_r = 0, sum_f = 0;
    for (std::size_t i = 0; i < frame.pixels.size(); ++i) {
      sum_r += reference.pixels[i];
      sum_f += frame.pixels[i];
    }
    const double gain = sum_f / sum_r;
    EXPECT_NEAR(gain, 1.0, 2.2 * demo.options.flicker);
    double sum2 = 0;
    for (std::size_t i = 0; i < frame.pixels.size(); ++i) {
      const double r = frame.pixels[i] - gain * reference.pixels[i];
      sum2 += r * r;
    }
    EXPECT_LT(std::sqrt(sum2 / frame.pixels.size()), 2 * 2 * std::sqrt(2.0)) << "frame " << f;
  }
  // Without noise and flicker the still frames are identical and the task frames are not.
  demo.options.brightness_noise = 0;
  demo.options.flicker = 0;
  const SimulatedCapture clean = simulate_capture(demo.worlds, demo.tasks, demo.options);
  for (int f = 1; f < demo.options.still_frames; ++f) EXPECT_EQ(clean.brightness[f], clean.brightness[0]);
  const int mid = (clean.tasks[0].first_motion + clean.tasks[0].last_motion) / 2;
  EXPECT_NE(clean.brightness[static_cast<std::size_t>(mid)], clean.brightness[0]);
  EXPECT_EQ(clean.brightness.back(), clean.brightness[clean.brightness.size() - 2]);
}

TEST(SensorSimulator, SameSeedSameCaptureOtherSeedOtherNoise) {
  OneTask demo;
  demo.options.depth_noise = 0.001;
  const SimulatedCapture a = simulate_capture(demo.worlds, demo.tasks, demo.options);
  const SimulatedCapture b = simulate_capture(demo.worlds, demo.tasks, demo.options);
  demo.options.seed = 2;
  const SimulatedCapture c = simulate_capture(demo.worlds, demo.tasks, demo.options);
  ASSERT_EQ(a.brightness.size(), b.brightness.size());
  for (std::size_t i = 0; i < a.brightness.size(); ++i) EXPECT_EQ(a.brightness[i], b.brightness[i]);
  for (std::size_t i = 0; i < a.depth.size(); ++i) EXPECT_EQ(a.depth[i].image, b.depth[i].image);
  EXPECT_NE(a.brightness[0], c.brightness[0]);
  EXPECT_NE(a.depth[0].image, c.depth[0].image);
  EXPECT_EQ(a.tasks[0].first_motion, c.tasks[0].first_motion);  // The truth does not depend on noise.
}

TEST(SensorSimulator, RejectsInconsistentDemonstrations) {
  OneTask demo;
  EXPECT_THROW(simulate_capture(demo.worlds, {}, demo.options), std::invalid_argument);
  EXPECT_THROW(simulate_capture(demo.worlds, {{"nothing", Eigen::Isometry3d::Identity()}}, demo.options),
               std::invalid_argument);
}

// Issue 14: a part placed at z = 1e300 made Embree abort on an assertion.
TEST(SensorSimulator, PartPlacedBeyondTheSceneRangeIsAnInputErrorNamingIt) {
  OneTask demo;
  demo.worlds[1][1].X_WB.translation().z() = 1e300;
  demo.tasks[0].X_WB_start = demo.worlds[1][1].X_WB;
  try {
    simulate_capture(demo.worlds, demo.tasks, demo.options);
    FAIL() << "no InputError";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("object block in world 1 has a vertex at"), std::string::npos)
        << e.what();
    EXPECT_NE(std::string(e.what()).find("1e+300"), std::string::npos) << e.what();
  }
  demo.worlds[1][1].X_WB.translation().z() = std::numeric_limits<double>::quiet_NaN();
  EXPECT_THROW(simulate_capture(demo.worlds, demo.tasks, demo.options), InputError);
}

TEST(SensorSimulator, StartOutsideViewProjectsNoVertexIntoTheImage) {
  std::mt19937 rng(8);
  std::uniform_real_distribution<double> u(-1, 1);
  const Camera camera = oblique_camera(160, 120, Eigen::Vector3d::Zero());
  const TriangleMesh block = geometry::box_mesh({-0.05, -0.05, 0}, {0.05, 0.05, 0.1});
  for (int trial = 0; trial < 10; ++trial) {
    const Eigen::Isometry3d X_WB =
        start_outside_view(camera, block, at(0.1 * u(rng), 0.1 * u(rng), 0, u(rng)));
    for (const Eigen::Vector3d& p_B : block.vertices_B) {
      const Eigen::Vector3d p_C = camera.X_WC.inverse() * (X_WB * p_B);
      if (p_C.z() <= 0) continue;
      const Eigen::Vector2d uv = camera.project(p_C);
      EXPECT_TRUE(uv.x() < 0 || uv.x() > camera.width || uv.y() < 0 || uv.y() > camera.height);
    }
  }
}

TEST(SensorSimulator, ObliqueCameraLooksAtItsTarget) {
  const Eigen::Vector3d p_WT(0.1, 0.2, 0.0);
  const Camera camera = oblique_camera(640, 480, p_WT, 0.9, 55);
  EXPECT_TRUE(camera.X_WC.linear().isUnitary(1e-12));
  EXPECT_NEAR(camera.X_WC.linear().determinant(), 1, 1e-12);
  const Eigen::Vector2d uv = camera.project(camera.X_WC.inverse() * p_WT);
  EXPECT_NEAR(uv.x(), camera.cx, 1e-9);
  EXPECT_NEAR(uv.y(), camera.cy, 1e-9);
  EXPECT_NEAR((camera.X_WC.translation() - p_WT).norm(), 0.9, 1e-12);
  EXPECT_NEAR(camera.X_WC.linear().col(0).z(), 0, 1e-12);  // Image rows stay horizontal.
  EXPECT_LT(camera.X_WC.linear().col(1).z(), 0);           // Image y (down) points down in the world.
}

}  // namespace
}  // namespace apo::observation
