// Contact extraction speed: two interlocking ridged plates of 101,000 triangles each, the paper's
// scene (stick into block on castle on table, from the shipped models), and FCL's mesh-mesh collision
// query with contacts on the same ridged pair as the baseline (report the ratio of the two times).
//
//   build/bench/geometry/contact_bench --benchmark_filter=Ridged
//
// find_contacts' interpenetration check erodes and crosses each polyhedron's coarse surface (a few
// triangles a planar face, built with the polyhedron: BM_RidgedBuildPolyhedron includes it).
//
// Issue 15's mesh row: BM_RidgedPolyhedronVersusAssimpRead times, in one run and alternately, assimp
// reading the top plate's OBJ file (101,000 triangles, identical vertices joined) and building the
// polyhedron from the same triangles (welding, solid check, planar faces, coarse surface); its counters
// are the CPU-time medians and their ratio (target: at most 2).
//
//   build/bench/geometry/contact_bench --benchmark_filter=VersusAssimp --benchmark_min_time=0.2
#include <assimp/postprocess.h>
#include <assimp/scene.h>
#include <benchmark/benchmark.h>
#include <fcl/geometry/bvh/BVH_model.h>
#include <fcl/math/bv/OBBRSS.h>
#include <fcl/narrowphase/collision.h>
#include <fcl/narrowphase/collision_object.h>
#include <time.h>

#include <algorithm>
#include <assimp/Importer.hpp>
#include <filesystem>

#include "engine/geometry/contact.hpp"
#include "engine/geometry/relation.hpp"
#include "engine/world/kb_models.hpp"
#include "engine/world/world_file.hpp"
#include "tests/support/test_solids.hpp"
#include "tests/support/scratch_folder.hpp"

namespace {

using namespace apo::geometry;
using apo::testing::VoxelSolid;

//  top plate:    ######################
//                #  #  #  #  #  #  #  #     ridges of the top plate fill the grooves of the bottom one:
//  bottom plate:  ##  ##  ##  ##  ##  ##    every ridge top, groove floor and ridge side is a contact
//                ######################
struct RidgedPair {
  std::shared_ptr<const Polyhedron> bottom, top;
  RidgedPair() {
    const int ridges = 100, length = 83;  // 101,000 triangles each (see the counter)
    VoxelSolid b, t;
    b.h = t.h = 0.001;
    b.fill(0, 2 * ridges, 0, length, -1, 0);
    t.fill(0, 2 * ridges, 0, length, 1, 2);
    for (int i = 0; i < 2 * ridges; ++i) (i % 2 == 0 ? b : t).fill(i, i + 1, 0, length, 0, 1);
    bottom = apo::testing::polyhedron_of(b);
    top = apo::testing::polyhedron_of(t);
  }
};

const RidgedPair& ridged() {
  static const RidgedPair pair;
  return pair;
}

void BM_RidgedContactPairs(benchmark::State& state) {
  const auto& pair = ridged();
  const Eigen::Isometry3d I = Eigen::Isometry3d::Identity();
  std::size_t count = 0;
  for (auto _ : state) {
    auto pairs = contact_pairs({pair.top.get(), I}, {pair.bottom.get(), I}, ContactTolerances{});
    count = pairs.size();
    benchmark::DoNotOptimize(pairs);
  }
  state.counters["triangles"] = static_cast<double>(pair.top->mesh.triangles.size());
  state.counters["faces"] = static_cast<double>(pair.top->faces.size());
  state.counters["pairs"] = static_cast<double>(count);
}
BENCHMARK(BM_RidgedContactPairs)->Unit(benchmark::kMillisecond);

// With the interpenetration check (FCL crossing triangles) as `apo contacts` runs it.
void BM_RidgedFindContacts(benchmark::State& state) {
  const auto& pair = ridged();
  const Eigen::Isometry3d I = Eigen::Isometry3d::Identity();
  const std::vector<PlacedPolyhedron> environment{{pair.bottom.get(), I}};
  // The coarse surfaces eroded by half the tolerance are built on first use and kept with each
  // polyhedron: build them before timing (the first call is BM_RidgedFindContactsCold).
  benchmark::DoNotOptimize(find_contacts({pair.top.get(), I}, environment, ContactTolerances{}));
  for (auto _ : state) {
    auto report = find_contacts({pair.top.get(), I}, environment, ContactTolerances{});
    benchmark::DoNotOptimize(report);
  }
  state.counters["surface_triangles"] =
      static_cast<double>(detail::eroded_surface(*pair.top->collision).triangles.size());
}
BENCHMARK(BM_RidgedFindContacts)->Unit(benchmark::kMillisecond);

// The first call on freshly built polyhedra: it erodes both coarse surfaces (kept with each polyhedron
// for later calls) before the query. Building the polyhedra themselves, with their coarse surfaces, is
// BM_RidgedBuildPolyhedron.
void BM_RidgedFindContactsCold(benchmark::State& state) {
  const auto& pair = ridged();
  const Eigen::Isometry3d I = Eigen::Isometry3d::Identity();
  for (auto _ : state) {
    state.PauseTiming();
    const auto top = build_polyhedron(pair.top->mesh), bottom = build_polyhedron(pair.bottom->mesh);
    const std::vector<PlacedPolyhedron> environment{{bottom.get(), I}};
    state.ResumeTiming();
    auto report = find_contacts({top.get(), I}, environment, ContactTolerances{});
    benchmark::DoNotOptimize(report);
  }
}
BENCHMARK(BM_RidgedFindContactsCold)->Unit(benchmark::kMillisecond);

// The baseline: FCL's mesh-mesh collision with contacts on the same pair of meshes.
void BM_RidgedFclCollideWithContacts(benchmark::State& state) {
  const auto& pair = ridged();
  auto model = [](const Polyhedron& p) {
    auto bvh = std::make_shared<fcl::BVHModel<fcl::OBBRSSd>>();
    std::vector<fcl::Vector3d> points(p.mesh.vertices_B.begin(), p.mesh.vertices_B.end());
    std::vector<fcl::Triangle> triangles;
    for (const auto& t : p.mesh.triangles) triangles.emplace_back(t[0], t[1], t[2]);
    bvh->beginModel();
    bvh->addSubModel(points, triangles);
    bvh->endModel();
    return bvh;
  };
  fcl::CollisionObjectd a(model(*pair.top)), b(model(*pair.bottom));
  std::size_t contacts = 0;
  for (auto _ : state) {
    fcl::CollisionRequestd request(1000000, true);
    fcl::CollisionResultd result;
    fcl::collide(&a, &b, request, result);
    contacts = result.numContacts();
    benchmark::DoNotOptimize(result);
  }
  state.counters["contacts"] = static_cast<double>(contacts);
}
BENCHMARK(BM_RidgedFclCollideWithContacts)->Unit(benchmark::kMillisecond);

void BM_RidgedBuildPolyhedron(benchmark::State& state) {
  const auto& pair = ridged();
  for (auto _ : state) benchmark::DoNotOptimize(build_polyhedron(pair.top->mesh));
}
BENCHMARK(BM_RidgedBuildPolyhedron)->Unit(benchmark::kMillisecond);

double cpu_seconds() {
  timespec t{};
  clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &t);
  return static_cast<double>(t.tv_sec) + 1e-9 * static_cast<double>(t.tv_nsec);
}

double median(std::vector<double> values) {
  std::sort(values.begin(), values.end());
  return values[values.size() / 2];
}

void BM_RidgedPolyhedronVersusAssimpRead(benchmark::State& state) {
  const auto& pair = ridged();
  const apo::testing::ScratchFolder folder("contact-bench");
  const std::string obj = (folder / "ridged-top.obj").string();
  {
    apo::testing::SimpleMesh simple;
    for (const auto& p : pair.top->mesh.vertices_B) simple.vertices.push_back({p.x(), p.y(), p.z()});
    for (const auto& t : pair.top->mesh.triangles) simple.triangles.push_back({t[0], t[1], t[2]});
    apo::testing::write_obj(simple, obj);
  }
  Eigen::AlignedBox3d box;
  for (const auto& p : pair.top->mesh.vertices_B) box.extend(p);
  const double weld_tolerance = 1e-9 * box.diagonal().norm();
  std::vector<double> reads, builds;
  for (auto _ : state) {
    const double start = cpu_seconds();
    {
      Assimp::Importer importer;
      const aiScene* scene =
          importer.ReadFile(obj, aiProcess_ValidateDataStructure | aiProcess_JoinIdenticalVertices);
      if (scene == nullptr || scene->mNumMeshes == 0) {
        state.SkipWithError("assimp cannot read the mesh");
        return;
      }
      benchmark::DoNotOptimize(scene->mMeshes[0]->mNumFaces);
    }
    const double read = cpu_seconds();
    {
      TriangleMesh mesh = pair.top->mesh;
      weld_vertices(mesh, weld_tolerance);
      validate_solid(mesh, "ridged-top");
      benchmark::DoNotOptimize(build_polyhedron(std::move(mesh)));
    }
    const double built = cpu_seconds();
    reads.push_back(read - start);
    builds.push_back(built - read);
  }
  state.counters["triangles"] = static_cast<double>(pair.top->mesh.triangles.size());
  state.counters["assimp_read_ms"] = 1e3 * median(reads);
  state.counters["polyhedron_ms"] = 1e3 * median(builds);
  state.counters["ratio"] = median(builds) / median(reads);
}
BENCHMARK(BM_RidgedPolyhedronVersusAssimpRead)->Unit(benchmark::kMillisecond);

// The paper's scene after the stick is inserted: the stick's contacts with block, castle and table, and
// its relation.
void BM_PaperSceneStickContactsAndRelation(benchmark::State& state) {
  const std::filesystem::path source(APO_SOURCE_DIR);
  if (!std::filesystem::exists(source / "examples/paper/after-stick.yaml")) {
    state.SkipWithError("no examples/paper");
    return;
  }
  const auto kb = apo::frames::KnowledgeBase::load(source / "kb");
  apo::world::ModelCache cache;
  const auto world = apo::world::load_world(source / "examples/paper/after-stick.yaml",
                                            apo::world::kb_model_resolver(kb), cache);
  const int stick = world.index_of("stick1");
  std::vector<PlacedPolyhedron> environment;
  for (int k = 0; k < static_cast<int>(world.objects.size()); ++k)
    if (k != stick) environment.push_back({world.objects[k].polyhedron.get(), world.objects[k].X_WB});
  const PlacedPolyhedron manipulated{world.objects[stick].polyhedron.get(), world.objects[stick].X_WB};
  char letter = '?';
  for (auto _ : state) {
    const auto report = find_contacts(manipulated, environment, ContactTolerances{});
    letter = relation_letter(classify(contact_normals(report.pairs)).relation);
    benchmark::DoNotOptimize(letter);
  }
  state.SetLabel(std::string("relation ") + letter);
}
BENCHMARK(BM_PaperSceneStickContactsAndRelation)->Unit(benchmark::kMicrosecond);

}  // namespace

BENCHMARK_MAIN();
