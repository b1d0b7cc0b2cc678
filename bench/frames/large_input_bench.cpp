// How loading grows with the size of a hostile but valid knowledge base: one frame of N slots, and an
// is-a chain of N frames (refused past the is-a depth limit); and how `apo kb check` grows with N slots
// that no frame declares, each needing a "did you mean" search over the frame's typed slots. Each is measured beside the parse of the
// same text into unlinked frames, so that the ratio (load / parse) and Google Benchmark's fitted
// complexity show whether the load stays near-linear. Before issue 14's fixes, the duplicate slot check
// was quadratic (2x10^4 slots took 1.6 s) and linearising a 3,000-frame chain took 3 s.
//
//   build/bench/frames/frames_large_input_bench
#include <benchmark/benchmark.h>

#include <string>
#include <vector>

#include "engine/frames/demon_registry.hpp"
#include "engine/frames/frame_loader.hpp"
#include "engine/frames/knowledge_base.hpp"
#include "engine/frames/validation.hpp"

namespace apo::frames {
namespace {

std::string frame_of_slots(std::int64_t n) {
  std::string yaml = "frame: f\nslots:\n";
  for (std::int64_t i = 0; i < n; ++i) yaml += "  s" + std::to_string(i) + ": " + std::to_string(i) + "\n";
  return yaml;
}

// "frame: f0", then "frame: fK / is-a: fK-1": the last frame ends a chain of n frames.
std::string is_a_chain(std::int64_t n) {
  std::string yaml = "frame: f0\n";
  for (std::int64_t k = 1; k < n; ++k) {
    yaml += "---\nframe: f" + std::to_string(k) + "\nis-a: f" + std::to_string(k - 1) + "\n";
  }
  return yaml;
}

void parse_only(benchmark::State& st, const std::string& yaml) {
  for (auto _ : st) {
    std::vector<Diagnostic> d;
    benchmark::DoNotOptimize(detail::parse_frames(yaml, "kb/x.yaml", d).size());
  }
  st.SetComplexityN(st.range(0));
}

void load(benchmark::State& st, const std::string& yaml) {
  for (auto _ : st) {
    std::vector<Diagnostic> d;
    benchmark::DoNotOptimize(KnowledgeBase::from_texts({{"kb/x.yaml", yaml}}, d).size());
  }
  st.SetComplexityN(st.range(0));
}

// A parent declaring 100 typed slots, and a frame of N slots that none declares.
std::string undeclared_slots(std::int64_t n) {
  std::string yaml = "frame: p\nslots:\n";
  for (int i = 0; i < 100; ++i) yaml += "  slot-" + std::to_string(i) + ": {type: number, doc: d}\n";
  yaml += "---\nframe: f\nis-a: p\nslots:\n";
  for (std::int64_t i = 0; i < n; ++i) yaml += "  s" + std::to_string(i) + ": 1\n";
  return yaml;
}

void BM_CheckFrameOfNUndeclaredSlots(benchmark::State& st) {
  std::vector<Diagnostic> d;
  const KnowledgeBase kb = KnowledgeBase::from_texts({{"kb/x.yaml", undeclared_slots(st.range(0))}}, d);
  const DemonRegistry demons;
  for (auto _ : st) {
    const auto found = check(kb, demons);
    if (found.size() < static_cast<std::size_t>(st.range(0))) st.SkipWithError("a slot went unreported");
  }
  st.SetComplexityN(st.range(0));
}

void BM_ParseFrameOfNSlots(benchmark::State& st) { parse_only(st, frame_of_slots(st.range(0))); }
void BM_LoadFrameOfNSlots(benchmark::State& st) { load(st, frame_of_slots(st.range(0))); }
void BM_ParseIsAChainOfN(benchmark::State& st) { parse_only(st, is_a_chain(st.range(0))); }
void BM_LoadIsAChainOfN(benchmark::State& st) { load(st, is_a_chain(st.range(0))); }

// Sizes 1k to 64k by fours; an is-a chain from 250 to 4,000 frames, past the is-a depth limit (1,000),
// where the load measures the refusal.
void by_fours(benchmark::internal::Benchmark* b) {
  b->RangeMultiplier(4)->Range(1 << 10, 1 << 16)->Complexity()->Unit(benchmark::kMillisecond);
}
void chain_lengths(benchmark::internal::Benchmark* b) {
  for (const int n : {250, 500, 1000, 2000, 4000}) b->Arg(n);
  b->Complexity()->Unit(benchmark::kMillisecond);
}
BENCHMARK(BM_ParseFrameOfNSlots)->Apply(by_fours);
BENCHMARK(BM_LoadFrameOfNSlots)->Apply(by_fours);
BENCHMARK(BM_CheckFrameOfNUndeclaredSlots)->Apply(by_fours);
BENCHMARK(BM_ParseIsAChainOfN)->Apply(chain_lengths);
BENCHMARK(BM_LoadIsAChainOfN)->Apply(chain_lengths);

}  // namespace
}  // namespace apo::frames

BENCHMARK_MAIN();
