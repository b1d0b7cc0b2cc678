// The environment of one object of a world model: every other object, placed at its pose, in file order.
// Contact finding, pose correction and the interpenetration check all take this list; it is built here
// once instead of by each of them.
#pragma once

#include <string>
#include <string_view>
#include <vector>

#include "engine/geometry/contact.hpp"
#include "engine/world/world.hpp"

namespace apo::world {

/// Every object of a world but one, placed: `placed[i]` is the object named `names[i]`.
struct PlacedEnvironment {
  std::vector<geometry::PlacedPolyhedron> placed;
  std::vector<std::string> names;
};

/// The objects of `world` other than the one named `except` (every object when `except` is empty: no
/// object has an empty name), in file order. They point into `world`, which must outlive the result.
PlacedEnvironment placed_environment(const World& world, std::string_view except);

}  // namespace apo::world
