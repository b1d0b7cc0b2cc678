// The fixed knowledge of every run of the `apo` command: the knowledge base, the demon registry, the one
// reading of frame `parameters`, the procedure graph, and the cache of the object meshes and the
// resolver of the objects that name a `model:`. Loaded once, const afterwards, and shared by any
// number of runs on any number of threads (the mesh cache is thread-safe; nothing else changes).
//
//   const pipeline::Model model = pipeline::Model::load(kb_dir);
//   pipeline::Run run(model, /*trace=*/true);                   // run.hpp: one run's working state
//   const pipeline::PlannedDemonstration planned = pipeline::plan(run, "demonstration.yaml");
//
// What a run reads from the user (worlds, demonstrations, captures) is not part of the model.
#pragma once

#include <filesystem>
#include <memory>
#include <vector>

#include "engine/frames/demon_registry.hpp"

namespace apo::frames {
class KnowledgeBase;
}
namespace apo::recognition {
struct Parameters;
class ProcedureGraph;
}  // namespace apo::recognition
namespace apo::world {
class ModelCache;
}

namespace apo::pipeline {

class Model {
 public:
  /// Loads the knowledge base of folder `kb_dir` and everything read from it. `extra_demons` are
  /// registered after the standard ones (demons::standard_demons), for a test's own demons. Throws
  /// apo::InputError for a bad knowledge base (its file:line:column), std::logic_error for an extra
  /// demon whose name is taken.
  static Model load(const std::filesystem::path& kb_dir, std::vector<frames::Demon> extra_demons = {});
  /// The same from a knowledge base already loaded.
  static Model from_knowledge_base(frames::KnowledgeBase kb, std::vector<frames::Demon> extra_demons = {});

  Model(Model&&) noexcept;
  Model& operator=(Model&&) noexcept;
  ~Model();

  const frames::KnowledgeBase& kb() const;
  const frames::DemonRegistry& demons() const;
  /// Frame `parameters` read once by its one reader (recognition::Parameters::from_knowledge_base).
  const recognition::Parameters& parameters() const;
  /// The procedure graph of the task models. Throws the apo::InputError that building it gave (no
  /// frame assembly-task-model, a bad task model): a knowledge base of object models alone still loads,
  /// for the commands that need no task models.
  const recognition::ProcedureGraph& graph() const;
  /// The meshes loaded so far; thread-safe, so a const Model may load more.
  world::ModelCache& cache() const;

 private:
  struct Parts;
  explicit Model(std::unique_ptr<Parts> parts);
  std::unique_ptr<Parts> parts_;  // Behind a pointer: the parts keep their addresses when a Model moves.
};

}  // namespace apo::pipeline
