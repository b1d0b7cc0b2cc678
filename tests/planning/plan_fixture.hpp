// Shared by the planning tests: the model of the shipped knowledge base (pipeline::Model: its demon
// registry, parameters and procedure graph), and planning an example demonstration of examples/.
#pragma once

#include <memory>
#include <string>

#include "engine/demons/parameters.hpp"
#include "engine/frames/knowledge_base.hpp"
#include "engine/frames/working_state.hpp"
#include "engine/pipeline/model.hpp"
#include "engine/planning/demonstration.hpp"
#include "engine/planning/planner.hpp"
#include "engine/recognition/procedure_graph.hpp"

namespace apo::planning::testing {

struct Shipped {
  pipeline::Model model = pipeline::Model::load(std::string(APO_SOURCE_DIR) + "/kb");
  const frames::KnowledgeBase& kb = model.kb();
  const demons::PlanningParameters& parameters = model.parameters();
  const recognition::ProcedureGraph& graph = model.graph();
  world::ModelCache& cache = model.cache();

  static Shipped& get() {
    static Shipped shipped;
    return shipped;
  }
  Demonstration example(const std::string& name) {
    return load_demonstration(std::string(APO_SOURCE_DIR) + "/examples/" + name + "/demonstration.yaml", kb,
                              cache);
  }
};

/// A demonstration planned, with its working state (trace on).
struct Planned {
  Demonstration demonstration;
  std::unique_ptr<frames::WorkingState> state;
  PlanResult result;
};

inline Planned plan_example(const std::string& name) {
  Shipped& s = Shipped::get();
  Planned p{s.example(name), std::make_unique<frames::WorkingState>(s.kb, s.model.demons(), true), {}};
  p.result = plan_demonstration(p.demonstration, *p.state, s.parameters, s.graph);
  return p;
}

}  // namespace apo::planning::testing
