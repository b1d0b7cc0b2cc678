// Slot reads, instantiation with demons, and instance creation as the working state grows.
// Targets (issue 15): a read through five levels at most 0.05x CLIPS `send get-`; a 15-slot instance with
// ten demons fired at most 0.1x CLIPS, trace on (demons untimed) at most 1.3x trace off; instance creation
// at 1e6 held within 1.5x of at 1e3. bench/frames/compare_clips.sh prints the ratios; the BM_Anchor*
// benchmarks are in-process yardsticks of the same run (a string-keyed hash lookup, a std::deque append).
// Reads name their slot by id (KnowledgeBase::slot_id), as CLIPS names a message by a symbol interned
// when the program is read; the ...ByName variants pay for the string lookup on every read.
#include <benchmark/benchmark.h>

#include <deque>
#include <memory>
#include <string>
#include <unordered_map>
#include <vector>

#include "bench/frames/bench_kb.hpp"
#include "engine/frames/working_state.hpp"

namespace apo::frames {
namespace {

const KnowledgeBase& kb() {
  static const KnowledgeBase k = KnowledgeBase::from_text(bench::hierarchy_yaml(), "bench.yaml");
  return k;
}
const DemonRegistry& demons() {
  static const DemonRegistry r = bench::bench_demons();
  return r;
}

// Reading s7 of an l5 instance: the value comes from l0, five levels up.
void BM_SlotReadThroughFiveLevels(benchmark::State& st) {
  WorkingState state(kb(), demons());
  const InstanceId id = state.make_instance("l5");
  const SlotId s7 = kb().slot_id("s7");
  for (auto _ : st) benchmark::DoNotOptimize(&state.get(id, s7));
}
BENCHMARK(BM_SlotReadThroughFiveLevels);

void BM_SlotReadThroughFiveLevelsByName(benchmark::State& st) {
  WorkingState state(kb(), demons());
  const InstanceId id = state.make_instance("l5");
  for (auto _ : st) benchmark::DoNotOptimize(&state.get(id, "s7"));
}
BENCHMARK(BM_SlotReadThroughFiveLevelsByName);

// Reading a slot filled in the instance.
void BM_SlotReadFilled(benchmark::State& st) {
  WorkingState state(kb(), demons());
  const InstanceId id = state.make_instance("l5");
  state.set(id, "s7", 70);
  const SlotId s7 = kb().slot_id("s7");
  for (auto _ : st) benchmark::DoNotOptimize(&state.get(id, s7));
}
BENCHMARK(BM_SlotReadFilled);

// Anchor: finding a short string key in a std::unordered_map of 15 (what a by-name read costs at least).
void BM_AnchorUnorderedMapFind(benchmark::State& st) {
  std::unordered_map<std::string, int> map;
  for (int i = 0; i < 15; ++i) map.emplace("s" + std::to_string(i), i);
  const std::string key = "s7";
  for (auto _ : st) benchmark::DoNotOptimize(map.find(key));
}
BENCHMARK(BM_AnchorUnorderedMapFind);

// Making a 15-slot instance and reading its ten demon slots (each demon reads one value slot). The
// working state is renewed every 1000 instances (untimed), as a run holds few instances. Arg: 0 trace
// off, 1 trace on (every event, demons untimed: the default), 2 trace on with demons timed (--trace-times:
// two clock reads a demon).
void BM_InstantiateAndFireTenDemons(benchmark::State& st) {
  const bool trace = st.range(0) != 0;
  const bool timed = st.range(0) == 2;
  auto state = std::make_unique<WorkingState>(kb(), demons(), trace);
  state->trace().set_times_demons(timed);
  const Frame& demo = kb().frame("demo");
  std::vector<SlotId> slots;
  for (const char* s : {"d0", "d1", "d2", "d3", "d4", "d5", "d6", "d7", "d8", "d9"})
    slots.push_back(kb().slot_id(s));
  for (auto _ : st) {
    if (state->instance_count() == 1000) {
      st.PauseTiming();
      state = std::make_unique<WorkingState>(kb(), demons(), trace);
      state->trace().set_times_demons(timed);
      st.ResumeTiming();
    }
    const InstanceId id = state->make_instance(demo);
    for (const SlotId s : slots) benchmark::DoNotOptimize(&state->get(id, s));
  }
  st.SetLabel(timed ? "trace on, timed" : trace ? "trace on" : "trace off");
}
BENCHMARK(BM_InstantiateAndFireTenDemons)->Arg(1)->Arg(0)->Arg(2);

// Creating 1000 instances of l5 in a working state already holding N: the time per instance should not
// grow with N. The trace is on (the default), so each instance also records its event.
// What was measured (issue 15): the cost is that of memory new to the process, not of N. An instance
// takes 28 bytes (24 in the working state, 4 in its frame's list; instances made in a row share one
// trace record); touching fresh pages costs ~1.5 ns a byte on the 2-core machine (a page fault, ~6 us,
// per 4 KiB), ~40 ns an instance, against 10-20 ns of work. In a full run the 1e3 case reuses memory the
// benchmark before it freed, the 1e6 case cannot. Since chunks past 512 KiB are cut from 2 MiB blocks on
// huge pages (engine/frames/big_block.hpp) the 1e6 case faults once per 2 MiB (~0.2 ns a byte).
void InstanceCreationAtSize(benchmark::State& st, bool trace) {
  const auto n = static_cast<std::size_t>(st.range(0));
  WorkingState state(kb(), demons(), trace);
  const Frame& l5 = kb().frame("l5");
  for (std::size_t i = 0; i < n; ++i) state.make_instance(l5);
  for (auto _ : st) {
    for (int i = 0; i < 1000; ++i) benchmark::DoNotOptimize(state.make_instance(l5));
  }
  st.SetItemsProcessed(static_cast<std::int64_t>(st.iterations()) * 1000);
}
void BM_InstanceCreationAtSize(benchmark::State& st) { InstanceCreationAtSize(st, true); }
void BM_InstanceCreationAtSizeTraceOff(benchmark::State& st) { InstanceCreationAtSize(st, false); }
BENCHMARK(BM_InstanceCreationAtSize)
    ->Arg(1000)
    ->Arg(10000)
    ->Arg(100000)
    ->Arg(1000000)
    ->Iterations(5)
    ->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_InstanceCreationAtSizeTraceOff)
    ->Arg(1000)
    ->Arg(1000000)
    ->Iterations(5)
    ->Unit(benchmark::kMicrosecond);

// Anchor: appending 1000 256-byte items (what an instance and its trace event take) to a std::deque
// already holding N. Appending does not depend on N either; what can differ is whether the memory is new
// to the process (first touch: a page fault per 4 KiB) or was freed by an earlier benchmark and reused.
void BM_AnchorDequePushAtSize(benchmark::State& st) {
  struct Item {
    char bytes[256];
  };
  std::deque<Item> items(static_cast<std::size_t>(st.range(0)));
  for (auto _ : st) {
    for (int i = 0; i < 1000; ++i) items.emplace_back().bytes[0] = static_cast<char>(i);
    benchmark::DoNotOptimize(&items.back());
  }
}
BENCHMARK(BM_AnchorDequePushAtSize)->Arg(1000)->Arg(1000000)->Iterations(5)->Unit(benchmark::kMicrosecond);

}  // namespace
}  // namespace apo::frames

BENCHMARK_MAIN();
