// Fuzzes the demonstration reader: the input is a demonstration file in a scratch folder that links to the
// world files of the shipped example `corner`, so that the seeds' relative world paths resolve.
#include <filesystem>

#include "engine/frames/knowledge_base.hpp"
#include "engine/planning/demonstration.hpp"
#include "engine/world/model_cache.hpp"
#include "fuzz/fuzz_support.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  namespace fs = std::filesystem;
  static const auto kb = apo::frames::KnowledgeBase::load(APO_SOURCE_DIR "/kb");
  static apo::world::ModelCache cache;
  static const bool linked = [] {
    for (const auto& entry : fs::directory_iterator(APO_SOURCE_DIR "/examples/corner")) {
      const fs::path link = apo::fuzz::scratch_folder() / entry.path().filename();
      std::error_code ignored;
      if (entry.path().extension() == ".yaml") fs::create_symlink(fs::absolute(entry.path()), link, ignored);
    }
    return true;
  }();
  (void)linked;
  const fs::path file = apo::fuzz::write_scratch("fuzz-demonstration.yaml", apo::fuzz::text(data, size));
  apo::fuzz::expect_only_input_errors([&] { apo::planning::load_demonstration(file, kb, cache); });
  return 0;
}
