// Polyhedra loaded once per (mesh file, scale) and shared read-only by every object that uses them.
#pragma once

#include <filesystem>
#include <map>
#include <memory>
#include <mutex>
#include <utility>

#include "engine/geometry/polyhedron.hpp"

namespace apo::world {

/// A thread-safe cache of polyhedra by canonical mesh path and scale.
class ModelCache {
 public:
  /// The polyhedron of `mesh_path` at `scale` (metres per mesh unit), loading it on first use. Throws
  /// apo::InputError (naming the mesh file) for a mesh that cannot be read or does not bound a solid.
  std::shared_ptr<const geometry::Polyhedron> get(const std::filesystem::path& mesh_path, double scale);

  /// How many meshes have been loaded.
  std::size_t size() const;

 private:
  mutable std::mutex mutex_;
  std::map<std::pair<std::string, double>, std::shared_ptr<const geometry::Polyhedron>> cache_;
};

}  // namespace apo::world
