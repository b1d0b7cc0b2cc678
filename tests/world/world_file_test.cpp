// World-model files: poses and meshes read as DESIGN.md says, every kind of bad input reported at its
// file:line:column, meshes shared between objects, and save then load giving the same world.
#include "engine/world/world_file.hpp"

#include <gtest/gtest.h>
#include <sys/stat.h>

#include <filesystem>
#include <fstream>
#include <random>

#include "engine/frames/knowledge_base.hpp"
#include "engine/world/kb_models.hpp"
#include "tests/support/test_solids.hpp"
#include "tests/support/scratch_folder.hpp"

namespace apo::world {
namespace {

namespace fs = std::filesystem;

class WorldFile : public ::testing::Test {
 protected:
  void SetUp() override {
    fs::create_directories(dir_ / "meshes");
    testing::write_obj(testing::VoxelSolid{}.fill(0, 4, 0, 4, 0, 1).mesh(),
                       (dir_ / "meshes" / "slab.obj").string());
    testing::write_obj(testing::VoxelSolid{}.fill(0, 2, 0, 2, 0, 2).mesh(),
                       (dir_ / "meshes" / "cube.obj").string());
  }
  testing::ScratchFolder scratch_{"world-test"};
  const fs::path& dir_ = scratch_.path();

  World parse(const std::string& text, const ModelResolver& resolver = no_models()) {
    return parse_world(text, dir_ / "world.yaml", resolver, cache_);
  }
  // The message of the InputError that parsing `text` throws ("" when none is thrown).
  std::string error_of(const std::string& text, const ModelResolver& resolver = no_models()) {
    try {
      parse(text, resolver);
    } catch (const InputError& e) {
      return e.what();
    }
    return "";
  }
  std::string at(int line, int column) const {
    return (dir_ / "world.yaml").string() + ":" + std::to_string(line) + ":" + std::to_string(column) + ":";
  }

  ModelCache cache_;
};

TEST_F(WorldFile, ReadsMeshesScalesAndPoses) {
  const World world = parse(
      "world: test/after\n"
      "objects:\n"
      "  - {name: slab, mesh: meshes/slab.obj, pose: {position: [0, 0, -0.01], rpy: [0, 0, 0]}}\n"
      "  - {name: cube, mesh: meshes/cube.obj, scale: 2, pose: {position: [0.1, 0.2, 0], rpy: [0, 0, 90]}}\n"
      "  - name: cube2\n"
      "    mesh: meshes/cube.obj\n"
      "    pose: {position: [0.3, 0, 0], quaternion: [0, 1, 0, 0]}\n");
  EXPECT_EQ(world.name, "test/after");
  ASSERT_EQ(world.objects.size(), 3u);
  const WorldObject& cube = *world.find("cube");
  EXPECT_EQ(cube.scale, 2.0);
  EXPECT_NEAR(cube.polyhedron->volume, 8.0 * 8e-6, 1e-10);  // assimp reads floats
  EXPECT_LT((cube.X_WB.linear() * Eigen::Vector3d::UnitX() - Eigen::Vector3d::UnitY()).norm(), 1e-12);
  EXPECT_EQ(cube.X_WB.translation(), Eigen::Vector3d(0.1, 0.2, 0));
  // Quaternion [0, 1, 0, 0]: half a turn about x.
  EXPECT_LT((world.find("cube2")->X_WB.linear() * Eigen::Vector3d::UnitZ() + Eigen::Vector3d::UnitZ()).norm(),
            1e-12);
  EXPECT_EQ(world.index_of("cube2"), 2);
  EXPECT_EQ(world.find("nothing"), nullptr);
}

TEST_F(WorldFile, MeshesAreLoadedOncePerPathAndScale) {
  const World world = parse(
      "world: shared\nobjects:\n"
      "  - {name: a, mesh: meshes/cube.obj, pose: {position: [0, 0, 0]}}\n"
      "  - {name: b, mesh: meshes/../meshes/cube.obj, pose: {position: [1, 0, 0]}}\n"
      "  - {name: c, mesh: meshes/cube.obj, scale: 0.5, pose: {position: [2, 0, 0]}}\n");
  EXPECT_EQ(world.objects[0].polyhedron.get(), world.objects[1].polyhedron.get());
  EXPECT_NE(world.objects[0].polyhedron.get(), world.objects[2].polyhedron.get());
  EXPECT_EQ(cache_.size(), 2u);
}

TEST_F(WorldFile, BadInputIsReportedAtItsPlace) {
  const std::string head = "world: bad\nobjects:\n";
  // A position of two numbers: at the position list.
  EXPECT_EQ(
      error_of(head + "  - {name: a, mesh: meshes/cube.obj, pose: {position: [0, 0], rpy: [0, 0, 0]}}\n")
          .rfind(at(3, 55), 0),
      0u);
  EXPECT_NE(
      error_of(head + "  - {name: a, mesh: meshes/cube.obj, pose: {position: [0, 0], rpy: [0, 0, 0]}}\n")
          .find("3 numbers"),
      std::string::npos);
  // Unknown key, duplicate name, both and neither of model and mesh, missing mesh, bad number.
  EXPECT_EQ(
      error_of(head + "  - {name: a, mesh: meshes/cube.obj, colour: red, pose: {position: [0, 0, 0]}}\n")
          .rfind(at(3, 38), 0),
      0u);
  const std::string two = head + "  - {name: a, mesh: meshes/cube.obj, pose: {position: [0, 0, 0]}}\n" +
                          "  - {name: a, mesh: meshes/cube.obj, pose: {position: [1, 0, 0]}}\n";
  EXPECT_EQ(error_of(two).rfind(at(4, 12), 0), 0u) << error_of(two);
  EXPECT_NE(error_of(two).find("duplicate object name 'a'"), std::string::npos);
  EXPECT_NE(
      error_of(head + "  - {name: a, model: cube, mesh: meshes/cube.obj, pose: {position: [0, 0, 0]}}\n")
          .find("both model and mesh"),
      std::string::npos);
  EXPECT_EQ(error_of(head + "  - {name: a, pose: {position: [0, 0, 0]}}\n").rfind(at(3, 5), 0), 0u);
  const std::string missing =
      error_of(head + "  - {name: a, mesh: meshes/none.obj, pose: {position: [0, 0, 0]}}\n");
  EXPECT_EQ(missing.rfind(at(3, 21), 0), 0u) << missing;
  EXPECT_NE(missing.find("none.obj"), std::string::npos);
  EXPECT_EQ(error_of(head + "  - {name: a, mesh: meshes/cube.obj, pose: {position: [0, x, 0]}}\n")
                .rfind(at(3, 59), 0),
            0u);
  EXPECT_NE(error_of(head + "  - {name: a, mesh: meshes/cube.obj, scale: -1, pose: {position: [0, 0, 0]}}\n")
                .find("scale must be positive"),
            std::string::npos);
  EXPECT_NE(
      error_of(head + "  - {name: a, mesh: meshes/cube.obj, pose: {position: [0, 0, 0], rpy: [0, 0, 0], "
                      "quaternion: [1, 0, 0, 0]}}\n")
          .find("both rpy and quaternion"),
      std::string::npos);
  EXPECT_NE(error_of(head +
                     "  - {name: a, mesh: meshes/cube.obj, pose: {position: [0, 0, 0], quaternion: [2, 0, 0, "
                     "0]}}\n")
                .find("bad quaternion"),
            std::string::npos);
  // An rpy of two numbers: at the rpy list, naming the key and the value seen.
  const std::string short_rpy =
      error_of(head + "  - {name: a, mesh: meshes/cube.obj, pose: {position: [0, 0, 0], rpy: [0, 90]}}\n");
  EXPECT_EQ(short_rpy.rfind(at(3, 71), 0), 0u) << short_rpy;
  EXPECT_NE(short_rpy.find("rpy must be a list of 3 numbers, not 2, got [0, 90]"), std::string::npos)
      << short_rpy;
  // Both rotations: at the quaternion.
  EXPECT_EQ(
      error_of(head + "  - {name: a, mesh: meshes/cube.obj, pose: {position: [0, 0, 0], rpy: [0, 0, 0], "
                      "quaternion: [1, 0, 0, 0]}}\n")
          .rfind(at(3, 94), 0),
      0u);
  EXPECT_NE(error_of("world: [unclosed\n").find("YAML syntax"), std::string::npos);
  EXPECT_NE(error_of("objects: []\n").find("no 'world:'"), std::string::npos);
  EXPECT_NE(error_of(head + "  - {name: a, model: cube, pose: {position: [0, 0, 0]}}\n")
                .find("unknown model 'cube'"),
            std::string::npos);
}

TEST_F(WorldFile, BadMeshNamesTheMeshAndTheObject) {
  { std::ofstream(dir_ / "meshes" / "open.obj") << "v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3\n"; }
  const std::string message =
      error_of("world: w\nobjects:\n  - {name: lid, mesh: meshes/open.obj, pose: {position: [0, 0, 0]}}\n");
  EXPECT_NE(message.find("open.obj"), std::string::npos) << message;
  EXPECT_NE(message.find("not closed"), std::string::npos) << message;
  EXPECT_NE(message.find("object lid"), std::string::npos) << message;
}

TEST_F(WorldFile, SaveThenLoadGivesTheSameWorld) {
  std::mt19937 rng(9);
  std::uniform_real_distribution<double> u(-180.0, 180.0);
  std::string text = "world: round/trip\nobjects:\n";
  for (int i = 0; i < 5; ++i) {
    text += "  - {name: o" + std::to_string(i) + ", mesh: meshes/cube.obj, scale: 0.5, pose: {position: [" +
            std::to_string(u(rng) / 100) + ", " + std::to_string(u(rng) / 100) + ", 0.01], rpy: [" +
            std::to_string(u(rng)) + ", " + std::to_string(u(rng) / 2) + ", " + std::to_string(u(rng)) +
            "]}}\n";
  }
  const World world = parse(text);
  const std::string saved = world_to_yaml(world);
  const World again = parse(saved);
  ASSERT_EQ(again.objects.size(), world.objects.size());
  EXPECT_EQ(again.name, world.name);
  for (std::size_t i = 0; i < world.objects.size(); ++i) {
    EXPECT_EQ(again.objects[i].name, world.objects[i].name);
    EXPECT_EQ(again.objects[i].scale, world.objects[i].scale);
    EXPECT_LT((again.objects[i].X_WB.matrix() - world.objects[i].X_WB.matrix()).norm(), 1e-12) << saved;
  }
}

TEST_F(WorldFile, ModelsComeFromObjectFramesOfTheKnowledgeBase) {
  fs::create_directories(dir_ / "kb" / "objects");
  {
    std::ofstream(dir_ / "kb" / "objects" / "cube.yaml")
        << "frame: cube\nslots:\n  mesh: ../../meshes/cube.obj\n  grasps:\n"
           "    - {name: top, position: [0, 0, 0.02], approach: [0, 0, -1], closing: [1, 0, 0], width: "
           "0.02}\n"
           "---\nframe: thing\nslots:\n  colour: red\n";
  }
  const auto kb = frames::KnowledgeBase::load(dir_ / "kb");
  const auto resolver = kb_model_resolver(kb);
  const World world =
      parse("world: kb\nobjects:\n  - {name: c1, model: cube, pose: {position: [0, 0, 0]}}\n", resolver);
  ASSERT_EQ(world.objects.size(), 1u);
  EXPECT_EQ(world.objects[0].model, "cube");
  EXPECT_NEAR(world.objects[0].polyhedron->volume, 8e-6, 1e-10);
  ASSERT_EQ(world.objects[0].grasps.size(), 1u);
  EXPECT_EQ(world.objects[0].grasps[0]["name"], "top");
  const std::string unknown =
      error_of("world: kb\nobjects:\n  - {name: c1, model: sphere, pose: {position: [0, 0, 0]}}\n", resolver);
  EXPECT_EQ(unknown.rfind(at(3, 23), 0), 0u) << unknown;
  EXPECT_NE(
      error_of("world: kb\nobjects:\n  - {name: c1, model: thing, pose: {position: [0, 0, 0]}}\n", resolver)
          .find("no mesh slot"),
      std::string::npos);
}

TEST(WorldFileLoad, MissingFileIsNamed) {
  ModelCache cache;
  try {
    load_world("/nonexistent/world.yaml", no_models(), cache);
    FAIL();
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("/nonexistent/world.yaml"), std::string::npos);
  }
}

// A world path that is not a regular file is refused at once, saying what it is (a directory said "must
// be a map"; the zero device was read for 2 GB, the random device and a FIFO hung).
TEST_F(WorldFile, OnlyARegularFileIsReadAsAWorld) {
  auto refusal = [&](const fs::path& path) {
    try {
      load_world(path, no_models(), cache_);
    } catch (const InputError& e) {
      EXPECT_EQ(e.where().file, path.string());
      return std::string(e.what());
    }
    ADD_FAILURE() << "no InputError for " << path;
    return std::string();
  };
  EXPECT_NE(refusal(dir_ / "meshes").find("world-model file is a directory"), std::string::npos);
  ASSERT_EQ(::mkfifo((dir_ / "fifo.yaml").c_str(), 0600), 0);
  EXPECT_NE(refusal(dir_ / "fifo.yaml").find("not a regular file (a FIFO)"), std::string::npos);
  for (const char* device : {"/dev/zero", "/dev/urandom"}) {
    if (fs::exists(device)) {
      EXPECT_NE(refusal(device).find("character device"), std::string::npos);
    }
  }
  fs::create_symlink(dir_ / "loop-b", dir_ / "loop-a");
  fs::create_symlink(dir_ / "loop-a", dir_ / "loop-b");
  EXPECT_NE(refusal(dir_ / "loop-a").find("loop of symbolic links"), std::string::npos);
}

TEST_F(WorldFile, NonScalarKeyIsReportedAtItsPlace) {
  const std::string list = error_of("world: w\n[a, b]: 1\nobjects: []\n");
  EXPECT_EQ(list.rfind(at(2, 1), 0), 0u) << list;
  EXPECT_NE(list.find("must be a plain name, not a list or a map"), std::string::npos) << list;
  const std::string map = error_of(
      "world: w\nobjects:\n  - {name: c, mesh: meshes/cube.obj, {x: 1}: 2, pose: {position: [0, 0, 0]}}\n");
  EXPECT_NE(map.find("must be a plain name"), std::string::npos) << map;
}

}  // namespace
}  // namespace apo::world
