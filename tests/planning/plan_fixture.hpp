// Shared by the planning tests: the shipped knowledge base, the command's demon registry, and planning
// an example demonstration of examples/.
#pragma once

#include <memory>
#include <string>

#include "engine/cli/standard_demons.hpp"
#include "engine/demons/parameters.hpp"
#include "engine/frames/knowledge_base.hpp"
#include "engine/frames/working_state.hpp"
#include "engine/planning/demonstration.hpp"
#include "engine/planning/planner.hpp"
#include "engine/recognition/procedure_graph.hpp"

namespace apo::planning::testing {

struct Shipped {
  frames::KnowledgeBase kb = frames::KnowledgeBase::load(std::string(APO_SOURCE_DIR) + "/kb");
  demons::PlanningParameters parameters = recognition::Parameters::from_knowledge_base(kb);
  recognition::ProcedureGraph graph = recognition::ProcedureGraph::from_knowledge_base(kb);
  world::ModelCache cache;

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
  Planned p{s.example(name), std::make_unique<frames::WorkingState>(s.kb, cli::standard_demons(), true), {}};
  p.result = plan_demonstration(p.demonstration, *p.state, s.parameters, s.graph);
  return p;
}

}  // namespace apo::planning::testing
