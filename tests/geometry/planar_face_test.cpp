// The rings of a planar face, as modules after geometry read them (no Boost): checked against a box of
// known sides, whose every face is one rectangle.
#include "engine/geometry/planar_face.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "engine/geometry/box_mesh.hpp"
#include "engine/geometry/polyhedron.hpp"

namespace apo::geometry {
namespace {

// Signed area of a closed ring by the shoelace formula (positive when counter-clockwise).
double shoelace(const std::vector<Eigen::Vector2d>& ring) {
  double twice = 0.0;
  for (std::size_t i = 0; i + 1 < ring.size(); ++i)
    twice += ring[i].x() * ring[i + 1].y() - ring[i + 1].x() * ring[i].y();
  return 0.5 * twice;
}

TEST(PlanarFace, EachFaceOfARandomBoxIsOneClosedCounterClockwiseRectangleOfItsSides) {
  std::mt19937 random(1217);
  std::uniform_real_distribution<double> side(0.01, 0.2);
  for (int trial = 0; trial < 20; ++trial) {
    const Eigen::Vector3d size(side(random), side(random), side(random));
    const auto polyhedron = build_polyhedron(box_mesh(-0.5 * size, 0.5 * size));
    ASSERT_EQ(polyhedron->faces.size(), 6u);
    for (const PlanarFace& face : polyhedron->faces) {
      const auto rings = rings_F(face);
      ASSERT_EQ(rings.size(), 1u) << "a rectangle has no hole";
      const std::vector<Eigen::Vector2d>& ring = rings.front();
      EXPECT_TRUE(ring.front().isApprox(ring.back())) << "the ring is closed";
      // The sides of the face are the two box sides across its normal.
      const Eigen::Vector3d n = face.n_B.cwiseAbs();
      const int axis = n.x() > 0.5 ? 0 : n.y() > 0.5 ? 1 : 2;
      const double expected = size.prod() / size[axis];
      EXPECT_NEAR(shoelace(ring), expected, 1e-12) << "counter-clockwise, of area side x side";
      // Every ring point lies on the box's face, placed by the face frame.
      for (const Eigen::Vector2d& p : ring) {
        const Eigen::Vector3d p_B = face.X_BF * Eigen::Vector3d(p.x(), p.y(), 0.0);
        EXPECT_NEAR(std::abs(p_B[axis]), 0.5 * size[axis], 1e-12);
      }
    }
  }
}

TEST(PlanarFace, ADefaultFaceHasNoRings) { EXPECT_TRUE(rings_F(PlanarFace{}).empty()); }

}  // namespace
}  // namespace apo::geometry
