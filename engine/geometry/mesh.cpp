#include "engine/geometry/mesh.hpp"

#include <assimp/DefaultIOSystem.h>
#include <assimp/postprocess.h>
#include <assimp/scene.h>

#include <Eigen/Geometry>
#include <algorithm>
#include <assimp/Importer.hpp>
#include <cmath>
#include <cstdint>
#include <functional>
#include <limits>
#include <queue>
#include <sstream>
#include <unordered_map>

#include "engine/core/input_error.hpp"
#include "engine/core/input_file.hpp"
#include "engine/geometry/detail/coarse_surface.hpp"

namespace apo::geometry {

namespace {

std::string format_point(const Eigen::Vector3d& p) {
  std::ostringstream s;
  s << "(" << p.x() << ", " << p.y() << ", " << p.z() << ")";
  return s.str();
}

double bounding_diagonal(const std::vector<Eigen::Vector3d>& points) {
  if (points.empty()) return 0.0;
  Eigen::AlignedBox3d box;
  for (const auto& p : points) box.extend(p);
  return box.diagonal().norm();
}

// One side of an edge: the edge a->b as triangle `triangle` winds it.
struct HalfEdge {
  int a = 0, b = 0, triangle = 0;
  std::uint64_t key() const {
    const auto lo = static_cast<std::uint64_t>(std::min(a, b)),
               hi = static_cast<std::uint64_t>(std::max(a, b));
    return (lo << 32) | hi;
  }
};

// Two triangles sharing an edge; `same_direction` when both wind it the same way (inconsistent).
struct Adjacency {
  int t1 = 0, t2 = 0;
  bool same_direction = false;
  int a = 0, b = 0;  // The shared edge's vertices.
};

// Groups half-edges by undirected edge: pairs become adjacencies, unpaired ones are returned. The sides of
// an edge with more than two are added to `non_manifold` as one group.
std::vector<HalfEdge> match_half_edges(std::vector<HalfEdge> half_edges, std::vector<Adjacency>& adjacency,
                                       std::vector<std::vector<HalfEdge>>& non_manifold) {
  std::sort(half_edges.begin(), half_edges.end(),
            [](const HalfEdge& x, const HalfEdge& y) { return x.key() < y.key(); });
  std::vector<HalfEdge> unmatched;
  for (std::size_t i = 0; i < half_edges.size();) {
    std::size_t j = i;
    while (j < half_edges.size() && half_edges[j].key() == half_edges[i].key()) ++j;
    const std::size_t count = j - i;
    if (count == 2) {
      adjacency.push_back({half_edges[i].triangle, half_edges[i + 1].triangle,
                           half_edges[i].a == half_edges[i + 1].a, half_edges[i].a, half_edges[i].b});
    } else if (count > 2) {
      non_manifold.emplace_back(half_edges.begin() + static_cast<std::ptrdiff_t>(i),
                                half_edges.begin() + static_cast<std::ptrdiff_t>(j));
    } else {
      // A boundary edge (or one piece of a T-junction): unresolved.
      unmatched.push_back(half_edges[i]);
    }
    i = j;
  }
  return unmatched;
}

// Splits each unmatched half-edge at the end points of other unmatched half-edges that lie on it (the
// T-junctions of CAD exports), so that the pieces can be matched.
std::vector<HalfEdge> split_at_t_junctions(const std::vector<HalfEdge>& unmatched,
                                           const std::vector<Eigen::Vector3d>& vertices, double tolerance) {
  std::vector<detail::DirectedEdge> edges;
  edges.reserve(unmatched.size());
  for (const auto& h : unmatched) edges.push_back({h.a, h.b});
  std::vector<int> origin;
  std::vector<HalfEdge> pieces;
  const auto split = detail::split_at_t_junctions(edges, vertices, tolerance, origin);
  pieces.reserve(split.size());
  for (std::size_t k = 0; k < split.size(); ++k)
    pieces.push_back({split[k].a, split[k].b, unmatched[origin[k]].triangle});
  return pieces;
}

}  // namespace

namespace detail {

std::vector<DirectedEdge> split_at_t_junctions(const std::vector<DirectedEdge>& edges,
                                               const std::vector<Eigen::Vector3d>& vertices_B,
                                               double tolerance, std::vector<int>& origin) {
  std::vector<int> ends;
  ends.reserve(2 * edges.size());
  for (const auto& e : edges) {
    ends.push_back(e.a);
    ends.push_back(e.b);
  }
  std::sort(ends.begin(), ends.end());
  ends.erase(std::unique(ends.begin(), ends.end()), ends.end());
  std::vector<DirectedEdge> pieces;
  origin.clear();
  if (edges.empty()) return pieces;
  // The end points in a uniform grid (cells about an edge long), so that an edge tests the end points of
  // the cells its box (grown by `tolerance`) covers rather than all of them: near-linear where the edges
  // are of similar length instead of quadratic (a planar face of a 100k-triangle mesh has thousands).
  // An edge whose box covers more cells than there are end points tests them all. The end points found
  // are the same either way, and sorted by (parameter, vertex) they come out in the same order.
  Eigen::AlignedBox3d box;
  for (int v : ends) box.extend(vertices_B[v]);
  double length_sum = 0.0;
  for (const auto& e : edges) length_sum += (vertices_B[e.b] - vertices_B[e.a]).norm();
  constexpr double kMaxCells = 1 << 20;  // Per axis: cell coordinates fit 21 bits.
  const double extent = box.sizes().maxCoeff();
  const double cell = std::max({length_sum / static_cast<double>(edges.size()), tolerance, extent / kMaxCells,
                                std::numeric_limits<double>::min()});
  const Eigen::Vector3d low = box.min();
  auto cell_of = [&](const Eigen::Vector3d& p) {
    const Eigen::Vector3d c = ((p - low) / cell).array().floor().max(0.0).min(kMaxCells);
    return Eigen::Vector3<std::int64_t>(c.cast<std::int64_t>());
  };
  auto key_of = [](const Eigen::Vector3<std::int64_t>& c) {
    return static_cast<std::uint64_t>(c.x()) << 42 | static_cast<std::uint64_t>(c.y()) << 21 |
           static_cast<std::uint64_t>(c.z());
  };
  std::vector<std::pair<std::uint64_t, int>> by_cell;
  by_cell.reserve(ends.size());
  for (int v : ends) by_cell.push_back({key_of(cell_of(vertices_B[v])), v});
  std::sort(by_cell.begin(), by_cell.end());
  std::unordered_map<std::uint64_t, std::pair<std::size_t, std::size_t>> cells;  // key -> [begin, end)
  cells.reserve(by_cell.size());
  for (std::size_t i = 0; i < by_cell.size();) {
    std::size_t j = i;
    while (j < by_cell.size() && by_cell[j].first == by_cell[i].first) ++j;
    cells.emplace(by_cell[i].first, std::make_pair(i, j));
    i = j;
  }
  std::vector<std::pair<double, int>> inside;
  for (std::size_t i = 0; i < edges.size(); ++i) {
    const DirectedEdge& e = edges[i];
    const Eigen::Vector3d p = vertices_B[e.a], pq = vertices_B[e.b] - p;
    const double length2 = pq.squaredNorm();
    // The end points strictly inside the segment, by their parameter along it.
    inside.clear();
    auto test = [&](int v) {
      if (v == e.a || v == e.b) return;
      const double t = (vertices_B[v] - p).dot(pq) / length2;
      if (t <= 1e-9 || t >= 1.0 - 1e-9) return;
      if ((p + t * pq - vertices_B[v]).norm() <= tolerance) inside.push_back({t, v});
    };
    // Twice the tolerance: an end point within it of the segment is within the grown box despite rounding.
    const Eigen::Vector3d margin = Eigen::Vector3d::Constant(2.0 * tolerance);
    const Eigen::Vector3<std::int64_t> c0 = cell_of(p.cwiseMin(vertices_B[e.b]) - margin),
                                       c1 = cell_of(p.cwiseMax(vertices_B[e.b]) + margin);
    const Eigen::Vector3<std::int64_t> span = c1 - c0 + Eigen::Vector3<std::int64_t>::Ones();
    if (static_cast<double>(span.x()) * static_cast<double>(span.y()) * static_cast<double>(span.z()) >
        static_cast<double>(ends.size())) {
      for (int v : ends) test(v);
    } else {
      for (std::int64_t x = c0.x(); x <= c1.x(); ++x)
        for (std::int64_t y = c0.y(); y <= c1.y(); ++y)
          for (std::int64_t z = c0.z(); z <= c1.z(); ++z) {
            const auto it = cells.find(key_of({x, y, z}));
            if (it == cells.end()) continue;
            for (std::size_t k = it->second.first; k < it->second.second; ++k) test(by_cell[k].second);
          }
    }
    std::sort(inside.begin(), inside.end());
    int from = e.a;
    for (const auto& [t, v] : inside) {
      pieces.push_back({from, v});
      origin.push_back(static_cast<int>(i));
      from = v;
    }
    pieces.push_back({from, e.b});
    origin.push_back(static_cast<int>(i));
  }
  return pieces;
}

}  // namespace detail

int weld_vertices(TriangleMesh& mesh, double tolerance) {
  const int n = static_cast<int>(mesh.vertices_B.size());
  std::vector<int> representative(n, -1);
  std::vector<Eigen::Vector3d> kept;
  if (tolerance > 0.0) {
    // Hash grid of cell `tolerance`: a vertex joins the first kept vertex within tolerance in the 27 cells
    // (cells in x, y, z order, a cell's vertices in the order kept). The grid is one open-addressing table
    // of cells, each the head and tail of a list of kept vertices (next_in_cell): no allocation per cell.
    struct Cell {
      Eigen::Vector3<std::int64_t> at;
      int head = -1, tail = -1;  // head < 0: an empty slot of the table.
    };
    std::size_t capacity = 16;
    while (capacity < 2 * static_cast<std::size_t>(n)) capacity *= 2;
    std::vector<Cell> table(capacity);
    std::vector<int> next_in_cell;
    next_in_cell.reserve(static_cast<std::size_t>(n));
    kept.reserve(static_cast<std::size_t>(n));
    auto slot_of = [&](const Eigen::Vector3<std::int64_t>& c) -> Cell& {
      const auto u = c.cast<std::uint64_t>();  // Unsigned: wrapping, not overflowing.
      std::uint64_t h = u.x() * 73856093ULL ^ u.y() * 19349663ULL ^ u.z() * 83492791ULL;
      h ^= h >> 29;
      h *= 0xbf58476d1ce4e5b9ULL;
      h ^= h >> 32;
      for (std::size_t i = static_cast<std::size_t>(h) & (capacity - 1);; i = (i + 1) & (capacity - 1)) {
        Cell& slot = table[i];
        if (slot.head < 0 || slot.at == c) return slot;
      }
    };
    for (int i = 0; i < n; ++i) {
      const Eigen::Vector3d& p = mesh.vertices_B[i];
      const Eigen::Vector3<std::int64_t> cell = (p / tolerance).array().floor().cast<std::int64_t>();
      int found = -1;
      for (int dx = -1; dx <= 1 && found < 0; ++dx)
        for (int dy = -1; dy <= 1 && found < 0; ++dy)
          for (int dz = -1; dz <= 1 && found < 0; ++dz) {
            const Cell& c = slot_of(cell + Eigen::Vector3<std::int64_t>(dx, dy, dz));
            for (int k = c.head; k >= 0; k = next_in_cell[k])
              if ((kept[k] - p).norm() <= tolerance) {
                found = k;
                break;
              }
          }
      if (found < 0) {
        found = static_cast<int>(kept.size());
        kept.push_back(p);
        next_in_cell.push_back(-1);
        Cell& c = slot_of(cell);  // At most n cells are filled, half the table: the probe ends.
        if (c.head < 0) {
          c.at = cell;
          c.head = found;
        } else {
          next_in_cell[c.tail] = found;
        }
        c.tail = found;
      }
      representative[i] = found;
    }
  } else {
    kept = mesh.vertices_B;
    for (int i = 0; i < n; ++i) representative[i] = i;
  }
  // Re-index the triangles, dropping those that lost a corner.
  std::vector<Eigen::Vector3i> triangles;
  triangles.reserve(mesh.triangles.size());
  for (const auto& t : mesh.triangles) {
    const Eigen::Vector3i r(representative[t[0]], representative[t[1]], representative[t[2]]);
    if (r[0] != r[1] && r[1] != r[2] && r[0] != r[2]) triangles.push_back(r);
  }
  // Drop unused vertices.
  std::vector<int> new_index(kept.size(), -1);
  std::vector<Eigen::Vector3d> used;
  for (auto& t : triangles)
    for (int c = 0; c < 3; ++c) {
      if (new_index[t[c]] < 0) {
        new_index[t[c]] = static_cast<int>(used.size());
        used.push_back(kept[t[c]]);
      }
      t[c] = new_index[t[c]];
    }
  const int removed = n - static_cast<int>(used.size());
  mesh.vertices_B = std::move(used);
  mesh.triangles = std::move(triangles);
  return removed;
}

double signed_volume(const TriangleMesh& mesh) {
  double six_volume = 0.0;
  for (const auto& t : mesh.triangles) {
    six_volume += mesh.vertices_B[t[0]].dot(mesh.vertices_B[t[1]].cross(mesh.vertices_B[t[2]]));
  }
  return six_volume / 6.0;
}

double surface_area(const TriangleMesh& mesh) {
  double area = 0.0;
  for (const auto& t : mesh.triangles) {
    area += 0.5 * (mesh.vertices_B[t[1]] - mesh.vertices_B[t[0]])
                      .cross(mesh.vertices_B[t[2]] - mesh.vertices_B[t[0]])
                      .norm();
  }
  return area;
}

namespace {

// Throws at `where` unless every coordinate is finite and within kMaxMeshCoordinate of the origin.
void check_coordinates(const std::vector<Eigen::Vector3d>& vertices_B, const SourceLocation& where,
                       const std::string& scale_note) {
  for (std::size_t i = 0; i < vertices_B.size(); ++i) {
    const Eigen::Vector3d& p = vertices_B[i];
    if (!p.allFinite()) {
      throw InputError(where, "vertex " + std::to_string(i + 1) + " has a non-finite coordinate " +
                                  format_point(p) + scale_note);
    }
    if (p.cwiseAbs().maxCoeff() > kMaxMeshCoordinate) {
      std::ostringstream limit;
      limit << kMaxMeshCoordinate;
      throw InputError(where, "vertex " + std::to_string(i + 1) + " at " + format_point(p) +
                                  " m is out of range: coordinates must lie within " + limit.str() +
                                  " m of the mesh's origin" + scale_note);
    }
  }
}

// Whether segment pq passes through the interior of triangle abc: its ends strictly on opposite sides of
// the plane and the crossing point strictly inside (both beyond `tolerance`, metres). Touching, sharing a
// corner or lying in the plane is not crossing.
bool segment_crosses_triangle(const Eigen::Vector3d& p, const Eigen::Vector3d& q, const Eigen::Vector3d& a,
                              const Eigen::Vector3d& b, const Eigen::Vector3d& c, double tolerance) {
  const Eigen::Vector3d n = (b - a).cross(c - a);
  const double length = n.norm();
  if (length == 0.0) return false;
  const Eigen::Vector3d u = n / length;
  const double dp = u.dot(p - a), dq = u.dot(q - a);
  if (!((dp > tolerance && dq < -tolerance) || (dp < -tolerance && dq > tolerance))) return false;
  const Eigen::Vector3d x = p + (dp / (dp - dq)) * (q - p);
  // Distances of x inside each edge of the triangle, in the plane.
  const Eigen::Vector3d corners[3] = {a, b, c};
  for (int k = 0; k < 3; ++k) {
    const Eigen::Vector3d edge = corners[(k + 1) % 3] - corners[k];
    const double inside = u.cross(edge).dot(x - corners[k]) / edge.norm();
    if (!(inside > tolerance)) return false;
  }
  return true;
}

// The first pair of triangles of different components that cross (an edge of one through the interior
// of the other), as {t1, t2}, or {-1, -1}. Triangles are swept along x by their boxes, so that only
// triangles whose boxes overlap are tested.
std::pair<int, int> crossing_components(const TriangleMesh& mesh, const std::vector<int>& component,
                                        double tolerance) {
  const int count = static_cast<int>(mesh.triangles.size());
  std::vector<Eigen::AlignedBox3d> box(count);
  for (int t = 0; t < count; ++t)
    for (int c = 0; c < 3; ++c) box[t].extend(mesh.vertices_B[mesh.triangles[t][c]]);
  std::vector<int> order(count);
  for (int t = 0; t < count; ++t) order[t] = t;
  std::sort(order.begin(), order.end(), [&](int x, int y) { return box[x].min().x() < box[y].min().x(); });
  auto crosses = [&](int s, int t) {
    const auto& S = mesh.triangles[s];
    const auto& T = mesh.triangles[t];
    const auto& V = mesh.vertices_B;
    for (int k = 0; k < 3; ++k) {
      if (segment_crosses_triangle(V[S[k]], V[S[(k + 1) % 3]], V[T[0]], V[T[1]], V[T[2]], tolerance) ||
          segment_crosses_triangle(V[T[k]], V[T[(k + 1) % 3]], V[S[0]], V[S[1]], V[S[2]], tolerance))
        return true;
    }
    return false;
  };
  for (int i = 0; i < count; ++i) {
    const int s = order[i];
    for (int j = i + 1; j < count && box[order[j]].min().x() <= box[s].max().x(); ++j) {
      const int t = order[j];
      if (component[s] == component[t] || !box[s].intersects(box[t])) continue;
      if (crosses(s, t)) return {s, t};
    }
  }
  return {-1, -1};
}

// Throws at `where` unless the coordinates are finite and in range, every index names a vertex and
// there is a triangle.
void check_vertices_and_indices(const TriangleMesh& mesh, const SourceLocation& where) {
  check_coordinates(mesh.vertices_B, where, "");
  for (const auto& t : mesh.triangles) {
    for (int c = 0; c < 3; ++c) {
      if (t[c] < 0 || t[c] >= static_cast<int>(mesh.vertices_B.size())) {
        throw InputError(where, "a triangle refers to vertex " + std::to_string(t[c] + 1) + " of " +
                                    std::to_string(mesh.vertices_B.size()));
      }
    }
  }
  if (mesh.triangles.empty()) throw InputError(where, "the mesh holds no triangle");
}

// Drops triangles of (numerically) zero area: they carry no face and no orientation.
void drop_degenerate_triangles(TriangleMesh& mesh, double diagonal, const SourceLocation& where) {
  const double min_double_area = 1e-14 * diagonal * diagonal;
  std::vector<Eigen::Vector3i> kept;
  for (const auto& t : mesh.triangles) {
    const double double_area = (mesh.vertices_B[t[1]] - mesh.vertices_B[t[0]])
                                   .cross(mesh.vertices_B[t[2]] - mesh.vertices_B[t[0]])
                                   .norm();
    if (double_area > min_double_area) kept.push_back(t);
  }
  if (kept.size() != mesh.triangles.size()) {
    mesh.notes.push_back("dropped " + std::to_string(mesh.triangles.size() - kept.size()) +
                         " degenerate triangles of zero area");
    mesh.triangles = std::move(kept);
  }
  if (mesh.triangles.empty()) throw InputError(where, "the mesh holds no triangle of non-zero area");
}

// The edges of a mesh: pairs of sides, and the sides of each edge of more than two.
struct EdgeSides {
  std::vector<Adjacency> adjacency;
  std::vector<std::vector<HalfEdge>> non_manifold;
};

// Matches the sides of every edge; the unmatched ones must pair up once split at T-junctions, else the
// mesh is not closed. An edge of more than two sides is checked once the orientation is known.
EdgeSides match_edges(const TriangleMesh& mesh, double diagonal, const SourceLocation& where) {
  const int triangle_count = static_cast<int>(mesh.triangles.size());
  std::vector<HalfEdge> half_edges;
  half_edges.reserve(3 * mesh.triangles.size());
  for (int t = 0; t < triangle_count; ++t) {
    for (int c = 0; c < 3; ++c)
      half_edges.push_back({mesh.triangles[t][c], mesh.triangles[t][(c + 1) % 3], t});
  }
  EdgeSides sides;
  std::vector<HalfEdge> unmatched =
      match_half_edges(std::move(half_edges), sides.adjacency, sides.non_manifold);
  if (!unmatched.empty()) {
    constexpr std::size_t kMaxBoundary = 20000;
    if (unmatched.size() <= kMaxBoundary) {
      unmatched = match_half_edges(split_at_t_junctions(unmatched, mesh.vertices_B, 1e-7 * diagonal),
                                   sides.adjacency, sides.non_manifold);
    }
  }
  if (!unmatched.empty()) {
    throw InputError(where, "the mesh is not closed: " + std::to_string(unmatched.size()) +
                                " edges bound one triangle only, e.g. from " +
                                format_point(mesh.vertices_B[unmatched[0].a]) + " to " +
                                format_point(mesh.vertices_B[unmatched[0].b]));
  }
  return sides;
}

// The edge-connected components (shells) of a mesh, each oriented consistently: `flip[t]` when triangle
// t must be turned over to agree with its component's first triangle.
struct Shells {
  std::vector<int> component;
  std::vector<bool> flip;
  int count = 0;
};

// Orients each edge-connected component consistently (breadth first from its first triangle); throws at
// `where` when a component cannot be.
Shells orient_shells(const TriangleMesh& mesh, const std::vector<Adjacency>& adjacency,
                     const SourceLocation& where) {
  const int triangle_count = static_cast<int>(mesh.triangles.size());
  struct Neighbour {
    int triangle;
    bool same;
    int a, b;  // The shared edge.
  };
  std::vector<std::vector<Neighbour>> neighbours(triangle_count);
  for (const auto& a : adjacency) {
    neighbours[a.t1].push_back({a.t2, a.same_direction, a.a, a.b});
    neighbours[a.t2].push_back({a.t1, a.same_direction, a.a, a.b});
  }
  Shells shells{std::vector<int>(triangle_count, -1), std::vector<bool>(triangle_count, false), 0};
  auto& [component, flip, component_count] = shells;
  for (int seed = 0; seed < triangle_count; ++seed) {
    if (component[seed] >= 0) continue;
    std::queue<int> queue;
    queue.push(seed);
    component[seed] = component_count;
    while (!queue.empty()) {
      const int t = queue.front();
      queue.pop();
      for (const auto& [u, same, a, b] : neighbours[t]) {
        const bool wanted = same ? !flip[t] : flip[t];
        if (component[u] < 0) {
          component[u] = component_count;
          flip[u] = wanted;
          queue.push(u);
        } else if (flip[u] != wanted) {
          throw InputError(where,
                           "the mesh cannot be oriented consistently (it is not orientable, a "
                           "Moebius strip or a Klein bottle): going around it turns over the "
                           "triangles at the edge from " +
                               format_point(mesh.vertices_B[a]) + " to " + format_point(mesh.vertices_B[b]));
        }
      }
    }
    ++component_count;
  }
  return shells;
}

// Shells may nest, as a cavity in a block, but not cross: throws at `where` when two do.
void check_shells_apart(const TriangleMesh& mesh, const Shells& shells, double diagonal,
                        const SourceLocation& where) {
  if (shells.count <= 1) return;
  const auto [s, t] = crossing_components(mesh, shells.component, 1e-9 * diagonal);
  if (s < 0) return;
  auto corners = [&](int k) {
    return format_point(mesh.vertices_B[mesh.triangles[k][0]]) + " " +
           format_point(mesh.vertices_B[mesh.triangles[k][1]]) + " " +
           format_point(mesh.vertices_B[mesh.triangles[k][2]]);
  };
  throw InputError(where, "two shells of the mesh cross: the triangle " + corners(s) +
                              " passes through the triangle " + corners(t) +
                              " (a solid's separate shells must be apart or nested)");
}

// The shells to turn over: those of negative volume that no other shell encloses (inside out), not the
// enclosed ones (cavities keep their inward orientation). Throws at `where` for a shell that encloses no
// volume.
std::vector<bool> inside_out_shells(const TriangleMesh& mesh, const Shells& shells, double diagonal,
                                    const SourceLocation& where) {
  const int triangle_count = static_cast<int>(mesh.triangles.size());
  const int component_count = shells.count;
  auto corner = [&](int t, int c) { return mesh.vertices_B[mesh.triangles[t][c]]; };
  // Each component's volume and box, after the consistent orientation.
  std::vector<double> volume(component_count, 0.0);
  std::vector<Eigen::AlignedBox3d> box(component_count);
  for (int t = 0; t < triangle_count; ++t) {
    const double v = corner(t, 0).dot(corner(t, 1).cross(corner(t, 2))) / 6.0;
    volume[shells.component[t]] += shells.flip[t] ? -v : v;
    for (int c = 0; c < 3; ++c) box[shells.component[t]].extend(corner(t, c));
  }
  std::vector<bool> turn(component_count, false);
  for (int k = 0; k < component_count; ++k) {
    if (volume[k] >= 0.0) continue;
    bool enclosed = false;
    for (int other = 0; other < component_count && !enclosed; ++other) {
      enclosed = other != k && box[other].contains(box[k]) && !box[k].contains(box[other]);
    }
    turn[k] = !enclosed;
  }
  // A shell must enclose a volume: a sheet (a fin, say: two triangles back to back) is no solid.
  for (int k = 0; k < component_count; ++k) {
    if (!(std::abs(volume[k]) > 1e-12 * diagonal * diagonal * diagonal)) {
      throw InputError(where,
                       "a shell of the mesh encloses no volume (a sheet of two faces back to back, "
                       "say), within the box from " +
                           format_point(box[k].min()) + " to " + format_point(box[k].max()));
    }
  }
  return turn;
}

// An edge of more than two sides is where solids touch along an edge (as voxels do) when its sides,
// oriented (`flipped(t)` when triangle t is to be turned over), come in opposite pairs; otherwise (three
// sides, an internal wall) the mesh is no solid and this throws at `where`.
template <typename Flipped>
void check_edges_of_many_sides(const TriangleMesh& mesh,
                               const std::vector<std::vector<HalfEdge>>& non_manifold, Flipped flipped,
                               const SourceLocation& where) {
  for (const auto& sides : non_manifold) {
    int balance = 0;
    for (const HalfEdge& h : sides) balance += (h.a < h.b) != flipped(h.triangle) ? 1 : -1;
    if (balance != 0) {
      throw InputError(where, "the mesh is not manifold: the edge from " +
                                  format_point(mesh.vertices_B[sides.front().a]) + " to " +
                                  format_point(mesh.vertices_B[sides.front().b]) + " bounds " +
                                  std::to_string(sides.size()) +
                                  " triangles, not in pairs facing each other (an internal wall or a fin)");
    }
  }
}

}  // namespace

void validate_solid(TriangleMesh& mesh, const std::string& source) {
  const SourceLocation where{source};
  check_vertices_and_indices(mesh, where);
  const double diagonal = bounding_diagonal(mesh.vertices_B);
  drop_degenerate_triangles(mesh, diagonal, where);
  const EdgeSides sides = match_edges(mesh, diagonal, where);
  const Shells shells = orient_shells(mesh, sides.adjacency, where);
  check_shells_apart(mesh, shells, diagonal, where);
  const std::vector<bool> turn = inside_out_shells(mesh, shells, diagonal, where);
  auto final_flip = [&](int t) { return shells.flip[t] != turn[shells.component[t]]; };
  check_edges_of_many_sides(mesh, sides.non_manifold, final_flip, where);

  const int triangle_count = static_cast<int>(mesh.triangles.size());
  int reoriented = 0;
  for (int t = 0; t < triangle_count; ++t) {
    if (final_flip(t)) {
      std::swap(mesh.triangles[t][1], mesh.triangles[t][2]);
      ++reoriented;
    }
  }
  if (reoriented > 0) {
    mesh.notes.push_back("re-oriented " + std::to_string(reoriented) + " of " +
                         std::to_string(triangle_count) +
                         " triangles to make the orientation consistent and outward");
  }
  const double enclosed_volume = signed_volume(mesh);
  if (!(enclosed_volume > 1e-12 * diagonal * diagonal * diagonal)) {
    throw InputError(where,
                     "the mesh encloses no volume (signed volume " + std::to_string(enclosed_volume) + ")");
  }
}

namespace {

// assimp's file access for one mesh: only regular files in the mesh's own folder (where the path names
// it, or where a symbolic link to it leads) are opened, so that a glTF buffer or an OBJ material library
// whose URI climbs out of the folder (to a system file, say) is never read. The first path refused is
// kept for the message.
class MeshFolderIOSystem : public Assimp::DefaultIOSystem {
 public:
  explicit MeshFolderIOSystem(const std::filesystem::path& mesh) {
    std::error_code error;
    folders_.push_back(
        std::filesystem::weakly_canonical(std::filesystem::absolute(mesh).parent_path(), error));
    folders_.push_back(
        std::filesystem::weakly_canonical(std::filesystem::absolute(mesh), error).parent_path());
  }

  bool Exists(const char* file) const override { return allowed(file) && DefaultIOSystem::Exists(file); }

  Assimp::IOStream* Open(const char* file, const char* mode = "rb") override {
    if (std::string(mode).find_first_of("wa+") != std::string::npos || !allowed(file)) {
      if (refused_.empty()) refused_ = file;
      return nullptr;
    }
    return DefaultIOSystem::Open(file, mode);
  }

  /// The first file refused, or "".
  const std::string& refused() const { return refused_; }

 private:
  bool allowed(const char* file) const {
    std::error_code error;
    const std::filesystem::path path =
        std::filesystem::weakly_canonical(std::filesystem::absolute(file), error);
    if (error) return false;
    const bool inside = std::any_of(folders_.begin(), folders_.end(), [&](const std::filesystem::path& f) {
      return !f.empty() && path.parent_path() == f;
    });
    if (!inside) return false;
    try {
      core::require_input_file(path, "file", kMaxMeshFileBytes);
    } catch (const InputError&) {
      return false;
    }
    return true;
  }
  std::vector<std::filesystem::path> folders_;
  mutable std::string refused_;
};

// A message of assimp's that is safe to print: printable ASCII only (bytes of a file it read may be in
// it), at most 300 characters, and a sentence when assimp gave none.
std::string assimp_message(const char* raw) {
  std::string message;
  for (const char* c = raw; c != nullptr && *c != '\0' && message.size() < 300; ++c)
    message += (*c >= 0x20 && *c < 0x7f) ? *c : '?';
  while (!message.empty() && message.back() == ' ') message.pop_back();
  if (message.empty()) return "assimp gave no reason (is it a mesh in a format assimp reads?)";
  return message;
}

// The triangles of one polygon face (corner ids into `vertices`, in the polygon's winding), by the
// project's ear clipping in the plane of the polygon's Newell normal: assimp's own triangulation of
// concave polygons can overlap and reverse triangles. Empty for a polygon of no area.
std::vector<Eigen::Vector3i> triangulate_face(const std::vector<int>& polygon,
                                              const std::vector<Eigen::Vector3d>& vertices,
                                              const SourceLocation& where, int face_number) {
  const int n = static_cast<int>(polygon.size());
  if (n == 3) return {Eigen::Vector3i(polygon[0], polygon[1], polygon[2])};
  Eigen::Vector3d normal = Eigen::Vector3d::Zero();
  for (int i = 0; i < n; ++i) normal += vertices[polygon[i]].cross(vertices[polygon[(i + 1) % n]]);
  if (!(normal.norm() > 0.0)) return {};
  normal.normalize();
  const Eigen::Vector3d u = normal.unitOrthogonal(), v = normal.cross(u);
  std::vector<Point2> ring;
  for (int id : polygon) ring.emplace_back(u.dot(vertices[id]), v.dot(vertices[id]));
  const auto pieces = detail::triangulate_polygon({ring});
  if (!pieces) {
    throw InputError(where, "face " + std::to_string(face_number) + " (a polygon of " + std::to_string(n) +
                                " corners) cannot be triangulated: its edges cross, or it has more "
                                "corners than the triangulation takes");
  }
  std::vector<Eigen::Vector3i> triangles;
  for (const auto& piece : *pieces)
    triangles.emplace_back(polygon[piece[0][1]], polygon[piece[1][1]], polygon[piece[2][1]]);
  return triangles;
}

// Reads the mesh file with assimp, which checks its own data structure (face indices among them) before
// any post-processing step, which would crash on a face index out of range; then checks the indices
// itself and applies the post-processing: node transforms applied, per-vertex attributes dropped so
// that identical positions are joined (polygons are triangulated by the caller, not by assimp).
const aiScene* read_scene(Assimp::Importer& importer, const std::filesystem::path& path,
                          const SourceLocation& where) {
  auto* io = new MeshFolderIOSystem(path);
  importer.SetIOHandler(io);  // The importer owns it.
  const aiScene* scene = importer.ReadFile(path.string(), aiProcess_ValidateDataStructure);
  if (scene == nullptr || (scene->mFlags & AI_SCENE_FLAGS_INCOMPLETE) != 0) {
    if (!io->refused().empty()) {
      throw InputError(where, "the mesh refers to the file '" + assimp_message(io->refused().c_str()) +
                                  "', which is not a regular file in the mesh's own folder: not read");
    }
    throw InputError(where, "cannot read the mesh: " + assimp_message(importer.GetErrorString()));
  }
  for (unsigned m = 0; m < scene->mNumMeshes; ++m) {
    const aiMesh* part = scene->mMeshes[m];
    if (part == nullptr || (part->mNumVertices > 0 && part->mVertices == nullptr))
      throw InputError(where, "cannot read the mesh: part " + std::to_string(m + 1) + " has no vertex data");
    for (unsigned f = 0; f < part->mNumFaces; ++f) {
      const aiFace& face = part->mFaces[f];
      for (unsigned k = 0; k < face.mNumIndices; ++k) {
        if (face.mIndices == nullptr || face.mIndices[k] >= part->mNumVertices) {
          throw InputError(where, "face " + std::to_string(f + 1) + " refers to vertex " +
                                      std::to_string(face.mIndices == nullptr ? 0 : face.mIndices[k] + 1) +
                                      " of " + std::to_string(part->mNumVertices));
        }
      }
    }
  }
  importer.SetPropertyInteger(AI_CONFIG_PP_RVC_FLAGS,
                              aiComponent_NORMALS | aiComponent_TANGENTS_AND_BITANGENTS | aiComponent_COLORS |
                                  aiComponent_TEXCOORDS | aiComponent_BONEWEIGHTS | aiComponent_ANIMATIONS |
                                  aiComponent_TEXTURES | aiComponent_LIGHTS | aiComponent_CAMERAS |
                                  aiComponent_MATERIALS);
  scene = importer.ApplyPostProcessing(aiProcess_RemoveComponent | aiProcess_JoinIdenticalVertices |
                                       aiProcess_PreTransformVertices);
  if (scene == nullptr) {
    throw InputError(where, "cannot read the mesh: " + assimp_message(importer.GetErrorString()));
  }
  return scene;
}

// The vertices of every mesh of the scene, scaled and checked to be in range, then its polygons as
// triangles (points and lines are not surfaces).
TriangleMesh scene_triangles(const aiScene& scene, double scale, const SourceLocation& where) {
  TriangleMesh mesh;
  std::vector<int> base;
  for (unsigned m = 0; m < scene.mNumMeshes; ++m) {
    const aiMesh* part = scene.mMeshes[m];
    base.push_back(static_cast<int>(mesh.vertices_B.size()));
    for (unsigned v = 0; v < part->mNumVertices; ++v) {
      const aiVector3D& p = part->mVertices[v];
      mesh.vertices_B.emplace_back(scale * static_cast<double>(p.x), scale * static_cast<double>(p.y),
                                   scale * static_cast<double>(p.z));
    }
  }
  std::ostringstream scale_note;
  if (scale != 1.0) scale_note << " (after the scale " << scale << ")";
  check_coordinates(mesh.vertices_B, where, scale_note.str());
  int face_number = 0;
  for (unsigned m = 0; m < scene.mNumMeshes; ++m) {
    const aiMesh* part = scene.mMeshes[m];
    for (unsigned f = 0; f < part->mNumFaces; ++f) {
      ++face_number;
      const aiFace& face = part->mFaces[f];
      // The corners, without repeats of the same vertex in a row.
      std::vector<int> polygon;
      for (unsigned k = 0; k < face.mNumIndices; ++k) {
        const int id = base[m] + static_cast<int>(face.mIndices[k]);
        if (polygon.empty() || polygon.back() != id) polygon.push_back(id);
      }
      while (polygon.size() > 1 && polygon.front() == polygon.back()) polygon.pop_back();
      if (polygon.size() < 3) continue;
      for (const auto& t : triangulate_face(polygon, mesh.vertices_B, where, face_number))
        mesh.triangles.push_back(t);
    }
  }
  return mesh;
}

}  // namespace

TriangleMesh load_mesh(const std::filesystem::path& path, double scale) {
  const SourceLocation where{path.string()};
  if (!(std::isfinite(scale) && scale > 0.0)) {
    throw InputError(where, "mesh scale " + std::to_string(scale) + " is not a positive number");
  }
  core::require_input_file(path, "mesh file", kMaxMeshFileBytes);
  Assimp::Importer importer;
  TriangleMesh mesh = scene_triangles(*read_scene(importer, path, where), scale, where);
  if (mesh.triangles.empty()) throw InputError(where, "the mesh holds no triangle");
  weld_vertices(mesh, 1e-9 * bounding_diagonal(mesh.vertices_B));
  validate_solid(mesh, path.string());
  return mesh;
}

}  // namespace apo::geometry
