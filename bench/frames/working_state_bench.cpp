// Slot reads, instantiation with demons, and instance creation as the working state grows.
// Targets (issue 2): a read through five levels under 50 ns; a 15-slot instance with ten demons fired
// under 5 us; instance creation flat from 1e3 to 1e6 instances.
#include <benchmark/benchmark.h>

#include <memory>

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
  for (auto _ : st) benchmark::DoNotOptimize(&state.get(id, "s7"));
}
BENCHMARK(BM_SlotReadThroughFiveLevels);

// Reading a slot filled in the instance.
void BM_SlotReadFilled(benchmark::State& st) {
  WorkingState state(kb(), demons());
  const InstanceId id = state.make_instance("l5");
  state.set(id, "s7", 70);
  for (auto _ : st) benchmark::DoNotOptimize(&state.get(id, "s7"));
}
BENCHMARK(BM_SlotReadFilled);

// Making a 15-slot instance and reading its ten demon slots (each demon reads one value slot). The
// working state is renewed every 1000 instances (untimed), as a run holds few instances.
void BM_InstantiateAndFireTenDemons(benchmark::State& st) {
  const bool trace = st.range(0) != 0;
  auto state = std::make_unique<WorkingState>(kb(), demons(), trace);
  const Frame& demo = kb().frame("demo");
  static const char* const slots[] = {"d0", "d1", "d2", "d3", "d4", "d5", "d6", "d7", "d8", "d9"};
  for (auto _ : st) {
    if (state->instance_count() == 1000) {
      st.PauseTiming();
      state = std::make_unique<WorkingState>(kb(), demons(), trace);
      st.ResumeTiming();
    }
    const InstanceId id = state->make_instance(demo);
    for (const char* s : slots) benchmark::DoNotOptimize(&state->get(id, s));
  }
  st.SetLabel(trace ? "trace on" : "trace off");
}
BENCHMARK(BM_InstantiateAndFireTenDemons)->Arg(1)->Arg(0);

// Creating 1000 instances of l5 in a working state already holding N: the time per instance should not
// grow with N.
void BM_InstanceCreationAtSize(benchmark::State& st) {
  const auto n = static_cast<std::size_t>(st.range(0));
  WorkingState state(kb(), demons());
  const Frame& l5 = kb().frame("l5");
  for (std::size_t i = 0; i < n; ++i) state.make_instance(l5);
  for (auto _ : st) {
    for (int i = 0; i < 1000; ++i) benchmark::DoNotOptimize(state.make_instance(l5));
  }
  st.SetItemsProcessed(static_cast<std::int64_t>(st.iterations()) * 1000);
}
BENCHMARK(BM_InstanceCreationAtSize)
    ->Arg(1000)
    ->Arg(10000)
    ->Arg(100000)
    ->Arg(1000000)
    ->Iterations(5)
    ->Unit(benchmark::kMicrosecond);

}  // namespace
}  // namespace apo::frames

BENCHMARK_MAIN();
