#include "engine/world/world.hpp"

namespace apo::world {

const WorldObject* World::find(std::string_view name) const {
  const int index = index_of(name);
  return index < 0 ? nullptr : &objects[index];
}

int World::index_of(std::string_view name) const {
  for (int i = 0; i < static_cast<int>(objects.size()); ++i) {
    if (objects[i].name == name) return i;
  }
  return -1;
}

}  // namespace apo::world
