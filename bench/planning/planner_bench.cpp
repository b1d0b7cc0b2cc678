// Planning speed. Targets (issue 4): recognising and planning one paper task under 5 ms in process; a
// 100-task demonstration under 1 s. Baselines in the same run, so that figures on a loaded machine
// compare as ratios: one find_contacts call (the block on the castle, the geometry kernel's unit of
// work), and recognition alone (observe_task), to show what instantiation, grasp checks and macro
// expansion add.
//   build-plan/bench/planning/planner_bench
#include <benchmark/benchmark.h>

#include <string>

#include "engine/demons/parameters.hpp"
#include "engine/demons/task_environment.hpp"
#include "engine/frames/knowledge_base.hpp"
#include "engine/frames/working_state.hpp"
#include "engine/geometry/contact.hpp"
#include "engine/pipeline/model.hpp"
#include "engine/planning/demonstration.hpp"
#include "engine/planning/planner.hpp"
#include "engine/recognition/procedure_graph.hpp"

namespace {

using namespace apo;

struct Setup {
  pipeline::Model model = pipeline::Model::load(std::string(APO_SOURCE_DIR) + "/kb");
  const frames::KnowledgeBase& kb = model.kb();
  const demons::PlanningParameters& parameters = model.parameters();
  const recognition::ProcedureGraph& graph = model.graph();
  world::ModelCache& cache = model.cache();
  planning::Demonstration paper = planning::load_demonstration(
      std::string(APO_SOURCE_DIR) + "/examples/paper/demonstration.yaml", kb, cache);

  // The paper's block onto the castle (observations 1 -> 2) alone.
  planning::Demonstration paper_task() const {
    planning::Demonstration d;
    d.name = "block-onto-castle";
    d.warehouse = paper.warehouse;
    d.warehouse_file = paper.warehouse_file;
    d.observations = {paper.observations[1], paper.observations[2]};
    d.observation_files = {paper.observation_files[1], paper.observation_files[2]};
    return d;
  }

  // 100 cubes put one by one on a 10 x 10 grid of the table, each waiting in the warehouse.
  planning::Demonstration hundred() {
    planning::Demonstration d;
    d.name = "hundred-cubes";
    const auto table = world::World{"t", {}, {paper.observations[0].objects[0]}};
    const auto cube = cache.get(std::string(APO_SOURCE_DIR) + "/models/cube.obj", 1.0);
    const auto warehouse_table = paper.warehouse.objects[0];
    d.warehouse.objects.push_back(warehouse_table);
    nlohmann::json grasps = nlohmann::json::parse(
        R"([{"name": "top-x", "position": [0, 0, 0.035], "approach": [0, 0, -1], "closing": [1, 0, 0], "width": 0.04}])");
    world::World current = table;
    d.observations.push_back(current);
    for (int i = 0; i < 100; ++i) {
      world::WorldObject o;
      o.name = "cube" + std::to_string(i);
      o.model = "cube";
      o.polyhedron = cube;
      o.grasps = grasps;
      o.X_WB = Eigen::Translation3d(0.73 + 0.06 * (i % 10), -0.27 + 0.06 * (i / 10), 0.0);
      d.warehouse.objects.push_back(o);
      o.X_WB = Eigen::Translation3d(-0.35 + 0.07 * (i % 10), -0.35 + 0.07 * (i / 10), 0.0);
      current.objects.push_back(o);
      d.observations.push_back(current);
    }
    d.observation_files.resize(d.observations.size(), "generated.yaml");
    d.warehouse_file = "generated-warehouse.yaml";
    return d;
  }
};

Setup& setup() {
  static Setup s;
  return s;
}

void BM_FindContactsOfTheBlockOnTheCastle_Baseline(benchmark::State& state) {
  Setup& s = setup();
  const world::World& post = s.paper.observations[2];
  const world::WorldObject& block = *post.find("block1");
  std::vector<geometry::PlacedPolyhedron> environment;
  for (const world::WorldObject& o : post.objects) {
    if (o.name != block.name) environment.push_back({o.polyhedron.get(), o.X_WB});
  }
  for (auto _ : state) {
    const geometry::ContactReport report =
        geometry::find_contacts({block.polyhedron.get(), block.X_WB}, environment, s.parameters.contact);
    benchmark::DoNotOptimize(report.pairs.size());
  }
}
BENCHMARK(BM_FindContactsOfTheBlockOnTheCastle_Baseline)->Unit(benchmark::kMicrosecond);

void BM_RecogniseOnePaperTask_Baseline(benchmark::State& state) {
  Setup& s = setup();
  const planning::Demonstration d = s.paper_task();
  for (auto _ : state) {
    demons::ObservedTask t =
        demons::observe_task(d.observations[0], d.observations[1], &d.warehouse, s.graph, s.parameters);
    benchmark::DoNotOptimize(t.path.arcs.size());
  }
}
BENCHMARK(BM_RecogniseOnePaperTask_Baseline)->Unit(benchmark::kMillisecond);

void BM_RecogniseAndPlanOnePaperTask(benchmark::State& state) {
  Setup& s = setup();
  const planning::Demonstration d = s.paper_task();
  for (auto _ : state) {
    frames::WorkingState ws(s.kb, s.model.demons(), false);
    planning::PlanResult r = planning::plan_demonstration(d, ws, s.parameters, s.graph);
    if (!r.found) state.SkipWithError(r.no_answer.c_str());
    benchmark::DoNotOptimize(r.program.tasks.size());
  }
}
BENCHMARK(BM_RecogniseAndPlanOnePaperTask)->Unit(benchmark::kMillisecond);

// Recognition alone of the paper's stick task.
void BM_RecogniseThePaperStickTask_Baseline(benchmark::State& state) {
  Setup& s = setup();
  const world::World& pre = s.paper.observations[2];
  const world::World& post = s.paper.observations[3];
  for (auto _ : state) {
    demons::ObservedTask t = demons::observe_task(pre, post, &s.paper.warehouse, s.graph, s.parameters);
    benchmark::DoNotOptimize(t.path.arcs.size());
  }
}
BENCHMARK(BM_RecogniseThePaperStickTask_Baseline)->Unit(benchmark::kMillisecond);

// The paper's stick into the block's hole (observations 2 -> 3): relation E, four wall pairs.
void BM_RecogniseAndPlanThePaperStickTask(benchmark::State& state) {
  Setup& s = setup();
  planning::Demonstration d = s.paper_task();
  d.observations = {s.paper.observations[2], s.paper.observations[3]};
  d.observation_files = {s.paper.observation_files[2], s.paper.observation_files[3]};
  for (auto _ : state) {
    frames::WorkingState ws(s.kb, s.model.demons(), false);
    planning::PlanResult r = planning::plan_demonstration(d, ws, s.parameters, s.graph);
    if (!r.found) state.SkipWithError(r.no_answer.c_str());
    benchmark::DoNotOptimize(r.program.tasks.size());
  }
}
BENCHMARK(BM_RecogniseAndPlanThePaperStickTask)->Unit(benchmark::kMillisecond);

void BM_PlanHundredTaskDemonstration(benchmark::State& state) {
  Setup& s = setup();
  const planning::Demonstration d = s.hundred();
  for (auto _ : state) {
    frames::WorkingState ws(s.kb, s.model.demons(), false);
    planning::PlanResult r = planning::plan_demonstration(d, ws, s.parameters, s.graph);
    if (!r.found) state.SkipWithError(r.no_answer.c_str());
    benchmark::DoNotOptimize(r.program.tasks.size());
  }
}
BENCHMARK(BM_PlanHundredTaskDemonstration)->Unit(benchmark::kMillisecond)->Iterations(3);

}  // namespace

BENCHMARK_MAIN();
