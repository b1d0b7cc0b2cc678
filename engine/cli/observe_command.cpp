// `apo observe CAPTURE --out DIR [--noise MM] [--json]`: sensor data to world models and a demonstration
// file (paper section IV). The brightness frames are segmented in time and the segmentation must agree
// with the range images (one range image in the still period before the first task and after each task);
// each consecutive pair of range images is observed (capture_observer.hpp) with the warehouse's parts not
// yet placed as the candidates; the environment carries over and the identified part is added at its
// fitted pose (of its symmetric equivalents, the one nearest its warehouse orientation), corrected from
// its contacts by Part II unless --no-correction, under its warehouse name. DIR receives warehouse.yaml,
// world-0000.yaml (the initial world), world-NNNN.yaml after each task and demonstration.yaml, all at once or
// not at all; DIR may not be or lie in the capture's folder. --why INSTANCE.SLOT plans the observed
// demonstration in memory (as `apo plan` would plan DIR/demonstration.yaml) and explains a slot of its task
// frames; a capture whose tasks are not all observed answers no --why. Exit 0 done, 1 a task with no
// change or an unidentified part (nothing written), 2 bad input (an unknown --why name among them).
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <iostream>
#include <nlohmann/json.hpp>
#include <sstream>

#include "engine/cli/command.hpp"
#include "engine/cli/standard_demons.hpp"
#include "engine/demons/parameters.hpp"
#include "engine/frames/knowledge_base.hpp"
#include "engine/frames/working_state.hpp"
#include "engine/geometry/pose.hpp"
#include "engine/observation/capture.hpp"
#include "engine/observation/capture_observer.hpp"
#include "engine/observation/temporal_segmentation.hpp"
#include "engine/planning/planner.hpp"
#include "engine/recognition/procedure_graph.hpp"
#include "engine/world/kb_models.hpp"
#include "engine/world/world_file.hpp"

namespace {

namespace fs = std::filesystem;
namespace ob = apo::observation;

struct ObserveOptions {
  apo::cli::CommonOptions common;
  std::string capture;
  std::string out;
  double noise_mm = 1.0;
  bool no_correction = false;
};

// A world model whose mesh references are rewritten relative to `folder`, where it will be written.
apo::world::World relocated(apo::world::World world, const fs::path& folder) {
  for (apo::world::WorldObject& object : world.objects) {
    if (object.model.empty()) {
      object.mesh_as_written =
          fs::relative(fs::absolute(object.mesh_path), fs::absolute(folder)).generic_string();
    }
  }
  return world;
}

std::string numbered(const char* stem, std::size_t i) {
  char buffer[64];
  std::snprintf(buffer, sizeof(buffer), "%s-%04zu.yaml", stem, i);
  return buffer;
}

// Checks that the brightness frames show one task between each pair of consecutive range images, and
// that every range image is taken while the scene is still. Throws InputError at the manifest otherwise.
std::vector<ob::TaskSegment> check_segmentation(const ob::Capture& capture) {
  ob::TemporalSegmenter segmenter;
  for (std::size_t i = 0; i < capture.brightness.size(); ++i) {
    segmenter.push(ob::load_brightness_frame(capture, i));
  }
  // Bursts of motion with no range image between them are one task (a hand that slows mid-task).
  std::vector<int> still_frames;
  for (const ob::DepthFrame& depth : capture.depth) still_frames.push_back(depth.frame);
  const std::vector<ob::TaskSegment> tasks = ob::join_unseparated(segmenter.tasks(), still_frames);
  const std::string manifest = capture.manifest.string();
  const std::size_t images = capture.depth.size();
  if (images < 2) {
    throw apo::InputError({manifest}, "the capture has " + std::to_string(images) +
                                          " range image(s); observing needs one before the first task and "
                                          "one after each task");
  }
  if (tasks.size() + 1 != images) {
    throw apo::InputError({manifest}, "the brightness frames show " + std::to_string(tasks.size()) +
                                          " task(s) but there are " + std::to_string(images) +
                                          " range images (expected one more than the tasks)");
  }
  for (std::size_t k = 0; k < images; ++k) {
    const int frame = capture.depth[k].frame;
    const bool after_previous = k == 0 || frame > tasks[k - 1].last;
    const bool before_next = k == tasks.size() || frame < tasks[k].first;
    if (!after_previous || !before_next) {
      std::ostringstream what;
      what << "range image " << k << " (frame " << frame << ") is not in the still period ";
      if (k == 0) {
        what << "before the first task (frames " << tasks[0].first << ".." << tasks[0].last << ")";
      } else {
        what << "after task " << k << " (frames " << tasks[k - 1].first << ".." << tasks[k - 1].last << ")";
      }
      throw apo::InputError(capture.depth[k].where, what.str());
    }
  }
  return tasks;
}

// --why INSTANCE.SLOT of `apo observe`: the observed demonstration (the world models about to be written
// into `out`) is planned in memory as `apo plan` would plan the files, and its task frames, alive in this
// function's working state, answer the names. Throws InputError for an unknown name, before anything is
// written.
void answer_why_observed(const ObserveOptions& o, const apo::frames::KnowledgeBase& kb,
                         const ob::Capture& capture, const apo::world::World& warehouse,
                         const std::vector<apo::world::World>& worlds, const fs::path& out) {
  apo::planning::Demonstration demonstration;
  demonstration.name = capture.name;
  demonstration.file = out / "demonstration.yaml";
  demonstration.warehouse_file = out / "warehouse.yaml";
  for (std::size_t k = 0; k < worlds.size(); ++k)
    demonstration.observation_files.push_back(out / numbered("world", k));
  demonstration.warehouse = warehouse;
  demonstration.observations = worlds;
  const auto graph = apo::recognition::ProcedureGraph::from_knowledge_base(kb);
  apo::frames::WorkingState state(kb, apo::cli::standard_demons(), true);
  apo::cli::stream_trace(o.common, state.trace());
  const apo::planning::PlanResult result = apo::planning::plan_demonstration(
      demonstration, state, apo::recognition::Parameters::from_knowledge_base(kb), graph);
  apo::cli::answer_why(o.common, state,
                       result.found ? "" : "planning the observed tasks stopped: " + result.no_answer);
}

void run_observe(const ObserveOptions& o, apo::cli::Context& context) {
  // Load the capture, the knowledge base and the world models known a priori.
  const ob::Capture capture = ob::load_capture(o.capture);
  const fs::path out = o.out;
  ob::check_output_folder(out, capture.manifest, "capture's");
  const auto kb = apo::frames::KnowledgeBase::load(apo::cli::resolve_kb_dir(o.common));
  const apo::world::ModelResolver resolver = apo::world::kb_model_resolver(kb);
  apo::world::ModelCache cache;
  const apo::world::World warehouse = apo::world::load_world(capture.warehouse, resolver, cache);
  const apo::world::World initial = apo::world::load_world(capture.initial, resolver, cache);

  // The tasks from the brightness frames, checked against the range images.
  const std::vector<ob::TaskSegment> segments = check_segmentation(capture);

  // Every range image, read and checked before any work is done.
  std::vector<ob::RangeImage> range_images;
  for (std::size_t k = 0; k < capture.depth.size(); ++k) {
    range_images.push_back(ob::to_metres(ob::load_depth_frame(capture, k), capture.depth_scale));
  }

  // Observe each task: the pair of range images around it, with the parts not yet placed.
  ob::CaptureObserverOptions options;
  options.task.depth_noise_m = o.noise_mm / 1000.0;
  options.correct = !o.no_correction;
  options.contact = apo::recognition::Parameters::from_knowledge_base(kb).contact;
  const ob::CaptureObservation observed =
      ob::observe_capture(capture.camera, range_images, warehouse, initial, capture.name, options);
  if (observed.status != ob::CaptureObservation::Status::kObserved) {
    const std::size_t k = static_cast<std::size_t>(observed.failed_task);
    const ob::TaskObservation& observation = observed.tasks.back().observation;
    const std::string frames =
        "frames " + std::to_string(segments[k].first) + ".." + std::to_string(segments[k].last);
    const std::string sentence =
        observed.status == ob::CaptureObservation::Status::kNoChange
            ? "task " + std::to_string(k + 1) + " (" + frames +
                  "): the range images before and after it show no change"
            : "task " + std::to_string(k + 1) + " (" + frames +
                  "): a part appeared but none of the warehouse's remaining parts fits it";
    if (o.common.json) {
      std::cout << nlohmann::json{{"observed", false},
                                  {"task", k + 1},
                                  {"status", ob::status_name(observed.status)},
                                  {"reason", sentence},
                                  {"summary", observation.summary}}
                       .dump(2)
                << "\n";
    } else {
      std::cout << sentence << "; nothing written.\n  " << observation.summary << "\n";
    }
    context.exit_code = apo::cli::kNoAnswer;
    return;
  }
  const std::vector<apo::world::World>& worlds = observed.worlds;
  nlohmann::json report = nlohmann::json::array();
  for (std::size_t k = 0; k < observed.tasks.size(); ++k) {
    const ob::ObservedTask& task = observed.tasks[k];
    const Eigen::Vector3d p_W = task.X_WB.translation();
    const Eigen::Vector3d rpy = apo::geometry::rpy_degrees_of(task.X_WB.linear());
    report.push_back(
        {{"task", k + 1},
         {"first", segments[k].first},
         {"last", segments[k].last},
         {"object", task.object},
         {"position", {p_W.x(), p_W.y(), p_W.z()}},
         {"rpy", {rpy.x(), rpy.y(), rpy.z()}},
         {"symmetries", task.symmetries},
         {"corrected", task.corrected},
         {"contacts", task.contacts},
         {"constrained_dof", task.constrained_dof},
         {"widened", task.widened},
         {"correction_mm", (task.X_WB.translation() - task.X_WB_fit.translation()).norm() * 1000.0},
         {"correction_deg",
          Eigen::AngleAxisd(task.X_WB_fit.linear().transpose() * task.X_WB.linear()).angle() * 180.0 / M_PI},
         {"summary", task.observation.summary}});
  }

  // --why, before anything is written.
  if (!o.common.why.empty()) answer_why_observed(o, kb, capture, warehouse, worlds, out);

  // The output files, paths relative to DIR.
  std::vector<std::pair<fs::path, std::string>> files;
  apo::world::World warehouse_out = relocated(warehouse, out);
  files.emplace_back(out / "warehouse.yaml", apo::world::world_to_yaml(warehouse_out));
  std::string observations;
  for (std::size_t k = 0; k < worlds.size(); ++k) {
    const std::string name = numbered("world", k);
    files.emplace_back(out / name, apo::world::world_to_yaml(relocated(worlds[k], out)));
    observations += (k == 0 ? "" : ", ") + name;
  }
  files.emplace_back(out / "demonstration.yaml", "demonstration: " + capture.name +
                                                     "\nwarehouse: warehouse.yaml\nobservations: [" +
                                                     observations + "]\n");

  // Write them all at once; remove the folder again if it was made here and writing failed.
  std::error_code ec;
  const bool made = !fs::exists(out, ec);
  fs::create_directories(out, ec);
  if (ec) throw apo::InputError({out.string()}, "cannot create the output folder: " + ec.message());
  try {
    apo::cli::write_files_atomically(files, {capture.manifest, capture.warehouse, capture.initial});
  } catch (...) {
    if (made) fs::remove_all(out, ec);
    throw;
  }

  // Report.
  const fs::path demonstration = out / "demonstration.yaml";
  if (o.common.json) {
    std::cout << nlohmann::json{{"observed", true},
                                {"demonstration", demonstration.generic_string()},
                                {"tasks", report}}
                     .dump(2)
              << "\n";
  } else {
    for (const auto& task : report) {
      std::cout << "task " << task["task"].get<int>() << " (frames " << task["first"].get<int>() << ".."
                << task["last"].get<int>() << "): " << task["summary"].get<std::string>() << "\n";
      // Part II's correction of the fitted pose, as the trace of what the contacts changed.
      char correction[200];
      if (task["corrected"].get<bool>()) {
        std::snprintf(correction, sizeof correction,
                      "  Part II: %s corrected from %d contact pair(s)%s, %d DOF constrained, moved %.2f mm "
                      "and %.2f deg\n",
                      task["object"].get<std::string>().c_str(), task["contacts"].get<int>(),
                      task["widened"].get<bool>() ? " found within the fit's uncertainty" : "",
                      task["constrained_dof"].get<int>(), task["correction_mm"].get<double>(),
                      task["correction_deg"].get<double>());
      } else {
        std::snprintf(correction, sizeof correction,
                      "  Part II: %s not corrected (%d contact pair(s) found)\n",
                      task["object"].get<std::string>().c_str(), task["contacts"].get<int>());
      }
      if (!o.no_correction) std::cout << correction;
    }
    std::cout << "demonstration " << capture.name << ": " << worlds.size() << " world models -> "
              << demonstration.generic_string() << "\n";
  }
}

void setup_observe(CLI::App& apo, apo::cli::Context& context) {
  auto options = std::make_shared<ObserveOptions>();
  auto* sub = apo.add_subcommand("observe", "turn a sensor capture into world models and a demonstration");
  sub->add_option("CAPTURE", options->capture, "the capture manifest (capture.yaml)")->required();
  sub->add_option("--out", options->out, "the folder to write (new or empty, outside the capture's folder)")
      ->required();
  sub->add_option("--noise", options->noise_mm,
                  "standard deviation of the sensor's depth noise, millimetres (default 1)")
      ->check(CLI::Range(0.0, 100.0));
  sub->add_flag("--no-correction", options->no_correction,
                "write the fitted poses as they are, without Part II's correction from the contacts");
  apo::cli::add_common_options(*sub, options->common);
  sub->callback([options, &context] { run_observe(*options, context); });
}

}  // namespace
APO_REGISTER_COMMAND(setup_observe);
