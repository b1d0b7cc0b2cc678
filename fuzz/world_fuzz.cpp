// Fuzzes the world-model reader: the input is a world file placed in a shipped example's folder, so that
// the relative mesh paths and `model:` names of the seeds (examples/*/*.yaml) resolve through the shipped
// knowledge base and its meshes.
#include "engine/frames/knowledge_base.hpp"
#include "engine/world/kb_models.hpp"
#include "engine/world/model_cache.hpp"
#include "engine/world/world_file.hpp"
#include "fuzz/fuzz_support.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  static const auto kb = apo::frames::KnowledgeBase::load(APO_SOURCE_DIR "/kb");
  static const auto resolver = apo::world::kb_model_resolver(kb);
  static apo::world::ModelCache cache;  // Shared across inputs: a mesh is read once.
  apo::fuzz::expect_only_input_errors([&] {
    apo::world::parse_world(std::string(apo::fuzz::text(data, size)),
                            APO_SOURCE_DIR "/examples/corner/fuzz.yaml", resolver, cache);
  });
  return 0;
}
