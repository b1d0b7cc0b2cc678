// Planning a demonstration, as `apo plan` does: the demonstration file and its world models loaded with
// the model's resolver and mesh cache, then planned in the run's working state with the model's
// parameters and procedure graph (engine/planning/planner.hpp).
#pragma once

#include <filesystem>
#include <memory>

namespace apo::planning {
struct Demonstration;
struct PlanResult;
}  // namespace apo::planning

namespace apo::pipeline {

class Run;

/// A demonstration and its plan (which refers to it).
struct PlannedDemonstration {
  PlannedDemonstration();
  PlannedDemonstration(PlannedDemonstration&&) noexcept;
  ~PlannedDemonstration();
  std::unique_ptr<const planning::Demonstration> demonstration;
  std::unique_ptr<const planning::PlanResult> result;
};

/// Loads demonstration file `file` and plans it in `run`. Throws apo::InputError for bad input; a
/// transition without an answer is a status of the result.
PlannedDemonstration plan(Run& run, const std::filesystem::path& file);

/// Plans `demonstration`, already in memory (an observed one), in `run`.
PlannedDemonstration plan(Run& run, planning::Demonstration demonstration);

}  // namespace apo::pipeline
