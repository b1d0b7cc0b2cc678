// Benchmarks of recognition from range images: observing one task (range difference, planes, four
// candidate models fitted and scored) from two 640x480 depth images (issue 15: within 33 ms and 3.5 times
// reading the two PNGs, CPU time), and the accuracy sweep against depth noise (right model rate, pose error
// before any contact-based correction).
//
//   build-observe/bench/observation/pose_fit_bench --benchmark_filter='ObserveTask|Baseline'
//   build-observe/bench/observation/pose_fit_bench --benchmark_filter=Ratio   (issue 15: at most 3.5)
//   build-observe/bench/observation/pose_fit_bench --benchmark_filter=Accuracy
#include <benchmark/benchmark.h>

#include <algorithm>
#include <ctime>
#include <filesystem>
#include <fstream>
#include <random>
#include <utility>
#include <vector>

#include "engine/geometry/angle.hpp"
#include "engine/observation/observer.hpp"
#include "engine/observation/png_io.hpp"
#include "tests/observation/observation_scenes.hpp"

namespace apo::observation {
namespace {

using namespace testing;

const std::vector<TriangleMesh>& meshes() {
  static const std::vector<TriangleMesh> all = {box_mesh(0.06, 0.04, 0.03), l_shape_mesh(),
                                                block_with_hole_mesh(), stick_mesh()};
  return all;
}

const std::vector<ModelSurface>& candidates() {
  static const std::vector<ModelSurface> models = [] {
    const char* const names[] = {"box", "l-shape", "block", "stick"};
    std::vector<ModelSurface> list;
    for (std::size_t i = 0; i < meshes().size(); ++i) list.emplace_back(names[i], meshes()[i]);
    return list;
  }();
  return models;
}

// The task observed: the box already on the table, the block placed beside it, at noise `sigma`.
struct Task {
  Camera camera;
  Eigen::Isometry3d X_WBlock;
  RangeImage before, after;
};

Task task640x480(double sigma) {
  const Camera camera = test_camera(640, 480);
  static const TriangleMesh table = table_mesh();
  const auto& all = meshes();
  const Eigen::Isometry3d I = Eigen::Isometry3d::Identity();
  const Eigen::Isometry3d X_WBox = resting_pose(all[0], 0, 0.3, 0.09, 0.06);
  const Eigen::Isometry3d X_WBlock = resting_pose(all[2], 0, -0.2, -0.03, -0.02);
  return {camera, X_WBlock,
          add_noise(render_depth(camera, {{&table, I}, {&all[0], X_WBox}}), sigma, 0.002, 1),
          add_noise(render_depth(camera, {{&table, I}, {&all[0], X_WBox}, {&all[2], X_WBlock}}), sigma, 0.002,
                    2)};
}

// The two 640x480 16-bit depth PNGs of the baseline, written to temporary files (removed by the caller).
std::pair<std::filesystem::path, std::filesystem::path> write_baseline_pngs() {
  const Camera camera = test_camera(640, 480);
  static const TriangleMesh table = table_mesh();
  const auto& all = meshes();
  const Eigen::Isometry3d I = Eigen::Isometry3d::Identity();
  const auto raw = [](const RangeImage& image) {
    DepthImage depth(image.width, image.height, 0);
    for (std::size_t i = 0; i < image.pixels.size(); ++i)
      depth.pixels[i] = static_cast<std::uint16_t>(std::lround(image.pixels[i] / 0.0001));
    return depth;
  };
  const std::string before = encode_png(raw(add_noise(render_depth(camera, {{&table, I}}), 0.001, 0.002, 1)));
  const std::string after = encode_png(raw(
      add_noise(render_depth(camera, {{&table, I}, {&all[2], resting_pose(all[2], 0, -0.2, -0.03, -0.02)}}),
                0.001, 0.002, 2)));
  const std::filesystem::path folder = std::filesystem::temp_directory_path();
  const std::filesystem::path a = folder / "apo-bench-before.png", b = folder / "apo-bench-after.png";
  std::ofstream(a, std::ios::binary) << before;
  std::ofstream(b, std::ios::binary) << after;
  return {a, b};
}

double cpu_seconds(clockid_t clock) {
  timespec now{};
  clock_gettime(clock, &now);
  return now.tv_sec + 1e-9 * now.tv_nsec;
}

// One task at 640x480: the box already on the table, the block placed beside it.
void BM_ObserveTask640x480(benchmark::State& state) {
  const double sigma = state.range(0) * 1e-6;
  const auto& all = meshes();
  const Task task = task640x480(sigma);
  const Camera& camera = task.camera;
  const Eigen::Isometry3d& X_WBlock = task.X_WBlock;
  const RangeImage& before = task.before;
  const RangeImage& after = task.after;
  ObserverOptions options;
  options.depth_noise_m = sigma;
  TaskObservation observation;
  // The benchmark's CPU time is the calling thread's; the fits run on every core, so the process's
  // CPU time (all threads) is reported beside it.
  const auto process_seconds = [] { return cpu_seconds(CLOCK_PROCESS_CPUTIME_ID); };
  const double process_start = process_seconds();
  for (auto _ : state) {
    observation = observe_task(camera, before, after, candidates(), options);
    benchmark::DoNotOptimize(observation.X_WB);
  }
  state.counters["process_cpu_ms"] =
      1000.0 * (process_seconds() - process_start) / static_cast<double>(state.iterations());
  const PoseError error = pose_error(all[2], observation.X_WB, X_WBlock);
  state.counters["right_model"] = observation.model == 2 ? 1 : 0;
  state.counters["points"] = static_cast<double>(observation.points.points_W.size());
  state.counters["position_mm"] = error.position_m * 1000;
  state.counters["angle_deg"] = geometry::degrees(error.angle_rad);
}
BENCHMARK(BM_ObserveTask640x480)->Arg(0)->Arg(1000)->Unit(benchmark::kMillisecond);

// Baselines measured in the same run, to report BM_ObserveTask640x480 as a ratio on a loaded machine:
// reading the two 640x480 16-bit depth PNGs of the task from files, and their range difference alone.
void BM_BaselineReadTwoDepthPngs640x480(benchmark::State& state) {
  const auto [a, b] = write_baseline_pngs();
  for (auto _ : state) {
    benchmark::DoNotOptimize(read_depth_png(a));
    benchmark::DoNotOptimize(read_depth_png(b));
  }
  std::filesystem::remove(a);
  std::filesystem::remove(b);
}
BENCHMARK(BM_BaselineReadTwoDepthPngs640x480)->Unit(benchmark::kMillisecond);

// Issue 15's ratio in one row: each iteration observes the task at 1 mm and reads the two PNGs, and the
// counters are the medians of the calling thread's CPU time of each (milliseconds) and of their ratio,
// so that the two share the machine's load; process_cpu_ms is the observation's CPU time of all threads.
void BM_RatioObserveTaskToPngReads640x480(benchmark::State& state) {
  const Task task = task640x480(0.001);
  const auto [a, b] = write_baseline_pngs();
  ObserverOptions options;
  options.depth_noise_m = 0.001;
  std::vector<double> observe_ms, process_ms, png_ms, ratios;
  for (auto _ : state) {
    const double thread0 = cpu_seconds(CLOCK_THREAD_CPUTIME_ID),
                 process0 = cpu_seconds(CLOCK_PROCESS_CPUTIME_ID);
    benchmark::DoNotOptimize(observe_task(task.camera, task.before, task.after, candidates(), options).X_WB);
    const double thread1 = cpu_seconds(CLOCK_THREAD_CPUTIME_ID),
                 process1 = cpu_seconds(CLOCK_PROCESS_CPUTIME_ID);
    benchmark::DoNotOptimize(read_depth_png(a));
    benchmark::DoNotOptimize(read_depth_png(b));
    const double thread2 = cpu_seconds(CLOCK_THREAD_CPUTIME_ID);
    observe_ms.push_back(1000.0 * (thread1 - thread0));
    process_ms.push_back(1000.0 * (process1 - process0));
    png_ms.push_back(1000.0 * (thread2 - thread1));
    ratios.push_back((thread1 - thread0) / (thread2 - thread1));
  }
  std::filesystem::remove(a);
  std::filesystem::remove(b);
  const auto median = [](std::vector<double> values) {
    std::nth_element(values.begin(), values.begin() + values.size() / 2, values.end());
    return values[values.size() / 2];
  };
  state.counters["observe_ms"] = median(observe_ms);
  state.counters["process_cpu_ms"] = median(process_ms);
  state.counters["png_reads_ms"] = median(png_ms);
  state.counters["ratio"] = median(ratios);
}
BENCHMARK(BM_RatioObserveTaskToPngReads640x480)->Unit(benchmark::kMillisecond);

void BM_BaselineRangeDifference640x480(benchmark::State& state) {
  const Camera camera = test_camera(640, 480);
  static const TriangleMesh table = table_mesh();
  const auto& all = meshes();
  const Eigen::Isometry3d I = Eigen::Isometry3d::Identity();
  const RangeImage before = add_noise(render_depth(camera, {{&table, I}}), 0.001, 0.002, 1);
  const RangeImage after =
      add_noise(render_depth(camera, {{&table, I}, {&all[2], resting_pose(all[2], 0, -0.2, -0.03, -0.02)}}),
                0.001, 0.002, 2);
  RangeDifferenceOptions options;
  options.depth_noise_m = 0.001;
  for (auto _ : state) benchmark::DoNotOptimize(range_difference(before, after, options));
}
BENCHMARK(BM_BaselineRangeDifference640x480)->Unit(benchmark::kMillisecond);

// Accuracy against depth noise (micrometres): each model at four seeded resting poses on the table,
// among the four candidates. Reports the right-model rate and the pose error (mean and worst, modulo
// symmetry) of the fit before any contact-based correction.
void BM_Accuracy(benchmark::State& state) {
  const double sigma = state.range(0) * 1e-6;
  const Camera camera = test_camera(640, 480);
  static const TriangleMesh table = table_mesh();
  const auto& all = meshes();
  const Eigen::Isometry3d I = Eigen::Isometry3d::Identity();
  // The clean scenes are rendered once for every noise level.
  struct Scene {
    int model;
    Eigen::Isometry3d X_WB;
    RangeImage after;
  };
  static const RangeImage empty = render_depth(camera, {{&table, I}});
  static const std::vector<Scene> scenes = [&] {
    std::vector<Scene> list;
    std::mt19937 random(99);
    std::uniform_real_distribution<double> yaw(-kPi, kPi), place(-0.08, 0.08);
    std::uniform_int_distribution<int> face(0, 5);
    for (int model = 0; model < 4; ++model) {
      for (int k = 0; k < 4; ++k) {
        const int down = model == 2 ? 0 : face(random);
        const double a = yaw(random), x = place(random), y = place(random);
        const Eigen::Isometry3d X_WB = resting_pose(all[model], down, a, x, y);
        list.push_back({model, X_WB, render_depth(camera, {{&table, I}, {&all[model], X_WB}})});
      }
    }
    return list;
  }();
  ObserverOptions options;
  options.depth_noise_m = sigma;
  double right = 0, position_sum = 0, angle_sum = 0, position_max = 0, angle_max = 0, milliseconds = 0;
  for (auto _ : state) {
    right = position_sum = angle_sum = position_max = angle_max = milliseconds = 0;
    std::uint32_t seed = 1;
    for (const Scene& scene : scenes) {
      const RangeImage before = add_noise(empty, sigma, 0.002, seed++);
      const RangeImage after = add_noise(scene.after, sigma, 0.002, seed++);
      const TaskObservation observation = observe_task(camera, before, after, candidates(), options);
      if (observation.model != scene.model) continue;
      right += 1;
      const PoseError error = pose_error(all[scene.model], observation.X_WB, scene.X_WB);
      // The worst vertex displacement is the position error that survives symmetric equivalents.
      position_sum += error.max_vertex_m * 1000;
      angle_sum += geometry::degrees(error.angle_rad);
      position_max = std::max(position_max, error.max_vertex_m * 1000);
      angle_max = std::max(angle_max, geometry::degrees(error.angle_rad));
    }
  }
  state.counters["right_model_rate"] = right / scenes.size();
  state.counters["mean_vertex_error_mm"] = right > 0 ? position_sum / right : 0;
  state.counters["max_vertex_error_mm"] = position_max;
  state.counters["mean_angle_deg"] = right > 0 ? angle_sum / right : 0;
  state.counters["max_angle_deg"] = angle_max;
}
BENCHMARK(BM_Accuracy)
    ->Arg(0)
    ->Arg(500)
    ->Arg(1000)
    ->Arg(2000)
    ->Arg(4000)
    ->Iterations(1)
    ->Unit(benchmark::kSecond);

}  // namespace
}  // namespace apo::observation

BENCHMARK_MAIN();
