// Fuzzes the frame loader: one frame file's text, loaded as a knowledge base (parse, link, C3, limits).
#include "engine/frames/knowledge_base.hpp"
#include "fuzz/fuzz_support.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  apo::fuzz::expect_only_input_errors(
      [&] { apo::frames::KnowledgeBase::from_text(apo::fuzz::text(data, size), "fuzz.yaml"); });
  return 0;
}
