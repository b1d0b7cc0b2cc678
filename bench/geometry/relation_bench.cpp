// Speed of the relation classifier (target: under 1 us for one contact set), against a baseline in the same
// run: an Eigen SVD of the same 3xN matrix of normals, the least any rank-based classifier must pay.
//
//   build/bench/geometry/relation_bench --benchmark_min_time=0.2
#include <benchmark/benchmark.h>

#include <Eigen/SVD>
#include <cmath>
#include <vector>

#include "engine/geometry/angle.hpp"
#include "engine/geometry/relation.hpp"

namespace {

using apo::geometry::classify;
using Eigen::Vector3d;

// Contact sets of the paper's examples, by relation.
std::vector<Vector3d> contact_set(int which) {
  const double c = std::cos(2 * apo::geometry::kPi / 3), s = std::sin(2 * apo::geometry::kPi / 3);
  switch (which) {
    case 0:
      return {{0, 0, 1}};  // A: box on table
    case 1:
      return {{1, 0, 0}, {0, 0, 1}};  // C: corner
    case 2:
      return {{1, 0, 0}, {-1, 0, 0}, {0, 1, 0}, {0, -1, 0}};  // E: stick in hole
    case 3:
      return {{1, 0, 0}, {c, s, 0}, {c, -s, 0}};  // E: triangular hole
    case 4:
      return {{1, 0, 0}, {0, 1, 0}, {0, 0, 1}};  // F: room corner
    case 5:
      return {{1, 0, 0}, {0, 1, 0}, {0, 0, 1}, {-1, 0, 0}};  // G: slot on floor
    case 6:
      return {{1, 0, 0}, {-1, 0, 0}, {0, 1, 0}, {0, -1, 0}, {0, 0, 1}};  // H: blind hole
    default:
      return {{1, 0, 0}, {0, 1, 0}, {0, 0, 1}, Vector3d(-1, -1, -1).normalized()};  // I
  }
}

const char* kNames[] = {"A_box_on_table", "C_corner", "E_square_hole", "E_triangle_hole",
                        "F_room_corner",  "G_slot",   "H_blind_hole",  "I_enclosed"};

void BM_Classify(benchmark::State& state) {
  const auto normals = contact_set(static_cast<int>(state.range(0)));
  state.SetLabel(kNames[state.range(0)]);
  for (auto _ : state) {
    auto result = classify(normals);
    benchmark::DoNotOptimize(result);
  }
}
BENCHMARK(BM_Classify)->DenseRange(0, 7);

// Baseline: the singular values of the 3xN matrix of the same normals.
void BM_BaselineEigenSvd(benchmark::State& state) {
  const auto normals = contact_set(static_cast<int>(state.range(0)));
  state.SetLabel(kNames[state.range(0)]);
  Eigen::Matrix3Xd m(3, static_cast<Eigen::Index>(normals.size()));
  for (std::size_t i = 0; i < normals.size(); ++i) m.col(static_cast<Eigen::Index>(i)) = normals[i];
  for (auto _ : state) {
    Eigen::JacobiSVD<Eigen::Matrix3Xd> svd(m);
    benchmark::DoNotOptimize(svd.singularValues());
  }
}
BENCHMARK(BM_BaselineEigenSvd)->DenseRange(0, 7);

// Many distinct normals, as a fine mesh's contact gives: n on a line (directions on one great circle, C)
// and n random in the upper half-space (spatial). The fitted complexity says how the classifier grows.
std::vector<Vector3d> normals_on_a_line(std::int64_t n) {
  std::vector<Vector3d> line;
  for (std::int64_t i = 0; i < n; ++i) line.emplace_back(1.0, 1e-3 * i, 1.0 + 0.5e-3 * i);
  return line;
}

std::vector<Vector3d> normals_in_a_half_space(std::int64_t n) {
  std::vector<Vector3d> normals;
  unsigned seed = 12345;
  const auto next = [&seed] {
    seed = seed * 1103515245u + 12345u;
    return static_cast<double>((seed >> 8) & 0xffff) / 65535.0;
  };
  while (static_cast<std::int64_t>(normals.size()) < n) {
    const Vector3d v(2 * next() - 1, 2 * next() - 1, next());
    if (v.norm() > 0.1 && v.norm() < 1) normals.push_back(v.normalized());
  }
  return normals;
}

template <std::vector<Vector3d> (*normals_of)(std::int64_t)>
void BM_ClassifyNormals(benchmark::State& state) {
  const auto normals = normals_of(state.range(0));
  for (auto _ : state) benchmark::DoNotOptimize(classify(normals));
  state.SetComplexityN(state.range(0));
}
BENCHMARK(BM_ClassifyNormals<normals_on_a_line>)->RangeMultiplier(4)->Range(256, 1 << 16)->Complexity()
    ->Unit(benchmark::kMillisecond);
BENCHMARK(BM_ClassifyNormals<normals_in_a_half_space>)->RangeMultiplier(4)->Range(64, 1 << 14)->Complexity()
    ->Unit(benchmark::kMillisecond);

}  // namespace

BENCHMARK_MAIN();
