// `apo observe CAPTURE --out DIR [--noise MM] [--noise-at-1m MM] [--flying-pixels MM] [--debug-images]
// [--json]`: sensor data to world models and a demonstration file (paper section IV). The brightness frames
// are segmented in time and the segmentation must agree with the range images (one range image in the still
// period before the first task and after each task); each consecutive pair of range images is observed
// (capture_observer.hpp) with the warehouse's parts not yet placed as the candidates; the environment carries
// over and the identified part is added at its fitted pose (of its symmetric equivalents, the one nearest its
// warehouse orientation), corrected from its contacts by Part II unless --no-correction, under its warehouse
// name. DIR receives warehouse.yaml, world-0000.yaml (the initial world), world-NNNN.yaml after each task and
// demonstration.yaml, all at once or not at all; DIR may not be or lie in the capture's folder. --why
// INSTANCE.SLOT plans the observed demonstration in memory (as `apo plan` would plan DIR/demonstration.yaml)
// and explains a slot of its task frames; a capture whose tasks are not all observed answers no --why. Exit 0
// done, 1 a task with no change or an unidentified part (nothing written but, with --debug-images, the
// pictures of the tasks up to that one), 2 bad input (an unknown --why name among them). When standard error
// is a terminal it shows the frames read and the tasks found and observed.
// --debug-images writes, with the rest and as part of the same all-or-nothing batch, each task's
// pictures of what observation saw (pipeline::debug_image_files) under DIR/debug/; alone when a task
// was not observed.
#include <cstdio>
#include <iostream>
#include <nlohmann/json.hpp>

#include "engine/cli/command.hpp"
#include "engine/cli/terminal_progress.hpp"
#include "engine/geometry/angle.hpp"
#include "engine/geometry/pose.hpp"
#include "engine/observation/capture_observer.hpp"
#include "engine/pipeline/demonstration_writer.hpp"
#include "engine/pipeline/observe.hpp"
#include "engine/pipeline/plan.hpp"
#include "engine/pipeline/run.hpp"
#include "engine/planning/demonstration.hpp"
#include "engine/planning/planner.hpp"

namespace {

namespace fs = std::filesystem;
namespace ob = apo::observation;

struct ObserveOptions {
  apo::cli::CommonOptions common;
  std::string capture;
  std::string out;
  double noise_mm = 1.0;
  bool no_correction = false;
  double flying_pixel_gap_mm = 0.0;
  double noise_at_1m_mm = 0.0;
  bool debug_images = false;
};

// --why INSTANCE.SLOT of `apo observe`: the observed demonstration (the world models about to be written
// into `out`) is planned in memory as `apo plan` would plan the files, and its task frames, alive in this
// function's run, answer the names. Throws InputError for an unknown name, before anything is written.
void answer_why_observed(const ObserveOptions& o, const apo::pipeline::Model& model,
                         const apo::pipeline::ObservedCapture& observed, const fs::path& out) {
  apo::pipeline::Run run(model, true);
  apo::cli::stream_trace(o.common, run.trace());
  const apo::pipeline::PlannedDemonstration planned =
      apo::pipeline::plan(run, apo::pipeline::observed_demonstration(observed, out));
  const apo::planning::PlanResult& result = *planned.result;
  apo::cli::answer_why(o.common, run.state(),
                       result.found ? "" : "planning the observed tasks stopped: " + result.no_answer);
}

// A capture whose task was not observed: the sentence, and the observation's summary.
void print_not_observed(const ObserveOptions& o, const apo::pipeline::ObservedCapture& observed,
                        const fs::path& out) {
  const ob::CaptureObservation& c = *observed.observed;
  const ob::TaskObservation& observation = c.tasks.back().observation;
  if (o.common.json) {
    std::cout << nlohmann::json{{"observed", false},
                                {"task", c.failed_task + 1},
                                {"status", ob::status_name(c.status)},
                                {"reason", observed.no_answer},
                                {"summary", observation.summary}}
                     .dump(2)
              << "\n";
  } else {
    const std::string written = o.debug_images ? "no demonstration written, the debug images are in " +
                                                     (out / "debug").generic_string()
                                               : "nothing written";
    std::cout << observed.no_answer << "; " << written << ".\n  " << observation.summary << "\n";
  }
}

// Each observed task as the JSON report prints it.
nlohmann::json task_report(const apo::pipeline::ObservedCapture& observed) {
  nlohmann::json report = nlohmann::json::array();
  const std::vector<ob::ObservedTask>& tasks = observed.observed->tasks;
  for (std::size_t k = 0; k < tasks.size(); ++k) {
    const ob::ObservedTask& task = tasks[k];
    const Eigen::Vector3d p_W = task.X_WB.translation();
    const Eigen::Vector3d rpy = apo::geometry::rpy_degrees_of(task.X_WB.linear());
    const double correction_rad =
        Eigen::AngleAxisd(task.X_WB_fit.linear().transpose() * task.X_WB.linear()).angle();
    report.push_back(
        {{"task", k + 1},
         {"first", observed.segments[k].first},
         {"last", observed.segments[k].last},
         {"object", task.object},
         {"position", {p_W.x(), p_W.y(), p_W.z()}},
         {"rpy", {rpy.x(), rpy.y(), rpy.z()}},
         {"symmetries", task.symmetries},
         {"corrected", task.corrected},
         {"contacts", task.contacts},
         {"constrained_dof", task.constrained_dof},
         {"widened", task.widened},
         {"correction_mm", (task.X_WB.translation() - task.X_WB_fit.translation()).norm() * 1000.0},
         {"correction_deg", apo::geometry::degrees(correction_rad)},
         {"summary", task.observation.summary}});
  }
  return report;
}

// Part II's correction of one task's fitted pose, as the trace of what the contacts changed.
std::string correction_line(const nlohmann::json& task) {
  char line[200];
  if (task["corrected"].get<bool>()) {
    std::snprintf(line, sizeof line,
                  "  Part II: %s corrected from %d contact pair(s)%s, %d DOF constrained, moved %.2f mm and "
                  "%.2f deg\n",
                  task["object"].get<std::string>().c_str(), task["contacts"].get<int>(),
                  task["widened"].get<bool>() ? " found within the fit's uncertainty" : "",
                  task["constrained_dof"].get<int>(), task["correction_mm"].get<double>(),
                  task["correction_deg"].get<double>());
  } else {
    std::snprintf(line, sizeof line, "  Part II: %s not corrected (%d contact pair(s) found)\n",
                  task["object"].get<std::string>().c_str(), task["contacts"].get<int>());
  }
  return line;
}

void print_report(const ObserveOptions& o, const apo::pipeline::ObservedCapture& observed,
                  const fs::path& demonstration) {
  const nlohmann::json report = task_report(observed);
  if (o.common.json) {
    std::cout << nlohmann::json{{"observed", true},
                                {"demonstration", demonstration.generic_string()},
                                {"tasks", report}}
                     .dump(2)
              << "\n";
    return;
  }
  for (const auto& task : report) {
    std::cout << "task " << task["task"].get<int>() << " (frames " << task["first"].get<int>() << ".."
              << task["last"].get<int>() << "): " << task["summary"].get<std::string>() << "\n";
    if (!o.no_correction) std::cout << correction_line(task);
  }
  std::cout << "demonstration " << observed.capture.name << ": " << observed.observed->worlds.size()
            << " world models -> " << demonstration.generic_string() << "\n";
}

void run_observe(const ObserveOptions& o, apo::cli::Context& context) {
  const apo::pipeline::Model model = apo::cli::load_model(o.common);
  const fs::path out = o.out;
  // Frames read, tasks found and observed, on standard error when it is a terminal.
  apo::cli::TerminalProgress shown("apo observe");
  const apo::pipeline::ObservedCapture observed = apo::pipeline::observe(
      model, o.capture, out,
      {o.noise_mm / 1000.0, !o.no_correction, o.flying_pixel_gap_mm / 1000.0, o.noise_at_1m_mm / 1000.0},
      shown.progress());
  shown.finish();
  if (!observed.complete()) {
    // What observation saw is most wanted when it fails: the pictures, without a demonstration.
    if (o.debug_images) apo::pipeline::write_debug_images(observed, out);
    print_not_observed(o, observed, out);
    context.exit_code = apo::cli::kNoAnswer;
    return;
  }
  // --why, before anything is written.
  if (!o.common.why.empty()) answer_why_observed(o, model, observed, out);
  const fs::path demonstration =
      apo::pipeline::write_demonstration(observed, out,
                                         o.debug_images ? apo::pipeline::debug_image_files(observed, out)
                                                        : std::vector<std::pair<fs::path, std::string>>{});
  print_report(o, observed, demonstration);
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
  sub->add_option("--noise-at-1m", options->noise_at_1m_mm,
                  "the depth noise that grows with the square of the depth (structured light, stereo): its "
                  "standard deviation at 1 m, millimetres; the noise at depth z is then "
                  "sqrt(NOISE^2 + (MM z^2)^2) (default 0)")
      ->check(CLI::Range(0.0, 100.0));
  sub->add_option("--flying-pixels", options->flying_pixel_gap_mm,
                  "leave out flying pixels: those lying between the two sides of a depth edge deeper than "
                  "twice this many millimetres (or 12 noise deviations), farther than 3 noise deviations "
                  "(at least 2 mm) from both (default: kept)")
      ->check(CLI::Range(0.0, 1000.0));
  sub->add_flag("--no-correction", options->no_correction,
                "write the fitted poses as they are, without Part II's correction from the contacts");
  sub->add_flag("--debug-images", options->debug_images,
                "also write each task's changed-pixel mask, planar regions and fitted silhouette as PNGs "
                "under DIR/debug/");
  apo::cli::add_common_options(*sub, options->common);
  sub->callback([options, &context] { run_observe(*options, context); });
}

}  // namespace
APO_REGISTER_COMMAND(setup_observe);
