#include "engine/geometry/planar_face.hpp"

#include "engine/geometry/detail/face_polygon.hpp"

namespace apo::geometry {

std::vector<std::vector<Eigen::Vector2d>> rings_F(const PlanarFace& face) {
  std::vector<std::vector<Eigen::Vector2d>> out;
  if (face.region_F == nullptr) return out;
  const auto add = [&](const Polygon2::ring_type& ring) {
    std::vector<Eigen::Vector2d>& points = out.emplace_back();
    for (const Point2& p : ring) points.emplace_back(p.x(), p.y());
  };
  for (const Polygon2& polygon : polygon_F(face)) {
    add(polygon.outer());
    for (const auto& inner : polygon.inners()) add(inner);
  }
  return out;
}

}  // namespace apo::geometry
