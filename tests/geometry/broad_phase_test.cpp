// The face-plane index never misses a face that the exact test accepts (seeded random faces against a
// brute-force scan), and it leaves most faces out.
#include "engine/geometry/detail/broad_phase.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <random>
#include <set>

#include "engine/geometry/angle.hpp"

namespace apo::geometry {
namespace {

TEST(FacePlaneIndex, ReturnsEveryOppositeCoplanarFace) {
  std::mt19937 rng(11);
  std::normal_distribution<double> normal(0.0, 1.0);
  std::uniform_real_distribution<double> offset(-0.5, 0.5);
  std::vector<PlanarFace> faces(3000);
  for (auto& f : faces) {
    f.n_B = Eigen::Vector3d(normal(rng), normal(rng), normal(rng)).normalized();
    f.offset = offset(rng);
  }
  const double angle = radians(2.0), margin = 0.01;
  const FacePlaneIndex index(faces, angle);
  std::size_t returned = 0;
  for (int q = 0; q < 300; ++q) {
    // Queries near some face's opposite, and random ones.
    Eigen::Vector3d m = Eigen::Vector3d(normal(rng), normal(rng), normal(rng)).normalized();
    double d = offset(rng);
    if (q % 2 == 0) {
      const auto& f = faces[q];
      m = (-f.n_B + 0.02 * Eigen::Vector3d(normal(rng), normal(rng), normal(rng))).normalized();
      d = -f.offset + 0.005;
    }
    std::vector<int> found;
    index.query_opposite(m, d, angle, margin, found);
    returned += found.size();
    const std::set<int> found_set(found.begin(), found.end());
    for (int i = 0; i < static_cast<int>(faces.size()); ++i) {
      const bool accepted =
          faces[i].n_B.dot(-m) >= std::cos(angle) && std::abs(faces[i].offset + d) <= margin;
      if (accepted) {
        EXPECT_TRUE(found_set.count(i)) << "query " << q << " missed face " << i;
      }
    }
  }
  EXPECT_LT(returned, 300u * faces.size() / 100);  // far fewer than all pairs
}

TEST(FacePlaneIndex, WideQueriesScanEverything) {
  std::vector<PlanarFace> faces(4);
  faces[0].n_B = Eigen::Vector3d::UnitX();
  faces[1].n_B = -Eigen::Vector3d::UnitX();
  faces[2].n_B = Eigen::Vector3d(1, 1, 0).normalized();
  faces[3].n_B = Eigen::Vector3d::UnitZ();
  const FacePlaneIndex index(faces, 0.01);
  std::vector<int> found;
  index.query_opposite(-Eigen::Vector3d::UnitX(), 0.0, 0.8, 1.0, found);  // 46 degrees
  std::sort(found.begin(), found.end());
  EXPECT_TRUE(std::binary_search(found.begin(), found.end(), 0));
  EXPECT_TRUE(std::binary_search(found.begin(), found.end(), 2));
}

}  // namespace
}  // namespace apo::geometry
