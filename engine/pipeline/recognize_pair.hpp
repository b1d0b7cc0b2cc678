// Recognising a pair of world models (section IV of the paper), as `apo recognize` does: the two worlds
// loaded with the model's resolver and mesh cache, the task recognised with the model's parameters and
// procedure graph (its reasoning recorded in the run's trace), and the path's assembly task frames
// instantiated by the demons in the run's working state (no detach or transport: there is no warehouse).
#pragma once

#include <filesystem>
#include <memory>
#include <string>
#include <vector>

#include "engine/frames/value.hpp"
#include "engine/frames/working_state.hpp"

namespace apo::recognition {
struct Recognition;
}
namespace apo::world {
struct World;
}

namespace apo::pipeline {

class Run;

/// The task frames instantiated for a recognised path.
struct TaskFrames {
  bool made = false;      ///< False when there is no path, or instantiation found no answer.
  std::string no_answer;  ///< Why not, when there was a path.
  std::vector<frames::InstanceId> instances;    ///< In assembly order, alive in the run's working state.
  frames::Value json = frames::Value::array();  ///< {instance, task-model, slots} for each, in that order.
};

/// What recognition says about a pair of worlds.
struct RecognizedPair {
  RecognizedPair();
  RecognizedPair(RecognizedPair&&) noexcept;
  ~RecognizedPair();
  std::unique_ptr<const world::World> pre, post;
  std::unique_ptr<const recognition::Recognition> recognition;
  TaskFrames task_frames;
  /// Whether a path of task models was found (RecognitionStatus::kRecognized).
  bool recognized() const;
  /// Why the run made no task frames (empty when it made them), for --why's list of instances.
  std::string why_no_frames() const;
};

/// Recognises the task from world file `pre` to world file `post` in `run`. Throws apo::InputError for
/// bad input (a world, a demon given bad data); a pair without an answer is a status.
RecognizedPair recognize_pair(Run& run, const std::filesystem::path& pre, const std::filesystem::path& post);

}  // namespace apo::pipeline
