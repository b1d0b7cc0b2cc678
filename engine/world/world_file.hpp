// The world-model file of DESIGN.md:
//   world: NAME
//   objects:
//     - {name: block1, model: block, pose: {position: [0.2, 0.1, 0], rpy: [0, 0, 90]}}
//     - {name: stick1, mesh: ../meshes/stick.obj, scale: 0.001, pose: {position: [0, 0, 0], quaternion: [1,
//     0, 0, 0]}}
// Lengths in metres, rpy in degrees (R = Rz(yaw) Ry(pitch) Rx(roll)). Every error is an apo::InputError at
// the file, line and column of the fault: unknown key, missing or duplicate name, both or neither of
// `model` and `mesh`, unknown model, missing mesh file, bad scale, malformed pose.
#pragma once

#include <cstdint>
#include <filesystem>
#include <functional>
#include <nlohmann/json.hpp>
#include <string>

#include "engine/core/input_error.hpp"
#include "engine/world/model_cache.hpp"
#include "engine/world/world.hpp"

namespace YAML {
class Node;
}  // namespace YAML

namespace apo::world {

/// What a `model:` name stands for: its mesh (an existing file path), scale and grasps (as data).
struct ObjectModel {
  std::filesystem::path mesh;
  double scale = 1.0;
  nlohmann::json grasps = nlohmann::json::array();
  SourceLocation grasps_where;  ///< Where the grasps are written (the object frame's slot), if anywhere.
};

/// Resolves a model name written at `where`; throws apo::InputError at `where` for an unknown model.
using ModelResolver = std::function<ObjectModel(const std::string& model, const SourceLocation& where)>;

/// A resolver that knows no model (for worlds of meshes only): every `model:` is an error.
ModelResolver no_models();

/// A pose node of a YAML file written by a user (a world model's object, a capture's camera):
/// {position, rpy} in degrees or {position, quaternion}, read by geometry::read_pose. Throws
/// apo::InputError naming the key and the value seen, at `file`:line:column of the element, value or key
/// at fault.
Eigen::Isometry3d pose_from_yaml(const std::string& file, const YAML::Node& pose);

/// The largest world-model file read, bytes (a world of a million objects is about 100 MB).
inline constexpr std::uintmax_t kMaxWorldFileBytes = std::uintmax_t{256} << 20;

/// Reads a world-model file (a regular file of at most kMaxWorldFileBytes: a directory, a device or a
/// FIFO is an apo::InputError saying so). Meshes come from `cache`; `model:` names go through `resolver`.
World load_world(const std::filesystem::path& file, const ModelResolver& resolver, ModelCache& cache);

/// Reads a world model from YAML text; `file` names it in messages and anchors relative mesh paths.
World parse_world(const std::string& text, const std::filesystem::path& file, const ModelResolver& resolver,
                  ModelCache& cache);

/// The world as YAML text in the same format (poses as position and quaternion, full precision), so that
/// parse_world(world_to_yaml(w)) gives the same objects and poses.
std::string world_to_yaml(const World& world);

}  // namespace apo::world
