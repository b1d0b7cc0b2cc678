#include "engine/world/model_cache.hpp"

namespace apo::world {

std::shared_ptr<const geometry::Polyhedron> ModelCache::get(const std::filesystem::path& mesh_path,
                                                            double scale) {
  std::error_code error;
  std::filesystem::path canonical = std::filesystem::weakly_canonical(mesh_path, error);
  if (error) canonical = mesh_path;
  const auto key = std::make_pair(canonical.string(), scale);
  {
    std::lock_guard lock(mutex_);
    if (auto it = cache_.find(key); it != cache_.end()) return it->second;
  }
  // Load outside the lock; if two threads race, the first stored wins.
  auto polyhedron = geometry::load_polyhedron(mesh_path, scale);
  std::lock_guard lock(mutex_);
  return cache_.emplace(key, std::move(polyhedron)).first->second;
}

std::size_t ModelCache::size() const {
  std::lock_guard lock(mutex_);
  return cache_.size();
}

}  // namespace apo::world
