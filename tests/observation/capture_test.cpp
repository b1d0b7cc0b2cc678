// Tests of capture: the manifest's round trip through save and load, every kind of bad manifest with its
// file:line:column, and image loading checked against the camera.
#include "engine/observation/capture.hpp"

#include <gtest/gtest.h>

#include <fstream>

#include "engine/geometry/angle.hpp"
#include "tests/support/scratch_folder.hpp"

namespace apo::observation {
namespace {

namespace fs = std::filesystem;

class CaptureFile : public ::testing::Test {
 protected:
  void SetUp() override {
    fs::create_directories(dir_ / "frames");
    for (int i = 0; i < 3; ++i)
      write_bytes("frames/b" + std::to_string(i) + ".png", encode_png(GreyImage(8, 6, 50)));
    DepthImage depth(8, 6, 0);
    depth.at(3, 2) = 1000;
    write_bytes("d0.png", encode_png(depth));
    write_bytes("d2.png", encode_png(depth));
    write_bytes("warehouse.yaml", "world: w\nobjects: []\n");
    write_bytes("initial.yaml", "world: i\nobjects: []\n");
  }

  void write_bytes(const std::string& name, const std::string& bytes) {
    std::ofstream(dir_ / name, std::ios::binary) << bytes;
  }

  // A valid manifest; `replace` swaps one line (by its start) for another.
  fs::path manifest(const std::string& from = "", const std::string& to = "") {
    std::string text =
        "capture: demo\n"                                              // 1
        "camera:\n"                                                    // 2
        "  width: 8\n"                                                 // 3
        "  height: 6\n"                                                // 4
        "  fx: 10\n"                                                   // 5
        "  fy: 11\n"                                                   // 6
        "  cx: 3.5\n"                                                  // 7
        "  cy: 2.5\n"                                                  // 8
        "  pose: {position: [0, -0.5, 0.6], rpy: [-130, 0, 10]}\n"     // 9
        "depth_scale: 0.0001\n"                                        // 10
        "fps: 30\n"                                                    // 11
        "brightness: [frames/b0.png, frames/b1.png, frames/b2.png]\n"  // 12
        "depth:\n"                                                     // 13
        "  - {frame: 0, image: d0.png}\n"                              // 14
        "  - {frame: 2, image: d2.png}\n"                              // 15
        "warehouse: warehouse.yaml\n"                                  // 16
        "initial: initial.yaml\n";                                     // 17
    if (!from.empty()) {
      const auto at = text.find(from);
      EXPECT_NE(at, std::string::npos) << from;
      text.replace(at, text.find('\n', at) - at, to);
    }
    write_bytes("capture.yaml", text);
    return dir_ / "capture.yaml";
  }

  // Expects load_capture to fail at `line`:`column` with `fragment` in the message.
  void expect_error(const fs::path& path, int line, int column, const std::string& fragment) {
    try {
      load_capture(path);
      FAIL() << "no error; expected " << fragment;
    } catch (const InputError& e) {
      EXPECT_EQ(e.where().file, path.string()) << e.what();
      EXPECT_EQ(e.where().line, line) << e.what();
      if (column > 0) {
        EXPECT_EQ(e.where().column, column) << e.what();
      }
      EXPECT_NE(std::string(e.what()).find(fragment), std::string::npos) << e.what();
    }
  }

  apo::testing::ScratchFolder dir_{"capture"};
};

TEST_F(CaptureFile, LoadsEveryFieldWithPathsRelativeToTheManifest) {
  const Capture capture = load_capture(manifest());
  EXPECT_EQ(capture.name, "demo");
  EXPECT_EQ(capture.camera.width, 8);
  EXPECT_EQ(capture.camera.height, 6);
  EXPECT_EQ(capture.camera.fx, 10);
  EXPECT_EQ(capture.camera.fy, 11);
  EXPECT_EQ(capture.camera.cx, 3.5);
  EXPECT_EQ(capture.camera.cy, 2.5);
  EXPECT_TRUE(capture.camera.X_WC.translation().isApprox(Eigen::Vector3d(0, -0.5, 0.6)));
  // R = Rz(10) Ry(0) Rx(-130), degrees.
  const Eigen::Matrix3d R = (Eigen::AngleAxisd(geometry::radians(10), Eigen::Vector3d::UnitZ()) *
                             Eigen::AngleAxisd(-geometry::radians(130), Eigen::Vector3d::UnitX()))
                                .toRotationMatrix();
  EXPECT_TRUE(capture.camera.X_WC.linear().isApprox(R, 1e-12));
  EXPECT_EQ(capture.depth_scale, 0.0001);
  EXPECT_EQ(capture.fps, 30);
  ASSERT_EQ(capture.brightness.size(), 3u);
  EXPECT_EQ(capture.brightness[1], dir_ / "frames/b1.png");
  ASSERT_EQ(capture.depth.size(), 2u);
  EXPECT_EQ(capture.depth[1].frame, 2);
  EXPECT_EQ(capture.depth[1].image, dir_ / "d2.png");
  EXPECT_EQ(capture.depth[1].where.line, 15);
  EXPECT_EQ(capture.warehouse, dir_ / "warehouse.yaml");
  EXPECT_EQ(capture.initial, dir_ / "initial.yaml");
}

TEST_F(CaptureFile, QuaternionPoseIsAccepted) {
  const Capture capture = load_capture(
      manifest("  pose:",
               "  pose: {position: [1, 2, 3], quaternion: [0.7071067811865476, 0.7071067811865476, 0, 0]}"));
  EXPECT_TRUE(capture.camera.X_WC.linear().isApprox(
      Eigen::AngleAxisd(geometry::kPi / 2, Eigen::Vector3d::UnitX()).toRotationMatrix(), 1e-12));
}

TEST_F(CaptureFile, SavedManifestLoadsBackTheSameCapture) {
  const Capture original = load_capture(manifest());
  // Saved into a subfolder: the paths are rewritten relative to it.
  fs::create_directories(dir_ / "copy");
  write_bytes("copy/capture.yaml", capture_to_yaml(original, dir_ / "copy"));
  const Capture back = load_capture(dir_ / "copy/capture.yaml");
  EXPECT_EQ(back.name, original.name);
  EXPECT_EQ(back.camera.width, original.camera.width);
  EXPECT_EQ(back.camera.fy, original.camera.fy);
  EXPECT_EQ(back.camera.cx, original.camera.cx);
  EXPECT_TRUE(back.camera.X_WC.isApprox(original.camera.X_WC, 1e-12));
  EXPECT_EQ(back.depth_scale, original.depth_scale);
  EXPECT_EQ(back.fps, original.fps);
  ASSERT_EQ(back.brightness.size(), original.brightness.size());
  for (std::size_t i = 0; i < back.brightness.size(); ++i) {
    EXPECT_TRUE(fs::equivalent(back.brightness[i], original.brightness[i]));
  }
  ASSERT_EQ(back.depth.size(), original.depth.size());
  EXPECT_EQ(back.depth[1].frame, original.depth[1].frame);
  EXPECT_TRUE(fs::equivalent(back.depth[1].image, original.depth[1].image));
  EXPECT_TRUE(fs::equivalent(back.warehouse, original.warehouse));
  EXPECT_TRUE(fs::equivalent(back.initial, original.initial));
}

TEST_F(CaptureFile, BadManifestsNameTheLineAndColumn) {
  expect_error(manifest("capture: demo", "name: demo"), 1, 1, "missing field 'capture'");
  expect_error(manifest("  fx: 10", "  fx: -3"), 5, 7, "'fx' must be positive");
  expect_error(manifest("  width: 8", "  width: eight"), 3, 10, "positive integer");
  expect_error(manifest("fps: 30", "fps: [30]"), 11, 6, "finite number");
  expect_error(manifest("depth_scale: 0.0001", "depth_scale: 0"), 10, 14, "must be positive");
  // Issue 14: a scale that makes every depth overflow is refused where it is written.
  expect_error(manifest("depth_scale: 0.0001", "depth_scale: 1e300"), 10, 14, "must be at most 1 metres");
  expect_error(manifest("  pose:", "  pose: {position: [0, 0], rpy: [0, 0, 0]}"), 9, 20, "list of 3 numbers");
  expect_error(manifest("  pose:", "  pose: {position: [0, 0, 0], quaternion: [2, 0, 0, 0]}"), 9, 43,
               "unit norm");
  expect_error(manifest("brightness:", "brightness: []"), 12, 13, "non-empty list");
  expect_error(manifest("brightness:", "brightness: [frames/b0.png, frames/nope.png]"), 12, 29,
               "does not exist");
  expect_error(manifest("  - {frame: 2", "  - {frame: 3, image: d2.png}"), 15, 13, "from 0 to 2");
  expect_error(manifest("  - {frame: 2", "  - {frame: 0, image: d2.png}"), 15, 13, "time order");
  expect_error(manifest("  - {frame: 2", "  - {frame: 2, image: missing.png}"), 15, 23, "does not exist");
  expect_error(manifest("initial:", "initial: nowhere.yaml"), 17, 10, "initial world model 'nowhere.yaml'");
  // The unclosed list is found where the next key starts.
  expect_error(manifest("fps: 30", "fps: [30"), 12, 0, "YAML syntax error");
}

TEST_F(CaptureFile, MissingManifestIsInputError) {
  expect_error(dir_ / "absent.yaml", 0, 0, "does not exist");
}

TEST_F(CaptureFile, ImagesAreCheckedAgainstTheCamera) {
  const Capture capture = load_capture(manifest());
  EXPECT_EQ(load_brightness_frame(capture, 1), GreyImage(8, 6, 50));
  EXPECT_EQ(load_depth_frame(capture, 0).at(3, 2), 1000);
  // A frame of the wrong size names the image and, in the context, the manifest entry.
  write_bytes("frames/b1.png", encode_png(GreyImage(9, 6, 50)));
  try {
    load_brightness_frame(capture, 1);
    FAIL();
  } catch (const InputError& e) {
    EXPECT_EQ(e.where().file, (dir_ / "frames/b1.png").string());
    EXPECT_NE(std::string(e.what()).find("image is 9x6 but the camera is 8x6"), std::string::npos)
        << e.what();
    EXPECT_NE(std::string(e.what()).find("capture.yaml:12"), std::string::npos) << e.what();
  }
  // A depth image with no return at all, or a brightness frame in its place.
  write_bytes("d2.png", encode_png(DepthImage(8, 6, 0)));
  EXPECT_THROW(load_depth_frame(capture, 1), InputError);
  write_bytes("d2.png", encode_png(GreyImage(8, 6, 1)));
  try {
    load_depth_frame(capture, 1);
    FAIL();
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("16-bit"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("capture.yaml:15"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace apo::observation
