// World models: the objects of one observed scene, each with its model (an object frame of the knowledge
// base, or a mesh file), the polyhedron of that model (shared, read-only) and its pose X_WB in the world.
// Loading and saving the YAML file of DESIGN.md is in world_file.hpp.
#pragma once

#include <Eigen/Geometry>
#include <filesystem>
#include <memory>
#include <nlohmann/json.hpp>
#include <string>
#include <string_view>
#include <vector>

#include "engine/core/input_error.hpp"
#include "engine/geometry/polyhedron.hpp"

namespace apo::world {

/// One object of a world model.
struct WorldObject {
  std::string name;
  std::string model;                ///< The object frame's name, or "" for an object given by `mesh`.
  std::string mesh_as_written;      ///< The `mesh:` value as written (relative to the world file), or "".
  std::filesystem::path mesh_path;  ///< The mesh file actually read.
  double scale = 1.0;               ///< Metres per mesh unit.
  Eigen::Isometry3d X_WB = Eigen::Isometry3d::Identity();  ///< The object's body frame B in the world.
  std::shared_ptr<const geometry::Polyhedron> polyhedron;  ///< Shared between objects of one model.
  nlohmann::json grasps = nlohmann::json::array();         ///< The model's grasps, as data (may be empty).
  SourceLocation grasps_where;                             ///< Where those grasps are written.
  SourceLocation where;                                    ///< Where the object is written.
};

/// A world model: objects in file order, names unique.
struct World {
  std::string name;            ///< The `world:` value.
  std::filesystem::path file;  ///< The file it was read from (empty when built in code).
  std::vector<WorldObject> objects;

  /// The object named `name`, or nullptr.
  const WorldObject* find(std::string_view name) const;
  /// The index of the object named `name`, or -1.
  int index_of(std::string_view name) const;
};

}  // namespace apo::world
