#include "engine/pipeline/run.hpp"

#include <utility>

#include "engine/demons/task_environment.hpp"
#include "engine/pipeline/model.hpp"

namespace apo::pipeline {

Run::Run(const Model& model, bool trace)
    : model_(&model), state_(std::make_unique<frames::WorkingState>(model.kb(), model.demons(), trace)) {}

Run::~Run() = default;

demons::TaskEnvironment& Run::environment_for(demons::ObservedTask task) {
  tasks_.push_back(std::make_unique<demons::ObservedTask>(std::move(task)));
  environments_.push_back(std::make_unique<demons::TaskEnvironment>());
  demons::TaskEnvironment& env = *environments_.back();
  env.task = tasks_.back().get();
  env.parameters = &model_->parameters();
  return env;
}

}  // namespace apo::pipeline
