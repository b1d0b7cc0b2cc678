// The glTF export read back by assimp (tests/support/glb_reader.hpp), a reader independent of the
// tinygltf that writes it: one node per object at its pose with its polyhedron's mesh, a rigid motion
// of the whole world moving every node by that motion, and for a sequence of worlds an animation whose
// last key frame holds the last world's poses.
#include "engine/view/gltf_export.hpp"

#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <random>
#include <string>

#include "engine/geometry/angle.hpp"
#include "tests/support/glb_reader.hpp"
#include "tests/support/test_solids.hpp"
#include "tests/support/test_world.hpp"

namespace {

using apo::testing::VoxelSolid;
using Eigen::Isometry3d;
using Eigen::Vector3d;

constexpr double kMetre = 1e-6;  // the poses' tolerance, metres (and radians times a metre)

// The largest distance between the two poses' images of the corners of a 1 m cube at the origin.
double pose_distance(const Isometry3d& a, const Isometry3d& b) {
  double d = 0;
  for (int i = 0; i < 8; ++i) {
    const Vector3d p(i & 1, (i >> 1) & 1, (i >> 2) & 1);
    d = std::max(d, (a * p - b * p).norm());
  }
  return d;
}

Isometry3d random_pose(std::mt19937& random) {
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  const Vector3d axis = Vector3d(u(random), u(random), u(random)).normalized();
  return Eigen::Translation3d(0.3 * u(random), 0.3 * u(random), 0.1 * u(random)) *
         Eigen::AngleAxisd(apo::geometry::kPi * u(random), axis);
}

apo::world::WorldObject object_of(const std::string& name, const VoxelSolid& solid, const Isometry3d& X_WB) {
  apo::world::WorldObject o = apo::testing::world_object_of(name, solid, X_WB);
  o.model = name;
  return o;
}

//   +--+            an L of three cells (3 x 2 x 1 cells of h), a cube of 2 x 2 x 2 cells and a
//   |  |__          slab of 6 x 6 x 1 cells, each at a random pose
//   |_____|
const VoxelSolid kL = VoxelSolid{}.fill(0, 2, 0, 1, 0, 1).fill(0, 1, 1, 2, 0, 1);
const VoxelSolid kCube = VoxelSolid{}.fill(0, 2, 0, 2, 0, 2);
const VoxelSolid kSlab = VoxelSolid{}.fill(0, 6, 0, 6, -1, 0);

apo::world::World random_world(std::mt19937& random) {
  apo::world::World w;
  w.name = "random";
  w.objects.push_back(object_of("slab", kSlab, random_pose(random)));
  w.objects.push_back(object_of("ell", kL, random_pose(random)));
  w.objects.push_back(object_of("cube", kCube, random_pose(random)));
  return w;
}

// The box of a voxel solid's cells, metres: what its mesh must span.
Eigen::AlignedBox3d box_of(const VoxelSolid& solid) {
  Eigen::AlignedBox3d box;
  for (const auto& c : solid.cells) {
    box.extend(Vector3d(c[0], c[1], c[2]) * solid.h);
    box.extend(Vector3d(c[0] + 1, c[1] + 1, c[2] + 1) * solid.h);
  }
  return box;
}

TEST(GltfExport, EveryObjectIsANodeAtItsPoseWithItsPolyhedronsMesh) {
  std::mt19937 random(13);
  for (int trial = 0; trial < 5; ++trial) {
    const apo::world::World world = random_world(random);
    const apo::testing::GlbScene scene = apo::testing::read_glb(apo::view::world_glb(world));
    ASSERT_EQ(scene.order, (std::vector<std::string>{"slab", "ell", "cube"}));
    EXPECT_EQ(scene.animation_count, 0u);
    // Above them, apo's z-up stood upright in glTF's y-up: +z to +y, +y to -z (assimp reads floats).
    EXPECT_LT((scene.X_parent * Vector3d::UnitZ() - Vector3d::UnitY()).norm(), 1e-6);
    EXPECT_LT((scene.X_parent * Vector3d::UnitY() + Vector3d::UnitZ()).norm(), 1e-6);
    const VoxelSolid* solids[] = {&kSlab, &kL, &kCube};
    for (std::size_t i = 0; i < world.objects.size(); ++i) {
      const apo::world::WorldObject& object = world.objects[i];
      const apo::testing::GlbNode& node = scene.nodes.at(object.name);
      EXPECT_LT(pose_distance(node.X_WB, object.X_WB), kMetre) << object.name;
      EXPECT_EQ(node.vertex_count, object.polyhedron->mesh.vertices_B.size()) << object.name;
      const Eigen::AlignedBox3d expected = box_of(*solids[i]);
      EXPECT_LT((node.box_B.min() - expected.min()).norm(), kMetre) << object.name;
      EXPECT_LT((node.box_B.max() - expected.max()).norm(), kMetre) << object.name;
    }
  }
}

TEST(GltfExport, ARigidMotionOfTheWholeWorldMovesEveryNodeByIt) {
  std::mt19937 random(7);
  const apo::world::World world = random_world(random);
  apo::world::World moved = world;
  const Isometry3d X_MW = random_pose(random);
  for (auto& object : moved.objects) object.X_WB = X_MW * object.X_WB;
  const apo::testing::GlbScene before = apo::testing::read_glb(apo::view::world_glb(world));
  const apo::testing::GlbScene after = apo::testing::read_glb(apo::view::world_glb(moved));
  for (const auto& object : world.objects) {
    EXPECT_LT(pose_distance(after.nodes.at(object.name).X_WB, X_MW * before.nodes.at(object.name).X_WB),
              kMetre)
        << object.name;
  }
}

// A demonstration of three observations: the slab alone, the cube put on it, then the ell beside it;
// the ell waits in the warehouse until then.
TEST(GltfExport, TheLastKeyFrameHoldsTheLastWorldsPosesAndOnlyMovingPartsAreAnimated) {
  std::mt19937 random(3);
  const apo::world::World full = random_world(random);
  apo::world::World first, second, third = full;
  first.objects = {full.objects[0]};
  second.objects = {full.objects[0], full.objects[2]};
  // The cube sits elsewhere in the last world: it moves twice.
  third.objects[2].X_WB = random_pose(random);
  apo::world::World warehouse;
  warehouse.objects = {object_of("ell", kL, random_pose(random)),
                       object_of("cube", kCube, random_pose(random))};

  const std::vector<apo::world::World> worlds{first, second, third};
  const apo::testing::GlbScene scene = apo::testing::read_glb(apo::view::worlds_glb(worlds, &warehouse));
  ASSERT_EQ(scene.order, (std::vector<std::string>{"slab", "cube", "ell"}));
  ASSERT_EQ(scene.animation_count, 1u);
  EXPECT_FALSE(scene.nodes.at("slab").X_WB_last_key.has_value());  // never moves
  for (const char* name : {"cube", "ell"}) {
    const apo::testing::GlbNode& node = scene.nodes.at(name);
    ASSERT_TRUE(node.X_WB_last_key.has_value()) << name;
    EXPECT_EQ(node.key_count, 3u) << name;
    EXPECT_LT(pose_distance(*node.X_WB_last_key, third.find(name)->X_WB), kMetre) << name;
    EXPECT_LT(pose_distance(node.X_WB, third.find(name)->X_WB), kMetre) << name;
  }
}

// A program of two tasks over the start scene (the first world and the warehouse): the cube carried in
// three key frames by a gripper, then the ell in two. The "program" animation has five key frames, the
// last at the tasks' last poses; the slab, which no task moves, has no channel in it.
TEST(GltfExport, AProgramsAnimationHasAKeyFramePerProgramKeyFrameEndingAtItsLastPoses) {
  std::mt19937 random(5);
  const apo::world::World full = random_world(random);
  apo::world::World first;
  first.objects = {full.objects[0]};
  apo::world::World start = first;
  start.objects.push_back(object_of("ell", kL, random_pose(random)));
  start.objects.push_back(object_of("cube", kCube, random_pose(random)));
  const auto task = [&](const char* object, std::vector<Isometry3d> poses) {
    apo::view::TimelineTask t;
    t.instance = std::string(object) + "#1";
    t.object = object;
    for (const Isometry3d& X : poses) t.keys.push_back({"move", X, true, std::nullopt});
    return t;
  };
  const Isometry3d cube_end = full.find("cube")->X_WB, ell_end = full.find("ell")->X_WB;
  std::vector<apo::view::TimelineTask> program{
      task("cube", {start.find("cube")->X_WB, random_pose(random), cube_end}),
      task("ell", {start.find("ell")->X_WB, ell_end})};
  // The cube is held by a parallel jaw 2 cm wide: the gripper follows it.
  apo::view::TimelineGripper jaw;
  jaw.grasp = "top";
  jaw.X_BG = random_pose(random);
  jaw.width = 0.02;
  program[0].gripper = jaw;
  for (apo::view::KeyPose& key : program[0].keys) key.X_WG = key.X_WB * jaw.X_BG;
  const apo::testing::GlbScene scene =
      apo::testing::read_glb(apo::view::worlds_glb({first, full}, &start, start, program));
  ASSERT_EQ(scene.animation_names, (std::vector<std::string>{"observations", "program"}));
  EXPECT_FALSE(scene.nodes.at("slab").animations.contains("program"));
  for (const auto& [name, end] : {std::pair<std::string, Isometry3d>{"cube", cube_end}, {"ell", ell_end}}) {
    ASSERT_TRUE(scene.nodes.at(name).animations.contains("program")) << name;
    const apo::testing::GlbKeys& keys = scene.nodes.at(name).animations.at("program");
    EXPECT_EQ(keys.count, 5u) << name;
    EXPECT_LT(pose_distance(keys.X_WB_first, start.find(name)->X_WB), kMetre) << name;
    EXPECT_LT(pose_distance(keys.X_WB_last, end), kMetre) << name;
  }
  // The gripper node: at X_WG through the cube's three keys, then still while the ell moves; its mesh
  // the two finger boxes of demons/finger_check.hpp at the grasp's width (depth along x, width along y,
  // length back along the approach from half a depth beyond the grasp point).
  ASSERT_TRUE(scene.nodes.contains("gripper cube top"));
  const apo::testing::GlbNode& gripper = scene.nodes.at("gripper cube top");
  ASSERT_TRUE(gripper.animations.contains("program"));
  const apo::testing::GlbKeys& keys = gripper.animations.at("program");
  EXPECT_EQ(keys.count, 5u);
  EXPECT_LT(pose_distance(keys.X_WB_first, start.find("cube")->X_WB * jaw.X_BG), kMetre);
  EXPECT_LT(pose_distance(keys.X_WB_last, cube_end * jaw.X_BG), kMetre);
  const apo::recognition::FingerGeometry f;
  EXPECT_LT(
      (gripper.box_B.min() - Vector3d(-(0.01 + f.depth), -0.5 * f.width, 0.5 * f.depth - f.length)).norm(),
      1e-6);
  EXPECT_LT((gripper.box_B.max() - Vector3d(0.01 + f.depth, 0.5 * f.width, 0.5 * f.depth)).norm(), 1e-6);
}

}  // namespace
