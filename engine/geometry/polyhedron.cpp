#include "engine/geometry/polyhedron.hpp"

#include <algorithm>
#include <boost/geometry.hpp>
#include <cmath>
#include <numeric>
#include <queue>
#include <stdexcept>

#include "engine/geometry/detail/coarse_surface.hpp"
#include "engine/geometry/detail/face_polygon.hpp"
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

// Each triangle's unit normal and area.
struct TriangleShapes {
  std::vector<Eigen::Vector3d> normal;
  std::vector<double> area;
};

TriangleShapes triangle_shapes(const TriangleMesh& mesh) {
  const int n = static_cast<int>(mesh.triangles.size());
  const auto& V = mesh.vertices_B;
  TriangleShapes shapes{std::vector<Eigen::Vector3d>(n), std::vector<double>(n)};
  for (int t = 0; t < n; ++t) {
    const auto& tri = mesh.triangles[t];
    const Eigen::Vector3d c = (V[tri[1]] - V[tri[0]]).cross(V[tri[2]] - V[tri[0]]);
    shapes.area[t] = 0.5 * c.norm();
    shapes.normal[t] = c.normalized();
  }
  return shapes;
}

// The triangles around each vertex, in compressed rows: those of vertex v are around[first[v]] up to
// around[first[v + 1]].
struct VertexTriangles {
  std::vector<int> first, around;
};

VertexTriangles triangles_around_vertices(const TriangleMesh& mesh) {
  const int n = static_cast<int>(mesh.triangles.size());
  VertexTriangles rows{std::vector<int>(mesh.vertices_B.size() + 1, 0), std::vector<int>(3 * n)};
  auto& first = rows.first;
  for (const auto& tri : mesh.triangles)
    for (int c = 0; c < 3; ++c) ++first[tri[c] + 1];
  std::partial_sum(first.begin(), first.end(), first.begin());
  std::vector<int> fill(first.begin(), first.end() - 1);
  for (int t = 0; t < n; ++t)
    for (int c = 0; c < 3; ++c) rows.around[fill[mesh.triangles[t][c]]++] = t;
  return rows;
}

// Groups of triangles, one a face, grown from the largest triangles: a triangle joins when it shares a
// vertex with the face, its normal is within the angle tolerance of the seed's and its corners are on
// the seed's plane.
std::vector<std::vector<int>> grow_faces(const TriangleMesh& mesh, const TriangleShapes& shapes,
                                         const MergeTolerances& tolerances) {
  const int n = static_cast<int>(mesh.triangles.size());
  const auto& V = mesh.vertices_B;
  const std::vector<Eigen::Vector3d>& normal = shapes.normal;  // Not a structured binding: clang 14
  const std::vector<double>& area = shapes.area;                 // cannot capture one in a lambda.
  const VertexTriangles rows = triangles_around_vertices(mesh);
  std::vector<int> order(n);
  std::iota(order.begin(), order.end(), 0);
  std::stable_sort(order.begin(), order.end(), [&](int a, int b) { return area[a] > area[b]; });
  std::vector<int> face_of(n, -1);
  std::vector<std::vector<int>> groups;
  const double min_cos = std::cos(tolerances.angle);
  auto on_seed_plane = [&](const Eigen::Vector3i& triangle, const Eigen::Vector3d& n_seed, double d_seed) {
    for (int c = 0; c < 3; ++c)
      if (!(std::abs(n_seed.dot(V[triangle[c]]) - d_seed) <= tolerances.distance)) return false;
    return true;
  };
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
        for (int j = rows.first[tri[c]]; j < rows.first[tri[c] + 1]; ++j) {
          const int u = rows.around[j];
          if (face_of[u] >= 0 || normal[u].dot(n_seed) < min_cos) continue;
          if (!on_seed_plane(mesh.triangles[u], n_seed, d_seed)) continue;
          face_of[u] = id;
          members.push_back(u);
        }
    }
    groups.push_back(std::move(members));
  }
  return groups;
}

// The face frame F of a group in B: z the area-weighted mean normal, x along the longest boundary edge
// (so that it turns with the body), origin at the area centroid.
Eigen::Isometry3d face_frame(const TriangleMesh& mesh, const TriangleShapes& shapes,
                             const std::vector<int>& members,
                             const std::vector<detail::DirectedEdge>& edges) {
  const auto& V = mesh.vertices_B;
  Eigen::Vector3d weighted_normal = Eigen::Vector3d::Zero(), weighted_centroid = Eigen::Vector3d::Zero();
  double total_area = 0.0;
  for (int t : members) {
    const auto& tri = mesh.triangles[t];
    weighted_normal += shapes.area[t] * shapes.normal[t];
    weighted_centroid += shapes.area[t] * (V[tri[0]] + V[tri[1]] + V[tri[2]]) / 3.0;
    total_area += shapes.area[t];
  }
  const Eigen::Vector3d n_B = weighted_normal.normalized();
  const Eigen::Vector3d centroid_B = weighted_centroid / total_area;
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
  Eigen::Isometry3d X_BF = Eigen::Isometry3d::Identity();
  X_BF.linear().col(0) = x_B;
  X_BF.linear().col(1) = n_B.cross(x_B);
  X_BF.linear().col(2) = n_B;
  X_BF.translation() = centroid_B;
  return X_BF;
}

// A closed Boost.Geometry ring of an open ring of points.
template <typename Ring>
Ring closed_ring(const std::vector<Point2>& open) {
  Ring ring;
  for (const auto& p : open) bg::append(ring, p);
  bg::append(ring, open.front());
  return ring;
}

// Loops to polygons: counter-clockwise loops are outer rings, clockwise ones holes of the smallest outer
// ring that holds them; loops of no area (T-junction slivers) are dropped. False when a hole lies in no
// outer ring (the region is then incomplete).
bool region_of_loops(const std::vector<std::vector<Point2>>& rings, double min_ring_area,
                     MultiPolygon2& region) {
  std::vector<const std::vector<Point2>*> holes;
  for (const auto& ring : rings) {
    const double a = detail::ring_signed_area(ring);
    if (a > min_ring_area) {
      Polygon2 polygon;
      polygon.outer() = closed_ring<Polygon2::ring_type>(ring);
      region.push_back(std::move(polygon));
    } else if (a < -min_ring_area) {
      holes.push_back(&ring);
    }
  }
  for (const auto* ring : holes) {
    int best = -1;
    double best_area = 0.0;
    for (int k = 0; k < static_cast<int>(region.size()); ++k) {
      const double a = bg::area(region[k].outer());
      if (bg::covered_by(ring->front(), region[k].outer()) && (best < 0 || a < best_area)) {
        best = k;
        best_area = a;
      }
    }
    if (best < 0) return false;
    region[best].inners().push_back(closed_ring<Polygon2::ring_type>(*ring));
  }
  return true;
}

// The rings without their collinear corners (within `tolerance`, metres).
void simplify_rings(MultiPolygon2& region, double tolerance) {
  auto simplify_ring = [&](Polygon2::ring_type& ring) {
    if (ring.size() < 5) return;
    std::vector<Point2> open(ring.begin(), ring.end() - 1);
    drop_collinear(open, tolerance);
    ring.assign(open.begin(), open.end());
    ring.push_back(open.front());
  };
  for (auto& polygon : region) {
    simplify_ring(polygon.outer());
    for (auto& inner : polygon.inners()) simplify_ring(inner);
  }
}

// The face's corners in B, its box and its radius, from its region.
void add_corners(PlanarFace& face, const MultiPolygon2& region) {
  auto add_ring = [&](const Polygon2::ring_type& ring) {
    for (std::size_t i = 0; i + 1 < ring.size(); ++i) {
      const Eigen::Vector3d p_B = face.X_BF * Eigen::Vector3d(ring[i].x(), ring[i].y(), 0.0);
      face.corners_B.push_back(p_B);
      face.box_B.extend(p_B);
      face.radius = std::max(face.radius, std::hypot(ring[i].x(), ring[i].y()));
    }
  };
  for (const auto& polygon : region) {
    add_ring(polygon.outer());
    for (const auto& inner : polygon.inners()) add_ring(inner);
  }
}

// One group of triangles as a planar face: its frame, its region (from its boundary loops when they make
// a valid polygon of the triangles' projected area, else the union of its triangles), corners and box.
// `loops` receives the boundary loops when they are good (for the coarse surface), else stays empty.
PlanarFace make_face(const TriangleMesh& mesh, const TriangleShapes& shapes, std::vector<int> members,
                     double diagonal, std::vector<std::vector<int>>& loops) {
  const auto& V = mesh.vertices_B;
  PlanarFace face;
  const std::vector<detail::DirectedEdge> edges = detail::boundary_edges(mesh, members, 1e-7 * diagonal);
  bool loops_ok = detail::chain_loops(edges, loops);
  face.X_BF = face_frame(mesh, shapes, members, edges);
  face.n_B = face.X_BF.linear().col(2);
  face.offset = face.n_B.dot(face.X_BF.translation());
  const Eigen::Isometry3d X_FB = face.X_BF.inverse();
  auto to_plane = [&](int v) {
    const Eigen::Vector3d p_F = X_FB * V[v];
    return Point2(p_F.x(), p_F.y());
  };
  std::vector<std::vector<Point2>> rings;
  for (const auto& loop : loops) {
    std::vector<Point2> ring;
    for (int v : loop) ring.push_back(to_plane(v));
    rings.push_back(std::move(ring));
  }
  const double min_ring_area = 1e-12 * diagonal * diagonal;
  MultiPolygon2 region;
  loops_ok = region_of_loops(rings, min_ring_area, region) && loops_ok;
  // Check against the triangles: a valid polygon of their projected area, else their union.
  double projected_area = 0.0;
  for (int t : members) projected_area += shapes.area[t] * shapes.normal[t].dot(face.n_B);
  if (!loops_ok || region.empty() || !bg::is_valid(region) ||
      std::abs(bg::area(region) - projected_area) > 1e-6 * projected_area + min_ring_area) {
    std::vector<std::vector<Point2>> triangles_F;
    for (int t : members) {
      const auto& tri = mesh.triangles[t];
      triangles_F.push_back({to_plane(tri[0]), to_plane(tri[1]), to_plane(tri[2])});
    }
    region = union_of_triangles(triangles_F);
  }
  face.area = bg::area(region);
  // The area, which orders the faces, is kept as computed before the collinear corners go.
  simplify_rings(region, 1e-9 * diagonal);
  add_corners(face, region);
  face.region_F = std::make_shared<const detail::FaceRegion>(detail::FaceRegion{std::move(region)});
  face.triangles = std::move(members);
  if (!loops_ok) loops.clear();
  return face;
}

}  // namespace

std::shared_ptr<const Polyhedron> build_polyhedron(TriangleMesh mesh, const MergeTolerances& tolerances) {
  if (mesh.triangles.empty()) throw std::invalid_argument("build_polyhedron: a mesh without triangles");
  auto polyhedron = std::make_shared<Polyhedron>();
  for (const auto& p : mesh.vertices_B) polyhedron->box_B.extend(p);
  const double diagonal = polyhedron->box_B.diagonal().norm();
  const TriangleShapes shapes = triangle_shapes(mesh);
  std::vector<std::vector<int>> groups = grow_faces(mesh, shapes, tolerances);

  // Each group becomes a face; its boundary loops, where good, make the coarse surface.
  std::vector<FaceBoundary> boundaries;
  boundaries.reserve(groups.size());
  for (auto& members : groups) {
    std::vector<std::vector<int>> loops;
    PlanarFace face = make_face(mesh, shapes, std::move(members), diagonal, loops);
    boundaries.push_back({{}, face.X_BF, std::move(loops)});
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
