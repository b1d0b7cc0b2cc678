// A demonstration file (DESIGN.md):
//   demonstration: castle-block-stick
//   warehouse: warehouse.yaml          # where each new part waits (known a priori)
//   observations: [before.yaml, after-castle.yaml, ...]   # the work table, the first before any task
// Paths are relative to the file. Loading reads every world model through engine/world.
#pragma once

#include <filesystem>
#include <string>
#include <vector>

#include "engine/core/input_error.hpp"
#include "engine/frames/knowledge_base.hpp"
#include "engine/world/model_cache.hpp"
#include "engine/world/world.hpp"

namespace apo::planning {

/// A demonstration with its world models loaded.
struct Demonstration {
  std::string name;
  std::filesystem::path file;
  std::filesystem::path warehouse_file;
  std::vector<std::filesystem::path> observation_files;
  world::World warehouse;
  std::vector<world::World> observations;  ///< At least two.
};

/// Reads a demonstration file and its world models (objects named by `model:` resolved in `kb`, meshes
/// through `cache`). Throws apo::InputError at `file:line:column` for a missing or unreadable file, an
/// unknown or missing key, fewer than two observations, or a bad world model (its own location).
Demonstration load_demonstration(const std::filesystem::path& file, const frames::KnowledgeBase& kb,
                                 world::ModelCache& cache);

/// Whether `file` reads as a YAML map with the key `demonstration` (a demonstration rather than a world
/// model); false for anything else, an unreadable file included (the reader called next reports it).
bool is_demonstration_file(const std::filesystem::path& file);

}  // namespace apo::planning
