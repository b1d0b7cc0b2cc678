// Tests of temporal_segmentation: the frame difference against a brute-force computation, its
// indifference to global flicker, the hysteresis and minimum durations on hand-made activity curves,
// the tasks found in simulated demonstrations with noise and flicker against the simulator's truth, and
// occlusion: tasks found again between range images that differ, in captures of the independent z-buffer
// renderer where the part is partly hidden, and how much of a part the range images saw.
#include "engine/observation/temporal_segmentation.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <random>

#include "engine/geometry/mesh.hpp"
#include "engine/observation/range_difference.hpp"
#include "engine/observation/sensor_simulator.hpp"
#include "tests/observation/simulated_scene.hpp"
#include "tests/support/scratch_folder.hpp"
#include "tests/support/zbuffer_renderer.hpp"

namespace apo::observation {
namespace {

using namespace testing;

// The frame difference computed plainly, in double: the gain rounded to 1/4096, residuals
// floor(b - gain a + 1/2), their median by sorting, the count of those farther than the threshold from it.
double brute_force_difference(const GreyImage& a, const GreyImage& b, int threshold) {
  double sum_a = 0, sum_b = 0;
  for (std::size_t i = 0; i < a.pixels.size(); ++i) {
    sum_a += a.pixels[i];
    sum_b += b.pixels[i];
  }
  const double gain = std::clamp(std::round(sum_b / sum_a * 4096) / 4096, 0.5, 2.0);
  std::vector<int> residuals;
  for (std::size_t i = 0; i < a.pixels.size(); ++i) {
    residuals.push_back(static_cast<int>(std::floor(b.pixels[i] - gain * a.pixels[i] + 0.5)));
  }
  std::vector<int> sorted = residuals;
  std::sort(sorted.begin(), sorted.end());
  const int median = sorted[(sorted.size() - 1) / 2];
  const auto far = std::count_if(residuals.begin(), residuals.end(),
                                 [&](int r) { return std::abs(r - median) > threshold; });
  return static_cast<double>(far) / static_cast<double>(residuals.size());
}

TEST(TemporalSegmentation, FrameDifferenceMatchesBruteForce) {
  std::mt19937 rng(17);
  SegmentationOptions options;
  for (int trial = 0; trial < 20; ++trial) {
    GreyImage a(37 + trial, 23), b(37 + trial, 23);
    std::uniform_int_distribution<int> level(0, 255), noise(-20, 20);
    for (std::size_t i = 0; i < a.pixels.size(); ++i) {
      a.pixels[i] = static_cast<std::uint8_t>(level(rng));
      b.pixels[i] = static_cast<std::uint8_t>(std::clamp(a.pixels[i] + noise(rng) + trial, 0, 255));
    }
    // A patch that really changed.
    for (int v = 2; v < 8; ++v) {
      for (int u = 3; u < 3 + trial; ++u) b.at(u, v) = static_cast<std::uint8_t>(255 - a.at(u, v));
    }
    EXPECT_NEAR(frame_difference(a, b, options), brute_force_difference(a, b, options.pixel_threshold), 1e-12)
        << "trial " << trial;
  }
}

TEST(TemporalSegmentation, GlobalGainAndOffsetAreNotChange) {
  std::mt19937 rng(2);
  std::uniform_int_distribution<int> level(20, 200);
  GreyImage a(200, 100);
  for (auto& p : a.pixels) p = static_cast<std::uint8_t>(level(rng));
  for (const double gain : {0.9, 0.95, 1.05, 1.1}) {
    for (const int offset : {-10, 0, 10}) {
      GreyImage b = a;
      for (auto& p : b.pixels)
        p = static_cast<std::uint8_t>(std::clamp(std::lround(gain * p + offset), 0L, 255L));
      EXPECT_LT(frame_difference(a, b, {}), 0.001) << gain << " " << offset;
    }
  }
  // Whereas a patch of 2% of the pixels that changed is seen as such.
  GreyImage c = a;
  for (int v = 0; v < 20; ++v) {
    for (int u = 0; u < 20; ++u) c.at(u, v) = static_cast<std::uint8_t>(a.at(u, v) > 128 ? 0 : 255);
  }
  EXPECT_NEAR(frame_difference(a, c, {}), 0.02, 0.002);
}

TEST(TemporalSegmentation, HysteresisAndMinimumDurations) {
  SegmentationOptions options;
  options.enter_fraction = 0.1;
  options.exit_fraction = 0.02;
  options.min_still_frames = 3;
  options.min_task_frames = 3;
  // frame:           0  1  2  3    4    5    6    7  8  9  10 11
  std::vector<double> a{0, 0, 0, 0.2, 0.2, 0.05, 0.2, 0.2, 0, 0, 0, 0};
  // The dip to 0.05 (above exit) does not end the task: one task from 3 to the frame before 8.
  auto tasks = segment_activity(a, options);
  ASSERT_EQ(tasks.size(), 1u);
  EXPECT_EQ(tasks[0].first, 3);
  EXPECT_EQ(tasks[0].last, 6);
  // A single-frame spike (a flash) is not a task.
  EXPECT_TRUE(segment_activity({0, 0, 0.9, 0, 0, 0, 0}, options).empty());
  // Activity between exit and enter never starts a task.
  EXPECT_TRUE(segment_activity({0, 0.05, 0.05, 0.09, 0.05, 0.05, 0.05}, options).empty());
  // A still gap shorter than min_still_frames joins two bursts; a longer one separates them.
  EXPECT_EQ(segment_activity({0, 0.2, 0.2, 0.2, 0.2, 0, 0, 0.2, 0.2, 0.2, 0.2, 0, 0, 0}, options).size(), 1u);
  tasks = segment_activity({0, 0.2, 0.2, 0.2, 0.2, 0, 0, 0, 0.2, 0.2, 0.2, 0.2, 0, 0, 0}, options);
  ASSERT_EQ(tasks.size(), 2u);
  EXPECT_EQ(tasks[0].first, 1);
  EXPECT_EQ(tasks[0].last, 3);
  EXPECT_EQ(tasks[1].first, 8);
  EXPECT_EQ(tasks[1].last, 10);
  // Three changed differences make a task of two frames in motion: below min_task_frames.
  EXPECT_TRUE(segment_activity({0, 0.2, 0.2, 0.2, 0, 0, 0}, options).empty());
  // A task still under way at the end of the sequence ends at the last frame.
  tasks = segment_activity({0, 0, 0.2, 0.2, 0.2, 0.2}, options);
  ASSERT_EQ(tasks.size(), 1u);
  EXPECT_EQ(tasks[0].last, 5);
  EXPECT_TRUE(segment_activity({}, options).empty());
}

const TriangleMesh kTable = geometry::box_mesh({-0.5, -0.5, -0.05}, {0.5, 0.5, 0});
const TriangleMesh kBlock = geometry::box_mesh({-0.025, -0.025, 0}, {0.025, 0.025, 0.05});

TEST(TemporalSegmentation, NoiseAndFlickerWithoutMotionGiveNoTask) {
  for (const std::uint64_t seed : {1, 2, 3}) {
    SensorOptions options;
    options.camera = oblique_camera(128, 96, Eigen::Vector3d::Zero());
    options.still_frames = 150;
    options.brightness_noise = 3;
    options.flicker = 0.06;
    options.seed = seed;
    const std::vector<Scene> worlds = {
        {{"table", &kTable, Eigen::Isometry3d::Identity(), 0.6}, {"block", &kBlock, at(0.05, 0, 0), 0.9}}};
    const SimulatedCapture capture = simulate_capture(worlds, {}, options);
    EXPECT_TRUE(segment_tasks(capture.brightness).empty()) << "seed " << seed;
  }
}

TEST(TemporalSegmentation, EachSimulatedTaskIsFoundWithinTwoFramesOfTheTruth) {
  std::mt19937 rng(4);
  std::uniform_real_distribution<double> u(-1, 1);
  for (int trial = 0; trial < 3; ++trial) {
    // k blocks put on the table one after the other, at random places, with random timing.
    SensorOptions options;
    options.camera = oblique_camera(128, 96, Eigen::Vector3d::Zero());
    options.brightness_noise = 2.5;
    options.flicker = 0.05;
    options.seed = 100 + trial;
    options.still_frames = 8 + trial * 3;
    options.carry_frames = 20 + trial * 5;
    const int k = 1 + trial;
    std::vector<Eigen::Isometry3d> X_WB;
    for (int i = 0; i < k; ++i) X_WB.push_back(at(0.1 * u(rng), 0.1 * u(rng), 0));
    const SimulatedDemonstration demonstration = blocks_onto_table(options.camera, kTable, kBlock, X_WB);
    const SimulatedCapture capture = simulate_capture(demonstration.worlds, demonstration.tasks, options);
    const std::vector<TaskSegment> found = segment_tasks(capture.brightness);
    ASSERT_EQ(found.size(), static_cast<std::size_t>(k)) << "trial " << trial;
    for (int i = 0; i < k; ++i) {
      EXPECT_NEAR(found[i].first, capture.tasks[i].first_motion, 2) << "trial " << trial << " task " << i;
      EXPECT_NEAR(found[i].last, capture.tasks[i].last_motion, 2) << "trial " << trial << " task " << i;
      // Each range image lies in a still period, outside every task found.
      EXPECT_LT(capture.depth[i].frame, found[i].first);
      EXPECT_GT(capture.depth[i + 1].frame, found[i].last);
    }
  }
}

TEST(TemporalSegmentation, IncrementalSegmenterAgreesWithWholeSequence) {
  SensorOptions options;
  options.camera = oblique_camera(64, 48, Eigen::Vector3d::Zero());
  const std::vector<Scene> worlds = {
      {{"table", &kTable, Eigen::Isometry3d::Identity(), 0.6}},
      {{"table", &kTable, Eigen::Isometry3d::Identity(), 0.6}, {"block", &kBlock, at(0, 0, 0), 0.9}}};
  const SimulatedCapture capture =
      simulate_capture(worlds, {{"block", start_outside_view(options.camera, kBlock, at(0, 0, 0))}}, options);
  TemporalSegmenter segmenter;
  for (const GreyImage& frame : capture.brightness) segmenter.push(frame);
  const auto whole = segment_tasks(capture.brightness);
  const auto incremental = segmenter.tasks();
  ASSERT_EQ(whole.size(), incremental.size());
  ASSERT_EQ(whole.size(), 1u);
  EXPECT_EQ(whole[0].first, incremental[0].first);
  EXPECT_EQ(whole[0].last, incremental[0].last);
  EXPECT_EQ(segmenter.activity().size(), capture.brightness.size());
}

// Frames:   0 .... 10-20 .. 24-30 ...... 40 ...... 50-60 ... 70
//  bursts:         [  a  ]   [ b ]                 [ c ]
//  stills:  5                        40                        70
// a and b have no still frame between them: one task; c is another.
TEST(TemporalSegmentation, BurstsWithNoStillFrameBetweenThemAreOneTask) {
  const std::vector<TaskSegment> bursts = {{10, 20}, {24, 30}, {50, 60}};
  const std::vector<TaskSegment> joined = join_unseparated(bursts, {5, 40, 70});
  ASSERT_EQ(joined.size(), 2u);
  EXPECT_EQ(joined[0].first, 10);
  EXPECT_EQ(joined[0].last, 30);
  EXPECT_EQ(joined[1].first, 50);
  EXPECT_EQ(joined[1].last, 60);
  // A still frame in the lull keeps them apart; with no still frame at all everything is one task.
  EXPECT_EQ(join_unseparated(bursts, {5, 22, 40, 70}).size(), 3u);
  EXPECT_EQ(join_unseparated(bursts, {}).size(), 1u);
  EXPECT_TRUE(join_unseparated({}, {1, 2}).empty());
  // A still frame on a burst's own frames separates nothing.
  EXPECT_EQ(join_unseparated(bursts, {20, 24}).size(), 1u);
}

// Frames:  0 . 2 ...... 6-12 ......... 20 ...... 25-31 ......... 40
//  still:      2                       20                         40
//  activity:         0.01 (a task)              0.001 (below enter)
TEST(TemporalSegmentation, AGapWhoseRangeImagesDifferIsSearchedAgainAtALowerLevel) {
  std::vector<double> activity(41, 0.0);
  for (int i = 6; i <= 13; ++i) activity[i] = 0.01;
  for (int i = 25; i <= 32; ++i) activity[i] = 0.001;
  const std::vector<int> still = {2, 20, 40};
  // Brightness alone: one task.
  ASSERT_EQ(join_unseparated(segment_activity(activity, {}), still).size(), 1u);
  RangeGuidedTasks found = segment_between_range_images(activity, still, {true, true});
  ASSERT_EQ(found.tasks.size(), 2u);
  EXPECT_EQ(found.tasks[0].first, 6);
  EXPECT_EQ(found.tasks[0].last, 12);
  EXPECT_EQ(found.tasks[1].first, 25);
  EXPECT_EQ(found.tasks[1].last, 31);
  EXPECT_EQ(found.found_again, std::vector<int>{1});
  // Range images that do not differ: the gap is not searched again.
  found = segment_between_range_images(activity, still, {true, false});
  EXPECT_EQ(found.tasks.size(), 1u);
  EXPECT_TRUE(found.found_again.empty());
  // Below the lowered level too (noise): nothing found, even where the range images differ.
  for (int i = 25; i <= 32; ++i) activity[i] = 0.0001;
  EXPECT_EQ(segment_between_range_images(activity, still, {true, true}).tasks.size(), 1u);
  // Two bursts in one gap are one task.
  for (int i = 25; i <= 27; ++i) activity[i] = 0.001;
  for (int i = 31; i <= 34; ++i) activity[i] = 0.001;
  found = segment_between_range_images(activity, still, {true, true});
  ASSERT_EQ(found.tasks.size(), 2u);
  EXPECT_EQ(found.tasks[1].first, 25);
  EXPECT_EQ(found.tasks[1].last, 33);
}

// A stick standing upright lowered by a hand from above (both vertical, uniformly shaded, sliding along
// their own length: few pixels change from frame to frame) beside a block that hides its lower part from
// the camera (the independent z-buffer renderer, tests/support/zbuffer_renderer.hpp). The brightness
// frames alone show no task; with the range images (which differ) the task is found, inside the frames
// of its motion.
TEST(TemporalSegmentation, AStickPartlyHiddenByABlockIsFoundWithTheRangeImages) {
  namespace zb = apo::testing::zbuffer;
  const TriangleMesh block = geometry::box_mesh({0.015, -0.03, 0}, {0.065, 0.03, 0.05});
  const TriangleMesh stick = geometry::box_mesh({-0.01, -0.01, 0}, {0.01, 0.01, 0.08});
  const std::vector<zb::Object> before = {{"table", &kTable, Eigen::Isometry3d::Identity(), 0.5},
                                          {"block", &block, Eigen::Isometry3d::Identity(), 0.7}};
  std::vector<zb::Object> after = before;
  after.push_back({"stick", &stick, Eigen::Isometry3d::Identity(), 0.8});
  // From 0.78 m (2.5 times the renderer's usual distance): the hand and the stick are small in the image.
  const zb::Camera camera = zb::camera_around({0, 0, 0.03}, 0, 320, 240, 0.5, 0.6);
  const double seen = zb::visible_fraction(camera, after, 2);
  EXPECT_GT(seen, 0.3);
  EXPECT_LT(seen, 0.8);  // Partly hidden.
  const apo::testing::ScratchFolder scratch("occluded-stick");
  zb::CaptureOptions options;
  options.seed = 3;
  // (The manifest must name world files; segmentation reads none.)
  const std::filesystem::path example = std::filesystem::path(APO_SOURCE_DIR) / "examples/paper";
  zb::write_capture(scratch.path() / "capture", "stick", camera, {before, after}, options,
                    example / "warehouse.yaml", example / "before.yaml");
  const Capture capture = load_capture(scratch.path() / "capture/capture.yaml");
  TemporalSegmenter segmenter;
  for (std::size_t i = 0; i < capture.brightness.size(); ++i)
    segmenter.push(load_brightness_frame(capture, i));
  EXPECT_TRUE(segmenter.tasks().empty());
  const RangeImage image_before = to_metres(load_depth_frame(capture, 0), capture.depth_scale);
  const RangeImage image_after = to_metres(load_depth_frame(capture, 1), capture.depth_scale);
  const bool changed = !range_difference(image_before, image_after).empty();
  ASSERT_TRUE(changed);
  const RangeGuidedTasks found = segment_between_range_images(
      segmenter.activity(), {capture.depth[0].frame, capture.depth[1].frame}, {changed});
  ASSERT_EQ(found.tasks.size(), 1u);
  // The motion: frames still_frames .. still_frames + lower + leave - 1.
  EXPECT_GE(found.tasks[0].first, options.still_frames);
  EXPECT_LE(found.tasks[0].last, options.still_frames + options.lower_frames + options.leave_frames - 1);
  EXPECT_GE(found.tasks[0].last - found.tasks[0].first + 1,
            (options.lower_frames + options.leave_frames) / 2);
}

// What part_seen expects: a quarter of the surface area (the mean projection of a convex body over all
// directions, Cauchy) times fx fy / depth^2, at the median depth of the new pixels, else of the image.
TEST(TemporalSegmentation, PartSeenCountsTheNewPixelsAgainstTheMeanProjectionOfThePart) {
  Camera camera;
  camera.width = 40;
  camera.height = 30;
  camera.fx = camera.fy = 300;
  RangeImage after(40, 30, 0.8f);
  std::vector<int> pixels;
  for (int i = 0; i < 100; ++i) {
    pixels.push_back(i);
    after.pixels[static_cast<std::size_t>(i)] = i < 60 ? 0.5f : 0.6f;
  }
  const double area = 6 * 0.04 * 0.04;  // A 4 cm cube.
  PartSeen seen = part_seen(camera, after, pixels, area);
  EXPECT_EQ(seen.seen_pixels, 100);
  EXPECT_FLOAT_EQ(seen.depth_m, 0.5f);
  EXPECT_NEAR(seen.expected_pixels, 0.25 * area * 300 * 300 / 0.25, 1e-6);
  EXPECT_NEAR(seen.percent(), 100 * 100 / seen.expected_pixels, 1e-9);
  EXPECT_EQ(seen.sentence("cube1"),
            "100 new pixel(s) in the range images, 12% of the about 864 that cube1 would show at 0.50 m");
  // Nothing new: the image's own median depth.
  seen = part_seen(camera, after, {}, area);
  EXPECT_EQ(seen.seen_pixels, 0);
  EXPECT_FLOAT_EQ(seen.depth_m, 0.8f);
  EXPECT_EQ(seen.percent(), 0);
}

// A cube put on the table, seen whole and then half hidden behind a wall (the z-buffer renderer): the
// range difference's pixels against part_seen's expectation give about what the renderer says is seen.
TEST(TemporalSegmentation, PartSeenTellsHowMuchOfAHiddenCubeTheRangeImagesSaw) {
  namespace zb = apo::testing::zbuffer;
  const TriangleMesh cube = geometry::box_mesh({-0.02, -0.02, 0}, {0.02, 0.02, 0.04});
  const TriangleMesh wall = geometry::box_mesh({0.04, -0.1, 0}, {0.05, 0.1, 0.045});
  const zb::Camera camera = zb::camera_around({0, 0, 0.02}, 0, 320, 240, 0.3, 0.12);
  for (const bool hidden : {false, true}) {
    SCOPED_TRACE(hidden ? "behind the wall" : "in the open");
    std::vector<zb::Object> before = {{"table", &kTable, Eigen::Isometry3d::Identity(), 0.5}};
    if (hidden) before.push_back({"wall", &wall, Eigen::Isometry3d::Identity(), 0.7});
    std::vector<zb::Object> after = before;
    after.push_back({"cube", &cube, Eigen::Isometry3d::Identity(), 0.8});
    const auto range_image = [&](const std::vector<zb::Object>& scene) {
      const zb::Frame frame = zb::rasterise(camera, scene);
      RangeImage image(frame.width, frame.height);
      for (std::size_t i = 0; i < image.pixels.size(); ++i)
        image.pixels[i] = static_cast<float>(frame.depth[i]);
      return image;
    };
    const RangeImage image_after = range_image(after);
    const RangeDifference difference = range_difference(range_image(before), image_after);
    const PartSeen seen =
        part_seen(camera, image_after, difference.all_pixels(), geometry::surface_area(cube));
    const double fraction = zb::visible_fraction(camera, after, after.size() - 1);
    if (hidden) {
      EXPECT_LT(fraction, 0.7);
      EXPECT_GT(fraction, 0.2);
    } else {
      EXPECT_EQ(fraction, 1.0);
    }
    // The cube seen from 22 degrees above the horizontal projects to (cos 22 + sin 22) = 1.3 faces, the
    // mean over directions to 1.5: about 0.87 of the expectation when whole.
    EXPECT_NEAR(seen.percent() / 100, 0.87 * fraction, 0.1) << seen.sentence("cube");
  }
}

}  // namespace
}  // namespace apo::observation
