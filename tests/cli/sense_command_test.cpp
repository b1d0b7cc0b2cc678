// End-to-end tests of `apo sense`: a small capture of the paper's demonstration, its files and manifest,
// reproducibility by seed, and refusals that leave nothing written.
#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>

#include "tests/cli/run_apo.hpp"
#include "tests/cli/run_apo_stderr.hpp"
#include "tests/support/scratch_folder.hpp"

namespace {

namespace fs = std::filesystem;
using apo::testing::read_text;
using apo::testing::run_apo;

const std::string kPaper = std::string(APO_SOURCE_DIR) + "/examples/paper/demonstration.yaml";

class SenseCommand : public ::testing::Test {
 protected:
  const apo::testing::ScratchFolder scratch_{"sense-test"};
  const fs::path dir_ = scratch_.path();
};

// Width and height from a PNG file's IHDR chunk (big-endian at bytes 16..23), read independently of apo.
std::pair<int, int> png_size(const fs::path& path) {
  const std::string bytes = read_text(path);
  if (bytes.size() < 24 || bytes.compare(1, 3, "PNG") != 0) return {-1, -1};
  auto be32 = [&](std::size_t at) {
    int v = 0;
    for (int i = 0; i < 4; ++i) v = (v << 8) | static_cast<unsigned char>(bytes[at + i]);
    return v;
  };
  return {be32(16), be32(20)};
}

TEST_F(SenseCommand, WritesACaptureOfThePaperDemonstration) {
  const fs::path out = dir_ / "capture";
  const auto r =
      run_apo({"sense", kPaper, "--out", out.string(), "--width", "96", "--height", "72", "--json"});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const auto report = nlohmann::json::parse(r.out);
  // Three tasks (castle, block, stick) and four still periods, each with its range image.
  ASSERT_EQ(report["tasks"].size(), 3u);
  EXPECT_EQ(report["tasks"][0]["object"], "castle1");
  EXPECT_EQ(report["tasks"][1]["object"], "block1");
  EXPECT_EQ(report["tasks"][2]["object"], "stick1");
  EXPECT_EQ(report["depth_images"], 4);
  const int frames = report["frames"];
  int brightness_files = 0;
  for (const auto& entry : fs::directory_iterator(out / "brightness")) {
    EXPECT_EQ(png_size(entry.path()), std::make_pair(96, 72)) << entry.path();
    ++brightness_files;
  }
  EXPECT_EQ(brightness_files, frames);
  int depth_files = 0;
  for (const auto& entry : fs::directory_iterator(out / "depth")) {
    EXPECT_EQ(png_size(entry.path()), std::make_pair(96, 72)) << entry.path();
    ++depth_files;
  }
  EXPECT_EQ(depth_files, 4);
  // The manifest names the camera and the a-priori world models of the demonstration.
  const std::string manifest = read_text(out / "capture.yaml");
  EXPECT_NE(manifest.find("capture: \"castle-block-stick\""), std::string::npos) << manifest;
  EXPECT_NE(manifest.find("width: 96"), std::string::npos);
  EXPECT_NE(manifest.find("height: 72"), std::string::npos);
  EXPECT_NE(manifest.find("warehouse.yaml\""), std::string::npos);
  EXPECT_NE(manifest.find("before.yaml\""), std::string::npos);
  EXPECT_NE(manifest.find("image: \"depth/depth-0003.png\""), std::string::npos);
  EXPECT_TRUE(fs::exists(out / "truth.yaml"));
  // Each task's visible motion lies between two range images.
  const auto truth = nlohmann::json::parse(read_text(out / "truth.yaml"));
  for (int k = 0; k < 3; ++k) EXPECT_LT(truth["tasks"][k]["first_motion"], truth["tasks"][k]["last_motion"]);
  // Nothing is left beside the capture.
  int siblings = 0;
  for ([[maybe_unused]] const auto& entry : fs::directory_iterator(dir_)) ++siblings;
  EXPECT_EQ(siblings, 1);
}

TEST_F(SenseCommand, SameSeedGivesTheSameFilesAndAnotherSeedOtherNoise) {
  const std::vector<std::string> common = {"--width", "48", "--height", "36", "--noise", "1"};
  auto sense = [&](const std::string& name, const std::string& seed) {
    std::vector<std::string> args = {"sense", kPaper, "--out", (dir_ / name).string(), "--seed", seed};
    args.insert(args.end(), common.begin(), common.end());
    const auto r = run_apo(args);
    EXPECT_EQ(r.exit_code, 0) << r.err;
  };
  sense("a", "7");
  sense("b", "7");
  sense("c", "8");
  for (const std::string file : {"depth/depth-0001.png", "brightness/frame-0005.png", "capture.yaml"}) {
    EXPECT_EQ(read_text(dir_ / "a" / file), read_text(dir_ / "b" / file)) << file;
  }
  EXPECT_NE(read_text(dir_ / "a/depth/depth-0001.png"), read_text(dir_ / "c/depth/depth-0001.png"));
}

TEST_F(SenseCommand, RefusesOutputInTheDemonstrationFolderOrOverOldFiles) {
  // Into the demonstration's folder: exit 2, nothing written there.
  const fs::path inside = fs::path(APO_SOURCE_DIR) / "examples/paper/capture-should-not-exist";
  auto r = run_apo({"sense", kPaper, "--out", inside.string(), "--width", "32", "--height", "24"});
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("demonstration's folder"), std::string::npos) << r.err;
  EXPECT_FALSE(fs::exists(inside));
  // Over a folder that holds files: exit 2, the files untouched.
  fs::create_directories(dir_ / "full");
  { std::ofstream(dir_ / "full" / "keep.txt") << "mine"; }
  r = run_apo({"sense", kPaper, "--out", (dir_ / "full").string(), "--width", "32", "--height", "24"});
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("not empty"), std::string::npos) << r.err;
  EXPECT_EQ(read_text(dir_ / "full" / "keep.txt"), "mine");
}

TEST_F(SenseCommand, BadInputExitsTwoWithAMessage) {
  auto r = run_apo({"sense", (dir_ / "absent.yaml").string(), "--out", (dir_ / "x").string()});
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("absent.yaml"), std::string::npos) << r.err;
  EXPECT_FALSE(fs::exists(dir_ / "x"));
  r = run_apo({"sense", kPaper, "--out", (dir_ / "x").string(), "--noise", "-1"});
  EXPECT_EQ(r.exit_code, 2);
  r = run_apo({"sense", kPaper});  // --out is required.
  EXPECT_EQ(r.exit_code, 2);
  // A demonstration in which nothing changes between two observations has no task to render.
  fs::copy(fs::path(APO_SOURCE_DIR) / "examples/paper", dir_ / "still", fs::copy_options::recursive);
  {
    std::ofstream(dir_ / "still/demonstration.yaml")
        << "demonstration: still\nwarehouse: warehouse.yaml\nobservations: [before.yaml, before.yaml]\n";
  }
  r = run_apo({"sense", (dir_ / "still/demonstration.yaml").string(), "--out", (dir_ / "y").string(),
               "--width", "32", "--height", "24"});
  EXPECT_EQ(r.exit_code, 2) << r.err;
  EXPECT_NE(r.err.find("no object appears or moves"), std::string::npos) << r.err;
  EXPECT_FALSE(fs::exists(dir_ / "y"));
}

// The artefacts of a real depth camera are options: each changes the range images only (the brightness
// frames keep their noise), a wrong calibration renders with other intrinsics while the manifest keeps
// the nominal ones, and a bad value exits 2 with nothing written.
TEST_F(SenseCommand, ArtefactsChangeTheRangeImagesAndBadValuesExitTwo) {
  auto sense = [&](const std::string& name, std::vector<std::string> extra) {
    std::vector<std::string> args = {
        "sense", kPaper, "--out", (dir_ / name).string(), "--width", "48", "--height", "36", "--noise", "1"};
    args.insert(args.end(), extra.begin(), extra.end());
    return run_apo(args);
  };
  ASSERT_EQ(sense("plain", {}).exit_code, 0);
  auto r = sense("shadow", {"--projector-baseline", "75", "--grazing-dropout", "70", "--noise-at-1m", "2",
                            "--flying-pixels", "10", "--disparity-step", "0.125", "--dark-dropout", "20"});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_NE(read_text(dir_ / "plain/depth/depth-0001.png"), read_text(dir_ / "shadow/depth/depth-0001.png"));
  EXPECT_EQ(read_text(dir_ / "plain/brightness/frame-0030.png"),
            read_text(dir_ / "shadow/brightness/frame-0030.png"));
  const auto shadow_truth = nlohmann::json::parse(read_text(dir_ / "shadow/truth.yaml"));
  EXPECT_EQ(shadow_truth["artefacts"]["projector_baseline_mm"], 75.0) << shadow_truth;
  EXPECT_FALSE(nlohmann::json::parse(read_text(dir_ / "plain/truth.yaml")).contains("artefacts"));
  r = sense("calibration", {"--intrinsics-error", "1"});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_EQ(read_text(dir_ / "plain/capture.yaml"), read_text(dir_ / "calibration/capture.yaml"));
  EXPECT_NE(read_text(dir_ / "plain/depth/depth-0001.png"),
            read_text(dir_ / "calibration/depth/depth-0001.png"));
  const auto truth = nlohmann::json::parse(read_text(dir_ / "calibration/truth.yaml"));
  const std::string manifest = read_text(dir_ / "plain/capture.yaml");
  const double fx = std::stod(manifest.substr(manifest.find("fx: ") + 4));
  const double rendered_fx = truth["rendered_camera"]["fx"];
  EXPECT_NE(rendered_fx, fx);
  EXPECT_LE(std::abs(rendered_fx / fx - 1), 0.01 + 1e-6);
  // Bad values: out of range, or disparity without the projector's baseline or with a depth step too.
  for (const std::vector<std::string>& bad :
       {std::vector<std::string>{"--grazing-dropout", "95"},
        {"--grazing-dropout", "0"},
        {"--noise-at-1m", "-1"},
        {"--depth-step", "x"},
        {"--dark-dropout", "300"},
        {"--flying-pixels", "-2"},
        {"--projector-baseline", "-75"},
        {"--intrinsics-error", "20"},
        {"--disparity-step", "0.125"},
        {"--disparity-step", "0.125", "--projector-baseline", "75", "--depth-step", "1"}}) {
    r = sense("bad", bad);
    EXPECT_EQ(r.exit_code, 2) << bad.front() << " " << bad.back() << "\n" << r.err;
    EXPECT_FALSE(fs::exists(dir_ / "bad"));
  }
}

// Progress on a terminal only: the frames rendered on a line rewritten with carriage returns and erased at
// the end; with standard error a pipe, nothing on it at all.
TEST_F(SenseCommand, ShowsProgressOnStandardErrorOnlyWhenItIsATerminal) {
  const std::vector<std::string> args{"sense", kPaper, "--width", "32", "--height", "24", "--out"};
  auto with_out = [&](const char* name) {
    std::vector<std::string> a = args;
    a.push_back((dir_ / name).string());
    return a;
  };
  const auto terminal = apo::testing::run_apo_with_stderr(with_out("on-terminal"), true);
  ASSERT_EQ(terminal.exit_code, 0) << terminal.err;
  EXPECT_NE(terminal.err.find("\rapo sense: frames rendered 1/"), std::string::npos) << terminal.err;
  EXPECT_NE(terminal.err.find("images written"), std::string::npos) << terminal.err;
  EXPECT_EQ(terminal.err.substr(terminal.err.size() - 4), "\r\x1b[K");  // the line erased at the end
  const auto pipe = apo::testing::run_apo_with_stderr(with_out("on-pipe"), false);
  ASSERT_EQ(pipe.exit_code, 0) << pipe.err;
  EXPECT_EQ(pipe.err, "");
  // Standard output is the same report (of its own folder).
  std::string expected = terminal.out;
  const std::size_t at = expected.find("on-terminal");
  ASSERT_NE(at, std::string::npos) << expected;
  EXPECT_EQ(pipe.out, expected.replace(at, 11, "on-pipe"));
}

}  // namespace
