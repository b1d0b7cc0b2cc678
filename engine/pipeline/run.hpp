// One run over a Model: its working state (the instances the demons fill), its causal trace, and the
// task environments the demons read while they fill them. A run is used by one thread; any number of
// runs may share one Model.
#pragma once

#include <memory>
#include <vector>

#include "engine/frames/working_state.hpp"

namespace apo::demons {
struct ObservedTask;
struct TaskEnvironment;
}  // namespace apo::demons

namespace apo::pipeline {

class Model;

class Run {
 public:
  /// A run over `model`, which must outlive it. `trace` turns the recording of events on (--trace and
  /// --why need it).
  explicit Run(const Model& model, bool trace = false);
  ~Run();
  Run(const Run&) = delete;
  Run& operator=(const Run&) = delete;

  const Model& model() const { return *model_; }
  frames::WorkingState& state() { return *state_; }
  /// The trace of the working state: set its listener right after making the run to stream it.
  frames::Trace& trace() { return state_->trace(); }

  /// A task environment for `task` that lives as long as the run, so that the instances made with it
  /// can still be read afterwards (--why).
  demons::TaskEnvironment& environment_for(demons::ObservedTask task);

 private:
  const Model* model_;
  std::unique_ptr<frames::WorkingState> state_;
  std::vector<std::unique_ptr<demons::ObservedTask>> tasks_;
  std::vector<std::unique_ptr<demons::TaskEnvironment>> environments_;
};

}  // namespace apo::pipeline
