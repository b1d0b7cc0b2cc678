// Speed of the relation classifier (target: under 1 us for one contact set), against a baseline in the same
// run: an Eigen SVD of the same 3xN matrix of normals, the least any rank-based classifier must pay.
//
//   build-x/bench/geometry/relation_bench --benchmark_min_time=0.2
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

}  // namespace

BENCHMARK_MAIN();
