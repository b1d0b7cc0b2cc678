#include "engine/world/placed_environment.hpp"

namespace apo::world {

PlacedEnvironment placed_environment(const World& world, std::string_view except) {
  PlacedEnvironment out;
  for (const WorldObject& o : world.objects) {
    if (o.name == except) continue;
    out.placed.push_back({o.polyhedron.get(), o.X_WB});
    out.names.push_back(o.name);
  }
  return out;
}

}  // namespace apo::world
