#include "engine/world/placed_environment.hpp"

#include <gtest/gtest.h>

#include <memory>

namespace apo::world {
namespace {

// Three objects: the environment of the middle one is the other two, in file order, each with its own
// polyhedron and pose.
TEST(PlacedEnvironment, IsEveryOtherObjectInFileOrderAtItsPose) {
  World world;
  for (const char* name : {"table", "block", "stick"}) {
    WorldObject& o = world.objects.emplace_back();
    o.name = name;
    o.polyhedron = std::make_shared<geometry::Polyhedron>();
    o.X_WB =
        Eigen::Translation3d(static_cast<double>(world.objects.size()), 0, 0) * Eigen::Isometry3d::Identity();
  }
  const PlacedEnvironment env = placed_environment(world, "block");
  ASSERT_EQ(env.names, (std::vector<std::string>{"table", "stick"}));
  ASSERT_EQ(env.placed.size(), 2u);
  EXPECT_EQ(env.placed[0].polyhedron, world.objects[0].polyhedron.get());
  EXPECT_EQ(env.placed[1].polyhedron, world.objects[2].polyhedron.get());
  EXPECT_DOUBLE_EQ(env.placed[1].X_WB.translation().x(), 3.0);
  // An object the world does not hold leaves every object in the environment.
  EXPECT_EQ(placed_environment(world, "glass").placed.size(), 3u);
}

}  // namespace
}  // namespace apo::world
