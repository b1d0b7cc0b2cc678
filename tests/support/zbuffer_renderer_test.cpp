// Tests of tests/support/zbuffer_renderer.hpp, the second, independent renderer: depth of a plane at a
// known distance exactly; depths that agree with the Embree ray caster of `apo sense` (render_view) on the
// same scene and camera wherever both see the same surface; a Lambertian brightness with flicker; a
// capture that load_capture reads; `apo observe` on a z-buffer capture of the paper's box (the castle)
// put on the table, which must recover the model, the relation and a program that replays; and captures
// of the examples where parts are partly or wholly hidden (occlusion).
#include "tests/support/zbuffer_renderer.hpp"

#include <gtest/gtest.h>

#include <nlohmann/json.hpp>
#include <set>

#include "engine/observation/sensor_simulator.hpp"
#include "engine/pipeline/model.hpp"
#include "engine/planning/demonstration.hpp"
#include "tests/cli/run_apo.hpp"
#include "tests/support/scratch_folder.hpp"
#include "tests/support/zbuffer_renderer_scenes.hpp"

namespace apo::testing::zbuffer {
namespace {

namespace fs = std::filesystem;

const geometry::TriangleMesh kTable = geometry::box_mesh({-0.5, -0.5, -0.02}, {0.5, 0.5, 0});

// A camera at p_WC looking along d_W (image x horizontal).
Camera looking(const Eigen::Vector3d& p_WC, const Eigen::Vector3d& d_W, int width = 64, int height = 48) {
  Camera camera;
  camera.width = width;
  camera.height = height;
  camera.fx = camera.fy = 60;
  camera.cx = 0.5 * (width - 1);
  camera.cy = 0.5 * (height - 1);
  const Eigen::Vector3d z = d_W.normalized(), x = z.cross(Eigen::Vector3d::UnitZ()).normalized();
  camera.X_WC.linear().col(0) = x;
  camera.X_WC.linear().col(1) = z.cross(x);
  camera.X_WC.linear().col(2) = z;
  camera.X_WC.translation() = p_WC;
  return camera;
}

//   camera at height h, tilted 35 degrees from looking straight down
//        *
//         \  ray p + t d (d's z in C is 1: t is the depth)
//  ========+======= table top z = 0, met at t = -p.z / d.z
TEST(ZBufferRenderer, APlaneAtAKnownDistanceHasItsExactDepth) {
  for (const double h : {0.3, 0.75}) {
    const Camera camera = looking({0.02, -0.01, h}, {0, std::sin(geometry::radians(35.0)), -1});
    const Frame frame = rasterise(camera, {{"table", &kTable, Eigen::Isometry3d::Identity(), 0.6}});
    int seen = 0;
    for (int v = 0; v < camera.height; ++v) {
      for (int u = 0; u < camera.width; ++u) {
        const Eigen::Vector3d d_W = camera.X_WC.linear() * camera.ray_C(u, v);
        const double t = -h / d_W.z();
        const Eigen::Vector3d p_W = camera.X_WC.translation() + t * d_W;
        if (std::abs(p_W.x()) > 0.499 || std::abs(p_W.y()) > 0.499) continue;  // Off the table's top.
        ++seen;
        ASSERT_EQ(frame.object_at(u, v), 0) << u << " " << v;
        EXPECT_NEAR(frame.depth_at(u, v), t, 1e-12) << u << " " << v;
      }
    }
    EXPECT_GT(seen, camera.width * camera.height / 2);
  }
}

// The paper's castle (a 10 cm box) and a stick lying across a block on the table, seen from the eight
// directions of camera_around(): where both renderers see the same object, away from its outline, the
// depths agree; outlines are where they may differ (which pixel centres an edge covers).
TEST(ZBufferRenderer, DepthsAgreeWithTheSimulatorsRayCasterWhereBothSeeTheSameSurface) {
  const geometry::TriangleMesh box = geometry::box_mesh({-0.05, -0.05, 0}, {0.05, 0.05, 0.06});
  const geometry::TriangleMesh stick = geometry::box_mesh({-0.06, -0.01, 0}, {0.06, 0.01, 0.02});
  Eigen::Isometry3d X_WS = Eigen::Isometry3d::Identity();
  X_WS.linear() = Eigen::AngleAxisd(0.4, Eigen::Vector3d::UnitZ()).toRotationMatrix();
  X_WS.translation() = Eigen::Vector3d(0.03, 0.02, 0.06);
  Eigen::Isometry3d X_WB = Eigen::Isometry3d::Identity();
  X_WB.translation() = Eigen::Vector3d(0.0, 0.0, 0.0);
  const std::vector<Object> scene = {{"table", &kTable, Eigen::Isometry3d::Identity(), 0.55},
                                     {"box", &box, X_WB, 0.7},
                                     {"stick", &stick, X_WS, 0.8}};
  observation::Scene simulated;
  for (const Object& o : scene) simulated.push_back({o.name, o.mesh, o.X_WB, o.albedo});
  const observation::RayCastDevice device;
  for (int direction = 0; direction < 8; ++direction) {
    SCOPED_TRACE(::testing::Message() << "direction " << direction);
    observation::SensorOptions options;
    options.camera = camera_around({0, 0, 0.03}, direction, 160, 120);
    const Frame frame = rasterise(options.camera, scene);
    const observation::View view = observation::render_view(device, simulated, options);
    int compared = 0, disagree = 0;
    for (int v = 1; v + 1 < frame.height; ++v) {
      for (int u = 1; u + 1 < frame.width; ++u) {
        const int id = view.object.at(u, v);
        bool interior = id >= 0;
        for (int dv = -1; dv <= 1; ++dv) {
          for (int du = -1; du <= 1; ++du) interior = interior && view.object.at(u + du, v + dv) == id;
        }
        if (!interior) continue;
        if (frame.object_at(u, v) != id) {
          ++disagree;
          continue;
        }
        ++compared;
        EXPECT_NEAR(frame.depth_at(u, v), view.depth.at(u, v), 2e-5) << u << " " << v;
      }
    }
    EXPECT_GT(compared, frame.width * frame.height / 2);
    EXPECT_LT(disagree, compared / 200);
  }
}

TEST(ZBufferRenderer, BrightnessIsLambertianWithAFlickerPerFrame) {
  const Camera camera = looking({0, 0, 0.5}, {0, 1e-9, -1});
  const std::vector<Object> scene = {{"table", &kTable, Eigen::Isometry3d::Identity(), 0.6}};
  const Frame frame = rasterise(camera, scene);
  // The table's top faces W's z: 255 * 0.6 * (0.25 + 0.75 * cos) with cos the light's z.
  const double lambert = 255 * 0.6 * (0.25 + 0.75 * Eigen::Vector3d(-0.2, 0.3, 1.0).normalized().z());
  std::mt19937_64 rng(2);
  const observation::GreyImage same = brightness_of(frame, scene, 1.0, 0.0, rng);
  for (const std::uint8_t p : same.pixels) EXPECT_EQ(p, std::round(lambert));
  const observation::GreyImage brighter = brightness_of(frame, scene, 1.03, 0.0, rng);
  for (const std::uint8_t p : brighter.pixels) EXPECT_EQ(p, std::round(1.03 * lambert));
}

// A camera at height h above W's origin looking straight down, C's x along W's x (so C's y is W's -y).
Camera looking_down(double h, int width, int height, double f) {
  Camera camera = looking({0, 0, h}, {0, 1e-12, -1}, width, height);
  camera.fx = camera.fy = f;
  camera.cx = 0.5 * (width - 1);
  camera.cy = 0.5 * (height - 1);
  return camera;
}

// The depth image of `scene` seen by `camera` with `options`, in metres (0: no depth).
std::vector<double> captured_depth(const Camera& camera, const std::vector<Object>& scene,
                                   const CaptureOptions& options) {
  std::mt19937_64 rng(options.seed), artefacts(options.seed + 1);
  const observation::DepthImage image =
      depth_of(camera, scene, rasterise(camera, scene), options, rng, artefacts);
  std::vector<double> z;
  for (const std::uint16_t p : image.pixels) z.push_back(p * 1e-4);
  return z;
}

// A table facing the camera at 0.3 m and at 0.6 m: the sample standard deviation of the depths about
// the true one (over 19200 pixels, within 1% of sigma) grows by (0.6 / 0.3)^2 = 4 and is noise_at_1m z^2
// at each.
TEST(ZBufferRenderer, DepthNoiseGrowsWithTheSquareOfTheDepth) {
  CaptureOptions options;
  options.noise_at_1m = 0.005;
  const std::vector<Object> scene = {{"table", &kTable, Eigen::Isometry3d::Identity(), 0.6}};
  double sd[2];
  const double heights[2] = {0.3, 0.6};
  for (int k = 0; k < 2; ++k) {
    const std::vector<double> z = captured_depth(looking_down(heights[k], 160, 120, 100), scene, options);
    double sum = 0;
    for (const double d : z) sum += (d - heights[k]) * (d - heights[k]);
    sd[k] = std::sqrt(sum / static_cast<double>(z.size()));
    EXPECT_NEAR(sd[k], options.noise_at_1m * heights[k] * heights[k], 0.03 * sd[k]) << heights[k];
  }
  EXPECT_NEAR(sd[1] / sd[0], 4.0, 0.12);
}

// A table seen obliquely (depths 0.3 to 0.5 m): with a depth step of 2 mm every depth is a multiple of
// it, within a half step of the true one; with a disparity step of 0.25 px (fx 60, baseline 5 cm) every
// disparity fx b / z is a multiple of 0.25 px (to the 0.1 mm of the image's units).
TEST(ZBufferRenderer, QuantisedDepthsAreMultiplesOfTheStep) {
  const Camera camera = looking({0.02, -0.01, 0.3}, {0, std::sin(geometry::radians(35.0)), -1});
  const std::vector<Object> scene = {{"table", &kTable, Eigen::Isometry3d::Identity(), 0.6}};
  const Frame frame = rasterise(camera, scene);
  CaptureOptions options;
  options.depth_step = 0.002;
  const std::vector<double> stepped = captured_depth(camera, scene, options);
  std::set<long> levels;
  for (std::size_t i = 0; i < stepped.size(); ++i) {
    ASSERT_GT(frame.depth[i], 0);
    const long units = std::lround(stepped[i] / 1e-4);
    EXPECT_EQ(units % 20, 0) << i << " " << stepped[i];
    EXPECT_LE(std::abs(stepped[i] - frame.depth[i]), 0.001 + 1e-9) << i;
    levels.insert(units);
  }
  EXPECT_GT(levels.size(), 20u);
  options = {};
  options.projector_baseline = 0.05;
  options.disparity_step = 0.25;
  const double fb = camera.fx * options.projector_baseline;
  const std::vector<double> disparity_stepped = captured_depth(camera, scene, options);
  for (std::size_t i = 0; i < disparity_stepped.size(); ++i) {
    ASSERT_GT(disparity_stepped[i], 0) << i;
    const double steps = fb / disparity_stepped[i] / options.disparity_step;
    EXPECT_NEAR(steps, std::round(steps), 0.02) << i;
    const double z = frame.depth[i];
    EXPECT_LE(std::abs(disparity_stepped[i] - z), 1.05 * z * z / fb * options.disparity_step / 2 + 1e-4) << i;
  }
}

// A plane tilted 75 degrees from facing a camera with a 6 degree field of view meets every ray more
// than 70 degrees from its normal: no depth at all with a grazing dropout of 70 degrees; tilted 65, every
// ray within 68 degrees: depth everywhere. Without the dropout both have depth everywhere.
TEST(ZBufferRenderer, AGrazingDropoutRemovesThePlaneTiltedPastItsAngleOnly) {
  const geometry::TriangleMesh slab = geometry::box_mesh({-0.3, -0.3, -0.01}, {0.3, 0.3, 0});
  const Camera camera = looking_down(0.5, 64, 48, 600);
  for (const double tilt : {65.0, 75.0}) {
    Eigen::Isometry3d X_WS = Eigen::Isometry3d::Identity();
    X_WS.linear() = Eigen::AngleAxisd(geometry::radians(tilt), Eigen::Vector3d::UnitX()).toRotationMatrix();
    const std::vector<Object> scene = {{"slab", &slab, X_WS, 0.6}};
    CaptureOptions options;
    const std::vector<double> plain = captured_depth(camera, scene, options);
    EXPECT_EQ(std::count(plain.begin(), plain.end(), 0.0), 0) << tilt;
    options.grazing_dropout = geometry::radians(70.0);
    const std::vector<double> z = captured_depth(camera, scene, options);
    EXPECT_EQ(std::count(z.begin(), z.end(), 0.0), tilt > 70 ? static_cast<long>(z.size()) : 0) << tilt;
  }
}

// A box of albedo 0.04 (at most 10 grey levels) on a table of albedo 0.6 (at least 38): with a dark
// dropout at 20, no pixel of the box has a depth and every pixel of the table has.
TEST(ZBufferRenderer, ADarkSurfaceHasNoDepth) {
  const geometry::TriangleMesh box = geometry::box_mesh({-0.05, -0.05, 0}, {0.05, 0.05, 0.05});
  const std::vector<Object> scene = {{"table", &kTable, Eigen::Isometry3d::Identity(), 0.6},
                                     {"box", &box, Eigen::Isometry3d::Identity(), 0.04}};
  Camera camera = looking({0.1, -0.2, 0.35}, {-0.1, 0.2, -0.3}, 160, 120);
  camera.fx = camera.fy = 200;
  const Frame frame = rasterise(camera, scene);
  CaptureOptions options;
  options.dark_dropout = 20;
  const std::vector<double> z = captured_depth(camera, scene, options);
  int box_pixels = 0;
  for (std::size_t i = 0; i < z.size(); ++i) {
    ASSERT_GE(frame.object[i], 0) << i;
    if (frame.object[i] == 1) {
      ++box_pixels;
      EXPECT_EQ(z[i], 0) << i;
    } else {
      EXPECT_NEAR(z[i], frame.depth[i], 0.6e-4) << i;
    }
  }
  EXPECT_GT(box_pixels, 500);
}

// A 5 cm box on a table seen from above: with flying pixels at 1 cm, the pixels whose depth changes are
// beside a jump of more than 1 cm in the rendered depths (to a pixel of the same row or column), and lie
// between the nearest and the farthest depth of those pixels; the box's outline has dozens of them.
TEST(ZBufferRenderer, FlyingPixelsLieBetweenTheTwoDepthsOfAnEdgeBesideIt) {
  const geometry::TriangleMesh box = geometry::box_mesh({-0.05, -0.05, 0}, {0.05, 0.05, 0.05});
  const std::vector<Object> scene = {{"table", &kTable, Eigen::Isometry3d::Identity(), 0.6},
                                     {"box", &box, Eigen::Isometry3d::Identity(), 0.7}};
  const Camera camera = looking_down(0.5, 64, 48, 60);
  const Frame frame = rasterise(camera, scene);
  CaptureOptions options;
  options.flying_pixels = 0.01;
  const std::vector<double> z = captured_depth(camera, scene, options);
  int flying = 0;
  for (int v = 0; v < frame.height; ++v) {
    for (int u = 0; u < frame.width; ++u) {
      const double rendered = frame.depth_at(u, v), seen = z[static_cast<std::size_t>(v) * frame.width + u];
      if (std::abs(seen - rendered) <= 0.6e-4) continue;
      ++flying;
      double nearest = rendered, farthest = rendered;
      for (const auto& [du, dv] : {std::pair{1, 0}, {-1, 0}, {0, 1}, {0, -1}}) {
        if (u + du < 0 || v + dv < 0 || u + du >= frame.width || v + dv >= frame.height) continue;
        nearest = std::min(nearest, frame.depth_at(u + du, v + dv));
        farthest = std::max(farthest, frame.depth_at(u + du, v + dv));
      }
      EXPECT_GT(farthest - nearest, 0.01) << u << " " << v;
      EXPECT_GE(seen, nearest - 0.6e-4) << u << " " << v;
      EXPECT_LE(seen, farthest + 0.6e-4) << u << " " << v;
    }
  }
  EXPECT_GT(flying, 30);
}

//   camera C and projector P (b along C's x = W's x), height H above the table, looking down
//      P   C
//       \  |        the box's top edge (height h) at x = -5 cm casts the projector's shadow on the
//   ___ _\_|__      table out to where C's own view over the same edge meets it: a strip of width
//   |box|  \        b h / (H - h) on the table, on the box's -x side (away from the projector), none on
//   |___|///\___    its +x side.
// In pixels: fx / H times that (10 and 20 px at b = 4 and 8 cm, H 0.4 m, h 0.1 m, fx 300).
TEST(ZBufferRenderer, TheProjectorsShadowIsBesideABoxAwayFromTheProjectorAndGrowsWithTheBaseline) {
  const geometry::TriangleMesh box = geometry::box_mesh({-0.05, -0.05, 0}, {0.05, 0.05, 0.1});
  const std::vector<Object> scene = {{"table", &kTable, Eigen::Isometry3d::Identity(), 0.6},
                                     {"box", &box, Eigen::Isometry3d::Identity(), 0.7}};
  const double H = 0.4, h = 0.1, f = 300;
  const Camera camera = looking_down(H, 320, 240, f);
  const Frame frame = rasterise(camera, scene);
  double widths[2];
  const double baselines[2] = {0.04, 0.08};
  for (int k = 0; k < 2; ++k) {
    SCOPED_TRACE(::testing::Message() << "baseline " << baselines[k]);
    CaptureOptions options;
    options.projector_baseline = baselines[k];
    const std::vector<double> z = captured_depth(camera, scene, options);
    const double expected = f / H * baselines[k] * h / (H - h);
    double total = 0;
    for (int v = 110; v <= 130; ++v) {
      int left = 0, right = 0;
      for (int u = 0; u < frame.width; ++u) {
        const std::size_t i = static_cast<std::size_t>(v) * frame.width + u;
        if (z[i] > 0) continue;
        ASSERT_EQ(frame.object[i], 0) << u << " " << v;  // Only the table is in shadow.
        (u < camera.cx ? left : right) += 1;
      }
      EXPECT_NEAR(left, expected, 2.0) << v;
      EXPECT_EQ(right, 0) << v;
      total += left;
    }
    widths[k] = total / 21;
  }
  EXPECT_NEAR(widths[1] / widths[0], 2.0, 0.2);
}

// Intrinsics 2% off: the manifest keeps the nominal camera, and a small square facing the camera (2 cm,
// 0.28 m below it, from 4 to 6 cm along W's x and 2 to 4 cm along -y) is seen where the rendered camera
// (fx, fy, cx, cy each within 2% of the nominal, drawn from the seed) projects it: the pixel centres
// between its projected corners, whose mean is computed here from the projection alone, more than half
// a pixel from where the nominal camera puts it.
TEST(ZBufferRenderer, WrongIntrinsicsMoveAKnownPointsPixelAndTheManifestKeepsTheNominalOnes) {
  const ScratchFolder scratch("zbuffer-intrinsics");
  const geometry::TriangleMesh marker = geometry::box_mesh({0.04, -0.04, 0}, {0.06, -0.02, 0.02});
  const std::vector<Object> scene = {{"table", &kTable, Eigen::Isometry3d::Identity(), 0.6},
                                     {"marker", &marker, Eigen::Isometry3d::Identity(), 0.7}};
  const Camera nominal = looking_down(0.3, 320, 240, 300);
  // The mean of the pixel centres inside the square's image, its corners at (0.04, 0.02) and (0.06, 0.04)
  // in C (C's y is W's -y), 0.28 m deep.
  const auto centres_mean = [](const Camera& camera) {
    const double u_a = camera.fx * 0.04 / 0.28 + camera.cx, u_b = camera.fx * 0.06 / 0.28 + camera.cx;
    const double v_a = camera.fy * 0.02 / 0.28 + camera.cy, v_b = camera.fy * 0.04 / 0.28 + camera.cy;
    return Eigen::Vector2d(0.5 * (std::ceil(u_a) + std::floor(u_b)),
                           0.5 * (std::ceil(v_a) + std::floor(v_b)));
  };
  std::ofstream(scratch.path() / "world.yaml") << "world: empty\nobjects: []\n";
  for (std::uint64_t seed = 1; seed <= 4; ++seed) {
    SCOPED_TRACE(::testing::Message() << "seed " << seed);
    CaptureOptions options;
    options.seed = seed;
    options.intrinsics_error = 0.02;
    const Camera rendered = rendered_camera(nominal, options);
    const std::pair<double, double> intrinsics[] = {{rendered.fx, nominal.fx},
                                                    {rendered.fy, nominal.fy},
                                                    {rendered.cx, nominal.cx},
                                                    {rendered.cy, nominal.cy}};
    for (const auto& [real, told] : intrinsics) {
      EXPECT_LE(std::abs(real / told - 1), 0.02);
      EXPECT_NE(real, told);
    }
    const fs::path folder = scratch.path() / ("capture-" + std::to_string(seed));
    write_capture(folder, "marker", nominal, {scene}, options, scratch.path() / "world.yaml",
                  scratch.path() / "world.yaml");
    const observation::Capture capture = observation::load_capture(folder / "capture.yaml");
    EXPECT_EQ(capture.camera.fx, nominal.fx);
    EXPECT_EQ(capture.camera.fy, nominal.fy);
    EXPECT_EQ(capture.camera.cx, nominal.cx);
    EXPECT_EQ(capture.camera.cy, nominal.cy);
    // The mean pixel of the square (depth 0.28 m) in the range image.
    const observation::DepthImage depth = observation::load_depth_frame(capture, 0);
    Eigen::Vector2d sum = Eigen::Vector2d::Zero();
    int count = 0;
    for (int v = 0; v < depth.height; ++v) {
      for (int u = 0; u < depth.width; ++u) {
        if (std::abs(depth.at(u, v) * 1e-4 - 0.28) > 2e-4) continue;
        sum += Eigen::Vector2d(u, v);
        ++count;
      }
    }
    ASSERT_GT(count, 300);
    const Eigen::Vector2d seen = sum / count;
    EXPECT_LT((seen - centres_mean(rendered)).norm(), 0.05) << seen.transpose();
    EXPECT_GT((centres_mean(rendered) - centres_mean(nominal)).norm(), 0.5);
  }
}

// The box-on-table demonstration: the paper's castle1 put on the empty table.
struct BoxOnTable {
  pipeline::Model model = pipeline::Model::load(fs::path(APO_SOURCE_DIR) / "kb");
  ScratchFolder scratch{"zbuffer"};
  fs::path demonstration_file;
  planning::Demonstration demonstration;
  BoxOnTable() {
    fs::copy(fs::path(APO_SOURCE_DIR) / "examples/paper", scratch.path() / "example",
             fs::copy_options::recursive);
    demonstration_file = scratch.path() / "example/box-on-table.yaml";
    std::ofstream(demonstration_file) << "demonstration: box-on-table\nwarehouse: warehouse.yaml\n"
                                         "observations: [before.yaml, after-castle.yaml]\n";
    demonstration = planning::load_demonstration(demonstration_file, model.kb(), model.cache());
  }
  // The worlds as the renderer's scenes: the part placed by each task is last.
  std::vector<std::vector<Object>> worlds() const {
    std::vector<std::vector<Object>> scenes;
    for (const world::World& world : demonstration.observations) {
      std::vector<Object> scene;
      for (const world::WorldObject& o : world.objects) {
        scene.push_back({o.name, &o.polyhedron->mesh, o.X_WB, o.name == "table" ? 0.5 : 0.75});
      }
      scenes.push_back(std::move(scene));
    }
    return scenes;
  }
  // Writes a capture seen from `direction` around the castle's goal.
  fs::path capture(const std::string& name, int direction, const CaptureOptions& options) const {
    const fs::path folder = scratch.path() / name;
    write_capture(folder, name, camera_around({0.1, 0.05, 0.03}, direction, 320, 240), worlds(), options,
                  demonstration.warehouse_file, demonstration.observation_files.front());
    return folder / "capture.yaml";
  }
};

TEST(ZBufferRenderer, WritesACaptureThatLoadCaptureReads) {
  const BoxOnTable setup;
  const fs::path manifest = setup.capture("read", 2, {});
  const observation::Capture capture = observation::load_capture(manifest);
  const CaptureOptions options;
  EXPECT_EQ(capture.brightness.size(),
            static_cast<std::size_t>(2 * options.still_frames + options.lower_frames + options.leave_frames));
  ASSERT_EQ(capture.depth.size(), 2u);
  EXPECT_EQ(capture.depth[0].frame, options.still_frames / 2);
  const Camera camera = camera_around({0.1, 0.05, 0.03}, 2, 320, 240);
  EXPECT_TRUE(capture.camera.X_WC.isApprox(camera.X_WC, 1e-12));
  EXPECT_EQ(capture.camera.fx, camera.fx);
  // The range image after the task is the castle's depth at 0.1 mm.
  const observation::DepthImage after = observation::load_depth_frame(capture, 1);
  const Frame frame = rasterise(camera, setup.worlds()[1]);
  for (std::size_t i = 0; i < after.pixels.size(); ++i) {
    EXPECT_NEAR(after.pixels[i] * 1e-4, frame.depth[i], 0.51e-4) << i;
  }
}

// The part and the hand are lowered from just out of view: at least half of the task's frames show them
// (25 to 27 of 34 here, the eased start and the hand's last frames out of view), in a capture without
// flicker or noise. Lowered from far above, they crossed the view in three frames, too few for a task.
TEST(ZBufferRenderer, ThePartAndTheHandAreInViewForMostOfTheTask) {
  const BoxOnTable setup;
  CaptureOptions options;
  options.flicker = 0;
  options.brightness_noise = 0;
  for (const int direction : {0, 3, 6}) {
    const observation::Capture capture =
        observation::load_capture(setup.capture("frames-" + std::to_string(direction), direction, options));
    const observation::GreyImage before = observation::load_brightness_frame(capture, 0);
    const observation::GreyImage after =
        observation::load_brightness_frame(capture, capture.brightness.size() - 1);
    int shown = 0;
    for (int f = 0; f < options.lower_frames + options.leave_frames; ++f) {
      const observation::GreyImage frame =
          observation::load_brightness_frame(capture, static_cast<std::size_t>(options.still_frames + f));
      shown += frame != before && frame != after;
    }
    EXPECT_GE(shown, (options.lower_frames + options.leave_frames) / 2) << direction;
  }
}

// The hand entering from the side (an arm lying on the part, along the image's horizontal): the first
// frame that differs from the still scene differs at the image's right border (the arm comes from the
// right for an odd seed), and most of the task's frames show the part or the arm: the arm starts just out
// of view, nothing of it behind the camera counted as in view.
TEST(ZBufferRenderer, TheSideHandEntersFromTheImagesSideAndIsInViewForMostOfTheTask) {
  const BoxOnTable setup;
  CaptureOptions options;
  options.flicker = 0;
  options.brightness_noise = 0;
  options.side_hand = true;
  options.seed = 1;
  for (const int direction : {0, 3, 6}) {
    SCOPED_TRACE(::testing::Message() << "direction " << direction);
    const observation::Capture capture =
        observation::load_capture(setup.capture("side-" + std::to_string(direction), direction, options));
    const observation::GreyImage before = observation::load_brightness_frame(capture, 0);
    const observation::GreyImage after =
        observation::load_brightness_frame(capture, capture.brightness.size() - 1);
    int shown = 0;
    bool first = true;
    for (int f = 0; f < options.lower_frames + options.leave_frames; ++f) {
      const observation::GreyImage frame =
          observation::load_brightness_frame(capture, static_cast<std::size_t>(options.still_frames + f));
      if (frame == before || frame == after) continue;
      ++shown;
      if (!first) continue;
      first = false;
      // Where the first changed frame differs: at the right border, not the left.
      bool right = false, left = false;
      for (int v = 0; v < frame.height; ++v) {
        right = right || frame.at(frame.width - 1, v) != before.at(frame.width - 1, v);
        left = left || frame.at(0, v) != before.at(0, v);
      }
      EXPECT_TRUE(right);
      EXPECT_FALSE(left);
    }
    EXPECT_GE(shown, (options.lower_frames + options.leave_frames) / 2);
  }
}

// End to end: `apo observe` on z-buffer captures of the castle put on the table, at 0 noise, from two of
// the eight directions, recovers castle1 within 2 mm, relation A reached by S-to-A, and a program that
// `apo replay` runs on the true demonstration.
TEST(ZBufferRenderer, ApoObserveRecoversTheBoxOnTheTableFromAZBufferCapture) {
  const BoxOnTable setup;
  for (const int direction : {0, 5}) {
    SCOPED_TRACE(::testing::Message() << "direction " << direction);
    const std::string name = "e2e-" + std::to_string(direction);
    const fs::path manifest = setup.capture(name, direction, {});
    const fs::path out = setup.scratch.path() / (name + "-observed");
    auto r = run_apo({"observe", manifest.string(), "--out", out.string(), "--json"});
    ASSERT_EQ(r.exit_code, 0) << r.err << r.out;
    const auto report = nlohmann::json::parse(r.out);
    ASSERT_EQ(report["tasks"].size(), 1u) << r.out;
    EXPECT_EQ(report["tasks"][0]["object"], "castle1");
    const auto& position = report["tasks"][0]["position"];
    const Eigen::Vector3d p_W(position[0].get<double>(), position[1].get<double>(),
                              position[2].get<double>());
    EXPECT_LT((p_W - Eigen::Vector3d(0.1, 0.05, 0)).norm(), 0.002) << p_W.transpose();
    // The relation and the task path of the observed worlds.
    r = run_apo(
        {"recognize", (out / "world-0000.yaml").string(), (out / "world-0001.yaml").string(), "--json"});
    ASSERT_EQ(r.exit_code, 0) << r.err << r.out;
    const auto recognized = nlohmann::json::parse(r.out);
    EXPECT_EQ(recognized["before"], "S") << r.out;
    EXPECT_EQ(recognized["after"], "A") << r.out;
    EXPECT_EQ(recognized["choices"][0]["chosen"], "S-to-A") << r.out;
    // The program planned from the observation replays on the true demonstration.
    r = run_apo({"plan", (out / "demonstration.yaml").string(), "--out", (out / "program.json").string()});
    ASSERT_EQ(r.exit_code, 0) << r.err << r.out;
    r = run_apo({"replay", (out / "program.json").string(), setup.demonstration_file.string()});
    EXPECT_EQ(r.exit_code, 0) << r.err << r.out;
  }
}

// An example's demonstration rendered by the z-buffer renderer (zbuffer_renderer_scenes.hpp), the camera
// at `direction`, on one side and the hand entering from it when `side`.
fs::path example_capture(const ScratchFolder& scratch, const std::string& example, int direction, bool side,
                         std::uint64_t seed, double flying_pixels_m = 0.0) {
  const pipeline::Model model = pipeline::Model::load(fs::path(APO_SOURCE_DIR) / "kb");
  const planning::Demonstration demonstration = planning::load_demonstration(
      fs::path(APO_SOURCE_DIR) / "examples" / example / "demonstration.yaml", model.kb(), model.cache());
  const std::vector<std::vector<Object>> scenes = scenes_of(demonstration);
  const Placement placement = placement_of(scenes, side);
  CaptureOptions options;
  options.seed = seed;
  options.side_hand = side;
  options.hand_from_right = seed % 2 == 1;
  options.flying_pixels = flying_pixels_m;
  const fs::path folder = scratch.path() / (example + "-" + std::to_string(direction));
  write_capture(folder, demonstration.name,
                camera_around(placement.p_WG, direction, 320, 240, placement.out, placement.up), scenes,
                options, demonstration.warehouse_file, demonstration.observation_files.front());
  return folder / "capture.yaml";
}

// The four sticks put into the stepped holes, seen from direction 0: each stick stands upright and the
// hand lowers it from above, both sliding along their length, and the hole's walls hide 30 to 52% of
// it, so that two tasks change fewer pixels a frame than a task's enter level. The range images, which
// differ, tell that a task happened between them: all four are observed.
TEST(ZBufferRenderer, ApoObserveFindsTasksOfPartlyHiddenPartsWithTheRangeImages) {
  const ScratchFolder scratch("zbuffer-hidden");
  const fs::path manifest = example_capture(scratch, "stepped-holes", 0, false, 1);
  const auto r = run_apo({"observe", manifest.string(), "--out", (scratch.path() / "o").string(), "--json"});
  ASSERT_EQ(r.exit_code, 0) << r.err << r.out;
  const auto report = nlohmann::json::parse(r.out);
  ASSERT_EQ(report["tasks"].size(), 4u) << r.out;
  for (int k = 0; k < 4; ++k) EXPECT_EQ(report["tasks"][k]["object"], "stick" + std::to_string(k + 1));
}

// The four sticks seen low from the side (direction 0), where each stick's top stands against the empty
// background and the hole hides its lower part: the points alone leave its height free (50 mm, the
// prior), the silhouette against what the camera saw nothing at, before or after, fixes it. Each stick
// is where it was put, and no direction is reported uncertain.
TEST(ZBufferRenderer, ApoObservePlacesSticksSeenFromTheSideByTheirSilhouette) {
  const ScratchFolder scratch("zbuffer-side-sticks");
  const fs::path manifest = example_capture(scratch, "stepped-holes", 0, true, 1);
  const auto r = run_apo({"observe", manifest.string(), "--out", (scratch.path() / "o").string(), "--json"});
  ASSERT_EQ(r.exit_code, 0) << r.err << r.out;
  const auto report = nlohmann::json::parse(r.out);
  ASSERT_EQ(report["tasks"].size(), 4u) << r.out;
  // examples/stepped-holes/after-*.yaml: stick k in hole k, its bottom 10 mm above the table.
  const Eigen::Vector3d p_W_true[] = {
      {-0.15, -0.15, 0.01}, {0.15, -0.15, 0.01}, {-0.15, 0.15, 0.01}, {0.15, 0.15, 0.01}};
  for (int k = 0; k < 4; ++k) {
    const auto& task = report["tasks"][k];
    EXPECT_EQ(task["object"], "stick" + std::to_string(k + 1));
    const auto& position = task["position"];
    const Eigen::Vector3d p_W(position[0].get<double>(), position[1].get<double>(),
                              position[2].get<double>());
    EXPECT_LT((p_W - p_W_true[k]).norm(), 0.002) << "stick" << k + 1 << " at " << p_W.transpose();
    EXPECT_EQ(task["summary"].get<std::string>().find("uncertain"), std::string::npos) << task["summary"];
  }
}

// Seen low from direction 4, the second stick shows one 20 x 20 mm square of its side above the walls of
// its hole: every estimate the fit keeps lies across the hole, 7 mm inside its walls. No world is
// written with the stick inside them: the task is refused (exit 1) saying what the fit penetrates.
TEST(ZBufferRenderer, ApoObserveRefusesAFitInsideTheEnvironment) {
  const ScratchFolder scratch("zbuffer-inside");
  const fs::path manifest = example_capture(scratch, "stepped-holes", 4, true, 5);
  const auto r = run_apo({"observe", manifest.string(), "--out", (scratch.path() / "o").string()});
  EXPECT_EQ(r.exit_code, 1) << r.err << r.out;
  EXPECT_NE(r.out.find("task 2 (frames"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("no candidate model fits the new points outside the environment"), std::string::npos)
      << r.out;
  EXPECT_NE(r.out.find("stick2: the best fit penetrates hole2"), std::string::npos) << r.out;
  EXPECT_FALSE(fs::exists(scratch.path() / "o" / "demonstration.yaml"));
}

// With flying pixels at depth jumps over 20 mm, a fifth of the first stick's new points lie between it
// and what is behind it: no candidate fits them well enough (exit 1). Told to leave flying pixels out,
// apo observe places all four sticks.
TEST(ZBufferRenderer, ApoObserveWithFlyingPixelsLeftOutPlacesTheSticks) {
  const ScratchFolder scratch("zbuffer-flying");
  const fs::path manifest = example_capture(scratch, "stepped-holes", 0, false, 1, 0.020);
  auto r = run_apo({"observe", manifest.string(), "--out", (scratch.path() / "kept").string()});
  EXPECT_EQ(r.exit_code, 1) << r.err << r.out;
  EXPECT_NE(r.out.find("task 1 ("), std::string::npos) << r.out;
  r = run_apo({"observe", manifest.string(), "--out", (scratch.path() / "o").string(), "--flying-pixels", "3",
               "--json"});
  ASSERT_EQ(r.exit_code, 0) << r.err << r.out;
  const auto report = nlohmann::json::parse(r.out);
  ASSERT_EQ(report["tasks"].size(), 4u) << r.out;
  for (int k = 0; k < 4; ++k) EXPECT_EQ(report["tasks"][k]["object"], "stick" + std::to_string(k + 1));
}

// The cube put between the plates, seen low from direction 3 (the plates hide it wholly): refused (exit
// 1) with a sentence that says how much of it was seen, against what the smallest part left would show.
TEST(ZBufferRenderer, ApoObserveRefusesAHiddenPartSayingHowMuchOfItWasSeen) {
  const ScratchFolder scratch("zbuffer-refused");
  const fs::path manifest = example_capture(scratch, "plates", 3, true, 3);
  const auto r = run_apo({"observe", manifest.string(), "--out", (scratch.path() / "o").string()});
  EXPECT_EQ(r.exit_code, 1) << r.err << r.out;
  EXPECT_NE(r.out.find("the range images before and after it show no change (0 new pixel(s) in the range "
                       "images, 0% of the about"),
            std::string::npos)
      << r.out;
  EXPECT_NE(r.out.find("that cube1, the smallest part left, would show at 0.29 m)"), std::string::npos)
      << r.out;
  EXPECT_FALSE(fs::exists(scratch.path() / "o" / "demonstration.yaml"));
}

}  // namespace
}  // namespace apo::testing::zbuffer
