// End-to-end tests of `apo observe`: `apo sense` renders a small capture of the paper's demonstration with
// known truth, `apo observe` must recover the parts in order at their poses and write a demonstration that
// `apo plan` takes; bad captures exit 2 (or 1 for a task with no change) and leave nothing written.
#include <gtest/gtest.h>
#include <unistd.h>

#include <Eigen/Core>
#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <map>
#include <nlohmann/json.hpp>
#include <regex>
#include <vector>

#include "tests/cli/run_apo.hpp"
#include "tests/cli/run_apo_stderr.hpp"
#include "tests/support/chromium.hpp"
#include "tests/support/scratch_folder.hpp"

namespace {

namespace fs = std::filesystem;
using apo::testing::read_text;
using apo::testing::run_apo;

const fs::path kExamples = fs::path(APO_SOURCE_DIR) / "examples/paper";

// Object name -> position of every object in a world-model file, read with a regex independently of apo
// (the flow form of DESIGN.md, names quoted or not).
std::map<std::string, Eigen::Vector3d> positions(const fs::path& file) {
  static const std::regex object(
      R"re(name:\s*"?([A-Za-z0-9_-]+)"?[^\n]*position:\s*\[([^,\]]+),([^,\]]+),([^,\]]+)\])re");
  const std::string text = read_text(file);
  std::map<std::string, Eigen::Vector3d> result;
  for (auto it = std::sregex_iterator(text.begin(), text.end(), object); it != std::sregex_iterator(); ++it) {
    result[(*it)[1]] = {std::stod((*it)[2]), std::stod((*it)[3]), std::stod((*it)[4])};
  }
  return result;
}

// A 16-bit grey PNG of the given size with every pixel 0 (no return), written independently of apo:
// zlib with stored (uncompressed) deflate blocks, CRC-32 and Adler-32 computed here.
std::string empty_depth_png(int width, int height) {
  const auto crc32 = [](const std::string& bytes) {
    std::uint32_t crc = 0xFFFFFFFFu;
    for (unsigned char c : bytes) {
      crc ^= c;
      for (int k = 0; k < 8; ++k) crc = (crc >> 1) ^ (0xEDB88320u & (0u - (crc & 1u)));
    }
    return crc ^ 0xFFFFFFFFu;
  };
  const auto be32 = [](std::uint32_t v) {
    return std::string{static_cast<char>(v >> 24), static_cast<char>(v >> 16), static_cast<char>(v >> 8),
                       static_cast<char>(v)};
  };
  const auto chunk = [&](const std::string& type, const std::string& data) {
    return be32(static_cast<std::uint32_t>(data.size())) + type + data + be32(crc32(type + data));
  };
  // Each row: filter byte 0, then width 16-bit zeros.
  const std::string raw(static_cast<std::size_t>(height) * (1 + 2 * width), '\0');
  std::string zlib = "\x78\x01";
  for (std::size_t at = 0; at < raw.size(); at += 65535) {
    const std::size_t n = std::min<std::size_t>(65535, raw.size() - at);
    zlib += static_cast<char>(at + n == raw.size() ? 1 : 0);
    zlib += static_cast<char>(n & 0xFF);
    zlib += static_cast<char>(n >> 8);
    zlib += static_cast<char>(~n & 0xFF);
    zlib += static_cast<char>((~n >> 8) & 0xFF);
    zlib += raw.substr(at, n);
  }
  std::uint32_t a = 1, b = 0;
  for (unsigned char c : raw) {
    a = (a + c) % 65521;
    b = (b + a) % 65521;
  }
  zlib += be32((b << 16) | a);
  const std::string header = be32(static_cast<std::uint32_t>(width)) +
                             be32(static_cast<std::uint32_t>(height)) +
                             std::string{16, 0, 0, 0, 0};  // Bit depth 16, grey, no interlace.
  return std::string("\x89PNG\r\n\x1a\n", 8) + chunk("IHDR", header) + chunk("IDAT", zlib) +
         chunk("IEND", "");
}

// One capture of the paper's demonstration, rendered once for the whole suite (160x120 pixels).
class ObserveCommand : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    scratch_ = new apo::testing::ScratchFolder("observe-test");
    root_ = scratch_->path();
    // The castle and the block of the paper's demonstration (the whole of it is the last test's).
    fs::copy(kExamples, root_ / "example", fs::copy_options::recursive);
    std::ofstream(root_ / "example/demonstration.yaml")
        << "demonstration: castle-block\nwarehouse: warehouse.yaml\n"
           "observations: [before.yaml, after-castle.yaml, after-block.yaml]\n";
    const auto r = run_apo({"sense", (root_ / "example/demonstration.yaml").string(), "--out",
                            (root_ / "capture").string(), "--width", "160", "--height", "120"});
    ASSERT_EQ(r.exit_code, 0) << r.err;
  }
  static void TearDownTestSuite() {
    delete scratch_;
    scratch_ = nullptr;
  }
  void SetUp() override {
    dir_ = root_ / ::testing::UnitTest::GetInstance()->current_test_info()->name();
    fs::create_directories(dir_);
  }
  // A copy of the capture that a test may damage.
  fs::path copy_capture() {
    // Beside the original, so that the manifest's relative paths to the world models still resolve.
    const fs::path copy = root_ / ("capture-" + dir_.filename().string());
    fs::copy(root_ / "capture", copy, fs::copy_options::recursive);
    return copy / "capture.yaml";
  }
  static apo::testing::ScratchFolder* scratch_;  // The suite's, made and removed with it.
  static fs::path root_;
  fs::path dir_;
};
apo::testing::ScratchFolder* ObserveCommand::scratch_ = nullptr;
fs::path ObserveCommand::root_;

TEST_F(ObserveCommand, RecoversThePartsInOrderAtTheirPoses) {
  const fs::path out = dir_ / "observed";
  const auto r =
      run_apo({"observe", (root_ / "capture/capture.yaml").string(), "--out", out.string(), "--json"});
  ASSERT_EQ(r.exit_code, 0) << r.err << r.out;
  const auto report = nlohmann::json::parse(r.out);
  ASSERT_EQ(report["tasks"].size(), 2u) << r.out;
  EXPECT_EQ(report["tasks"][0]["object"], "castle1");
  EXPECT_EQ(report["tasks"][1]["object"], "block1");

  // Every observed world holds what the demonstration's world holds, each object within 3 mm (the
  // observer takes, of a symmetric part's equivalent poses, the upright one it had in the warehouse).
  const std::vector<std::string> truth = {"before.yaml", "after-castle.yaml", "after-block.yaml"};
  for (std::size_t k = 0; k < truth.size(); ++k) {
    char name[32];
    std::snprintf(name, sizeof(name), "world-%04zu.yaml", k);
    const auto expected = positions(kExamples / truth[k]);
    const auto observed = positions(out / name);
    ASSERT_EQ(observed.size(), expected.size()) << name << "\n" << read_text(out / name);
    for (const auto& [object, p_W] : expected) {
      ASSERT_TRUE(observed.count(object)) << object << " missing from " << name;
      EXPECT_LT((observed.at(object) - p_W).norm(), 0.003)
          << object << " in " << name << " at " << observed.at(object).transpose();
    }
  }
  // The demonstration names the warehouse and the worlds, relative to the output folder.
  const std::string demonstration = read_text(out / "demonstration.yaml");
  EXPECT_NE(demonstration.find("warehouse: warehouse.yaml"), std::string::npos) << demonstration;
  EXPECT_NE(demonstration.find("world-0000.yaml, world-0001.yaml, world-0002.yaml"), std::string::npos)
      << demonstration;
  EXPECT_EQ(positions(out / "warehouse.yaml").size(), positions(kExamples / "warehouse.yaml").size());

  // Nothing was written into the capture.
  EXPECT_FALSE(fs::exists(root_ / "capture" / "demonstration.yaml"));
}

// --noise-at-1m: each task takes the noise at its new points' median depth z, sqrt(0.5^2 + (3 z^2)^2) mm
// (checked here from the depth its summary prints), and still recovers the parts; without the flag the
// summary says nothing of depth; a negative value is a usage error.
TEST_F(ObserveCommand, NoiseGrowingWithDepthIsTakenAtEachTasksDepth) {
  const auto r = run_apo({"observe", (root_ / "capture/capture.yaml").string(), "--out",
                          (dir_ / "observed").string(), "--noise", "0.5", "--noise-at-1m", "3", "--json"});
  ASSERT_EQ(r.exit_code, 0) << r.err << r.out;
  const auto report = nlohmann::json::parse(r.out);
  ASSERT_EQ(report["tasks"].size(), 2u) << r.out;
  static const std::regex at_depth(R"re( at ([0-9.]+) m \(noise ([0-9.]+) mm\))re");
  for (const auto& task : report["tasks"]) {
    const std::string summary = task["summary"];
    std::smatch match;
    ASSERT_TRUE(std::regex_search(summary, match, at_depth)) << summary;
    const double z = std::stod(match[1]), noise_mm = std::stod(match[2]);
    EXPECT_GT(z, 0.2) << summary;
    EXPECT_LT(z, 2.0) << summary;
    // z is printed to 0.005 m: the noise to within what that rounding moves it.
    EXPECT_NEAR(noise_mm, std::hypot(0.5, 3.0 * z * z), 6.0 * z * 0.005 + 0.005) << summary;
  }
  EXPECT_EQ(report["tasks"][0]["object"], "castle1");
  EXPECT_EQ(report["tasks"][1]["object"], "block1");

  const auto plain = run_apo({"observe", (root_ / "capture/capture.yaml").string(), "--out",
                              (dir_ / "plain").string(), "--json"});
  ASSERT_EQ(plain.exit_code, 0) << plain.err;
  EXPECT_EQ(plain.out.find("(noise"), std::string::npos) << plain.out;

  const auto bad = run_apo({"observe", (root_ / "capture/capture.yaml").string(), "--out",
                            (dir_ / "bad").string(), "--noise-at-1m", "-1"});
  EXPECT_EQ(bad.exit_code, 2) << bad.out;
  EXPECT_NE(bad.err.find("--noise-at-1m"), std::string::npos) << bad.err;
  EXPECT_FALSE(fs::exists(dir_ / "bad"));
}

// Part II's correction is the trace of what the contacts changed: each task's line says which pairs
// fixed how many degrees of freedom and how far the pose moved; --no-correction leaves the fits alone.
// Progress on a terminal only: frames read and tasks found, on a line rewritten with carriage returns;
// with standard error a pipe, standard error holds nothing, and standard output is the same report.
TEST_F(ObserveCommand, ShowsFramesReadAndTasksFoundOnlyWhenStandardErrorIsATerminal) {
  const std::string manifest = (root_ / "capture/capture.yaml").string();
  const auto terminal = apo::testing::run_apo_with_stderr(
      {"observe", manifest, "--out", (dir_ / "t").string(), "--json"}, true);
  ASSERT_EQ(terminal.exit_code, 0) << terminal.err;
  EXPECT_NE(terminal.err.find("\rapo observe: frames read 1/"), std::string::npos) << terminal.err;
  // The capture shows two tasks (the castle, the block): the last count of frames read says so.
  const std::size_t last_frames = terminal.err.rfind("frames read");
  ASSERT_NE(last_frames, std::string::npos);
  EXPECT_NE(terminal.err.find(", 2 tasks found", last_frames), std::string::npos) << terminal.err;
  EXPECT_NE(terminal.err.find("tasks observed 2/2"), std::string::npos) << terminal.err;
  const auto pipe = apo::testing::run_apo_with_stderr(
      {"observe", manifest, "--out", (dir_ / "p").string(), "--json"}, false);
  ASSERT_EQ(pipe.exit_code, 0) << pipe.err;
  EXPECT_EQ(pipe.err, "");
  const auto json_of = [](const std::string& text) { return nlohmann::json::parse(text)["tasks"]; };
  EXPECT_EQ(json_of(pipe.out), json_of(terminal.out));
}

TEST_F(ObserveCommand, EachTasksCorrectionIsReported) {
  const auto text =
      run_apo({"observe", (root_ / "capture/capture.yaml").string(), "--out", (dir_ / "t").string()});
  ASSERT_EQ(text.exit_code, 0) << text.err << text.out;
  // The castle rests on the table (z, roll, pitch), the block on the castle.
  EXPECT_NE(text.out.find("Part II: castle1 corrected from 1 contact pair(s), 3 DOF constrained, moved"),
            std::string::npos)
      << text.out;
  EXPECT_NE(text.out.find("Part II: block1 corrected from"), std::string::npos) << text.out;
  const auto json = run_apo({"observe", (root_ / "capture/capture.yaml").string(), "--out",
                             (dir_ / "j").string(), "--json", "--no-correction"});
  ASSERT_EQ(json.exit_code, 0) << json.err << json.out;
  const auto report = nlohmann::json::parse(json.out);
  for (const auto& task : report["tasks"]) {
    EXPECT_FALSE(task["corrected"].get<bool>()) << task;
    EXPECT_EQ(task["correction_mm"].get<double>(), 0.0) << task;
    EXPECT_EQ(task["correction_deg"].get<double>(), 0.0) << task;
  }
  const auto again = run_apo({"observe", (root_ / "capture/capture.yaml").string(), "--out",
                              (dir_ / "k").string(), "--no-correction"});
  EXPECT_EQ(again.out.find("Part II"), std::string::npos) << again.out;
}

// The whole paper demonstration (castle, block on it, stick into the block's hole, seen only above the
// block), at 0 and 1 mm depth noise: the observed world models are the true ones (positions within 3 mm,
// rotations within 2 degrees: of a part's symmetric poses the observer takes the one nearest its
// warehouse orientation, here upright), `apo plan` writes a program for the observed demonstration and
// `apo replay` finds that it reproduces both the observed and the true assembly.
TEST_F(ObserveCommand, WholePaperDemonstrationObservesPlansAndReplays) {
  for (const std::string noise : {"0", "1"}) {
    SCOPED_TRACE("noise " + noise + " mm");
    const fs::path dir = dir_ / ("noise-" + noise);
    const auto s =
        run_apo({"sense", (kExamples / "demonstration.yaml").string(), "--out", (dir / "capture").string(),
                 "--width", "160", "--height", "120", "--noise", noise});
    ASSERT_EQ(s.exit_code, 0) << s.err;
    const auto r = run_apo({"observe", (dir / "capture/capture.yaml").string(), "--out", (dir / "o").string(),
                            "--noise", noise == "0" ? "0.5" : noise, "--json"});
    ASSERT_EQ(r.exit_code, 0) << r.err << r.out;
    const auto report = nlohmann::json::parse(r.out);
    ASSERT_EQ(report["tasks"].size(), 3u) << r.out;
    const std::vector<std::string> parts = {"castle1", "block1", "stick1"};
    const std::vector<std::string> truth = {"after-castle.yaml", "after-block.yaml", "after-stick.yaml"};
    for (std::size_t k = 0; k < parts.size(); ++k) {
      const auto& task = report["tasks"][k];
      EXPECT_EQ(task["object"], parts[k]) << r.out;
      // Every world in the paper's demonstration is upright (rpy 0 0 0).
      const Eigen::Vector3d rpy(task["rpy"][0].get<double>(), task["rpy"][1].get<double>(),
                                task["rpy"][2].get<double>());
      EXPECT_LT(rpy.cwiseAbs().maxCoeff(), 2.0) << parts[k] << " rpy " << rpy.transpose();
      char name[32];
      std::snprintf(name, sizeof(name), "world-%04zu.yaml", k + 1);
      const auto expected = positions(kExamples / truth[k]);
      const auto observed = positions(dir / "o" / name);
      ASSERT_EQ(observed.size(), expected.size()) << name;
      for (const auto& [object, p_W] : expected) {
        ASSERT_TRUE(observed.count(object)) << object << " missing from " << name;
        EXPECT_LT((observed.at(object) - p_W).norm(), 0.003)
            << object << " in " << name << " at " << observed.at(object).transpose();
      }
    }
    const fs::path program = dir / "program.json";
    const auto plan = run_apo({"plan", (dir / "o/demonstration.yaml").string(), "--out", program.string()});
    ASSERT_EQ(plan.exit_code, 0) << plan.err << plan.out;
    for (const fs::path& demonstration : {dir / "o/demonstration.yaml", kExamples / "demonstration.yaml"}) {
      const auto replay = run_apo({"replay", program.string(), demonstration.string(), "--json"});
      EXPECT_EQ(replay.exit_code, 0) << replay.err << replay.out;
      EXPECT_EQ(nlohmann::json::parse(replay.out).value("reproduced", false), true) << demonstration << "\n"
                                                                                    << replay.out;
    }
  }
}

// --why plans the observed demonstration in memory and explains a slot of its task frames; a name it
// did not make exits 2, listing them, before anything is written.
TEST_F(ObserveCommand, WhyExplainsASlotOfTheObservedTasksAndAnUnknownOneWritesNothing) {
  const std::string manifest = (root_ / "capture/capture.yaml").string();
  const auto r = run_apo({"observe", manifest, "--out", (dir_ / "o").string(), "--why", "S-to-A#2.grasp"});
  ASSERT_EQ(r.exit_code, 0) << r.err << r.out;
  EXPECT_EQ(r.err.rfind("S-to-A#2.grasp = ", 0), 0u) << r.err;
  EXPECT_NE(r.err.find("computed by demon select-grasp"), std::string::npos) << r.err;
  // The world models it read are the ones written.
  EXPECT_NE(r.err.find("world-0002.yaml"), std::string::npos) << r.err;
  EXPECT_TRUE(fs::exists(dir_ / "o" / "demonstration.yaml"));
  const auto bad =
      run_apo({"observe", manifest, "--out", (dir_ / "bad").string(), "--why", "S-to-A#3.grasp"});
  EXPECT_EQ(bad.exit_code, 2) << bad.err << bad.out;
  EXPECT_NE(bad.err.find("unknown instance 'S-to-A#3'"), std::string::npos) << bad.err;
  EXPECT_NE(bad.err.find("S-to-A#2"), std::string::npos) << bad.err;
  EXPECT_EQ(bad.out, "");
  EXPECT_FALSE(fs::exists(dir_ / "bad"));
}

TEST_F(ObserveCommand, OutputInsideTheCaptureFolderIsRefused) {
  const fs::path manifest = copy_capture();
  for (const fs::path& out : {manifest.parent_path(), manifest.parent_path() / "observed"}) {
    const auto r = run_apo({"observe", manifest.string(), "--out", out.string()});
    EXPECT_EQ(r.exit_code, 2) << r.err;
    EXPECT_NE(r.err.find("capture's folder"), std::string::npos) << r.err;
  }
  EXPECT_FALSE(fs::exists(manifest.parent_path() / "observed"));
  EXPECT_FALSE(fs::exists(manifest.parent_path() / "demonstration.yaml"));
}

TEST_F(ObserveCommand, DeletedImageExitsTwoNamingItAndWritesNothing) {
  const fs::path manifest = copy_capture();
  fs::remove(manifest.parent_path() / "depth/depth-0002.png");
  const auto r = run_apo({"observe", manifest.string(), "--out", (dir_ / "observed").string()});
  EXPECT_EQ(r.exit_code, 2) << r.err;
  EXPECT_NE(r.err.find("depth-0002.png"), std::string::npos) << r.err;
  EXPECT_FALSE(fs::exists(dir_ / "observed"));
}

TEST_F(ObserveCommand, TruncatedPngExitsTwoNamingItAndWritesNothing) {
  const fs::path manifest = copy_capture();
  const fs::path image = manifest.parent_path() / "depth/depth-0001.png";
  const std::string bytes = read_text(image);
  { std::ofstream(image, std::ios::binary | std::ios::trunc) << bytes.substr(0, bytes.size() / 2); }
  const auto r = run_apo({"observe", manifest.string(), "--out", (dir_ / "observed").string()});
  EXPECT_EQ(r.exit_code, 2) << r.err;
  EXPECT_NE(r.err.find("depth-0001.png"), std::string::npos) << r.err;
  EXPECT_FALSE(fs::exists(dir_ / "observed"));
}

TEST_F(ObserveCommand, ImageOfTheWrongSizeExitsTwoNamingIt) {
  const fs::path manifest = copy_capture();
  // A capture of another size provides a depth image with the same name.
  const fs::path small = dir_ / "small";
  const auto s = run_apo({"sense", (kExamples / "demonstration.yaml").string(), "--out", small.string(),
                          "--width", "32", "--height", "24"});
  ASSERT_EQ(s.exit_code, 0) << s.err;
  fs::copy_file(small / "depth/depth-0002.png", manifest.parent_path() / "depth/depth-0002.png",
                fs::copy_options::overwrite_existing);
  const auto r = run_apo({"observe", manifest.string(), "--out", (dir_ / "observed").string()});
  EXPECT_EQ(r.exit_code, 2) << r.err;
  EXPECT_NE(r.err.find("depth-0002.png"), std::string::npos) << r.err;
  EXPECT_FALSE(fs::exists(dir_ / "observed"));
}

TEST_F(ObserveCommand, AllEmptyDepthImageExitsTwoNamingItAndWritesNothing) {
  const fs::path manifest = copy_capture();
  const fs::path image = manifest.parent_path() / "depth/depth-0001.png";
  { std::ofstream(image, std::ios::binary | std::ios::trunc) << empty_depth_png(160, 120); }
  const auto r = run_apo({"observe", manifest.string(), "--out", (dir_ / "observed").string()});
  EXPECT_EQ(r.exit_code, 2) << r.err << r.out;
  EXPECT_NE(r.err.find("depth-0001.png"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("no return"), std::string::npos) << r.err;
  EXPECT_FALSE(fs::exists(dir_ / "observed"));
}

TEST_F(ObserveCommand, TaskWithNoChangeExitsOneAndWritesNothing) {
  const fs::path manifest = copy_capture();
  // The range image after the second task replaced by the one before it: that task shows no change.
  fs::copy_file(manifest.parent_path() / "depth/depth-0001.png",
                manifest.parent_path() / "depth/depth-0002.png", fs::copy_options::overwrite_existing);
  const auto r = run_apo({"observe", manifest.string(), "--out", (dir_ / "observed").string()});
  EXPECT_EQ(r.exit_code, 1) << r.err << r.out;
  EXPECT_NE(r.out.find("no change"), std::string::npos) << r.out;
  EXPECT_FALSE(fs::exists(dir_ / "observed"));
}

// The files under a folder, relative to it, sorted.
std::vector<std::string> listing(const fs::path& folder) {
  std::vector<std::string> names;
  for (const auto& entry : fs::recursive_directory_iterator(folder))
    if (entry.is_regular_file()) names.push_back(fs::relative(entry.path(), folder).generic_string());
  std::sort(names.begin(), names.end());
  return names;
}

// The pixel box of the pixels of a picture that `keep` selects; u1 < u0 when none.
struct PixelBox {
  int u0 = 1 << 20, v0 = 1 << 20, u1 = -1, v1 = -1, count = 0;
};
template <class Keep>
PixelBox pixel_box(const apo::testing::Screenshot& picture, Keep keep) {
  PixelBox box;
  for (int v = 0; v < picture.height; ++v) {
    for (int u = 0; u < picture.width; ++u) {
      if (!keep(picture.at(u, v))) continue;
      box.u0 = std::min(box.u0, u), box.v0 = std::min(box.v0, v);
      box.u1 = std::max(box.u1, u), box.v1 = std::max(box.v1, v);
      ++box.count;
    }
  }
  return box;
}

// --debug-images adds, under DIR/debug/, three pictures per task (docs/capture.md's names) and changes
// nothing else; each part's silhouette (magenta, docs/pictures.md) covers the pixels that changed in its
// task (the castle and the block are seen whole).
TEST_F(ObserveCommand, DebugImagesAddThreePicturesPerTaskAndNothingElse) {
  const std::string manifest = (root_ / "capture/capture.yaml").string();
  const auto plain = run_apo({"observe", manifest, "--out", (dir_ / "plain").string()});
  ASSERT_EQ(plain.exit_code, 0) << plain.err << plain.out;
  const auto r = run_apo({"observe", manifest, "--out", (dir_ / "debug").string(), "--debug-images"});
  ASSERT_EQ(r.exit_code, 0) << r.err << r.out;
  std::vector<std::string> expected = listing(dir_ / "plain");
  EXPECT_EQ(std::count_if(expected.begin(), expected.end(),
                          [](const std::string& name) { return name.find("debug") != std::string::npos; }),
            0);
  for (const std::string task : {"0001", "0002"})
    for (const std::string kind : {"mask", "regions", "silhouette"})
      expected.push_back("debug/task-" + task + "-" + kind + ".png");
  std::sort(expected.begin(), expected.end());
  EXPECT_EQ(listing(dir_ / "debug"), expected);
  for (const std::string file : {"world-0001.yaml", "world-0002.yaml", "demonstration.yaml"})
    EXPECT_EQ(read_text(dir_ / "debug" / file), read_text(dir_ / "plain" / file)) << file;

  for (const std::string task : {"0001", "0002"}) {
    SCOPED_TRACE("task " + task);
    const fs::path debug = dir_ / "debug/debug";
    const auto mask = apo::testing::read_rgb_png(debug / ("task-" + task + "-mask.png"));
    const auto silhouette = apo::testing::read_rgb_png(debug / ("task-" + task + "-silhouette.png"));
    ASSERT_EQ(mask.width, 160);
    ASSERT_EQ(mask.height, 120);
    const PixelBox changed = pixel_box(mask, [](apo::testing::Rgb c) { return c.r == 255; });
    const PixelBox outline =
        pixel_box(silhouette, [](apo::testing::Rgb c) { return c.r == 255 && c.g == 0 && c.b == 255; });
    ASSERT_GT(changed.count, 50);
    ASSERT_GT(outline.count, 20);
    EXPECT_NEAR(outline.u0, changed.u0, 2);
    EXPECT_NEAR(outline.u1, changed.u1, 2);
    EXPECT_NEAR(outline.v0, changed.v0, 2);
    EXPECT_NEAR(outline.v1, changed.v1, 2);
  }
}

// An --out that cannot be made (its parent is a file), and one whose debug pictures cannot be written
// after the demonstration's files could (their paths reach PATH_MAX, 4096 bytes, where the shorter
// names of the demonstration do not): exit 2, and nothing is left behind.
TEST_F(ObserveCommand, DebugImagesThatCannotBeWrittenExitTwoAndLeaveNothing) {
  const std::string manifest = (root_ / "capture/capture.yaml").string();
  { std::ofstream(dir_ / "file") << "mine"; }
  const auto r = run_apo({"observe", manifest, "--out", (dir_ / "file/observed").string(), "--debug-images"});
  EXPECT_EQ(r.exit_code, 2) << r.err << r.out;
  EXPECT_EQ(read_text(dir_ / "file"), "mine");

  // A folder whose path is 4060 bytes long: "/demonstration.yaml.tmp.<pid>" fits under it, but
  // "/debug/task-0001-regions.png.tmp.<pid>" does not.
  fs::path parent = fs::absolute(dir_ / "deep");
  while (parent.string().size() < 4060 - 250) parent /= std::string(200, 'd');
  fs::create_directories(parent);
  const fs::path out = parent / std::string(4060 - parent.string().size() - 1, 'o');
  ASSERT_EQ(out.string().size(), 4060u);
  const auto deep = run_apo({"observe", manifest, "--out", out.string(), "--debug-images"});
  EXPECT_EQ(deep.exit_code, 2) << deep.err << deep.out;
  EXPECT_NE(deep.err.find("task-0001-"), std::string::npos) << deep.err;
  EXPECT_TRUE(fs::is_empty(parent));
  // An empty --out folder given stays, empty: the debug folder made in it is removed again.
  fs::create_directory(out);
  const auto given = run_apo({"observe", manifest, "--out", out.string(), "--debug-images"});
  EXPECT_EQ(given.exit_code, 2) << given.err << given.out;
  EXPECT_TRUE(fs::is_directory(out));
  EXPECT_TRUE(fs::is_empty(out));
  EXPECT_EQ(listing(dir_), std::vector<std::string>{"file"});
}

// When a task is not observed, --debug-images still writes what observation saw, up to that task, and
// no demonstration: the second task's mask of a capture whose images around it are one image is empty.
TEST_F(ObserveCommand, TaskWithNoChangeWritesItsPicturesButNoDemonstration) {
  const fs::path manifest = copy_capture();
  fs::copy_file(manifest.parent_path() / "depth/depth-0001.png",
                manifest.parent_path() / "depth/depth-0002.png", fs::copy_options::overwrite_existing);
  const fs::path out = dir_ / "observed";
  const auto r = run_apo({"observe", manifest.string(), "--out", out.string(), "--debug-images"});
  EXPECT_EQ(r.exit_code, 1) << r.err << r.out;
  EXPECT_NE(r.out.find("no demonstration written, the debug images are in"), std::string::npos) << r.out;
  const std::vector<std::string> expected = {"debug/task-0001-mask.png", "debug/task-0001-regions.png",
                                             "debug/task-0001-silhouette.png", "debug/task-0002-mask.png",
                                             "debug/task-0002-regions.png"};
  EXPECT_EQ(listing(out), expected);
  const auto unchanged = apo::testing::read_rgb_png(out / "debug/task-0002-mask.png");
  EXPECT_EQ(pixel_box(unchanged, [](apo::testing::Rgb c) { return c.r != 0; }).count, 0);
  const auto castle = apo::testing::read_rgb_png(out / "debug/task-0001-mask.png");
  EXPECT_GT(pixel_box(castle, [](apo::testing::Rgb c) { return c.r == 255; }).count, 50);
}

TEST_F(ObserveCommand, NonEmptyOutputFolderIsRefusedAndKept) {
  fs::create_directories(dir_ / "full");
  { std::ofstream(dir_ / "full" / "keep.txt") << "mine"; }
  const auto r =
      run_apo({"observe", (root_ / "capture/capture.yaml").string(), "--out", (dir_ / "full").string()});
  EXPECT_EQ(r.exit_code, 2) << r.err;
  EXPECT_NE(r.err.find("not empty"), std::string::npos) << r.err;
  EXPECT_EQ(read_text(dir_ / "full" / "keep.txt"), "mine");
}

}  // namespace
