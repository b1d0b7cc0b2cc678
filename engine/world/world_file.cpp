#include "engine/world/world_file.hpp"

#include <yaml-cpp/yaml.h>

#include <cmath>
#include <iomanip>
#include <optional>
#include <set>
#include <sstream>
#include <stdexcept>

#include "engine/core/input_file.hpp"
#include "engine/core/utf8.hpp"
#include "engine/geometry/pose.hpp"

namespace apo::world {

namespace {

SourceLocation at(const std::string& file, const YAML::Node& node) {
  const YAML::Mark mark = node.Mark();
  if (mark.line < 0) return {file};
  return {file, mark.line + 1, mark.column + 1};
}

std::string scalar_text(const YAML::Node& node) { return node.IsScalar() ? node.Scalar() : std::string("?"); }

double number(const std::string& file, const YAML::Node& node, const std::string& what) {
  double value = 0.0;
  if (!node.IsScalar() || !YAML::convert<double>::decode(node, value) || !std::isfinite(value)) {
    throw InputError(at(file, node), what + " must be a finite number, not '" + scalar_text(node) + "'");
  }
  return value;
}

std::string text(const std::string& file, const YAML::Node& node, const std::string& what) {
  if (!node.IsScalar() || node.Scalar().empty()) {
    throw InputError(at(file, node), what + " must be a non-empty string");
  }
  return node.Scalar();
}

// A node on one line, as a message shows the value seen: "[0, 0]".
std::string flow_text(const YAML::Node& node) {
  YAML::Emitter out;
  out.SetSeqFormat(YAML::Flow);
  out.SetMapFormat(YAML::Flow);
  out << node;
  return out.c_str();
}

void check_keys(const std::string& file, const YAML::Node& map, const std::set<std::string>& allowed,
                const std::string& where_text) {
  for (auto it = map.begin(); it != map.end(); ++it) {
    if (!it->first.IsScalar()) {
      throw InputError(at(file, it->first),
                       "a key in " + where_text + " must be a plain name, not a list or a map");
    }
    const std::string key = it->first.Scalar();
    if (!allowed.count(key)) {
      std::string list;
      for (const auto& k : allowed) list += (list.empty() ? "" : ", ") + k;
      throw InputError(at(file, it->first),
                       "unknown key '" + key + "' in " + where_text + " (expected " + list + ")");
    }
  }
}

}  // namespace

// The YAML front-end of the one pose reader: entries from the map, errors placed at the key or element.
Eigen::Isometry3d pose_from_yaml(const std::string& file, const YAML::Node& pose) {
  if (!pose.IsMap()) {
    throw InputError(at(file, pose), std::string("pose must be a map with ") + geometry::kPoseKeys +
                                         ", got " + flow_text(pose));
  }
  std::vector<geometry::PoseEntry> entries;
  std::vector<std::pair<YAML::Node, YAML::Node>> nodes;  // (key, value) of each entry.
  for (auto it = pose.begin(); it != pose.end(); ++it) {
    geometry::PoseEntry& e = entries.emplace_back();
    e.key = it->first.IsScalar() ? it->first.Scalar() : flow_text(it->first);
    e.is_list = it->second.IsSequence();
    e.seen = flow_text(it->second);
    if (e.is_list) {
      // A copy: `it->second` is a member of a proxy that dies with its statement, so a range-for over it
      // would read a dead object (AddressSanitizer: stack-use-after-scope).
      const YAML::Node values = it->second;
      for (const YAML::Node& x : values) {
        double value = 0.0;
        const bool ok = x.IsScalar() && YAML::convert<double>::decode(x, value);
        e.numbers.push_back(ok ? std::optional<double>(value) : std::nullopt);
      }
    }
    nodes.emplace_back(it->first, it->second);
  }
  try {
    return geometry::read_pose(entries);
  } catch (const geometry::PoseSyntaxError& e) {
    // At the element, the value, or (an unknown key) the key at fault; else at the pose.
    SourceLocation where = at(file, pose);
    for (std::size_t i = 0; i < entries.size(); ++i) {
      if (entries[i].key != e.key()) continue;
      const bool known = e.key() == "position" || e.key() == "rpy" || e.key() == "quaternion";
      const YAML::Node& value = nodes[i].second;
      where = !known             ? at(file, nodes[i].first)
              : e.element() >= 0 ? at(file, value[static_cast<std::size_t>(e.element())])
                                 : at(file, value);
      break;
    }
    throw InputError(where, e.what());
  }
}

ModelResolver no_models() {
  return [](const std::string& model, const SourceLocation& where) -> ObjectModel {
    throw InputError(where, "unknown model '" + model + "' (no knowledge base to look it up in)");
  };
}

World load_world(const std::filesystem::path& file, const ModelResolver& resolver, ModelCache& cache) {
  return parse_world(core::read_input_file(file, "world-model file", kMaxWorldFileBytes), file, resolver,
                     cache);
}

World parse_world(const std::string& text_in, const std::filesystem::path& file_path,
                  const ModelResolver& resolver, ModelCache& cache) {
  const std::string file = file_path.string();
  YAML::Node root;
  try {
    core::require_text(text_in, file);
    root = YAML::Load(text_in);
  } catch (const YAML::Exception& e) {
    throw InputError({file, e.mark.line + 1, e.mark.column + 1}, "YAML syntax: " + e.msg);
  }
  if (!root.IsMap()) throw InputError({file, 1, 1}, "a world model must be a map with 'world' and 'objects'");
  check_keys(file, root, {"world", "objects"}, "the world model");
  World world;
  world.file = file_path;
  if (!root["world"]) throw InputError({file, 1, 1}, "the world model has no 'world:' name");
  world.name = text(file, root["world"], "world");
  const YAML::Node objects = root["objects"];
  if (!objects) throw InputError({file, 1, 1}, "the world model has no 'objects:' list");
  if (!objects.IsSequence()) throw InputError(at(file, objects), "objects must be a list");

  const std::filesystem::path base = file_path.parent_path();
  for (const YAML::Node& node : objects) {
    if (!node.IsMap())
      throw InputError(at(file, node), "an object must be a map with name, model or mesh, and pose");
    check_keys(file, node, {"name", "model", "mesh", "scale", "pose"}, "an object");
    WorldObject object;
    object.where = at(file, node);
    if (!node["name"]) throw InputError(at(file, node), "an object has no name");
    object.name = text(file, node["name"], "name");
    if (world.find(object.name)) {
      throw InputError(at(file, node["name"]), "duplicate object name '" + object.name + "'");
    }
    const std::string context = "while reading object " + object.name + " of " + object.where.str();
    if (node["model"] && node["mesh"]) {
      throw InputError(at(file, node["mesh"]),
                       "object " + object.name + " has both model and mesh; give one");
    }
    if (!node["model"] && !node["mesh"]) {
      throw InputError(at(file, node), "object " + object.name + " has neither model nor mesh");
    }
    double scale = 1.0;
    if (node["scale"]) {
      scale = number(file, node["scale"], "scale");
      if (!(scale > 0.0))
        throw InputError(at(file, node["scale"]),
                         "scale must be positive, not " + scalar_text(node["scale"]));
    }
    if (node["model"]) {
      object.model = text(file, node["model"], "model");
      const ObjectModel model = resolver(object.model, at(file, node["model"]));
      object.mesh_path = model.mesh;
      object.scale = model.scale * scale;
      object.grasps = model.grasps;
      object.grasps_where = model.grasps_where;
    } else {
      object.mesh_as_written = text(file, node["mesh"], "mesh");
      object.mesh_path = base / object.mesh_as_written;
      object.scale = scale;
      std::error_code error;
      if (!std::filesystem::is_regular_file(object.mesh_path, error)) {
        throw InputError(at(file, node["mesh"]), "mesh file '" + object.mesh_as_written + "' of object " +
                                                     object.name + " not found (" +
                                                     object.mesh_path.string() + ")");
      }
    }
    if (!node["pose"]) throw InputError(at(file, node), "object " + object.name + " has no pose");
    object.X_WB = pose_from_yaml(file, node["pose"]);
    try {
      object.polyhedron = cache.get(object.mesh_path, object.scale);
    } catch (const InputError& e) {
      throw e.with_context(context);
    }
    world.objects.push_back(std::move(object));
  }
  return world;
}

std::string world_to_yaml(const World& world) {
  std::ostringstream out;
  out << std::setprecision(17);
  auto list = [&](const auto& v) {
    out << "[";
    for (int i = 0; i < static_cast<int>(v.size()); ++i) out << (i ? ", " : "") << v[i];
    out << "]";
  };
  auto quoted = [](const std::string& s) {
    YAML::Emitter e;
    e << YAML::DoubleQuoted << s;
    return std::string(e.c_str());
  };
  out << "world: " << quoted(world.name) << "\nobjects:\n";
  for (const auto& object : world.objects) {
    out << "  - {name: " << quoted(object.name) << ", ";
    if (!object.model.empty()) {
      out << "model: " << quoted(object.model);
    } else {
      out << "mesh: "
          << quoted(object.mesh_as_written.empty() ? object.mesh_path.string() : object.mesh_as_written);
      if (object.scale != 1.0) out << ", scale: " << object.scale;
    }
    const Eigen::Quaterniond q(object.X_WB.linear());
    out << ", pose: {position: ";
    list(object.X_WB.translation());
    out << ", quaternion: ";
    list(Eigen::Vector4d(q.w(), q.x(), q.y(), q.z()));
    out << "}}\n";
  }
  return out.str();
}

}  // namespace apo::world
