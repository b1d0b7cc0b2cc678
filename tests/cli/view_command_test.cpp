// `apo view` end to end: the page of an example world with one object highlighted, its binary glTF read
// back by assimp, and the exit status 2 with nothing written for an unknown object, a path that cannot be
// written and the world file itself.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <map>
#include <nlohmann/json.hpp>
#include <string>

#include "engine/geometry/angle.hpp"
#include "engine/geometry/mesh.hpp"
#include "tests/cli/run_apo.hpp"
#include "tests/support/glb_reader.hpp"
#include "tests/support/html_scene.hpp"
#include "tests/support/scratch_folder.hpp"

namespace {

namespace fs = std::filesystem;
using apo::testing::read_text;
using apo::testing::run_apo;
using nlohmann::json;

const std::string kCorner = APO_SOURCE_DIR "/examples/corner/after.yaml";

json scene_json(const std::string& html) { return apo::testing::html_scene(html); }

TEST(ViewCommand, WritesThePageOfAWorldWithTheObjectsContacts) {
  const apo::testing::ScratchFolder scratch("view-command");
  const fs::path out = scratch / "corner.html";
  const auto r = run_apo({"view", kCorner, "--object", "cube1", "--out", out.string()});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_EQ(r.out, "");
  const std::string html = read_text(out);
  const json scene = scene_json(html);
  ASSERT_EQ(scene["objects"].size(), 3u);  // table, corner1, cube1
  EXPECT_TRUE(scene["objects"][2]["highlighted"]);
  // As `apo contacts` finds them: cube1 sits in the corner on three faces, three contact groups.
  const json contacts = json::parse(run_apo({"contacts", kCorner, "--object", "cube1", "--json"}).out);
  ASSERT_EQ(scene["contacts"].size(), contacts["contacts"].size());
  for (std::size_t i = 0; i < contacts["contacts"].size(); ++i)
    EXPECT_EQ(scene["contacts"][i]["with"], contacts["contacts"][i]["with"]) << i;
  EXPECT_LT(html.size(), 3u << 20);  // under 3 MB
}

// The pose a world file writes as position and rpy (degrees about fixed x, y, z: R = Rz Ry Rx).
Eigen::Isometry3d pose_of(const Eigen::Vector3d& p, double roll, double pitch, double yaw) {
  using apo::geometry::radians;
  return Eigen::Translation3d(p) * Eigen::AngleAxisd(radians(yaw), Eigen::Vector3d::UnitZ()) *
         Eigen::AngleAxisd(radians(pitch), Eigen::Vector3d::UnitY()) *
         Eigen::AngleAxisd(radians(roll), Eigen::Vector3d::UnitX());
}

TEST(ViewCommand, WritesBinaryGltfWithANodePerObjectAtItsPoseForAGlbPath) {
  const apo::testing::ScratchFolder scratch("view-command");
  const fs::path world = scratch / "tilted.yaml";
  const std::string models = APO_SOURCE_DIR "/models/";
  {
    std::ofstream(world) << "world: tilted\nobjects:\n"
                         << "  - {name: table, mesh: " << models << "table.obj, pose: {position: [0, 0, 0], "
                         << "rpy: [0, 0, 0]}}\n"
                         << "  - {name: cube1, mesh: " << models << "cube.obj, pose: {position: [0.1, -0.05, "
                         << "0.2], rpy: [10, -20, 35]}}\n";
  }
  const fs::path out = scratch / "tilted.glb";
  const auto r = run_apo({"view", world.string(), "--out", out.string()});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_EQ(r.out, "");
  const apo::testing::GlbScene scene = apo::testing::read_glb(read_text(out));
  ASSERT_EQ(scene.order, (std::vector<std::string>{"table", "cube1"}));
  const Eigen::Isometry3d X_WC = pose_of({0.1, -0.05, 0.2}, 10, -20, 35);
  const apo::testing::GlbNode& cube = scene.nodes.at("cube1");
  EXPECT_LT((cube.X_WB.matrix() - X_WC.matrix()).cwiseAbs().maxCoeff(), 1e-6);
  EXPECT_LT((scene.nodes.at("table").X_WB.matrix() - Eigen::Matrix4d::Identity()).cwiseAbs().maxCoeff(),
            1e-6);
  // The mesh as the project's loader reads the model file: as many vertices, the same box (metres).
  for (const char* name : {"table", "cube1"}) {
    const apo::geometry::TriangleMesh mesh =
        apo::geometry::load_mesh(models + (std::string(name) == "table" ? "table.obj" : "cube.obj"));
    Eigen::AlignedBox3d box;
    for (const Eigen::Vector3d& p : mesh.vertices_B) box.extend(p);
    const apo::testing::GlbNode& node = scene.nodes.at(name);
    EXPECT_EQ(node.vertex_count, mesh.vertices_B.size()) << name;
    EXPECT_LT((node.box_B.min() - box.min()).norm(), 1e-6) << name;
    EXPECT_LT((node.box_B.max() - box.max()).norm(), 1e-6) << name;
  }
}

// The paper's demonstration: the castle, the block and the stick come from the warehouse one by one.
TEST(ViewCommand, ADemonstrationsGlbAnimatesThePartsFromTheWarehouseToThePostWorldsPoses) {
  const apo::testing::ScratchFolder scratch("view-command");
  const fs::path out = scratch / "paper.glb";
  const auto r =
      run_apo({"view", APO_SOURCE_DIR "/examples/paper/demonstration.yaml", "--out", out.string()});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const apo::testing::GlbScene scene = apo::testing::read_glb(read_text(out));
  ASSERT_EQ(scene.order, (std::vector<std::string>{"table", "castle1", "block1", "stick1"}));
  ASSERT_EQ(scene.animation_count, 1u);
  EXPECT_FALSE(scene.nodes.at("table").X_WB_last_key.has_value());  // it never moves
  // As examples/paper/warehouse.yaml and after-stick.yaml write them (no rotation).
  const std::map<std::string, std::pair<Eigen::Vector3d, Eigen::Vector3d>> waiting_and_post{
      {"castle1", {{0.85, -0.15, 0}, {0.1, 0.05, 0}}},
      {"block1", {{1.0, 0.15, 0}, {0.1, 0.05, 0.06}}},
      {"stick1", {{1.15, -0.15, 0}, {0.1, 0.05, 0.07}}}};
  for (const auto& [name, poses] : waiting_and_post) {
    const apo::testing::GlbNode& node = scene.nodes.at(name);
    ASSERT_TRUE(node.X_WB_last_key.has_value()) << name;
    EXPECT_EQ(node.key_count, 4u) << name;  // one key frame per observation
    const auto expect_at = [&](const Eigen::Isometry3d& X_WB, const Eigen::Vector3d& p_W, const char* which) {
      EXPECT_LT((X_WB.translation() - p_W).norm(), 1e-6) << name << " " << which;
      EXPECT_LT((X_WB.linear() - Eigen::Matrix3d::Identity()).norm(), 1e-6) << name << " " << which;
    };
    expect_at(*node.X_WB_first_key, poses.first, "first key");
    expect_at(*node.X_WB_last_key, poses.second, "last key");
    expect_at(node.X_WB, poses.second, "node");
  }
}

TEST(ViewCommand, ADemonstrationAsHtmlExitsTwoAndWritesNothing) {
  const apo::testing::ScratchFolder scratch("view-command");
  const auto r = run_apo(
      {"view", APO_SOURCE_DIR "/examples/paper/demonstration.yaml", "--out", (scratch / "x.html").string()});
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find(".glb"), std::string::npos) << r.err;
  EXPECT_TRUE(fs::is_empty(scratch.path()));
}

TEST(ViewCommand, HighlightingAnObjectInGltfExitsTwoAndWritesNothing) {
  const apo::testing::ScratchFolder scratch("view-command");
  const auto r = run_apo({"view", kCorner, "--object", "cube1", "--out", (scratch / "x.glb").string()});
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("--object cube1"), std::string::npos) << r.err;
  EXPECT_TRUE(fs::is_empty(scratch.path()));
}

TEST(ViewCommand, AGlbPathThatCannotBeWrittenExitsTwoAndLeavesNothing) {
  const apo::testing::ScratchFolder scratch("view-command");
  const auto r = run_apo({"view", kCorner, "--out", (scratch / "missing" / "x.glb").string()});
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("missing"), std::string::npos) << r.err;
  EXPECT_TRUE(fs::is_empty(scratch.path()));
}

TEST(ViewCommand, AnUnknownObjectExitsTwoNamingItAndWritesNothing) {
  const apo::testing::ScratchFolder scratch("view-command");
  const fs::path out = scratch / "x.html";
  const auto r = run_apo({"view", kCorner, "--object", "cube9", "--out", out.string()});
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("cube9"), std::string::npos) << r.err;
  EXPECT_FALSE(fs::exists(out));
}

TEST(ViewCommand, AnUnwritablePathExitsTwoAndLeavesNothing) {
  const apo::testing::ScratchFolder scratch("view-command");
  const auto r = run_apo({"view", kCorner, "--out", (scratch / "missing" / "x.html").string()});
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("missing"), std::string::npos) << r.err;
  EXPECT_TRUE(fs::is_empty(scratch.path()));
}

TEST(ViewCommand, TheWorldFileIsNeverWrittenOver) {
  const apo::testing::ScratchFolder scratch("view-command");
  const fs::path world = scratch / "after.yaml";
  fs::copy_file(kCorner, world);
  // The copy names its models from the knowledge base, so it loads from anywhere.
  const std::string before = read_text(world);
  const auto r = run_apo({"view", world.string(), "--out", world.string()});
  EXPECT_EQ(r.exit_code, 2) << r.err;
  EXPECT_EQ(read_text(world), before);
}

}  // namespace
