#include "engine/pipeline/model.hpp"

#include <optional>
#include <utility>

#include "engine/core/input_error.hpp"

#include "engine/demons/assembly_demons.hpp"
#include "engine/frames/knowledge_base.hpp"
#include "engine/recognition/parameters.hpp"
#include "engine/recognition/procedure_graph.hpp"
#include "engine/world/model_cache.hpp"

namespace apo::pipeline {

struct Model::Parts {
  Parts(frames::KnowledgeBase kb_, frames::DemonRegistry demons_)
      : kb(std::move(kb_)),
        demons(std::move(demons_)),
        parameters(recognition::Parameters::from_knowledge_base(kb)) {
    try {
      graph.emplace(recognition::ProcedureGraph::from_knowledge_base(kb));
    } catch (const InputError& e) {
      graph_error.emplace(e);
    }
  }
  const frames::KnowledgeBase kb;
  const frames::DemonRegistry demons;
  const recognition::Parameters parameters;
  // The graph, or why the knowledge base has none (rethrown by graph()): a command that needs no task
  // models (`apo contacts` of a small knowledge base of object models) still loads.
  std::optional<const recognition::ProcedureGraph> graph;
  std::optional<const InputError> graph_error;
  mutable world::ModelCache cache;
};

Model Model::load(const std::filesystem::path& kb_dir, std::vector<frames::Demon> extra_demons) {
  return from_knowledge_base(frames::KnowledgeBase::load(kb_dir), std::move(extra_demons));
}

Model Model::from_knowledge_base(frames::KnowledgeBase kb, std::vector<frames::Demon> extra_demons) {
  frames::DemonRegistry demons = demons::standard_demons();
  for (frames::Demon& demon : extra_demons) demons.add(std::move(demon));
  return Model(std::make_unique<Parts>(std::move(kb), std::move(demons)));
}

Model::Model(std::unique_ptr<Parts> parts) : parts_(std::move(parts)) {}
Model::Model(Model&&) noexcept = default;
Model& Model::operator=(Model&&) noexcept = default;
Model::~Model() = default;

const frames::KnowledgeBase& Model::kb() const { return parts_->kb; }
const frames::DemonRegistry& Model::demons() const { return parts_->demons; }
const recognition::Parameters& Model::parameters() const { return parts_->parameters; }
const recognition::ProcedureGraph& Model::graph() const {
  if (parts_->graph_error) throw *parts_->graph_error;
  return *parts_->graph;
}
world::ModelCache& Model::cache() const { return parts_->cache; }

}  // namespace apo::pipeline
