// The largest inscribed circle, checked against methods that share none of its code: for convex polygons
// the exact Chebyshev centre (the best vertex of the linear program "r below every edge's distance",
// enumerated over triples of edges); for concave ones and polygons with holes a dense grid whose
// distances Boost.Geometry measures.
#include "engine/geometry/inscribed_circle.hpp"

#include <gtest/gtest.h>

#include <boost/geometry.hpp>
#include <cmath>
#include <random>

#include "engine/geometry/angle.hpp"
#include "engine/geometry/box_mesh.hpp"
#include "engine/geometry/polyhedron.hpp"

namespace apo::geometry {
namespace {

namespace bg = boost::geometry;
using BPoint = bg::model::d2::point_xy<double>;
using BPolygon = bg::model::polygon<BPoint, /*ClockWise=*/false, /*Closed=*/false>;
using Ring = std::vector<Eigen::Vector2d>;

// A convex polygon: 3 to 9 points at random angles on a random ellipse, counter-clockwise.
Ring random_convex(std::mt19937& random) {
  std::uniform_int_distribution<int> count(3, 9);
  std::uniform_real_distribution<double> angle(0.0, 2.0 * kPi), axis(0.02, 0.2), shift(-0.1, 0.1);
  const double a = axis(random), b = axis(random), dx = shift(random), dy = shift(random);
  std::vector<double> angles(static_cast<std::size_t>(count(random)));
  for (double& t : angles) t = angle(random);
  std::sort(angles.begin(), angles.end());
  Ring ring;
  for (double t : angles) ring.emplace_back(dx + a * std::cos(t), dy + b * std::sin(t));
  return ring;
}

// A star-shaped, usually concave polygon: 5 to 14 points at sorted random angles, radii 0.3 to 1 of 0.1 m.
Ring random_star(std::mt19937& random) {
  std::uniform_int_distribution<int> count(5, 14);
  std::uniform_real_distribution<double> angle(0.0, 2.0 * kPi), radius(0.03, 0.1);
  std::vector<double> angles(static_cast<std::size_t>(count(random)));
  for (double& t : angles) t = angle(random);
  std::sort(angles.begin(), angles.end());
  Ring ring;
  for (double t : angles) {
    const double r = radius(random);
    ring.emplace_back(r * std::cos(t), r * std::sin(t));
  }
  return ring;
}

// The exact radius of the largest circle in convex counter-clockwise `ring`: max r subject to
// n_i . x + r <= c_i for every edge (n_i its outward unit normal); the optimum is a vertex where three
// constraints hold with equality.
double chebyshev_radius(const Ring& ring) {
  const std::size_t n = ring.size();
  std::vector<Eigen::Vector2d> normal(n);
  std::vector<double> offset(n);
  for (std::size_t i = 0; i < n; ++i) {
    const Eigen::Vector2d edge = ring[(i + 1) % n] - ring[i];
    normal[i] = Eigen::Vector2d(edge.y(), -edge.x()).normalized();
    offset[i] = normal[i].dot(ring[i]);
  }
  double best = 0.0;
  for (std::size_t i = 0; i < n; ++i) {
    for (std::size_t j = i + 1; j < n; ++j) {
      for (std::size_t k = j + 1; k < n; ++k) {
        Eigen::Matrix3d A;
        A << normal[i].x(), normal[i].y(), 1, normal[j].x(), normal[j].y(), 1, normal[k].x(), normal[k].y(),
            1;
        if (std::abs(A.determinant()) < 1e-12) continue;
        const Eigen::Vector3d x = A.partialPivLu().solve(Eigen::Vector3d(offset[i], offset[j], offset[k]));
        bool feasible = true;
        for (std::size_t m = 0; m < n; ++m)
          feasible = feasible && normal[m].dot(x.head<2>()) + x.z() <= offset[m] + 1e-12;
        if (feasible) best = std::max(best, x.z());
      }
    }
  }
  return best;
}

BPolygon boost_polygon(const std::vector<Ring>& rings) {
  BPolygon polygon;
  for (const Eigen::Vector2d& p : rings[0]) polygon.outer().emplace_back(p.x(), p.y());
  for (std::size_t h = 1; h < rings.size(); ++h) {
    polygon.inners().emplace_back();
    for (const Eigen::Vector2d& p : rings[h]) polygon.inners().back().emplace_back(p.x(), p.y());
  }
  bg::correct(polygon);
  return polygon;
}

// Boost's distance from p to the polygon's boundary, negative outside.
double boost_clearance(const BPolygon& polygon, const Eigen::Vector2d& p) {
  const BPoint q(p.x(), p.y());
  double d = bg::distance(q, bg::model::linestring<BPoint>(polygon.outer().begin(), polygon.outer().end()));
  d = std::min(d, bg::distance(q, BPoint(polygon.outer().back().x(), polygon.outer().back().y())));
  // The closing edge (last to first) of the open ring.
  bg::model::segment<BPoint> closing(polygon.outer().back(), polygon.outer().front());
  d = std::min(d, bg::distance(q, closing));
  for (const auto& inner : polygon.inners()) {
    d = std::min(d, bg::distance(q, bg::model::linestring<BPoint>(inner.begin(), inner.end())));
    d = std::min(d, bg::distance(q, bg::model::segment<BPoint>(inner.back(), inner.front())));
  }
  return bg::within(q, polygon) ? d : -d;
}

// The best clearance on a grid of `steps` x `steps` points over the region's box, and the grid's step.
std::pair<double, double> grid_radius(const BPolygon& polygon, int steps) {
  bg::model::box<BPoint> box;
  bg::envelope(polygon, box);
  const double w = box.max_corner().x() - box.min_corner().x(),
               h = box.max_corner().y() - box.min_corner().y();
  const double step = std::max(w, h) / steps;
  double best = 0.0;
  for (double x = box.min_corner().x(); x <= box.max_corner().x(); x += step) {
    for (double y = box.min_corner().y(); y <= box.max_corner().y(); y += step)
      best = std::max(best, boost_clearance(polygon, {x, y}));
  }
  return {best, step};
}

TEST(InscribedCircle, ARectangleHoldsACircleOfHalfItsShortSideAtItsCentre) {
  const InscribedCircle c = inscribed_circle({{{0, 0}, {0.2, 0}, {0.2, 0.1}, {0, 0.1}}});
  EXPECT_NEAR(c.radius, 0.05, 1e-5);
  EXPECT_NEAR(c.centre.y(), 0.05, 1e-5);
  EXPECT_GE(c.centre.x(), 0.05 - 1e-5);
  EXPECT_LE(c.centre.x(), 0.15 + 1e-5);
}

TEST(InscribedCircle, RandomConvexPolygonsMatchTheExactChebyshevCentre) {
  std::mt19937 random(20261217);
  for (int trial = 0; trial < 200; ++trial) {
    const Ring ring = random_convex(random);
    const InscribedCircle c = inscribed_circle({ring}, 1e-6);
    const double exact = chebyshev_radius(ring);
    EXPECT_NEAR(c.radius, exact, 2e-6) << "trial " << trial;
    // The circle found fits: its centre is inside, at least its radius from every edge.
    EXPECT_GE(boost_clearance(boost_polygon({ring}), c.centre), c.radius - 1e-9) << "trial " << trial;
  }
}

TEST(InscribedCircle, RandomConcavePolygonsMatchABoostGridSearch) {
  std::mt19937 random(1994);
  for (int trial = 0; trial < 60; ++trial) {
    const Ring ring = random_star(random);
    const BPolygon polygon = boost_polygon({ring});
    const InscribedCircle c = inscribed_circle({ring}, 1e-6);
    const auto [grid, step] = grid_radius(polygon, 150);
    // No grid point beats it; it beats the grid by at most half a cell's diagonal.
    EXPECT_GE(c.radius, grid - 1e-6) << "trial " << trial;
    EXPECT_LE(c.radius, grid + step * std::sqrt(0.5) + 1e-6) << "trial " << trial;
    EXPECT_GE(boost_clearance(polygon, c.centre), c.radius - 1e-9) << "trial " << trial;
  }
}

TEST(InscribedCircle, AHoleKeepsTheCircleOutOfIt) {
  // A 0.2 m square with a 0.08 m square hole in the middle (clockwise, as faces give holes).
  const std::vector<Ring> rings = {{{0, 0}, {0.2, 0}, {0.2, 0.2}, {0, 0.2}},
                                   {{0.06, 0.06}, {0.06, 0.14}, {0.14, 0.14}, {0.14, 0.06}}};
  const BPolygon polygon = boost_polygon(rings);
  const InscribedCircle c = inscribed_circle(rings, 1e-6);
  const auto [grid, step] = grid_radius(polygon, 200);
  EXPECT_GE(c.radius, grid - 1e-6);
  EXPECT_LE(c.radius, grid + step * std::sqrt(0.5) + 1e-6);
  EXPECT_GE(boost_clearance(polygon, c.centre), c.radius - 1e-9);
  EXPECT_LT(c.radius, 0.1 - 0.03);  // Smaller than the square's own circle, which the hole cuts.
}

TEST(InscribedCircle, AnEmptyRegionHasNoCircle) {
  EXPECT_EQ(inscribed_circle(std::vector<Ring>{}).radius, 0.0);
  EXPECT_EQ(inscribed_circle(PlanarFace{}).radius, 0.0);
  EXPECT_EQ(inscribed_circle({{{0, 0}, {1, 0}, {2, 0}}}).radius, 0.0);
}

TEST(InscribedCircle, EveryFaceOfABoxHoldsHalfItsShorterSideAtTheFaceCentre) {
  const auto box =
      build_polyhedron(box_mesh(Eigen::Vector3d(-0.03, -0.02, 0), Eigen::Vector3d(0.03, 0.02, 0.1)));
  for (const PlanarFace& face : box->faces) {
    const Eigen::Vector3d size = face.box_B.sizes();
    // The two sides of the face: the box's extents off the normal's axis.
    std::vector<double> sides;
    for (int a = 0; a < 3; ++a) {
      if (std::abs(face.n_B[a]) < 0.5) sides.push_back(size[a]);
    }
    const InscribedCircle c = inscribed_circle(face);
    EXPECT_NEAR(c.radius, 0.5 * std::min(sides[0], sides[1]), 1e-5);
  }
}

}  // namespace
}  // namespace apo::geometry
