#include "engine/pipeline/plan.hpp"

#include <utility>

#include "engine/pipeline/model.hpp"
#include "engine/pipeline/run.hpp"
#include "engine/planning/demonstration.hpp"
#include "engine/planning/planner.hpp"

namespace apo::pipeline {

PlannedDemonstration::PlannedDemonstration() = default;
PlannedDemonstration::PlannedDemonstration(PlannedDemonstration&&) noexcept = default;
PlannedDemonstration::~PlannedDemonstration() = default;

PlannedDemonstration plan(Run& run, const std::filesystem::path& file) {
  return plan(run, planning::load_demonstration(file, run.model().kb(), run.model().cache()));
}

PlannedDemonstration plan(Run& run, planning::Demonstration demonstration) {
  PlannedDemonstration out;
  // On the heap before planning: the plan's observed tasks point into it.
  out.demonstration = std::make_unique<const planning::Demonstration>(std::move(demonstration));
  out.result = std::make_unique<const planning::PlanResult>(planning::plan_demonstration(
      *out.demonstration, run.state(), run.model().parameters(), run.model().graph()));
  return out;
}

}  // namespace apo::pipeline
