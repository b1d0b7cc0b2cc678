// Speed of temporal segmentation: the difference of two 640x480 frames (target: more than 1000 frames a
// second, i.e. under 1 ms a frame), on simulated frames with noise and flicker.
#include <benchmark/benchmark.h>

#include <algorithm>
#include <cstdlib>
#include <random>

#include "engine/observation/temporal_segmentation.hpp"

namespace apo::observation {
namespace {

std::vector<GreyImage> noisy_frames(int width, int height, int count) {
  std::mt19937 rng(1);
  std::uniform_int_distribution<int> level(20, 220), noise(-3, 3);
  GreyImage base(width, height);
  for (auto& p : base.pixels) p = static_cast<std::uint8_t>(level(rng));
  std::vector<GreyImage> frames(static_cast<std::size_t>(count), base);
  for (int f = 0; f < count; ++f) {
    const double gain = 1.0 + 0.04 * ((f % 5) - 2) / 2.0;
    for (auto& p : frames[f].pixels)
      p = static_cast<std::uint8_t>(std::clamp(int(gain * p) + noise(rng), 0, 255));
  }
  return frames;
}

void BM_FrameDifference(benchmark::State& state) {
  const int width = static_cast<int>(state.range(0)), height = static_cast<int>(state.range(1));
  const std::vector<GreyImage> frames = noisy_frames(width, height, 8);
  const SegmentationOptions options;
  std::size_t i = 0;
  for (auto _ : state) {
    benchmark::DoNotOptimize(frame_difference(frames[i % 8], frames[(i + 1) % 8], options));
    ++i;
  }
  state.SetItemsProcessed(state.iterations());  // frames
  state.counters["frames_per_s"] =
      benchmark::Counter(static_cast<double>(state.iterations()), benchmark::Counter::kIsRate);
}
BENCHMARK(BM_FrameDifference)->Args({640, 480})->Args({320, 240})->Unit(benchmark::kMicrosecond);

// Baseline measured in the same run: a plain loop summing the absolute differences of two frames (the
// least any frame difference must do), to report the segmentation rate as a ratio on a loaded machine.
void BM_BaselineAbsoluteDifferenceSum(benchmark::State& state) {
  const std::vector<GreyImage> frames = noisy_frames(640, 480, 8);
  std::size_t i = 0;
  for (auto _ : state) {
    const auto& a = frames[i % 8].pixels;
    const auto& b = frames[(i + 1) % 8].pixels;
    std::uint64_t sum = 0;
    for (std::size_t p = 0; p < a.size(); ++p)
      sum += static_cast<std::uint64_t>(std::abs(int(a[p]) - int(b[p])));
    benchmark::DoNotOptimize(sum);
    ++i;
  }
  state.counters["frames_per_s"] =
      benchmark::Counter(static_cast<double>(state.iterations()), benchmark::Counter::kIsRate);
}
BENCHMARK(BM_BaselineAbsoluteDifferenceSum)->Unit(benchmark::kMicrosecond);

void BM_SegmentSequence(benchmark::State& state) {
  // A whole sequence of 200 frames through the incremental segmenter.
  const std::vector<GreyImage> frames = noisy_frames(640, 480, 200);
  for (auto _ : state) {
    TemporalSegmenter segmenter;
    for (const GreyImage& frame : frames) segmenter.push(frame);
    benchmark::DoNotOptimize(segmenter.tasks());
  }
  state.counters["frames_per_s"] =
      benchmark::Counter(static_cast<double>(state.iterations()) * 200, benchmark::Counter::kIsRate);
}
BENCHMARK(BM_SegmentSequence)->Unit(benchmark::kMillisecond);

}  // namespace
}  // namespace apo::observation

BENCHMARK_MAIN();
