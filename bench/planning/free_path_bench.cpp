// Speed of the collision-free transport (engine/demons/free_path.hpp). Target (issue 12): a demonstration
// needing OMPL plans in under 1 s per transport on the 2-core machine, as a median over seeds; one
// without obstacles stays as fast as today. In the same run: the paper's castle transport (the safe-height
// path checked densely and kept, no planner) and the shelf's (the safe-height path collides with the
// plate: RRTConnect, shortcut, smoothing and the dense re-check), one seed per iteration (1, 2, ...). At the
// end the medians and their ratio are printed.
//   build/bench/planning/free_path_bench
#include <benchmark/benchmark.h>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <string>
#include <vector>

#include "engine/demons/free_path.hpp"
#include "engine/demons/grasp.hpp"
#include "engine/pipeline/model.hpp"
#include "engine/planning/demonstration.hpp"

namespace {

using namespace apo;

struct Setup {
  pipeline::Model model = pipeline::Model::load(std::string(APO_SOURCE_DIR) + "/kb");

  // The transport of `part` of example `name` (its first observation and warehouse) from 1 cm above its
  // warehouse pose to `to`, held by the object's first grasp in the standard jaw.
  demons::FreePathRequest transport(const std::string& name, const std::string& part,
                                    const Eigen::Isometry3d& to) {
    const planning::Demonstration d = planning::load_demonstration(
        std::string(APO_SOURCE_DIR) + "/examples/" + name + "/demonstration.yaml", model.kb(), model.cache());
    demons::FreePathRequest r;
    const world::WorldObject* o = d.warehouse.find(part);
    r.part = o->polyhedron;
    r.part_name = part;
    r.grasp = demons::grasp_from_value(o->grasps.at(0));
    r.gripper = model.parameters().gripper(recognition::kDefaultGripper);
    for (const world::WorldObject& w : d.observations.front().objects)
      r.obstacles.push_back({w.name, w.polyhedron, w.X_WB});
    for (const world::WorldObject& w : d.warehouse.objects) {
      if (w.name != part) r.obstacles.push_back({w.name, w.polyhedron, w.X_WB});
    }
    r.X_W_from = Eigen::Translation3d(0, 0, 0.01) * o->X_WB;
    r.X_W_to = to;
    r.safe_height = model.parameters().safe_height;
    r.contact_tolerance = model.parameters().contact.distance;
    r.clearance = model.parameters().planner_clearance;
    r.time_budget = model.parameters().planner_time_budget;
    return r;
  }

  // The castle to 3 cm above its goal (0.1, 0.05, 0); the cube to 3 cm above its goal under the shelf.
  demons::FreePathRequest paper =
      transport("paper", "castle1", Eigen::Isometry3d(Eigen::Translation3d(0.1, 0.05, 0.03)));
  demons::FreePathRequest shelf =
      transport("shelf", "cube1", Eigen::Isometry3d(Eigen::Translation3d(0, 0, 0.03)));
};

Setup& setup() {
  static Setup s;
  return s;
}

std::vector<double> paper_seconds, shelf_seconds;

double median(std::vector<double> v) {
  if (v.empty()) return 0.0;
  std::sort(v.begin(), v.end());
  return v[v.size() / 2];
}

// Runs free_path() once per iteration with seeds 1, 2, ...; records each time.
void run(benchmark::State& state, demons::FreePathRequest r, bool planned, std::vector<double>& times) {
  unsigned seed = 0;
  for (auto _ : state) {
    r.seed = ++seed;
    const auto began = std::chrono::steady_clock::now();
    const demons::FreePath p = demons::free_path(r);
    times.push_back(std::chrono::duration<double>(std::chrono::steady_clock::now() - began).count());
    if (!p.found || p.planned != planned) {
      state.SkipWithError(("unexpected free path: " + p.why).c_str());
      break;
    }
    benchmark::DoNotOptimize(p.via.data());
  }
  state.counters["median_ms"] = median(times) * 1000.0;
}

void BM_PaperCastleTransport_SafeHeightKept(benchmark::State& state) {
  run(state, setup().paper, false, paper_seconds);
}
BENCHMARK(BM_PaperCastleTransport_SafeHeightKept)->Unit(benchmark::kMillisecond)->Iterations(50);

void BM_ShelfCubeTransport_PlannedOverSeeds(benchmark::State& state) {
  run(state, setup().shelf, true, shelf_seconds);
}
BENCHMARK(BM_ShelfCubeTransport_PlannedOverSeeds)->Unit(benchmark::kMillisecond)->Iterations(20);

}  // namespace

int main(int argc, char** argv) {
  benchmark::Initialize(&argc, argv);
  if (benchmark::ReportUnrecognizedArguments(argc, argv)) return 1;
  benchmark::RunSpecifiedBenchmarks();
  benchmark::Shutdown();
  const double paper = median(paper_seconds), shelf = median(shelf_seconds);
  std::printf("median safe-height transport (paper castle): %.3f ms\n", paper * 1000.0);
  std::printf("median planned transport (shelf cube, %zu seeds): %.3f ms (target: under 1000 ms)\n",
              shelf_seconds.size(), shelf * 1000.0);
  if (paper > 0.0) std::printf("ratio planned / safe-height: %.1f\n", shelf / paper);
  return 0;
}
