#include "engine/geometry/polyhedron.hpp"

#include <algorithm>
#include <boost/geometry.hpp>
#include <cmath>
#include <numeric>
#include <queue>
#include <stdexcept>

#include "engine/geometry/coarse_surface.hpp"
#include "engine/geometry/penetration.hpp"

namespace bg = boost::geometry;

namespace apo::geometry {

namespace {

// Removes the corners of a closed ring (first point not repeated) that lie within `tolerance` (metres) of
// the line through their neighbours: the T-junction points along a straight edge, which would only slow
// every polygon operation down.
void drop_collinear(std::vector<Point2>& ring, double tolerance) {
  auto off_line = [&](const Point2& p, const Point2& a, const Point2& b) {
    const double dx = b.x() - a.x(), dy = b.y() - a.y();
    const double length = std::hypot(dx, dy);
    if (!(length > 0.0)) return std::hypot(p.x() - a.x(), p.y() - a.y());
    return std::abs(dx * (p.y() - a.y()) - dy * (p.x() - a.x())) / length;
  };
  for (bool removed = true; removed && ring.size() > 3;) {
    removed = false;
    std::vector<Point2> kept;
    kept.reserve(ring.size());
    const std::size_t n = ring.size();
    for (std::size_t i = 0; i < n; ++i) {
      const Point2& prev = kept.empty() ? ring[n - 1] : kept.back();
      const Point2& next = ring[(i + 1) % n];
      if (n - (i - kept.size()) > 3 && off_line(ring[i], prev, next) <= tolerance) {
        removed = true;
        continue;
      }
      kept.push_back(ring[i]);
    }
    ring = std::move(kept);
  }
}

// The union of the face's triangles in F's plane, cascaded pairwise (the fallback when the boundary
// loops do not make a valid polygon).
MultiPolygon2 union_of_triangles(const std::vector<std::vector<Point2>>& triangles) {
  std::vector<MultiPolygon2> level;
  for (const auto& t : triangles) {
    Polygon2 polygon;
    for (const auto& p : t) bg::append(polygon.outer(), p);
    bg::append(polygon.outer(), t.front());
    bg::correct(polygon);
    level.push_back(MultiPolygon2{polygon});
  }
  while (level.size() > 1) {
    std::vector<MultiPolygon2> next;
    for (std::size_t i = 0; i + 1 < level.size(); i += 2) {
      MultiPolygon2 merged;
      bg::union_(level[i], level[i + 1], merged);
      next.push_back(std::move(merged));
    }
    if (level.size() % 2 == 1) next.push_back(std::move(level.back()));
    level = std::move(next);
  }
  return level.empty() ? MultiPolygon2{} : level.front();
}

}  // namespace

std::shared_ptr<const Polyhedron> build_polyhedron(TriangleMesh mesh, const MergeTolerances& tolerances) {
  if (mesh.triangles.empty()) throw std::invalid_argument("build_polyhedron: a mesh without triangles");
  auto polyhedron = std::make_shared<Polyhedron>();
  const int n = static_cast<int>(mesh.triangles.size());
  const auto& V = mesh.vertices_B;
  for (const auto& p : V) polyhedron->box_B.extend(p);
  const double diagonal = polyhedron->box_B.diagonal().norm();

  // Each triangle's unit normal and area.
  std::vector<Eigen::Vector3d> normal(n);
  std::vector<double> area(n);
  for (int t = 0; t < n; ++t) {
    const auto& tri = mesh.triangles[t];
    const Eigen::Vector3d c = (V[tri[1]] - V[tri[0]]).cross(V[tri[2]] - V[tri[0]]);
    area[t] = 0.5 * c.norm();
    normal[t] = c.normalized();
  }

  // Triangles around each vertex (compressed rows).
  std::vector<int> first(V.size() + 1, 0), around(3 * n);
  for (const auto& tri : mesh.triangles)
    for (int c = 0; c < 3; ++c) ++first[tri[c] + 1];
  std::partial_sum(first.begin(), first.end(), first.begin());
  {
    std::vector<int> fill(first.begin(), first.end() - 1);
    for (int t = 0; t < n; ++t)
      for (int c = 0; c < 3; ++c) around[fill[mesh.triangles[t][c]]++] = t;
  }

  // Grow faces from the largest triangles: a triangle joins when it shares a vertex with the face, its
  // normal is within the angle tolerance of the seed's and its corners are on the seed's plane.
  std::vector<int> order(n);
  std::iota(order.begin(), order.end(), 0);
  std::stable_sort(order.begin(), order.end(), [&](int a, int b) { return area[a] > area[b]; });
  std::vector<int> face_of(n, -1);
  std::vector<std::vector<int>> groups;
  const double min_cos = std::cos(tolerances.angle);
  for (int seed : order) {
    if (face_of[seed] >= 0) continue;
    const int id = static_cast<int>(groups.size());
    const Eigen::Vector3d n_seed = normal[seed];
    const double d_seed = n_seed.dot(V[mesh.triangles[seed][0]]);
    std::vector<int> members{seed};
    face_of[seed] = id;
    for (std::size_t k = 0; k < members.size(); ++k) {
      const auto& tri = mesh.triangles[members[k]];
      for (int c = 0; c < 3; ++c)
        for (int j = first[tri[c]]; j < first[tri[c] + 1]; ++j) {
          const int u = around[j];
          if (face_of[u] >= 0 || normal[u].dot(n_seed) < min_cos) continue;
          const auto& other = mesh.triangles[u];
          bool on_plane = true;
          for (int cc = 0; cc < 3 && on_plane; ++cc) {
            on_plane = std::abs(n_seed.dot(V[other[cc]]) - d_seed) <= tolerances.distance;
          }
          if (!on_plane) continue;
          face_of[u] = id;
          members.push_back(u);
        }
    }
    groups.push_back(std::move(members));
  }

  // Each group becomes a face: mean plane, frame, boundary polygon.
  std::vector<FaceBoundary> boundaries;
  boundaries.reserve(groups.size());
  for (auto& members : groups) {
    PlanarFace face;
    Eigen::Vector3d weighted_normal = Eigen::Vector3d::Zero(), weighted_centroid = Eigen::Vector3d::Zero();
    double total_area = 0.0;
    for (int t : members) {
      const auto& tri = mesh.triangles[t];
      weighted_normal += area[t] * normal[t];
      weighted_centroid += area[t] * (V[tri[0]] + V[tri[1]] + V[tri[2]]) / 3.0;
      total_area += area[t];
    }
    const Eigen::Vector3d n_B = weighted_normal.normalized();
    const Eigen::Vector3d centroid_B = weighted_centroid / total_area;

    // Boundary loops of the group (vertex ids).
    std::vector<std::vector<int>> loops;
    const std::vector<detail::DirectedEdge> edges = detail::boundary_edges(mesh, members, 1e-7 * diagonal);
    bool loops_ok = detail::chain_loops(edges, loops);

    // The face frame: z the normal, x along the longest boundary edge (so that it turns with the body).
    Eigen::Vector3d x_B = Eigen::Vector3d::Zero();
    double longest = 0.0;
    for (const auto& e : edges) {
      const Eigen::Vector3d d = V[e.b] - V[e.a];
      if (d.norm() > longest) {
        longest = d.norm();
        x_B = d;
      }
    }
    x_B -= x_B.dot(n_B) * n_B;
    if (x_B.norm() < 1e-12) x_B = n_B.unitOrthogonal();
    x_B.normalize();
    face.X_BF.linear().col(0) = x_B;
    face.X_BF.linear().col(1) = n_B.cross(x_B);
    face.X_BF.linear().col(2) = n_B;
    face.X_BF.translation() = centroid_B;
    face.n_B = n_B;
    face.offset = n_B.dot(centroid_B);
    const Eigen::Isometry3d X_FB = face.X_BF.inverse();
    auto to_plane = [&](int v) {
      const Eigen::Vector3d p_F = X_FB * V[v];
      return Point2(p_F.x(), p_F.y());
    };

    // Loops to polygons: counter-clockwise loops are outer rings, clockwise ones holes of the smallest
    // outer ring that holds them; loops of no area (T-junction slivers) are dropped.
    const double min_ring_area = 1e-12 * diagonal * diagonal;
    std::vector<std::vector<Point2>> outers, holes;
    for (const auto& loop : loops) {
      std::vector<Point2> ring;
      for (int v : loop) ring.push_back(to_plane(v));
      const double a = detail::ring_signed_area(ring);
      if (a > min_ring_area) {
        outers.push_back(std::move(ring));
      } else if (a < -min_ring_area) {
        holes.push_back(std::move(ring));
      }
    }
    MultiPolygon2 region;
    for (const auto& ring : outers) {
      Polygon2 polygon;
      for (const auto& p : ring) bg::append(polygon.outer(), p);
      bg::append(polygon.outer(), ring.front());
      region.push_back(std::move(polygon));
    }
    for (const auto& ring : holes) {
      int best = -1;
      double best_area = 0.0;
      for (int k = 0; k < static_cast<int>(region.size()); ++k) {
        const double a = bg::area(region[k].outer());
        if (bg::covered_by(ring.front(), region[k].outer()) && (best < 0 || a < best_area)) {
          best = k;
          best_area = a;
        }
      }
      if (best < 0) {
        loops_ok = false;
        break;
      }
      Polygon2::ring_type inner;
      for (const auto& p : ring) bg::append(inner, p);
      bg::append(inner, ring.front());
      region[best].inners().push_back(std::move(inner));
    }
    // Check against the triangles: a valid polygon of their projected area, else their union.
    double projected_area = 0.0;
    for (int t : members) projected_area += area[t] * normal[t].dot(n_B);
    if (!loops_ok || region.empty() || !bg::is_valid(region) ||
        std::abs(bg::area(region) - projected_area) > 1e-6 * projected_area + min_ring_area) {
      std::vector<std::vector<Point2>> triangles_F;
      for (int t : members) {
        const auto& tri = mesh.triangles[t];
        triangles_F.push_back({to_plane(tri[0]), to_plane(tri[1]), to_plane(tri[2])});
      }
      region = union_of_triangles(triangles_F);
    }
    face.polygon_F = std::move(region);
    face.area = bg::area(face.polygon_F);
    // The rings without their collinear corners (the area, which orders the faces, is kept as computed).
    auto simplify_ring = [&](Polygon2::ring_type& ring) {
      if (ring.size() < 5) return;
      std::vector<Point2> open(ring.begin(), ring.end() - 1);
      drop_collinear(open, 1e-9 * diagonal);
      ring.assign(open.begin(), open.end());
      ring.push_back(open.front());
    };
    for (auto& polygon : face.polygon_F) {
      simplify_ring(polygon.outer());
      for (auto& inner : polygon.inners()) simplify_ring(inner);
    }

    // Corners in B, box and radius.
    auto add_ring = [&](const Polygon2::ring_type& ring) {
      for (std::size_t i = 0; i + 1 < ring.size(); ++i) {
        const Eigen::Vector3d p_B = face.X_BF * Eigen::Vector3d(ring[i].x(), ring[i].y(), 0.0);
        face.corners_B.push_back(p_B);
        face.box_B.extend(p_B);
        face.radius = std::max(face.radius, std::hypot(ring[i].x(), ring[i].y()));
      }
    };
    for (const auto& polygon : face.polygon_F) {
      add_ring(polygon.outer());
      for (const auto& inner : polygon.inners()) add_ring(inner);
    }
    face.triangles = std::move(members);
    boundaries.push_back({{}, face.X_BF, loops_ok ? std::move(loops) : std::vector<std::vector<int>>{}});
    polyhedron->faces.push_back(std::move(face));
  }
  // The same surface with a few triangles a face, for the interpenetration test.
  for (std::size_t f = 0; f < boundaries.size(); ++f)
    boundaries[f].triangles = polyhedron->faces[f].triangles;
  TriangleMesh surface = coarse_surface(mesh, boundaries);

  // Faces by decreasing area (ties by their first triangle), so that ids do not depend on hash order.
  std::stable_sort(polyhedron->faces.begin(), polyhedron->faces.end(),
                   [](const PlanarFace& a, const PlanarFace& b) { return a.area > b.area; });
  polyhedron->plane_index = FacePlaneIndex(polyhedron->faces, 0.2);
  polyhedron->volume = signed_volume(mesh);
  polyhedron->collision = detail::make_collision_model(mesh, std::move(surface));
  polyhedron->mesh = std::move(mesh);
  return polyhedron;
}

std::shared_ptr<const Polyhedron> load_polyhedron(const std::filesystem::path& path, double scale,
                                                  const MergeTolerances& tolerances) {
  return build_polyhedron(load_mesh(path, scale), tolerances);
}

}  // namespace apo::geometry
