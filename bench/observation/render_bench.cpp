// Speed of the sensor simulator: rendering one 640x480 view (Embree, packets of 16 rays) of a table and
// a few blocks, and sensing its depth and brightness images with noise.
#include <benchmark/benchmark.h>

#include "engine/observation/sensor_simulator.hpp"
#include "tests/observation/simulated_scene.hpp"

namespace apo::observation {
namespace {

using namespace testing;

struct Fixture {
  TriangleMesh table = geometry::box_mesh({-0.5, -0.5, -0.05}, {0.5, 0.5, 0});
  TriangleMesh block = geometry::box_mesh({-0.03, -0.03, 0}, {0.03, 0.03, 0.06});
  Scene scene;
  SensorOptions options;
  Fixture() {
    options.camera = oblique_camera(640, 480, Eigen::Vector3d::Zero(), 0.6);
    options.depth_noise = 0.001;
    scene.push_back({"table", &table, Eigen::Isometry3d::Identity(), 0.6});
    for (int i = 0; i < 4; ++i) {
      Eigen::Isometry3d X_WB = Eigen::Isometry3d::Identity();
      X_WB.translation() = Eigen::Vector3d(0.08 * i - 0.12, 0.02 * i, 0);
      scene.push_back({"block", &block, X_WB, 0.8});
    }
  }
};

void BM_RenderView640x480(benchmark::State& state) {
  const Fixture fixture;
  const RayCastDevice device;
  for (auto _ : state) benchmark::DoNotOptimize(render_view(device, fixture.scene, fixture.options));
  state.counters["rays_per_s"] =
      benchmark::Counter(640.0 * 480 * static_cast<double>(state.iterations()), benchmark::Counter::kIsRate);
}
BENCHMARK(BM_RenderView640x480)->Unit(benchmark::kMillisecond);

void BM_SenseDepthAndBrightness640x480(benchmark::State& state) {
  const Fixture fixture;
  const RayCastDevice device;
  const View view = render_view(device, fixture.scene, fixture.options);
  std::mt19937_64 rng(1);
  for (auto _ : state) {
    benchmark::DoNotOptimize(sense_depth(view, fixture.options, rng));
    benchmark::DoNotOptimize(sense_brightness(view, 1.01, fixture.options, rng));
  }
}
BENCHMARK(BM_SenseDepthAndBrightness640x480)->Unit(benchmark::kMillisecond);

}  // namespace
}  // namespace apo::observation

BENCHMARK_MAIN();
