#include "engine/planning/demonstration.hpp"

#include <yaml-cpp/yaml.h>

#include "engine/core/input_file.hpp"
#include "engine/core/utf8.hpp"
#include "engine/world/kb_models.hpp"
#include "engine/world/world_file.hpp"

namespace apo::planning {

namespace {

SourceLocation at(const std::filesystem::path& file, const YAML::Node& node) {
  const YAML::Mark m = node.Mark();
  return {file.string(), m.line + 1, m.column + 1};
}

// A world file named in the demonstration: it must exist.
std::filesystem::path world_path(const std::filesystem::path& file, const YAML::Node& node,
                                 const char* what) {
  if (!node.IsScalar() || node.Scalar().empty()) {
    throw InputError(at(file, node), std::string(what) + " must be the path of a world-model file");
  }
  const std::filesystem::path path = file.parent_path() / node.Scalar();
  std::error_code error;
  if (!std::filesystem::exists(path, error)) {
    throw InputError(at(file, node),
                     std::string(what) + " '" + node.Scalar() + "' not found (" + path.string() + ")");
  }
  return path;
}

}  // namespace

Demonstration load_demonstration(const std::filesystem::path& file, const frames::KnowledgeBase& kb,
                                 world::ModelCache& cache) {
  const std::string text = core::read_input_file(file, "demonstration file", world::kMaxWorldFileBytes);
  YAML::Node root;
  try {
    core::require_text(text, file.string());
    root = YAML::Load(text);
  } catch (const YAML::Exception& e) {
    throw InputError({file.string(), e.mark.line + 1, e.mark.column + 1}, "YAML syntax: " + e.msg);
  }
  if (!root.IsMap())
    throw InputError({file.string(), 1, 1},
                     "a demonstration must be a map with keys demonstration, warehouse, observations");
  // Keys.
  for (const auto& kv : root) {
    if (!kv.first.IsScalar())
      throw InputError(at(file, kv.first),
                       "a key of the demonstration must be a plain name, not a list or a map");
    const std::string key = kv.first.Scalar();
    if (key != "demonstration" && key != "warehouse" && key != "observations") {
      throw InputError(at(file, kv.first),
                       "unknown key '" + key + "' (expected demonstration, warehouse, observations)");
    }
  }
  Demonstration d;
  d.file = file;
  if (!root["demonstration"]) {
    throw InputError(at(file, root), "missing key 'demonstration' (the demonstration's name)");
  }
  if (!root["demonstration"].IsScalar()) {
    throw InputError(at(file, root["demonstration"]),
                     "'demonstration' must be the demonstration's name (a string), not a list or a map");
  }
  d.name = root["demonstration"].Scalar();
  if (!root["warehouse"])
    throw InputError(at(file, root), "missing key 'warehouse' (the world model where new parts wait)");
  d.warehouse_file = world_path(file, root["warehouse"], "warehouse");
  const YAML::Node observations = root["observations"];
  if (!observations || !observations.IsSequence()) {
    throw InputError(observations ? at(file, observations) : at(file, root),
                     "'observations' must be a list of world-model files");
  }
  if (observations.size() < 2) {
    throw InputError(at(file, observations),
                     "a demonstration needs at least two observations (before and after a task), got " +
                         std::to_string(observations.size()));
  }
  for (const YAML::Node& o : observations) d.observation_files.push_back(world_path(file, o, "observation"));
  // The world models.
  const world::ModelResolver resolver = world::kb_model_resolver(kb);
  d.warehouse = world::load_world(d.warehouse_file, resolver, cache);
  for (const auto& path : d.observation_files)
    d.observations.push_back(world::load_world(path, resolver, cache));
  return d;
}

bool is_demonstration_file(const std::filesystem::path& file) {
  try {
    const YAML::Node root =
        YAML::Load(core::read_input_file(file, "demonstration file", world::kMaxWorldFileBytes));
    return root.IsMap() && root["demonstration"].IsDefined();
  } catch (const std::exception&) {
    return false;
  }
}

}  // namespace apo::planning
