// `apo sense DEMONSTRATION --out DIR [--noise MM] [--seed N] [--width W --height H] [ARTEFACTS]`: renders
// a sensor capture (docs/capture.md) of a demonstration with the simulated sensor of engine/observation:
// brightness frames in which a hand carries each part to its observed pose, and a range image in each
// still period, with a real depth camera's artefacts when asked (engine/observation/sensor_artefacts.hpp).
// The capture is written to a temporary folder beside DIR and renamed to DIR at the end, so that either
// all of it is there or nothing; DIR must not exist or be empty, and may not lie in the demonstration's
// folder. Exit 0 done, 2 bad input. When standard error is a terminal it shows the frames rendered and
// the files written.
#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <iostream>
#include <map>
#include <nlohmann/json.hpp>

#include "engine/cli/command.hpp"
#include "engine/cli/terminal_progress.hpp"
#include "engine/geometry/angle.hpp"
#include "engine/observation/capture.hpp"
#include "engine/observation/sensor_simulator.hpp"
#include "engine/planning/demonstration.hpp"

namespace {

namespace fs = std::filesystem;
namespace ob = apo::observation;

struct SenseOptions {
  apo::cli::CommonOptions common;
  std::string demonstration;
  std::string out;
  double noise_mm = 0;
  std::uint64_t seed = 1;
  int width = 640;
  int height = 480;
  // The artefacts, in the units of their flags.
  double noise_at_1m_mm = 0;
  double depth_step_mm = 0;
  double disparity_step_px = 0;
  double grazing_degrees = 90;
  double dark_level = 0;
  double flying_jump_mm = 0;
  double projector_baseline_mm = 0;
  double intrinsics_error_percent = 0;
};

// The artefacts in the simulator's units.
ob::SensorArtefacts artefacts_of(const SenseOptions& o) {
  ob::SensorArtefacts a;
  a.noise_at_1m = o.noise_at_1m_mm / 1000.0;
  a.depth_step = o.depth_step_mm / 1000.0;
  a.disparity_step = o.disparity_step_px;
  a.grazing_degrees = o.grazing_degrees;
  a.dark_level = o.dark_level;
  a.flying_jump = o.flying_jump_mm / 1000.0;
  a.projector_baseline = o.projector_baseline_mm / 1000.0;
  a.intrinsics_error = o.intrinsics_error_percent / 100.0;
  return a;
}

// The world's axis-aligned box of an object's mesh.
Eigen::AlignedBox3d world_box(const ob::TriangleMesh& mesh, const Eigen::Isometry3d& X_WB) {
  Eigen::AlignedBox3d box;
  for (const Eigen::Vector3d& p_B : mesh.vertices_B) box.extend(X_WB * p_B);
  return box;
}

// Which object task k moves: the one that appears or changes pose from observation k to k + 1.
std::string carried_object(const apo::world::World& before, const apo::world::World& after, std::size_t k,
                           const apo::planning::Demonstration& demonstration) {
  std::vector<std::string> changed;
  for (const apo::world::WorldObject& object : after.objects) {
    const apo::world::WorldObject* old = before.find(object.name);
    if (old == nullptr || !old->X_WB.isApprox(object.X_WB, 1e-9) ||
        (old->X_WB.translation() - object.X_WB.translation()).norm() > 1e-9) {
      changed.push_back(object.name);
    }
  }
  const std::string where = demonstration.observation_files[k + 1].string();
  if (changed.empty()) {
    throw apo::InputError({where}, "no object appears or moves since the previous observation (" +
                                       demonstration.observation_files[k].string() +
                                       "): there is no task to render");
  }
  if (changed.size() > 1) {
    std::string names;
    for (const auto& name : changed) names += (names.empty() ? "" : ", ") + name;
    throw apo::InputError({where}, "several objects appear or move at once (" + names +
                                       "): the simulator renders one part carried per task");
  }
  for (const apo::world::WorldObject& object : before.objects) {
    if (after.find(object.name) == nullptr) {
      throw apo::InputError(
          {where}, "object " + object.name + " disappears: the simulator renders parts put down only");
    }
  }
  return changed.front();
}

// Writes `bytes` to `path`, throwing InputError when it cannot.
void write_file(const fs::path& path, const std::string& bytes) {
  std::ofstream out(path, std::ios::binary | std::ios::trunc);
  out.write(bytes.data(), static_cast<std::streamsize>(bytes.size()));
  out.close();
  if (!out) throw apo::InputError({path.string()}, "cannot write the output file");
}

std::string numbered(const std::string& stem, std::size_t i) {
  char buffer[64];
  std::snprintf(buffer, sizeof(buffer), "%s-%04zu.png", stem.c_str(), i);
  return buffer;
}

// The mesh of an object's model (shared by the objects of one model).
const ob::TriangleMesh& mesh_of(const apo::world::WorldObject& object) { return object.polyhedron->mesh; }

// The tasks: which part each one carries.
std::vector<std::string> carried_objects(const apo::planning::Demonstration& demonstration) {
  const auto& observations = demonstration.observations;
  std::vector<std::string> carried;
  for (std::size_t k = 0; k + 1 < observations.size(); ++k) {
    carried.push_back(carried_object(observations[k], observations[k + 1], k, demonstration));
  }
  return carried;
}

// The sensor: a camera looking obliquely at where the carried parts end up.
ob::SensorOptions sensor_options(const SenseOptions& o, const apo::world::World& last,
                                 const std::vector<std::string>& carried) {
  Eigen::AlignedBox3d parts;
  for (const std::string& name : carried) {
    const apo::world::WorldObject& object = *last.find(name);
    parts.extend(world_box(mesh_of(object), object.X_WB));
  }
  const Eigen::Vector3d target(parts.center().x(), parts.center().y(), parts.min().z());
  const double extent = 0.5 * Eigen::Vector2d(parts.sizes().x(), parts.sizes().y()).norm();
  const double distance = std::max(0.45, 1.6 * (extent + 0.05) / std::tan(apo::geometry::radians(23.0)));
  ob::SensorOptions options;
  options.camera = ob::oblique_camera(o.width, o.height, target, distance);
  options.depth_noise = o.noise_mm / 1000.0;
  options.seed = o.seed;
  options.artefacts = artefacts_of(o);
  return options;
}

// The scenes: every observation as posed meshes, with a shade per object.
std::vector<ob::Scene> scenes_of(const std::vector<apo::world::World>& observations) {
  std::vector<ob::Scene> worlds;
  for (const apo::world::World& world : observations) {
    ob::Scene scene;
    for (std::size_t i = 0; i < world.objects.size(); ++i) {
      const apo::world::WorldObject& object = world.objects[i];
      const double albedo = i == 0 ? 0.55 : 0.7 + 0.05 * static_cast<double>(i % 4);
      scene.push_back({object.name, &mesh_of(object), object.X_WB, albedo});
    }
    worlds.push_back(std::move(scene));
  }
  return worlds;
}

// Each part starts where it was, or in the warehouse when that is out of view, or just out of view.
std::vector<ob::TaskMotion> task_motions(const apo::planning::Demonstration& demonstration,
                                         const std::vector<std::string>& carried, const ob::Camera& camera) {
  const auto& observations = demonstration.observations;
  std::vector<ob::TaskMotion> tasks;
  for (std::size_t k = 0; k < carried.size(); ++k) {
    const apo::world::WorldObject& goal = *observations[k + 1].find(carried[k]);
    const ob::TriangleMesh& mesh = mesh_of(goal);
    Eigen::Isometry3d X_WB_start = ob::start_outside_view(camera, mesh, goal.X_WB);
    if (const auto* before = observations[k].find(carried[k])) {
      X_WB_start = before->X_WB;
    } else if (const auto* waiting = demonstration.warehouse.find(carried[k]);
               waiting != nullptr && !ob::mesh_in_view(camera, mesh, waiting->X_WB)) {
      X_WB_start = waiting->X_WB;
    }
    tasks.push_back({carried[k], X_WB_start});
  }
  return tasks;
}

// The manifest, with the paths the files will have in `out`. Its camera is the nominal one, which differs
// from the one rendered with when the intrinsics are wrong: the user's calibration.
ob::Capture manifest_of(const apo::planning::Demonstration& demonstration, const ob::SensorOptions& options,
                        const ob::Camera& nominal, const ob::SimulatedCapture& simulated,
                        const fs::path& out) {
  ob::Capture capture;
  capture.name = demonstration.name;
  capture.camera = nominal;
  capture.depth_scale = options.depth_scale;
  capture.fps = options.fps;
  for (std::size_t i = 0; i < simulated.brightness.size(); ++i) {
    capture.brightness.push_back(out / "brightness" / numbered("frame", i));
  }
  for (std::size_t i = 0; i < simulated.depth.size(); ++i) {
    capture.depth.push_back({simulated.depth[i].frame, out / "depth" / numbered("depth", i), {}});
  }
  capture.warehouse = fs::absolute(demonstration.warehouse_file);
  capture.initial = fs::absolute(demonstration.observation_files.front());
  return capture;
}

// truth.yaml: what the simulator did, for tests and for judging an observation.
nlohmann::json truth_of(const SenseOptions& o, const apo::planning::Demonstration& demonstration,
                        const ob::SensorOptions& options, const ob::SimulatedCapture& simulated,
                        const fs::path& out) {
  nlohmann::json truth = {{"demonstration", fs::relative(demonstration.file, out).generic_string()},
                          {"noise_mm", o.noise_mm},
                          {"seed", o.seed},
                          {"tasks", nlohmann::json::array()}};
  for (const ob::SimulatedTask& task : simulated.tasks) {
    truth["tasks"].push_back({{"object", task.object},
                              {"first_motion", task.first_motion},
                              {"last_motion", task.last_motion},
                              {"begin", task.begin},
                              {"end", task.end}});
  }
  // The artefacts and the camera really rendered with, only when there are any (so that a capture
  // without them is as it always was).
  if (options.artefacts.any()) {
    truth["artefacts"] = {{"noise_at_1m_mm", o.noise_at_1m_mm},
                          {"depth_step_mm", o.depth_step_mm},
                          {"disparity_step_px", o.disparity_step_px},
                          {"grazing_dropout_deg", o.grazing_degrees},
                          {"dark_dropout", o.dark_level},
                          {"flying_pixels_mm", o.flying_jump_mm},
                          {"projector_baseline_mm", o.projector_baseline_mm},
                          {"intrinsics_error_percent", o.intrinsics_error_percent}};
    truth["rendered_camera"] = {{"fx", options.camera.fx},
                                {"fy", options.camera.fy},
                                {"cx", options.camera.cx},
                                {"cy", options.camera.cy}};
  }
  return truth;
}

// Writes everything into a temporary folder beside `out`, then renames it to `out`.
void write_capture(const fs::path& out, const ob::SimulatedCapture& simulated, const ob::Capture& capture,
                   const nlohmann::json& truth, const apo::core::Progress& progress) {
  fs::path parent = fs::absolute(out).parent_path();
  fs::create_directories(parent);
  const fs::path staging = parent / (out.filename().string() + ".partial-" + std::to_string(::getpid()));
  std::error_code ec;
  fs::remove_all(staging, ec);
  const std::size_t images = simulated.brightness.size() + simulated.depth.size();
  try {
    fs::create_directories(staging / "brightness");
    fs::create_directories(staging / "depth");
    for (std::size_t i = 0; i < simulated.brightness.size(); ++i) {
      write_file(staging / "brightness" / numbered("frame", i), ob::encode_png(simulated.brightness[i]));
      apo::core::report(progress, {"images written", i + 1, images, -1});
    }
    for (std::size_t i = 0; i < simulated.depth.size(); ++i) {
      write_file(staging / "depth" / numbered("depth", i), ob::encode_png(simulated.depth[i].image));
      apo::core::report(progress, {"images written", simulated.brightness.size() + i + 1, images, -1});
    }
    write_file(staging / "capture.yaml", ob::capture_to_yaml(capture, out));
    write_file(staging / "truth.yaml", truth.dump(2) + "\n");  // JSON is YAML.
    if (fs::exists(out)) fs::remove(out);                      // Checked empty above.
    fs::rename(staging, out);
  } catch (...) {
    fs::remove_all(staging, ec);
    throw;
  }
}

void print_report(const SenseOptions& o, const ob::Capture& capture, const ob::SimulatedCapture& simulated,
                  const nlohmann::json& truth, const fs::path& out) {
  if (o.common.json) {
    std::cout << nlohmann::json{{"capture", (out / "capture.yaml").generic_string()},
                                {"frames", simulated.brightness.size()},
                                {"depth_images", simulated.depth.size()},
                                {"tasks", truth["tasks"]}}
                     .dump(2)
              << "\n";
  } else {
    std::cout << "capture " << capture.name << ": " << simulated.brightness.size() << " frames, "
              << simulated.depth.size() << " depth images, " << simulated.tasks.size() << " tasks -> "
              << (out / "capture.yaml").generic_string() << "\n";
  }
}

void run_sense(const SenseOptions& o, apo::cli::Context&) {
  // The demonstration with its world models, and the output folder checked.
  const apo::pipeline::Model model = apo::cli::load_model(o.common);
  const apo::planning::Demonstration demonstration =
      apo::planning::load_demonstration(o.demonstration, model.kb(), model.cache());
  const fs::path out = o.out;
  ob::check_output_folder(out, demonstration.file, "demonstration's");
  // Render: which part each task carries, the camera, the scenes and the parts' motions.
  const std::vector<std::string> carried = carried_objects(demonstration);
  ob::SensorOptions options = sensor_options(o, demonstration.observations.back(), carried);
  const ob::Camera nominal = options.camera;
  options.camera = ob::perturbed_intrinsics(nominal, options.artefacts.intrinsics_error, o.seed);
  apo::cli::TerminalProgress shown("apo sense");  // on standard error when it is a terminal
  const ob::SimulatedCapture simulated =
      ob::simulate_capture(scenes_of(demonstration.observations),
                           task_motions(demonstration, carried, options.camera), options, shown.progress());
  // Write the capture all at once, and report.
  const ob::Capture capture = manifest_of(demonstration, options, nominal, simulated, out);
  const nlohmann::json truth = truth_of(o, demonstration, options, simulated, out);
  write_capture(out, simulated, capture, truth, shown.progress());
  shown.finish();
  print_report(o, capture, simulated, truth, out);
}

void setup_sense(CLI::App& apo, apo::cli::Context& context) {
  auto options = std::make_shared<SenseOptions>();
  auto* sub = apo.add_subcommand(
      "sense", "render a simulated sensor capture (brightness frames, depth images) of a demonstration");
  sub->add_option("DEMONSTRATION", options->demonstration, "the demonstration file")->required();
  sub->add_option("--out", options->out, "the capture folder to create (new or empty)")->required();
  sub->add_option("--noise", options->noise_mm,
                  "standard deviation of the depth noise, millimetres (default 0)")
      ->check(CLI::Range(0.0, 100.0));
  sub->add_option("--seed", options->seed, "seed of the sensor noise (default 1)");
  sub->add_option("--width", options->width, "image width, pixels (default 640)")
      ->check(CLI::Range(16, 4096));
  sub->add_option("--height", options->height, "image height, pixels (default 480)")
      ->check(CLI::Range(16, 4096));
  // A real depth camera's artefacts (docs/capture.md), each off by default.
  sub->add_option("--noise-at-1m", options->noise_at_1m_mm,
                  "depth noise growing with the square of the depth: sigma at 1 m, millimetres")
      ->check(CLI::Range(0.0, 100.0));
  auto* depth_step = sub->add_option("--depth-step", options->depth_step_mm,
                                     "depth quantised to multiples of this step, millimetres")
                         ->check(CLI::Range(0.0, 100.0));
  auto* baseline = sub->add_option("--projector-baseline", options->projector_baseline_mm,
                                   "projector offset along the camera's x, millimetres: no depth where it "
                                   "cannot see")
                       ->check(CLI::Range(0.0, 1000.0));
  sub->add_option("--disparity-step", options->disparity_step_px,
                  "disparity (fx * baseline / depth) quantised to this step, pixels; needs "
                  "--projector-baseline")
      ->check(CLI::Range(0.0, 10.0))
      ->needs(baseline)
      ->excludes(depth_step);
  sub->add_option("--grazing-dropout", options->grazing_degrees,
                  "no depth where the ray meets the surface more than this many degrees from its normal")
      ->check(CLI::Range(1.0, 90.0));
  sub->add_option("--dark-dropout", options->dark_level,
                  "no depth where the surface's grey level is below this (0..255)")
      ->check(CLI::Range(0.0, 255.0));
  sub->add_option("--flying-pixels", options->flying_jump_mm,
                  "at depth jumps above this many millimetres, edge pixels take a mix of both depths")
      ->check(CLI::Range(0.0, 1000.0));
  sub->add_option("--intrinsics-error", options->intrinsics_error_percent,
                  "render with intrinsics off by up to this percent; the manifest keeps the nominal ones")
      ->check(CLI::Range(0.0, 10.0));
  apo::cli::add_common_options(*sub, options->common);
  sub->callback([options, &context] { run_sense(*options, context); });
}

}  // namespace
APO_REGISTER_COMMAND(setup_sense);
