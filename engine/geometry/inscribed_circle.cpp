#include "engine/geometry/inscribed_circle.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <queue>

namespace apo::geometry {

namespace {

// Squared distance from p to segment ab.
double segment_distance2(const Eigen::Vector2d& p, const Eigen::Vector2d& a, const Eigen::Vector2d& b) {
  const Eigen::Vector2d ab = b - a;
  const double length2 = ab.squaredNorm();
  const double t = length2 > 0.0 ? std::clamp((p - a).dot(ab) / length2, 0.0, 1.0) : 0.0;
  return (a + t * ab - p).squaredNorm();
}

// One square cell of the search: centre, half side, distance of the centre, best distance inside.
struct Cell {
  Eigen::Vector2d centre;
  double half = 0.0;
  double distance = 0.0;
  double bound = 0.0;
  long order = 0;  // Creation order: breaks ties of `bound` so the search is deterministic.
};

struct ByBound {
  bool operator()(const Cell& a, const Cell& b) const {
    return a.bound != b.bound ? a.bound < b.bound : a.order > b.order;
  }
};

}  // namespace

double signed_boundary_distance(const std::vector<std::vector<Eigen::Vector2d>>& rings,
                                const Eigen::Vector2d& p) {
  bool inside = false;
  double best2 = std::numeric_limits<double>::infinity();
  for (const std::vector<Eigen::Vector2d>& ring : rings) {
    const std::size_t n = ring.size();
    for (std::size_t i = 0, j = n - 1; i < n; j = i++) {
      const Eigen::Vector2d& a = ring[i];
      const Eigen::Vector2d& b = ring[j];
      // Even-odd crossing of the ray from p along +x (a closing repeat adds a zero-length edge: harmless).
      if ((a.y() > p.y()) != (b.y() > p.y()) &&
          p.x() < (b.x() - a.x()) * (p.y() - a.y()) / (b.y() - a.y()) + a.x())
        inside = !inside;
      best2 = std::min(best2, segment_distance2(p, a, b));
    }
  }
  if (!std::isfinite(best2)) return -std::numeric_limits<double>::infinity();
  return (inside ? 1.0 : -1.0) * std::sqrt(best2);
}

InscribedCircle inscribed_circle(const std::vector<std::vector<Eigen::Vector2d>>& rings, double precision) {
  Eigen::AlignedBox2d box;
  for (const auto& ring : rings) {
    for (const Eigen::Vector2d& p : ring) box.extend(p);
  }
  InscribedCircle best;
  if (box.isEmpty()) return best;
  const Eigen::Vector2d size = box.sizes();
  const double side = std::min(size.x(), size.y());
  if (!(side > 0.0)) return best;
  long order = 0;
  auto make = [&](const Eigen::Vector2d& c, double half) {
    const double d = signed_boundary_distance(rings, c);
    return Cell{c, half, d, d + half * std::sqrt(2.0), order++};
  };
  // Start from the box centre, then cover the box with square cells of the shorter side.
  const Cell centre = make(box.center(), 0.0);
  best = {centre.centre, std::max(0.0, centre.distance)};
  std::priority_queue<Cell, std::vector<Cell>, ByBound> queue;
  const double half = 0.5 * side;
  for (double x = box.min().x(); x < box.max().x(); x += side) {
    for (double y = box.min().y(); y < box.max().y(); y += side) queue.push(make({x + half, y + half}, half));
  }
  while (!queue.empty()) {
    const Cell cell = queue.top();
    queue.pop();
    if (cell.distance > best.radius) best = {cell.centre, cell.distance};
    // No point of this cell can beat the best by more than the precision.
    if (cell.bound - best.radius <= precision) continue;
    const double h = 0.5 * cell.half;
    for (const Eigen::Vector2d& offset :
         {Eigen::Vector2d(-h, -h), Eigen::Vector2d(h, -h), Eigen::Vector2d(-h, h), Eigen::Vector2d(h, h)}) {
      queue.push(make(cell.centre + offset, h));
    }
  }
  return best;
}

InscribedCircle inscribed_circle(const PlanarFace& face, double precision) {
  if (face.region_F == nullptr) return {};
  return inscribed_circle(rings_F(face), precision);
}

}  // namespace apo::geometry
