// Tests of engine/observation/debug_images: the pictures of one observed task against what is computed
// here independently of the observer: the changed pixels from the two range images by the rule
// range_difference.hpp documents (a brute-force window, a flood fill of our own), the model's outline
// from its vertices projected with the camera's intrinsics; and the silhouette picture as a browser
// shows it.
//
//      camera
//         \          box (appears in the task)
//          \        [####]
//   ________\_______[####]________ table
#include "engine/observation/debug_images.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <set>
#include <tuple>

#include "engine/observation/png_io.hpp"
#include "tests/observation/observation_scenes.hpp"
#include "tests/support/chromium.hpp"
#include "tests/support/scratch_folder.hpp"

namespace apo::observation {
namespace {

using namespace testing;
namespace fs = std::filesystem;

bool returned(float depth) { return depth > 0.0f && std::isfinite(depth); }

// The changed pixels as range_difference.hpp states the rule, computed plainly: a pixel with a return
// after the task whose own decrease exceeds max(min_decrease, pixel_sigmas sqrt(2) noise) (or that had no
// return before), and whose window's mean decrease over pixels returned in both images (at least half of
// the window) exceeds max(min_decrease, window_sigmas sqrt(2) noise / sqrt(n)); then 8-connected groups
// of at least min_region_pixels. 1 = changed.
std::vector<std::uint8_t> changed_pixels(const RangeImage& before, const RangeImage& after, double noise) {
  const RangeDifferenceOptions rule;  // The documented defaults; observe_task copies only the noise.
  const int w = after.width, h = after.height, r = rule.window_radius;
  const double pair_sigma = std::sqrt(2.0) * noise;
  const double pixel_threshold = std::max(rule.min_decrease_m, rule.pixel_sigmas * pair_sigma);
  std::vector<std::uint8_t> candidate(static_cast<std::size_t>(w) * h, 0);
  for (int v = 0; v < h; ++v) {
    for (int u = 0; u < w; ++u) {
      const float a = after.at(u, v), b = before.at(u, v);
      if (!returned(a)) continue;
      if (returned(b) && static_cast<double>(b) - a <= pixel_threshold) continue;
      double sum = 0.0;
      int n = 0, area = 0;
      for (int dv = -r; dv <= r; ++dv) {
        for (int du = -r; du <= r; ++du) {
          const int x = u + du, y = v + dv;
          if (x < 0 || y < 0 || x >= w || y >= h) continue;
          ++area;
          if (returned(after.at(x, y)) && returned(before.at(x, y))) {
            sum += static_cast<double>(before.at(x, y)) - after.at(x, y);
            ++n;
          }
        }
      }
      if (n == 0 || n < 0.5 * area) continue;
      const double threshold = std::max(rule.min_decrease_m, rule.window_sigmas * pair_sigma / std::sqrt(n));
      if (sum / n > threshold) candidate[static_cast<std::size_t>(v) * w + u] = 1;
    }
  }
  // Keep the 8-connected groups that are large enough.
  std::vector<std::uint8_t> kept(candidate.size(), 0);
  std::vector<bool> seen(candidate.size(), false);
  for (int start = 0; start < w * h; ++start) {
    if (!candidate[start] || seen[start]) continue;
    std::vector<int> group, todo = {start};
    seen[start] = true;
    while (!todo.empty()) {
      const int p = todo.back();
      todo.pop_back();
      group.push_back(p);
      for (int dv = -1; dv <= 1; ++dv) {
        for (int du = -1; du <= 1; ++du) {
          const int x = p % w + du, y = p / w + dv;
          if (x < 0 || y < 0 || x >= w || y >= h) continue;
          const int q = y * w + x;
          if (candidate[q] && !seen[q]) seen[q] = true, todo.push_back(q);
        }
      }
    }
    if (static_cast<int>(group.size()) >= rule.min_region_pixels)
      for (int p : group) kept[p] = 1;
  }
  return kept;
}

// The pixel box [u0, u1] x [v0, v1] of a set of pixels, or of projected points.
struct Box {
  double u0 = 1e9, v0 = 1e9, u1 = -1e9, v1 = -1e9;
  void add(double u, double v) {
    u0 = std::min(u0, u), v0 = std::min(v0, v), u1 = std::max(u1, u), v1 = std::max(v1, v);
  }
  bool empty() const { return u1 < u0; }
};

// Where the model's vertices at X_WB project with the camera's pinhole intrinsics.
Box projected_box(const Camera& camera, const TriangleMesh& mesh, const Eigen::Isometry3d& X_WB) {
  Box box;
  const Eigen::Isometry3d X_CW = camera.X_WC.inverse();
  for (const Eigen::Vector3d& p_B : mesh.vertices_B) {
    const Eigen::Vector3d p_C = X_CW * X_WB * p_B;
    box.add(camera.fx * p_C.x() / p_C.z() + camera.cx, camera.fy * p_C.y() / p_C.z() + camera.cy);
  }
  return box;
}

void expect_boxes_match(const Box& seen, const Box& projected, double pixels) {
  ASSERT_FALSE(seen.empty());
  EXPECT_NEAR(seen.u0, projected.u0, pixels);
  EXPECT_NEAR(seen.u1, projected.u1, pixels);
  EXPECT_NEAR(seen.v0, projected.v0, pixels);
  EXPECT_NEAR(seen.v1, projected.v1, pixels);
}

// A box appears on the table between two noisy range images; the task is observed with the box as
// the one candidate.
class DebugImages : public ::testing::Test {
 protected:
  void SetUp() override {
    const Eigen::Isometry3d I = Eigen::Isometry3d::Identity();
    X_WBox_ = resting_pose(box_, 0, 0.3, 0.02, 0.01);
    before_ = add_noise(render_depth(camera_, {{&table_, I}}), kNoise, 0.01, 1);
    after_ = add_noise(render_depth(camera_, {{&table_, I}, {&box_, X_WBox_}}), kNoise, 0.01, 2);
    const std::vector<ModelSurface> candidates = {ModelSurface("box", box_)};
    ObserverOptions options;
    options.depth_noise_m = kNoise;
    observation_ = observe_task(camera_, before_, after_, candidates, options);
    ASSERT_EQ(observation_.status, TaskObservation::Status::kObserved) << observation_.summary;
  }
  static constexpr double kNoise = 0.001;
  const Camera camera_ = test_camera();
  const TriangleMesh table_ = table_mesh(), box_ = box_mesh(0.06, 0.04, 0.03);
  Eigen::Isometry3d X_WBox_;
  RangeImage before_, after_;
  TaskObservation observation_;
  apo::testing::ScratchFolder scratch_{"debug-images-test"};
};

TEST_F(DebugImages, MaskReadBackIsThePixelsThatChangedBetweenTheImages) {
  const fs::path file = scratch_ / "mask.png";
  { std::ofstream(file, std::ios::binary) << encode_png(mask_picture(observation_.difference)); }
  const GreyImage mask = read_grey_png(file);
  ASSERT_EQ(mask.width, camera_.width);
  ASSERT_EQ(mask.height, camera_.height);
  const std::vector<std::uint8_t> changed = changed_pixels(before_, after_, kNoise);
  int count = 0, differ = 0;
  for (std::size_t i = 0; i < changed.size(); ++i) {
    count += changed[i];
    differ += (mask.pixels[i] == 255) != (changed[i] == 1);
    EXPECT_TRUE(mask.pixels[i] == 0 || mask.pixels[i] == 255) << i;
  }
  EXPECT_GT(count, 500);  // The box covers a patch of the image.
  EXPECT_EQ(differ, 0) << "of " << count << " changed pixels";
}

TEST_F(DebugImages, RegionsHaveOneColourEachInsideTheMask) {
  const RgbImage regions = regions_picture(observation_);
  const std::vector<std::uint8_t> changed = changed_pixels(before_, after_, kNoise);
  // An oblique box shows its top and two sides: several planes.
  ASSERT_GE(observation_.regions.size(), 2u) << observation_.summary;
  std::set<std::tuple<int, int, int>> colours;
  int outside = 0;
  for (std::size_t i = 0; i < regions.pixels.size(); ++i) {
    const Rgb c = regions.pixels[i];
    const bool grey = c.r == c.g && c.g == c.b;  // Black background, grey changed pixels.
    if (grey) continue;
    colours.insert({c.r, c.g, c.b});
    outside += changed[i] == 0;
  }
  EXPECT_EQ(colours.size(), observation_.regions.size());
  EXPECT_EQ(outside, 0);
  // Every changed pixel is drawn, in a region's colour or grey; nothing else is.
  for (std::size_t i = 0; i < regions.pixels.size(); ++i)
    EXPECT_EQ(regions.pixels[i] == Rgb{}, changed[i] == 0) << "pixel " << i;
}

TEST_F(DebugImages, SilhouetteLiesWhereTheFittedPoseProjectsTheModel) {
  const RgbImage picture = silhouette_picture(camera_, after_, box_, observation_.X_WB);
  Box outline;
  for (int v = 0; v < picture.height; ++v)
    for (int u = 0; u < picture.width; ++u)
      if (picture.at(u, v) == kSilhouetteColour) outline.add(u, v);
  expect_boxes_match(outline, projected_box(camera_, box_, observation_.X_WB), 1.5);
  // Away from the model the picture is the depth's grey.
  const Rgb corner = picture.at(0, picture.height - 1);
  EXPECT_TRUE(corner.r == corner.g && corner.g == corner.b);
}

// As a person sees it: the PNG opened in headless Chromium shows the silhouette's colour where the
// fitted pose projects the model.
TEST_F(DebugImages, BrowserShowsTheSilhouetteWhereThePoseProjects) {
  if (apo::testing::chromium_binary().empty()) GTEST_SKIP() << "no chromium installed";
  {
    std::ofstream(scratch_ / "silhouette.png", std::ios::binary)
        << encode_png(silhouette_picture(camera_, after_, box_, observation_.X_WB));
  }
  {
    std::ofstream(scratch_ / "page.html") << "<!DOCTYPE html><html><body style='margin:0;background:#000'>"
                                             "<img src='silhouette.png'></body></html>";
  }
  const apo::testing::Screenshot shot =
      apo::testing::screenshot(scratch_ / "page.html", camera_.width, camera_.height);
  const apo::testing::Rgb magenta{kSilhouetteColour.r, kSilhouetteColour.g, kSilhouetteColour.b};
  Box shown;
  for (int v = 0; v < shot.height; ++v)
    for (int u = 0; u < shot.width; ++u)
      if (shot.at(u, v).near(magenta, 8)) shown.add(u, v);
  expect_boxes_match(shown, projected_box(camera_, box_, observation_.X_WB), 2.0);
}

}  // namespace
}  // namespace apo::observation
