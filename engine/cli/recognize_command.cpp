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
#include <cmath>
#include <iomanip>
#include <iostream>
#include <memory>
#include <nlohmann/json.hpp>
#include <sstream>

#include "engine/cli/command.hpp"
#include "engine/cli/standard_demons.hpp"
#include "engine/demons/instantiation.hpp"
#include "engine/demons/pose_value.hpp"
#include "engine/demons/task_environment.hpp"
#include "engine/frames/knowledge_base.hpp"
#include "engine/frames/working_state.hpp"
#include "engine/geometry/pose.hpp"
#include "engine/recognition/procedure_graph.hpp"
#include "engine/recognition/task_recognition.hpp"
#include "engine/world/kb_models.hpp"
#include "engine/world/world_file.hpp"

namespace {

using nlohmann::json;
namespace rec = apo::recognition;

struct RecognizeOptions {
  apo::cli::CommonOptions common;
  std::string pre;
  std::string post;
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

// The task frames instantiated for a recognised path.
struct Instances {
  bool made = false;            ///< False when there is no path, or instantiation found no answer.
  std::string no_answer;        ///< Why not, when there was a path.
  json frames = json::array();  ///< {instance, task-model, slots} in assembly order.
};

Instances instantiate(const rec::Recognition& r, const apo::world::World& pre, const apo::world::World& post,
                      apo::frames::WorkingState& state, const apo::demons::PlanningParameters& parameters) {
  Instances out;
  if (r.status != rec::RecognitionStatus::kRecognized) return out;
  const apo::demons::ObservedTask task = apo::demons::observed_task(r, pre, post, nullptr);
  if (task.status != apo::demons::ObservedStatus::kFound) {
    out.no_answer = task.explanation;
    return out;
  }
  apo::demons::TaskEnvironment env;
  env.task = &task;
  env.parameters = &parameters;
  env.pre_file = pre.file.filename().string();
  env.post_file = post.file.filename().string();
  const apo::demons::InstantiationResult made = apo::demons::instantiate_assembly(state, env);
  state.set_environment({});
  if (!made.found) {
    out.no_answer = made.no_answer;
    return out;
  }
  out.made = true;
  for (apo::frames::InstanceId id : made.tasks) {
    json slots = json::object();
    for (const std::string& slot : apo::demons::fillable_slots(state.frame(id)))
      slots[slot] = state.get(id, slot);
    out.frames.push_back(
        {{"instance", state.name(id)}, {"task-model", state.frame(id).name()}, {"slots", slots}});
  }
  return out;
}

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
    out["pose"] = pose_json(r.X_WO_post);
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
                    {"goal-configuration", pose_json(task.X_WO_goal)},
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
  out["instances"] = instances.frames;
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
                << vector_text(task.X_WO_goal.translation()) << ", rpy "
                << vector_text(apo::geometry::rpy_degrees_of(task.X_WO_goal.rotation()))
                << " deg, approach along -" << vector_text(task.d_W) << "\n";
      // Why this task model, where several cover the transition (k is already the next task's number).
      const auto& choice = r.choices.at(static_cast<std::size_t>(k - 2));
      if (!choice.rejected.empty()) std::cout << "     chosen: " << choice.why << "\n";
      for (const auto& other : choice.rejected)
        std::cout << "     not " << other.task_model << ": " << other.reason << "\n";
    }
    if (instances.made) {
      std::cout << "task frames:\n";
      for (const json& frame : instances.frames) {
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

// Why the run made fewer instances than a recognised path would have, for --why's list of instances.
std::string why_context(const rec::Recognition& r, const Instances& instances) {
  if (r.status != rec::RecognitionStatus::kRecognized) return "no task: " + r.explanation;
  return "not instantiated: " + instances.no_answer;
}

void run_recognize(const RecognizeOptions& options, apo::cli::Context& context) {
  // The knowledge base, its procedure graph and tolerances, then the two world models.
  const apo::frames::KnowledgeBase kb =
      apo::frames::KnowledgeBase::load(apo::cli::resolve_kb_dir(options.common));
  const rec::ProcedureGraph graph = rec::ProcedureGraph::from_knowledge_base(kb);
  // One reading of the parameters frame for recognition and the task frames alike.
  const rec::Parameters parameters = rec::Parameters::from_knowledge_base(kb);
  const rec::RecognitionOptions recognition_options = rec::RecognitionOptions::from_parameters(parameters);
  apo::world::ModelCache cache;
  const apo::world::ModelResolver resolver = apo::world::kb_model_resolver(kb);
  const apo::world::World pre = apo::world::load_world(options.pre, resolver, cache);
  const apo::world::World post = apo::world::load_world(options.post, resolver, cache);

  // The run's working state, its trace streamed to standard error as it happens.
  apo::frames::WorkingState state(kb, apo::cli::standard_demons(), apo::cli::records_trace(options.common));
  apo::cli::stream_trace(options.common, state.trace());

  // Recognition, its reasoning into the trace, and the path's task frames instantiated.
  const rec::Recognition result = rec::recognize(pre, post, graph, recognition_options);
  for (const std::string& note : result.notes) state.record_input("recognition: " + note);
  const Instances instances = instantiate(result, pre, post, state, parameters);
  apo::cli::answer_why(options.common, state, instances.made ? "" : why_context(result, instances));

  // Printed.
  if (options.common.json) {
    std::cout << result_json(result, instances).dump(2) << "\n";
  } else {
    print_text(result, instances);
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
  apo::cli::add_common_options(*sub, options->common);
  sub->callback([options, &context] { run_recognize(*options, context); });
}

APO_REGISTER_COMMAND(setup_recognize);

}  // namespace
