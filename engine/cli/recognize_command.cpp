// `apo recognize PRE POST [--json] [--trace]`: the task recognition module on two world models (section IV
// of the paper): the manipulated object, its relations before and after, and the path of task models
// (assembly order) that the disassembly sweep of the post world picks, with the configuration where each
// task's end relation holds, and the path's task frames instantiated by the demons (as `apo plan` makes
// them, through the same recognize(); without a warehouse there is no detach or transport, and grasps are
// checked at the goals only). Exit 0 when a path is found; 1, with a sentence, when the input is sound but
// there is no answer (nothing or several objects changed, a disassembly, interpenetrating objects, a
// transition no task model achieves); 2 for bad input. Where several task models cover a task's
// transition, it says which was chosen and why each other was not (`choices` in the JSON, one entry per
// task: chosen, why, rejected [{task-model, reason}]). --trace streams the reasoning and every demon
// firing to standard error as it happens.
#include <algorithm>
#include <cmath>
#include <iomanip>
#include <iostream>
#include <memory>
#include <nlohmann/json.hpp>
#include <sstream>

#include "engine/cli/command.hpp"
#include "engine/demons/pose_value.hpp"
#include "engine/geometry/pose.hpp"
#include "engine/pipeline/model.hpp"
#include "engine/pipeline/output_files.hpp"
#include "engine/pipeline/recognize_pair.hpp"
#include "engine/pipeline/run.hpp"
#include "engine/recognition/task_recognition.hpp"
#include "engine/view/gaussian_sphere.hpp"
#include "engine/view/procedure_graph_svg.hpp"

namespace {

using nlohmann::json;
namespace rec = apo::recognition;

struct RecognizeOptions {
  apo::cli::CommonOptions common;
  std::string pre;
  std::string post;
  std::string svg;  // --svg FILE
};

// Numbers rounded to 1e-9 (no -0) as programs are, so that outputs compare exactly across machines.
double tidy(double x) { return apo::demons::rounded(x); }

json vector_json(const Eigen::Vector3d& v) { return json::array({tidy(v.x()), tidy(v.y()), tidy(v.z())}); }

json pose_json(const Eigen::Isometry3d& X) {
  return {{"position", vector_json(X.translation())},
          {"rpy", vector_json(apo::geometry::rpy_degrees_of(X.rotation()))}};
}

std::string letter(apo::geometry::Relation relation) {
  return std::string(1, apo::geometry::relation_letter(relation));
}

std::string vector_text(const Eigen::Vector3d& v) {
  std::ostringstream s;
  s << "(" << tidy(v.x()) << ", " << tidy(v.y()) << ", " << tidy(v.z()) << ")";
  return s.str();
}

using Instances = apo::pipeline::TaskFrames;

json result_json(const rec::Recognition& r, const Instances& instances) {
  json out;
  out["status"] = rec::status_name(r.status);
  out["explanation"] = r.explanation;
  const bool found = r.manipulated.status == rec::ManipulatedStatus::kFound;
  out["manipulated"] = found ? json(r.manipulated.name) : json(nullptr);
  if (found) out["appeared"] = r.manipulated.appeared;
  out["before"] = found ? json(letter(r.before)) : json(nullptr);
  const bool has_after = found && r.status != rec::RecognitionStatus::kInterpenetrating;
  out["after"] = has_after ? json(letter(r.after)) : json(nullptr);
  if (has_after) {
    const auto& dof = r.after_classification.dof;
    out["dof"] = {
        {"maintaining", dof.maintaining}, {"detaching", dof.detaching}, {"constraining", dof.constraining}};
    json contacts = json::array();
    for (const auto& pair : r.contacts_after) {
      contacts.push_back({{"with", r.contact_with[static_cast<std::size_t>(pair.environment)]},
                          {"object_face", pair.face_manipulated},
                          {"with_face", pair.face_environment},
                          {"normal", vector_json(pair.n_W)},
                          {"area", tidy(pair.area)}});
    }
    out["contacts"] = contacts;
    out["pose"] = pose_json(r.X_WB_post);
  }
  json tasks = json::array(), path = json::array();
  for (const auto& task : r.tasks) {
    tasks.push_back(task.task_model);
    json directions = json::array();
    for (const auto& d : task.contact_directions_W) directions.push_back(vector_json(d.normalized()));
    path.push_back({{"task-model", task.task_model},
                    {"start-relation", letter(task.start)},
                    {"end-relation", letter(task.end)},
                    {"action", task.action},
                    {"goal-configuration", pose_json(task.X_WB_goal)},
                    {"approach-direction", vector_json(task.d_W)},
                    {"sweep-distance", tidy(task.distance)},
                    {"contact-directions", directions},
                    {"reason", task.reason}});
  }
  out["tasks"] = tasks;
  out["path"] = path;
  // Per task, the task model chosen among those of its transition and why each other one was not.
  json choices = json::array();
  for (const auto& choice : r.choices) {
    json rejected = json::array();
    for (const auto& other : choice.rejected)
      rejected.push_back({{"task-model", other.task_model}, {"reason", other.reason}});
    choices.push_back({{"chosen", choice.chosen->task_model}, {"why", choice.why}, {"rejected", rejected}});
  }
  out["choices"] = choices;
  out["instances"] = instances.json;
  if (r.status == rec::RecognitionStatus::kRecognized && !instances.made)
    out["instantiation"] = instances.no_answer;
  if (r.status != rec::RecognitionStatus::kRecognized) out["reason"] = r.explanation;
  return out;
}

// A slot value on one line, numbers as JSON prints them.
std::string slot_text(const apo::frames::Value& v) { return v.dump(); }

void print_text(const rec::Recognition& r, const Instances& instances) {
  if (r.manipulated.status == rec::ManipulatedStatus::kFound) {
    std::cout << "manipulated: " << r.manipulated.name
              << (r.manipulated.appeared ? " (appeared)" : " (moved)") << "\n";
    if (r.status != rec::RecognitionStatus::kInterpenetrating) {
      std::cout << "relation: " << letter(r.before) << " before, " << letter(r.after) << " after ("
                << r.contacts_after.size() << " contact face pairs)\n";
    }
  }
  if (r.status == rec::RecognitionStatus::kRecognized) {
    std::string names;
    for (const auto& task : r.tasks) names += (names.empty() ? "" : ", ") + task.task_model;
    std::cout << "path: " << names << "\n";
    int k = 1;
    for (const auto& task : r.tasks) {
      std::cout << "  " << k++ << ". " << task.task_model << " (" << task.action << "): goal at "
                << vector_text(task.X_WB_goal.translation()) << ", rpy "
                << vector_text(apo::geometry::rpy_degrees_of(task.X_WB_goal.rotation()))
                << " deg, approach along -" << vector_text(task.d_W) << "\n";
      // Why this task model, where several cover the transition (k is already the next task's number).
      const auto& choice = r.choices.at(static_cast<std::size_t>(k - 2));
      if (!choice.rejected.empty()) std::cout << "     chosen: " << choice.why << "\n";
      for (const auto& other : choice.rejected)
        std::cout << "     not " << other.task_model << ": " << other.reason << "\n";
    }
    if (instances.made) {
      std::cout << "task frames:\n";
      for (const json& frame : instances.json) {
        std::cout << "  " << frame["instance"].get<std::string>() << "\n";
        for (const auto& [slot, value] : frame["slots"].items())
          std::cout << "    " << slot << ": " << slot_text(value) << "\n";
      }
    } else {
      std::cout << "task frames: not instantiated: " << instances.no_answer << "\n";
    }
  } else {
    std::cout << "no task: " << r.explanation << "\n";
  }
}

// The picture of a recognition: the Gaussian spheres of the manipulated object's relation before (when it
// is not S) and after, side by side, and below them the procedure graph with the recognised path
// highlighted. What is unknown (no manipulated object, interpenetration) is left out of it.
std::string recognition_svg(const rec::Recognition& r, const apo::recognition::ProcedureGraph& graph) {
  namespace view = apo::view;
  std::string body;
  double x = 0.0;
  const bool found = r.manipulated.status == rec::ManipulatedStatus::kFound;
  if (found && r.before != apo::geometry::Relation::S) {
    body += view::gaussian_sphere_group(r.before_classification, r.manipulated.name + " before", {x, 0.0});
    x += view::kSphereWidth;
  }
  if (found && r.status != rec::RecognitionStatus::kInterpenetrating) {
    body += view::gaussian_sphere_group(r.after_classification, r.manipulated.name + " after", {x, 0.0});
    x += view::kSphereWidth;
  }
  std::vector<std::string> path;
  for (const auto& task : r.tasks) path.push_back(task.task_model);
  const double top = x > 0.0 ? view::kSphereHeight : 0.0;
  double width = 0.0, height = 0.0;
  body += view::procedure_graph_element(view::graph_arcs(graph, path), 0.0, top, width, height);
  return view::svg_document(std::max(x, width), top + height, body);
}

void run_recognize(const RecognizeOptions& options, apo::cli::Context& context) {
  const apo::pipeline::Model model = apo::cli::load_model(options.common);
  // The run's working state, its trace streamed to standard error as it happens.
  apo::pipeline::Run run(model, apo::cli::records_trace(options.common));
  apo::cli::stream_trace(options.common, run.trace());
  // Recognition, its reasoning into the trace, and the path's task frames instantiated.
  const apo::pipeline::RecognizedPair pair = apo::pipeline::recognize_pair(run, options.pre, options.post);
  const rec::Recognition& result = *pair.recognition;
  apo::cli::answer_why(options.common, run.state(), pair.why_no_frames());
  // The picture, before anything is printed: a path that cannot be written exits 2 with nothing else.
  if (!options.svg.empty()) {
    apo::pipeline::write_files_atomically({{options.svg, recognition_svg(result, model.graph())}},
                                          {options.pre, options.post});
  }

  // Printed.
  if (options.common.json) {
    std::cout << apo::cli::json_text(result_json(result, pair.task_frames), 2, {options.pre, options.post})
              << "\n";
  } else {
    print_text(result, pair.task_frames);
  }
  if (result.status != rec::RecognitionStatus::kRecognized) {
    if (options.common.json) std::cerr << result.explanation << "\n";
    context.exit_code = apo::cli::kNoAnswer;
  }
}

void setup_recognize(CLI::App& apo, apo::cli::Context& context) {
  auto options = std::make_shared<RecognizeOptions>();
  auto* sub = apo.add_subcommand("recognize",
                                 "the task between two world models: manipulated object, relations before "
                                 "and after, path of task models");
  sub->add_option("pre", options->pre, "the world model before the task (YAML)")->required();
  sub->add_option("post", options->post, "the world model after the task (YAML)")->required();
  sub->add_option("--svg", options->svg,
                  "also write the picture as SVG to this file: the Gaussian spheres of the relation before "
                  "(unless S) and after, and the procedure graph with the recognised path highlighted");
  apo::cli::add_common_options(*sub, options->common);
  sub->callback([options, &context] { run_recognize(*options, context); });
}

APO_REGISTER_COMMAND(setup_recognize);

}  // namespace
