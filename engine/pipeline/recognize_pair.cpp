#include "engine/pipeline/recognize_pair.hpp"

#include "engine/demons/instantiation.hpp"
#include "engine/demons/task_environment.hpp"
#include "engine/pipeline/model.hpp"
#include "engine/pipeline/run.hpp"
#include "engine/recognition/task_recognition.hpp"
#include "engine/world/kb_models.hpp"
#include "engine/world/world_file.hpp"

namespace apo::pipeline {

namespace rec = apo::recognition;

RecognizedPair::RecognizedPair() = default;
RecognizedPair::RecognizedPair(RecognizedPair&&) noexcept = default;
RecognizedPair::~RecognizedPair() = default;

bool RecognizedPair::recognized() const {
  return recognition != nullptr && recognition->status == rec::RecognitionStatus::kRecognized;
}

std::string RecognizedPair::why_no_frames() const {
  if (task_frames.made) return "";
  if (!recognized()) return "no task: " + recognition->explanation;
  return "not instantiated: " + task_frames.no_answer;
}

namespace {

// The assembly task frames of a recognised path, instantiated in `run`.
TaskFrames instantiate(Run& run, const rec::Recognition& r, const world::World& pre,
                       const world::World& post) {
  TaskFrames out;
  if (r.status != rec::RecognitionStatus::kRecognized) return out;
  demons::ObservedTask task = demons::observed_task(r, pre, post, nullptr);
  if (task.status != demons::ObservedStatus::kFound) {
    out.no_answer = task.explanation;
    return out;
  }
  demons::TaskEnvironment& env = run.environment_for(std::move(task));
  env.pre_file = pre.file.filename().string();
  env.post_file = post.file.filename().string();
  frames::WorkingState& state = run.state();
  const demons::InstantiationResult made = demons::instantiate_assembly(state, env);
  state.set_environment({});
  if (!made.found) {
    out.no_answer = made.no_answer;
    return out;
  }
  out.made = true;
  out.instances = made.tasks;
  for (frames::InstanceId id : made.tasks) {
    frames::Value slots = frames::Value::object();
    for (const std::string& slot : demons::fillable_slots(state.frame(id))) slots[slot] = state.get(id, slot);
    out.json.push_back(
        {{"instance", state.name(id)}, {"task-model", state.frame(id).name()}, {"slots", slots}});
  }
  return out;
}

}  // namespace

RecognizedPair recognize_pair(Run& run, const std::filesystem::path& pre, const std::filesystem::path& post) {
  const Model& model = run.model();
  const world::ModelResolver resolver = world::kb_model_resolver(model.kb());
  RecognizedPair out;
  out.pre = std::make_unique<const world::World>(world::load_world(pre, resolver, model.cache()));
  out.post = std::make_unique<const world::World>(world::load_world(post, resolver, model.cache()));
  const rec::RecognitionOptions options = rec::RecognitionOptions::from_parameters(model.parameters());
  out.recognition =
      std::make_unique<const rec::Recognition>(rec::recognize(*out.pre, *out.post, model.graph(), options));
  for (const std::string& note : out.recognition->notes) run.state().record_input("recognition: " + note);
  out.task_frames = instantiate(run, *out.recognition, *out.pre, *out.post);
  return out;
}

}  // namespace apo::pipeline
