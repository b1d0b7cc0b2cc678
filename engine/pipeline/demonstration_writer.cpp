#include "engine/pipeline/demonstration_writer.hpp"

#include <yaml-cpp/yaml.h>

#include <cstdio>

#include "engine/observation/capture_observer.hpp"
#include "engine/pipeline/observe.hpp"
#include "engine/pipeline/output_files.hpp"
#include "engine/planning/demonstration.hpp"
#include "engine/world/world_file.hpp"

namespace apo::pipeline {

namespace fs = std::filesystem;

namespace {

// A world model whose mesh references are rewritten relative to `folder`, where it will be written.
world::World relocated(world::World world, const fs::path& folder) {
  for (world::WorldObject& object : world.objects) {
    if (object.model.empty()) {
      object.mesh_as_written =
          fs::relative(fs::absolute(object.mesh_path), fs::absolute(folder)).generic_string();
    }
  }
  return world;
}

}  // namespace

std::string world_file_name(std::size_t index) {
  char buffer[64];
  std::snprintf(buffer, sizeof(buffer), "world-%04zu.yaml", index);
  return buffer;
}

std::string demonstration_yaml(const std::string& name, const std::string& warehouse,
                               const std::vector<std::string>& observations) {
  YAML::Emitter out;
  out << YAML::BeginMap;
  out << YAML::Key << "demonstration" << YAML::Value << name;
  out << YAML::Key << "warehouse" << YAML::Value << warehouse;
  out << YAML::Key << "observations" << YAML::Value << YAML::Flow << observations;
  out << YAML::EndMap;
  return std::string(out.c_str()) + "\n";
}

std::vector<std::pair<fs::path, std::string>> demonstration_files(const ObservedCapture& observed,
                                                                  const fs::path& out) {
  std::vector<std::pair<fs::path, std::string>> files;
  files.emplace_back(out / "warehouse.yaml", world::world_to_yaml(relocated(*observed.warehouse, out)));
  std::vector<std::string> observations;
  const std::vector<world::World>& worlds = observed.observed->worlds;
  for (std::size_t k = 0; k < worlds.size(); ++k) {
    observations.push_back(world_file_name(k));
    files.emplace_back(out / observations.back(), world::world_to_yaml(relocated(worlds[k], out)));
  }
  files.emplace_back(out / "demonstration.yaml",
                     demonstration_yaml(observed.capture.name, "warehouse.yaml", observations));
  return files;
}

planning::Demonstration observed_demonstration(const ObservedCapture& observed, const fs::path& out) {
  planning::Demonstration demonstration;
  demonstration.name = observed.capture.name;
  demonstration.file = out / "demonstration.yaml";
  demonstration.warehouse_file = out / "warehouse.yaml";
  const std::vector<world::World>& worlds = observed.observed->worlds;
  for (std::size_t k = 0; k < worlds.size(); ++k)
    demonstration.observation_files.push_back(out / world_file_name(k));
  demonstration.warehouse = *observed.warehouse;
  demonstration.observations = worlds;
  return demonstration;
}

fs::path write_demonstration(const ObservedCapture& observed, const fs::path& out,
                             const std::vector<std::pair<fs::path, std::string>>& extra) {
  auto files = demonstration_files(observed, out);
  files.insert(files.end(), extra.begin(), extra.end());
  write_files_into_folder(out, files,
                          {observed.capture.manifest, observed.capture.warehouse, observed.capture.initial});
  return out / "demonstration.yaml";
}

}  // namespace apo::pipeline
