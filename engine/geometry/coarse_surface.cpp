#include "engine/geometry/detail/coarse_surface.hpp"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <numeric>
#include <unordered_map>

namespace apo::geometry {

namespace {

// Twice the signed area of the triangle o a b (positive when counter-clockwise).
double orient(const Point2& o, const Point2& a, const Point2& b) {
  return (a.x() - o.x()) * (b.y() - o.y()) - (a.y() - o.y()) * (b.x() - o.x());
}

}  // namespace

namespace detail {

namespace {

std::uint64_t edge_key(int a, int b) {
  return (static_cast<std::uint64_t>(static_cast<std::uint32_t>(a)) << 32) | static_cast<std::uint32_t>(b);
}

}  // namespace

std::vector<DirectedEdge> boundary_edges(const TriangleMesh& mesh, std::span<const int> triangles,
                                         double tolerance) {
  std::unordered_map<std::uint64_t, int> count;
  count.reserve(3 * triangles.size());
  for (int t : triangles)
    for (int c = 0; c < 3; ++c) ++count[edge_key(mesh.triangles[t][c], mesh.triangles[t][(c + 1) % 3])];
  auto cancel = [](std::unordered_map<std::uint64_t, int>& counts) {
    std::vector<DirectedEdge> left;
    for (const auto& [key, n] : counts) {
      const int a = static_cast<int>(key >> 32), b = static_cast<int>(key & 0xffffffffu);
      const auto reverse = counts.find(edge_key(b, a));
      const int net = n - (reverse == counts.end() ? 0 : reverse->second);
      for (int k = 0; k < net; ++k) left.push_back({a, b});
    }
    return left;
  };
  std::vector<DirectedEdge> left = cancel(count);
  // T-junctions: split each remaining edge at remaining end points lying on it, then cancel again.
  if (left.size() > 4000) return left;  // No T-junction search on huge boundaries (kept as they are).
  std::vector<int> origin;
  const std::vector<DirectedEdge> split = split_at_t_junctions(left, mesh.vertices_B, tolerance, origin);
  if (split.size() == left.size()) return left;
  std::unordered_map<std::uint64_t, int> pieces;
  for (const auto& e : split) ++pieces[edge_key(e.a, e.b)];
  return cancel(pieces);
}

bool chain_loops(const std::vector<DirectedEdge>& edges, std::vector<std::vector<int>>& loops) {
  std::unordered_map<int, std::vector<int>> outgoing;  // vertex -> indices of edges leaving it
  for (int i = 0; i < static_cast<int>(edges.size()); ++i) outgoing[edges[i].a].push_back(i);
  std::vector<bool> used(edges.size(), false);
  for (int start = 0; start < static_cast<int>(edges.size()); ++start) {
    if (used[start]) continue;
    std::vector<int> loop;
    int e = start;
    while (true) {
      used[e] = true;
      loop.push_back(edges[e].a);
      const int next_vertex = edges[e].b;
      if (next_vertex == edges[start].a) break;
      auto it = outgoing.find(next_vertex);
      if (it == outgoing.end()) return false;
      int next = -1;
      for (int candidate : it->second)
        if (!used[candidate]) {
          next = candidate;
          break;
        }
      if (next < 0) return false;
      e = next;
    }
    loops.push_back(std::move(loop));
  }
  return true;
}

namespace {

double cross2(double ux, double uy, double wx, double wy) { return ux * wy - uy * wx; }

bool same(const Point2& p, const Point2& q) { return p.x() == q.x() && p.y() == q.y(); }

// Whether the direction from v towards d lies strictly inside the region's angle at v, the region being
// on the left of the ring's travel prev -> v -> next.
bool in_wedge(const Point2& prev, const Point2& v, const Point2& next, const Point2& d) {
  const double e1x = next.x() - v.x(), e1y = next.y() - v.y();
  const double e2x = prev.x() - v.x(), e2y = prev.y() - v.y();
  const double dx = d.x() - v.x(), dy = d.y() - v.y();
  const double turn = cross2(e1x, e1y, e2x, e2y);
  if (turn > 0.0) return cross2(e1x, e1y, dx, dy) > 0.0 && cross2(dx, dy, e2x, e2y) > 0.0;
  if (turn < 0.0) return !(cross2(e2x, e2y, dx, dy) >= 0.0 && cross2(dx, dy, e1x, e1y) >= 0.0);
  // Straight on: the left half-plane; a spike has no inside.
  return e1x * e2x + e1y * e2y < 0.0 && cross2(e1x, e1y, dx, dy) > 0.0;
}

// Whether p lies on the closed segment ab (within `eps` of twice-area).
bool on_segment(const Point2& a, const Point2& b, const Point2& p, double eps) {
  if (std::abs(orient(a, b, p)) > eps) return false;
  return std::min(a.x(), b.x()) <= p.x() && p.x() <= std::max(a.x(), b.x()) &&
         std::min(a.y(), b.y()) <= p.y() && p.y() <= std::max(a.y(), b.y());
}

// Whether the segments pq and uv share a point other than an end point they have in common.
bool segments_meet(const Point2& p, const Point2& q, const Point2& u, const Point2& v, double eps) {
  const bool shares = same(p, u) || same(p, v) || same(q, u) || same(q, v);
  if (shares) {
    // Apart from the shared end, they meet only when collinear and overlapping.
    const Point2& other_edge = same(p, u) || same(q, u) ? v : u;
    const Point2& other_segment = same(p, u) || same(p, v) ? q : p;
    return (!same(other_edge, p) && !same(other_edge, q) && on_segment(p, q, other_edge, eps)) ||
           (!same(other_segment, u) && !same(other_segment, v) && on_segment(u, v, other_segment, eps));
  }
  const double o1 = orient(p, q, u), o2 = orient(p, q, v), o3 = orient(u, v, p), o4 = orient(u, v, q);
  if (((o1 > eps && o2 < -eps) || (o1 < -eps && o2 > eps)) &&
      ((o3 > eps && o4 < -eps) || (o3 < -eps && o4 > eps)))
    return true;
  return on_segment(p, q, u, eps) || on_segment(p, q, v, eps) || on_segment(u, v, p, eps) ||
         on_segment(u, v, q, eps);
}

struct Corner {
  Point2 p;
  std::array<int, 2> id;  // ring, index
};

}  // namespace

double ring_signed_area(const std::vector<Point2>& ring) {
  double twice = 0.0;
  for (std::size_t i = 0; i < ring.size(); ++i) {
    const Point2 &p = ring[i], &q = ring[(i + 1) % ring.size()];
    twice += p.x() * q.y() - q.x() * p.y();
  }
  return 0.5 * twice;
}

namespace {

using Triangles = std::vector<std::array<std::array<int, 2>, 3>>;

// The edges and corners tested so far by one triangulation, bounded so that no polygon takes long (about
// 0.1 s).
constexpr std::int64_t kMaxWork = 30'000'000;

// The index of the rightmost corner of a ring (the highest of those).
int rightmost(const std::vector<Point2>& ring) {
  return static_cast<int>(std::max_element(ring.begin(), ring.end(),
                                           [](const Point2& a, const Point2& b) {
                                             return a.x() < b.x() || (a.x() == b.x() && a.y() < b.y());
                                           }) -
                          ring.begin());
}

// The corner of `polygon` that a bridge from the rightmost corner of hole holes[h] goes to: the nearest
// one in whose angle the hole's corner lies (and the reverse) and that it sees past the edges of the
// polygon and of the holes not yet spliced in. -1 when there is none or the work runs out.
int find_bridge(const std::vector<Corner>& polygon, const std::vector<std::vector<Point2>>& rings,
                const std::vector<int>& holes, std::size_t h, double eps, std::int64_t& work) {
  const auto& hole = rings[holes[h]];
  const int n_hole = static_cast<int>(hole.size());
  const int m = rightmost(hole);
  const Point2 M = hole[m];
  const Point2& M_prev = hole[(m + n_hole - 1) % n_hole];
  const Point2& M_next = hole[(m + 1) % n_hole];
  // Whether the segment M p crosses no edge of the polygon so far or of the holes still apart.
  auto visible = [&](const Point2& p) {
    const int n = static_cast<int>(polygon.size());
    work += n;
    for (int i = 0; i < n; ++i)
      if (segments_meet(M, p, polygon[i].p, polygon[(i + 1) % n].p, eps)) return false;
    for (std::size_t k = h; k < holes.size(); ++k) {
      const auto& ring = rings[holes[k]];
      for (std::size_t i = 0; i < ring.size(); ++i)
        if (segments_meet(M, p, ring[i], ring[(i + 1) % ring.size()], eps)) return false;
    }
    return true;
  };
  std::vector<int> order(polygon.size());
  std::iota(order.begin(), order.end(), 0);
  auto distance2 = [&](int i) {
    const double dx = polygon[i].p.x() - M.x(), dy = polygon[i].p.y() - M.y();
    return dx * dx + dy * dy;
  };
  std::sort(order.begin(), order.end(), [&](int a, int b) { return distance2(a) < distance2(b); });
  const int n = static_cast<int>(polygon.size());
  for (int i : order) {
    const Point2& P = polygon[i].p;
    if (same(P, M)) continue;
    if (!in_wedge(polygon[(i + n - 1) % n].p, P, polygon[(i + 1) % n].p, M)) continue;
    if (!in_wedge(M_prev, M, M_next, P)) continue;
    if (work > kMaxWork) return -1;
    if (visible(P)) return i;
  }
  return -1;
}

// The outer ring with each hole spliced in through a bridge from its rightmost corner to the nearest
// corner it sees (Eberly, "Triangulation by ear clipping"), rightmost holes first; nullopt when a hole
// finds no bridge.
std::optional<std::vector<Corner>> bridge_holes(const std::vector<std::vector<Point2>>& rings, double eps,
                                                std::int64_t& work) {
  std::vector<Corner> polygon;
  for (int i = 0; i < static_cast<int>(rings[0].size()); ++i) polygon.push_back({rings[0][i], {0, i}});
  std::vector<int> holes(rings.size() - 1);
  std::iota(holes.begin(), holes.end(), 1);
  std::sort(holes.begin(), holes.end(), [&](int a, int b) {
    return rings[a][rightmost(rings[a])].x() > rings[b][rightmost(rings[b])].x();
  });
  for (std::size_t h = 0; h < holes.size(); ++h) {
    const int bridge = find_bridge(polygon, rings, holes, h, eps, work);
    if (bridge < 0) return std::nullopt;
    const auto& hole = rings[holes[h]];
    const int n_hole = static_cast<int>(hole.size());
    const int m = rightmost(hole);
    std::vector<Corner> spliced(polygon.begin(), polygon.begin() + bridge + 1);
    for (int k = 0; k <= n_hole; ++k) {
      const int index = (m + k) % n_hole;
      spliced.push_back({hole[index], {holes[h], index}});
    }
    spliced.push_back(polygon[bridge]);
    spliced.insert(spliced.end(), polygon.begin() + bridge + 1, polygon.end());
    polygon = std::move(spliced);
  }
  return polygon;
}

// Ear clipping: a strictly convex corner whose triangle holds no other corner (corners at the same place
// as one of its three, left by the bridges, aside) is cut off, until three corners are left.
std::optional<Triangles> clip_ears(const std::vector<Corner>& polygon, double eps, std::int64_t& work) {
  const int n = static_cast<int>(polygon.size());
  std::vector<int> prev(n), next(n);
  for (int i = 0; i < n; ++i) {
    prev[i] = (i + n - 1) % n;
    next[i] = (i + 1) % n;
  }
  auto convex = [&](int a, int b, int c) {
    const Point2 &pa = polygon[a].p, &pb = polygon[b].p, &pc = polygon[c].p;
    const double ab = std::hypot(pb.x() - pa.x(), pb.y() - pa.y());
    const double bc = std::hypot(pc.x() - pb.x(), pc.y() - pb.y());
    return orient(pa, pb, pc) > 1e-12 * ab * bc;
  };
  auto is_ear = [&](int b) {
    const int a = prev[b], c = next[b];
    if (!convex(a, b, c)) return false;
    const Point2 &pa = polygon[a].p, &pb = polygon[b].p, &pc = polygon[c].p;
    for (int w = next[c]; w != a; w = next[w]) {
      ++work;
      const Point2& p = polygon[w].p;
      if (same(p, pa) || same(p, pb) || same(p, pc)) continue;
      if (orient(pa, pb, p) >= -eps && orient(pb, pc, p) >= -eps && orient(pc, pa, p) >= -eps) return false;
    }
    return true;
  };
  Triangles triangles;
  triangles.reserve(static_cast<std::size_t>(n));
  int count = n, v = 0, stalled = 0;
  while (count > 3) {
    if (is_ear(v)) {
      triangles.push_back({polygon[prev[v]].id, polygon[v].id, polygon[next[v]].id});
      const int a = prev[v], c = next[v];
      next[a] = c;
      prev[c] = a;
      --count;
      v = c;
      stalled = 0;
    } else {
      v = next[v];
      if (++stalled > count) return std::nullopt;
    }
    if (work > kMaxWork) return std::nullopt;
  }
  if (!convex(prev[v], v, next[v])) return std::nullopt;
  triangles.push_back({polygon[prev[v]].id, polygon[v].id, polygon[next[v]].id});
  return triangles;
}

}  // namespace

std::optional<std::vector<std::array<std::array<int, 2>, 3>>> triangulate_polygon(
    const std::vector<std::vector<Point2>>& rings) {
  std::size_t total = 0;
  Eigen::AlignedBox2d box;
  for (const auto& ring : rings) {
    total += ring.size();
    if (ring.size() < 3) return std::nullopt;
    for (const auto& p : ring) box.extend(Eigen::Vector2d(p.x(), p.y()));
  }
  if (rings.empty() || total > 4000) return std::nullopt;
  const double scale = box.diagonal().norm();
  const double eps = 1e-14 * scale * scale;  // zero for twice-areas
  std::int64_t work = 0;
  const auto polygon = bridge_holes(rings, eps, work);
  if (!polygon) return std::nullopt;
  return clip_ears(*polygon, eps, work);
}

}  // namespace detail

namespace {

using detail::edge_key;

// A 1-chain of directed edges by vertex id: +1 for a -> b when a < b, -1 when a > b.
void add_edge(std::unordered_map<std::uint64_t, int>& chain, int a, int b, int sign) {
  if (a == b) return;
  chain[a < b ? edge_key(a, b) : edge_key(b, a)] += a < b ? sign : -sign;
}

bool is_zero(const std::unordered_map<std::uint64_t, int>& chain) {
  return std::all_of(chain.begin(), chain.end(), [](const auto& entry) { return entry.second == 0; });
}

// The boundary of triangles as a 1-chain.
void add_boundary(std::unordered_map<std::uint64_t, int>& chain, const Eigen::Vector3i& t, int sign) {
  for (int c = 0; c < 3; ++c) add_edge(chain, t[c], t[(c + 1) % 3], sign);
}

// Whether v lies strictly between u and w, within `tolerance` (metres) of the segment.
bool between(const Eigen::Vector3d& u, const Eigen::Vector3d& v, const Eigen::Vector3d& w, double tolerance) {
  const Eigen::Vector3d d = w - u;
  const double length2 = d.squaredNorm();
  if (!(length2 > 0.0)) return false;
  const double t = (v - u).dot(d) / length2;
  return t > 0.0 && t < 1.0 && ((v - u) - t * d).norm() <= tolerance;
}

// Whether p is inside the ring (crossing number).
bool in_ring(const std::vector<Point2>& ring, const Point2& p) {
  bool inside = false;
  for (std::size_t i = 0, j = ring.size() - 1; i < ring.size(); j = i++) {
    const Point2 &a = ring[i], &b = ring[j];
    if ((a.y() > p.y()) != (b.y() > p.y()) &&
        p.x() < (b.x() - a.x()) * (p.y() - a.y()) / (b.y() - a.y()) + a.x())
      inside = !inside;
  }
  return inside;
}

// The triangles (vertex ids, counter-clockwise about the face normal) of one face's loops reduced to
// their kept vertices, checked to cover exactly the face's region; nullopt when they do not.
std::optional<std::vector<Eigen::Vector3i>> triangulate_face(const TriangleMesh& mesh,
                                                             const FaceBoundary& face,
                                                             const std::vector<char>& keep) {
  const Eigen::Isometry3d X_FB = face.X_BF.inverse();
  struct Ring {
    std::vector<int> ids;
    std::vector<Point2> points;
    double area = 0.0;
  };
  std::vector<Ring> outers, holes;
  std::unordered_map<std::uint64_t, int> chain;
  for (const auto& loop : face.loops) {
    Ring ring;
    for (int v : loop) {
      if (!keep[v]) continue;
      ring.ids.push_back(v);
      const Eigen::Vector3d p_F = X_FB * mesh.vertices_B[v];
      ring.points.push_back(Point2(p_F.x(), p_F.y()));
    }
    if (ring.ids.size() < 3) return std::nullopt;
    for (std::size_t i = 0; i < ring.ids.size(); ++i)
      add_edge(chain, ring.ids[i], ring.ids[(i + 1) % ring.ids.size()], -1);
    ring.area = detail::ring_signed_area(ring.points);
    if (ring.area > 0.0) {
      outers.push_back(std::move(ring));
    } else if (ring.area < 0.0) {
      holes.push_back(std::move(ring));
    } else {
      return std::nullopt;
    }
  }
  // Each hole goes to the smallest outer ring holding one of its corners that the two do not share.
  std::vector<std::vector<int>> holes_of(outers.size());
  for (int h = 0; h < static_cast<int>(holes.size()); ++h) {
    int best = -1;
    for (int o = 0; o < static_cast<int>(outers.size()); ++o) {
      const auto& outer = outers[o];
      for (std::size_t i = 0; i < holes[h].ids.size(); ++i) {
        if (std::find(outer.ids.begin(), outer.ids.end(), holes[h].ids[i]) != outer.ids.end()) continue;
        if (in_ring(outer.points, holes[h].points[i]) && (best < 0 || outer.area < outers[best].area))
          best = o;
        break;
      }
    }
    if (best < 0) return std::nullopt;
    holes_of[best].push_back(h);
  }
  std::vector<Eigen::Vector3i> triangles;
  for (std::size_t o = 0; o < outers.size(); ++o) {
    std::vector<std::vector<Point2>> rings{outers[o].points};
    std::vector<const Ring*> sources{&outers[o]};
    for (int h : holes_of[o]) {
      rings.push_back(holes[h].points);
      sources.push_back(&holes[h]);
    }
    const auto pieces = detail::triangulate_polygon(rings);
    if (!pieces) return std::nullopt;
    for (const auto& piece : *pieces) {
      Eigen::Vector3i t;
      std::array<Point2, 3> p;
      for (int k = 0; k < 3; ++k) {
        t[k] = sources[piece[k][0]]->ids[piece[k][1]];
        p[k] = rings[piece[k][0]][piece[k][1]];
      }
      // Every triangle turns the face's way, with a real area.
      const double longest = std::max({std::hypot(p[1].x() - p[0].x(), p[1].y() - p[0].y()),
                                       std::hypot(p[2].x() - p[1].x(), p[2].y() - p[1].y()),
                                       std::hypot(p[0].x() - p[2].x(), p[0].y() - p[2].y())});
      if (!(orient(p[0], p[1], p[2]) > 1e-12 * longest * longest)) return std::nullopt;
      add_boundary(chain, t, +1);
      triangles.push_back(t);
    }
  }
  // Positive triangles whose boundary is the face's boundary cover its region once: nothing more.
  if (!is_zero(chain)) return std::nullopt;
  return triangles;
}

// The faces that may be re-triangulated: all their vertices on their plane (within 1e-9 of `diagonal`).
std::vector<char> planar_faces(const TriangleMesh& mesh, std::span<const FaceBoundary> faces,
                               double diagonal) {
  const auto& V = mesh.vertices_B;
  const int n_faces = static_cast<int>(faces.size());
  std::vector<char> simplify(n_faces, 0);
  for (int f = 0; f < n_faces; ++f) {
    const Eigen::Vector3d n_B = faces[f].X_BF.linear().col(2), o_B = faces[f].X_BF.translation();
    bool planar = !faces[f].loops.empty();
    for (int t : faces[f].triangles)
      for (int c = 0; c < 3 && planar; ++c)
        planar = std::abs(n_B.dot(V[mesh.triangles[t][c]] - o_B)) <= 1e-9 * diagonal;
    simplify[f] = planar;
  }
  return simplify;
}

// The vertices kept: those of faces kept as they are, those on no loop or on loops of more than two faces
// or twice on one, and those where a loop turns (beyond `line_tolerance`, metres).
std::vector<char> turning_vertices(const TriangleMesh& mesh, std::span<const FaceBoundary> faces,
                                   const std::vector<char>& simplify, double line_tolerance) {
  const auto& V = mesh.vertices_B;
  const int n_faces = static_cast<int>(faces.size());
  std::vector<char> keep(V.size(), 0);
  std::vector<int> occurrences(V.size(), 0), last_face(V.size(), -1);
  for (int f = 0; f < n_faces; ++f) {
    if (simplify[f]) continue;
    for (int t : faces[f].triangles)
      for (int c = 0; c < 3; ++c) keep[mesh.triangles[t][c]] = 1;
  }
  for (int f = 0; f < n_faces; ++f) {
    if (!simplify[f]) continue;
    for (const auto& loop : faces[f].loops) {
      const std::size_t n = loop.size();
      for (std::size_t i = 0; i < n; ++i) {
        const int v = loop[i];
        if (last_face[v] == f) keep[v] = 1;
        last_face[v] = f;
        ++occurrences[v];
        if (!between(V[loop[(i + n - 1) % n]], V[v], V[loop[(i + 1) % n]], line_tolerance)) keep[v] = 1;
      }
    }
  }
  for (std::size_t v = 0; v < V.size(); ++v)
    if (occurrences[v] != 0 && occurrences[v] != 2) keep[v] = 1;
  return keep;
}

// Keeps more vertices until every run of dropped vertices of a loop stays near the segment between the
// kept ones at its ends (the same run is seen from the face on its other side, so both drop it or keep
// it). Returns whether a vertex was added.
bool keep_far_runs(const TriangleMesh& mesh, std::span<const FaceBoundary> faces,
                   const std::vector<char>& simplify, double line_tolerance, std::vector<char>& keep) {
  const auto& V = mesh.vertices_B;
  bool changed = false;
  for (int f = 0; f < static_cast<int>(faces.size()); ++f) {
    if (!simplify[f]) continue;
    for (const auto& loop : faces[f].loops) {
      const int n = static_cast<int>(loop.size());
      int first_kept = -1;
      for (int i = 0; i < n && first_kept < 0; ++i)
        if (keep[loop[i]]) first_kept = i;
      if (first_kept < 0) {
        for (int v : loop) keep[v] = 1;
        changed = true;
        continue;
      }
      for (int k = 0; k < n;) {
        const int start = (first_kept + k) % n;
        int length = 1;
        while (length <= n && !keep[loop[(start + length) % n]]) ++length;
        const int end = (start + length) % n;
        bool near = true;
        for (int j = 1; j < length && near; ++j)
          near = between(V[loop[start]], V[loop[(start + j) % n]], V[loop[end]], line_tolerance);
        if (!near) {
          for (int j = 1; j < length; ++j) keep[loop[(start + j) % n]] = 1;
          changed = true;
        }
        k += length;
      }
    }
  }
  return changed;
}

// The surface of the faces' new triangles (those re-triangulated) and of their own triangles (the
// others), with only the vertices it uses; `mesh` itself when it would not enclose the same volume or
// would be open where the mesh is not (T-junctions as CAD exports have them).
TriangleMesh assemble_surface(const TriangleMesh& mesh, std::span<const FaceBoundary> faces,
                              const std::vector<char>& simplify,
                              const std::vector<std::vector<Eigen::Vector3i>>& triangles_of) {
  const auto& V = mesh.vertices_B;
  TriangleMesh coarse;
  std::vector<int> index(V.size(), -1);
  std::unordered_map<std::uint64_t, int> boundary;
  auto add = [&](const Eigen::Vector3i& t) {
    add_boundary(boundary, t, +1);
    Eigen::Vector3i u;
    for (int c = 0; c < 3; ++c) {
      if (index[t[c]] < 0) {
        index[t[c]] = static_cast<int>(coarse.vertices_B.size());
        coarse.vertices_B.push_back(V[t[c]]);
      }
      u[c] = index[t[c]];
    }
    coarse.triangles.push_back(u);
  };
  for (int f = 0; f < static_cast<int>(faces.size()); ++f) {
    if (simplify[f]) {
      for (const auto& t : triangles_of[f]) add(t);
    } else {
      for (int t : faces[f].triangles) add(mesh.triangles[t]);
    }
  }
  const double volume = signed_volume(mesh);
  if (!(std::abs(signed_volume(coarse) - volume) <= 1e-9 * std::abs(volume))) return mesh;
  if (!is_zero(boundary)) {
    for (const auto& t : mesh.triangles) add_boundary(boundary, t, -1);
    if (!is_zero(boundary)) return mesh;
  }
  return coarse;
}

}  // namespace

TriangleMesh coarse_surface(const TriangleMesh& mesh, std::span<const FaceBoundary> faces) {
  Eigen::AlignedBox3d box;
  for (const auto& p : mesh.vertices_B) box.extend(p);
  const double diagonal = box.diagonal().norm();
  const double line_tolerance = 1e-10 * diagonal;
  const int n_faces = static_cast<int>(faces.size());
  std::vector<char> simplify = planar_faces(mesh, faces, diagonal);

  // Each face triangulated from its kept loop vertices; a face that fails keeps its triangles, which
  // keeps more vertices of its neighbours: a few rounds.
  std::vector<std::vector<Eigen::Vector3i>> triangles_of(n_faces);
  for (int round = 0;; ++round) {
    if (round == 4) return mesh;
    std::vector<char> keep = turning_vertices(mesh, faces, simplify, line_tolerance);
    while (keep_far_runs(mesh, faces, simplify, line_tolerance, keep)) {
    }
    bool failed = false;
    for (int f = 0; f < n_faces; ++f) {
      if (!simplify[f]) continue;
      auto triangles = triangulate_face(mesh, faces[f], keep);
      if (!triangles) {
        simplify[f] = 0;
        failed = true;
        continue;
      }
      triangles_of[f] = std::move(*triangles);
    }
    if (!failed) break;
  }
  return assemble_surface(mesh, faces, simplify, triangles_of);
}

}  // namespace apo::geometry
