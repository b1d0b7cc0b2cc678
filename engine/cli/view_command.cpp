// `apo view WORLD --out FILE.html [--object NAME]`: one world model in 3-D as a self-contained HTML page
// (three.js inlined: it opens with no network access), orbit, pan and zoom; with --object, that object
// highlighted, its contact face pairs coloured by contact group with the contact directions as arrows,
// and its Gaussian sphere beside the scene (engine/view/scene_html.hpp). The page is written to a
// temporary beside FILE and renamed, so that a path that cannot be written exits 2 leaving nothing.
// `apo view WORLD --out FILE.glb`: the extension chooses binary glTF 2.0 instead, one node per object at
// its pose (engine/view/gltf_export.hpp); `apo view DEMONSTRATION --out FILE.glb` adds the observed
// motion as an animation, one key frame per observation. The HTML page of a demonstration and robot
// programs are not drawn yet (issue 13).
#include <cctype>
#include <filesystem>
#include <iostream>
#include <memory>

#include "engine/cli/command.hpp"
#include "engine/pipeline/model.hpp"
#include "engine/pipeline/output_files.hpp"
#include "engine/planning/demonstration.hpp"
#include "engine/recognition/parameters.hpp"
#include "engine/view/gltf_export.hpp"
#include "engine/view/scene_html.hpp"
#include "engine/world/kb_models.hpp"
#include "engine/world/world_file.hpp"

namespace {

struct ViewOptions {
  apo::cli::CommonOptions common;
  std::string world;
  std::string out;
  std::string object;
};

// Whether `out` asks for binary glTF: its extension is .glb, in any case.
bool wants_glb(const std::string& out) {
  std::string extension = std::filesystem::path(out).extension().string();
  for (char& c : extension) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  return extension == ".glb";
}

// A demonstration as binary glTF: its observations as the key frames of one animation.
void view_demonstration(const ViewOptions& options, const apo::pipeline::Model& model) {
  const apo::planning::Demonstration demonstration =
      apo::planning::load_demonstration(options.world, model.kb(), model.cache());
  if (!wants_glb(options.out))
    throw apo::InputError({},
                          "a demonstration is exported as binary glTF only (--out FILE.glb); its HTML "
                          "page is not written yet: view one of its world models instead");
  if (!options.object.empty())
    throw apo::InputError({},
                          "--object " + options.object + " highlights an object in a world's HTML page only");
  std::vector<std::filesystem::path> inputs{demonstration.file, demonstration.warehouse_file};
  inputs.insert(inputs.end(), demonstration.observation_files.begin(), demonstration.observation_files.end());
  apo::pipeline::write_files_atomically(
      {{options.out, apo::view::worlds_glb(demonstration.observations, &demonstration.warehouse)}}, inputs);
}

void run_view(const ViewOptions& options) {
  const apo::pipeline::Model model = apo::cli::load_model(options.common);
  if (apo::planning::is_demonstration_file(options.world)) return view_demonstration(options, model);
  const apo::world::World world =
      apo::world::load_world(options.world, apo::world::kb_model_resolver(model.kb()), model.cache());
  if (!options.object.empty() && world.index_of(options.object) < 0) {
    std::string names;
    for (const auto& o : world.objects) names += (names.empty() ? "" : ", ") + o.name;
    throw apo::InputError({options.world}, "no object '" + options.object + "' in world " + world.name +
                                               " (it has " + (names.empty() ? "none" : names) + ")");
  }
  if (world.objects.empty())
    throw apo::InputError({options.world}, "world " + world.name + " has no object to view");
  if (wants_glb(options.out)) {
    if (!options.object.empty())
      throw apo::InputError(
          {}, "--object " + options.object + " highlights an object in the HTML page only, not in glTF");
    apo::pipeline::write_files_atomically({{options.out, apo::view::world_glb(world)}}, {options.world});
    return;
  }
  apo::view::SceneOptions scene;
  scene.highlighted = options.object;
  scene.tolerances = model.parameters().contact;
  scene.title = options.world;
  apo::pipeline::write_files_atomically({{options.out, apo::view::world_html(world, scene)}},
                                        {options.world});
}

void setup_view(CLI::App& apo, apo::cli::Context&) {
  auto options = std::make_shared<ViewOptions>();
  auto* sub = apo.add_subcommand(
      "view",
      "a world model in 3-D as one self-contained HTML page, or as binary glTF (a demonstration too)");
  sub->add_option("world", options->world,
                  "the world-model file (YAML), or a demonstration file (with --out FILE.glb)")
      ->required();
  sub->add_option("--out", options->out, "the file to write: FILE.html a page, FILE.glb binary glTF 2.0")
      ->required();
  sub->add_option(
      "--object", options->object,
      "highlight this object with its contact face pairs, contact directions and Gaussian sphere");
  apo::cli::add_common_options(*sub, options->common);
  sub->callback([options] { run_view(*options); });
}

}  // namespace
APO_REGISTER_COMMAND(setup_view);
