// `apo view WORLD --out FILE.html [--object NAME]`: one world model in 3-D as a self-contained HTML page
// (three.js inlined: it opens with no network access), orbit, pan and zoom; with --object, that object
// highlighted, its contact face pairs coloured by contact group with the contact directions as arrows,
// and its Gaussian sphere beside the scene (engine/view/scene_html.hpp). The page is written to a
// temporary beside FILE and renamed, so that a path that cannot be written exits 2 leaving nothing.
// `apo view WORLD --out FILE.glb`: the extension chooses binary glTF 2.0 instead, one node per object at
// its pose (engine/view/gltf_export.hpp). `apo view DEMONSTRATION --out FILE.html|FILE.glb [--program
// PROGRAM]`: the robot program (planned first when not given; exit 1 when there is none) animated on a
// timeline over the demonstration's start scene (engine/view/demonstration_html.hpp), or in glTF the
// observed motion as one animation (a key frame per observation) and the program's as another (a key
// frame per program key frame); a given program that names an object the demonstration lacks or does
// not replay exits 2.
#include <cctype>
#include <filesystem>
#include <iostream>
#include <memory>
#include <optional>

#include "engine/cli/command.hpp"
#include "engine/pipeline/model.hpp"
#include "engine/pipeline/output_files.hpp"
#include "engine/pipeline/plan.hpp"
#include "engine/pipeline/run.hpp"
#include "engine/planning/demonstration.hpp"
#include "engine/planning/planner.hpp"
#include "engine/planning/program.hpp"
#include "engine/planning/replay.hpp"
#include "engine/recognition/parameters.hpp"
#include "engine/view/demonstration_html.hpp"
#include "engine/view/gltf_export.hpp"
#include "engine/view/program_motion.hpp"
#include "engine/view/scene_html.hpp"
#include "engine/world/kb_models.hpp"
#include "engine/world/world_file.hpp"

namespace {

struct ViewOptions {
  apo::cli::CommonOptions common;
  std::string world;
  std::string out;
  std::string object;
  std::string program;
};

// Whether `out` asks for binary glTF: its extension is .glb, in any case.
bool wants_glb(const std::string& out) {
  std::string extension = std::filesystem::path(out).extension().string();
  for (char& c : extension) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  return extension == ".glb";
}

// The files a demonstration was read from: the demonstration, the warehouse and the observations.
std::vector<std::filesystem::path> input_files(const apo::planning::Demonstration& demonstration) {
  std::vector<std::filesystem::path> inputs{demonstration.file, demonstration.warehouse_file};
  inputs.insert(inputs.end(), demonstration.observation_files.begin(), demonstration.observation_files.end());
  return inputs;
}

// The scene a program starts from, as replay has it: the first observation plus the parts waiting in the
// warehouse.
apo::world::World start_world(const apo::planning::Demonstration& demonstration) {
  apo::world::World start = demonstration.observations.front();
  for (const apo::world::WorldObject& object : demonstration.warehouse.objects)
    if (start.index_of(object.name) < 0) start.objects.push_back(object);
  return start;
}

// A demonstration with its program: given (which must belong to the demonstration and replay it: exit
// 2 otherwise) or planned here (exit 1 when planning finds none).
struct DemonstrationProgram {
  std::optional<apo::pipeline::PlannedDemonstration> planned;
  std::optional<apo::planning::Program> given;
  std::unique_ptr<apo::planning::Demonstration> loaded;
  const apo::planning::Demonstration* demonstration = nullptr;
  const apo::planning::Program* program = nullptr;  ///< Null when planning found none.
};

void find_program(const ViewOptions& options, const apo::pipeline::Model& model, DemonstrationProgram& out) {
  apo::pipeline::Run run(model);
  if (options.program.empty()) {
    out.planned.emplace(apo::pipeline::plan(run, options.world));
    out.demonstration = out.planned->demonstration.get();
    if (!out.planned->result->found) {
      std::cout << "no program: " << out.planned->result->no_answer << "\n";
      return;
    }
    out.program = &out.planned->result->program;
    return;
  }
  out.loaded = std::make_unique<apo::planning::Demonstration>(
      apo::planning::load_demonstration(options.world, model.kb(), model.cache()));
  out.demonstration = out.loaded.get();
  out.given = apo::planning::load_program(options.program);
  out.program = &*out.given;
  const apo::world::World start = start_world(*out.demonstration);
  for (const apo::planning::ProgramTask& task : out.program->tasks)
    if (start.index_of(task.object) < 0)
      throw apo::InputError(task.where, "program " + options.program + " task " + task.instance + " moves '" +
                                            task.object + "', which demonstration " +
                                            out.demonstration->name + " does not have");
  const apo::planning::ReplayResult replayed =
      apo::planning::replay(*out.program, *out.demonstration, model.parameters());
  if (!replayed.reproduced)
    throw apo::InputError({options.program}, "program " + options.program +
                                                 " does not reproduce demonstration " +
                                                 out.demonstration->name + ": " + replayed.reason);
}

// A demonstration's HTML page (its program on a timeline over its start scene) or binary glTF (its
// observations as one animation, its program as another). Exit 1 when planning finds no program, 2 when
// the given one does not belong to the demonstration.
void view_demonstration(const ViewOptions& options, const apo::pipeline::Model& model,
                        apo::cli::Context& context) {
  if (!options.object.empty())
    throw apo::InputError({},
                          "--object " + options.object + " highlights an object in a world's HTML page only");
  DemonstrationProgram found;
  find_program(options, model, found);
  if (found.program == nullptr) {
    context.exit_code = apo::cli::kNoAnswer;
    return;
  }
  const apo::planning::Demonstration& demonstration = *found.demonstration;
  const apo::world::World start = start_world(demonstration);
  const std::vector<apo::view::TimelineTask> motion =
      apo::view::program_motion(*found.program, start, model.parameters());
  std::vector<std::filesystem::path> inputs = input_files(demonstration);
  if (found.given) inputs.push_back(options.program);
  if (wants_glb(options.out)) {
    apo::pipeline::write_files_atomically(
        {{options.out,
          apo::view::worlds_glb(demonstration.observations, &demonstration.warehouse, start, motion)}},
        inputs);
    return;
  }
  apo::pipeline::write_files_atomically(
      {{options.out, apo::view::demonstration_html(start, motion, demonstration.observations,
                                                   model.parameters().contact, options.world)}},
      inputs);
}

void run_view(const ViewOptions& options, apo::cli::Context& context) {
  const apo::pipeline::Model model = apo::cli::load_model(options.common);
  if (apo::planning::is_demonstration_file(options.world)) return view_demonstration(options, model, context);
  const apo::world::World world =
      apo::world::load_world(options.world, apo::world::kb_model_resolver(model.kb()), model.cache());
  if (!options.object.empty() && world.index_of(options.object) < 0) {
    std::string names;
    for (const auto& o : world.objects) names += (names.empty() ? "" : ", ") + o.name;
    throw apo::InputError({options.world}, "no object '" + options.object + "' in world " + world.name +
                                               " (it has " + (names.empty() ? "none" : names) + ")");
  }
  if (!options.program.empty())
    throw apo::InputError({}, "--program " + options.program + " needs a demonstration, not a world");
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

void setup_view(CLI::App& apo, apo::cli::Context& context) {
  auto options = std::make_shared<ViewOptions>();
  auto* sub = apo.add_subcommand(
      "view",
      "a world model in 3-D as one self-contained HTML page, or as binary glTF (a demonstration too)");
  sub->add_option("world", options->world, "the world-model file (YAML), or a demonstration file")
      ->required();
  sub->add_option("--out", options->out, "the file to write: FILE.html a page, FILE.glb binary glTF 2.0")
      ->required();
  sub->add_option(
      "--object", options->object,
      "highlight this object with its contact face pairs, contact directions and Gaussian sphere");
  sub->add_option("--program", options->program,
                  "with a demonstration: the robot program (JSON) to animate; planned when not given");
  apo::cli::add_common_options(*sub, options->common);
  sub->callback([options, &context] { run_view(*options, context); });
}

}  // namespace
APO_REGISTER_COMMAND(setup_view);
