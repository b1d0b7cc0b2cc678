#include "engine/geometry/penetration.hpp"

#include <fcl/geometry/bvh/BVH_model.h>
#include <fcl/math/bv/OBBRSS.h>
#include <fcl/narrowphase/collision.h>
#include <fcl/narrowphase/collision_object.h>

#include <Eigen/SVD>
#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <mutex>
#include <numeric>
#include <optional>
#include <stdexcept>
#include <vector>

namespace apo::geometry {

namespace detail {

namespace {

using Bvh = fcl::BVHModel<fcl::OBBRSSd>;
using Triangle3 = std::array<Eigen::Vector3d, 3>;

std::shared_ptr<Bvh> make_bvh(const std::vector<Eigen::Vector3d>& vertices, const TriangleMesh& mesh) {
  auto bvh = std::make_shared<Bvh>();
  std::vector<fcl::Vector3d> points(vertices.begin(), vertices.end());
  std::vector<fcl::Triangle> triangles;
  triangles.reserve(mesh.triangles.size());
  for (const auto& t : mesh.triangles) triangles.emplace_back(t[0], t[1], t[2]);
  bvh->beginModel(static_cast<int>(triangles.size()), static_cast<int>(points.size()));
  bvh->addSubModel(points, triangles);
  bvh->endModel();
  return bvh;
}

// The point of triangle abc nearest to p (Ericson, Real-Time Collision Detection, 5.1.5).
Eigen::Vector3d closest_on_triangle(const Eigen::Vector3d& p, const Eigen::Vector3d& a,
                                    const Eigen::Vector3d& b, const Eigen::Vector3d& c) {
  const Eigen::Vector3d ab = b - a, ac = c - a, ap = p - a;
  const double d1 = ab.dot(ap), d2 = ac.dot(ap);
  if (d1 <= 0 && d2 <= 0) return a;
  const Eigen::Vector3d bp = p - b;
  const double d3 = ab.dot(bp), d4 = ac.dot(bp);
  if (d3 >= 0 && d4 <= d3) return b;
  const double vc = d1 * d4 - d3 * d2;
  if (vc <= 0 && d1 >= 0 && d3 <= 0) return a + d1 / (d1 - d3) * ab;
  const Eigen::Vector3d cp = p - c;
  const double d5 = ab.dot(cp), d6 = ac.dot(cp);
  if (d6 >= 0 && d5 <= d6) return c;
  const double vb = d5 * d2 - d1 * d6;
  if (vb <= 0 && d2 >= 0 && d6 <= 0) return a + d2 / (d2 - d6) * ac;
  const double va = d3 * d6 - d5 * d4;
  if (va <= 0 && (d4 - d3) >= 0 && (d5 - d6) >= 0) return b + (d4 - d3) / ((d4 - d3) + (d5 - d6)) * (c - b);
  const double denominator = 1.0 / (va + vb + vc);
  return a + ab * (vb * denominator) + ac * (vc * denominator);
}

// Whether the ray origin + t d, t > 0, crosses triangle abc (Moller-Trumbore).
bool ray_crosses(const Eigen::Vector3d& origin, const Eigen::Vector3d& d, const Triangle3& t3) {
  const Eigen::Vector3d e1 = t3[1] - t3[0], e2 = t3[2] - t3[0];
  const Eigen::Vector3d h = d.cross(e2);
  const double det = e1.dot(h);
  if (std::abs(det) < 1e-300) return false;
  const Eigen::Vector3d s = origin - t3[0];
  const double u = s.dot(h) / det;
  if (u < 0.0 || u > 1.0) return false;
  const Eigen::Vector3d q = s.cross(e1);
  const double v = d.dot(q) / det;
  if (v < 0.0 || u + v > 1.0) return false;
  return e2.dot(q) / det > 0.0;
}

// Whether the ray origin + t d, t >= 0, meets the box (slab test; `inverse` is 1 / d componentwise).
bool ray_meets_box(const Eigen::Vector3d& origin, const Eigen::Vector3d& inverse,
                   const Eigen::AlignedBox3d& box) {
  double t_min = 0.0, t_max = std::numeric_limits<double>::infinity();
  for (int i = 0; i < 3; ++i) {
    double t1 = (box.min()[i] - origin[i]) * inverse[i], t2 = (box.max()[i] - origin[i]) * inverse[i];
    if (t1 > t2) std::swap(t1, t2);
    t_min = std::max(t_min, t1);
    t_max = std::min(t_max, t2);
  }
  return t_min <= t_max;
}

}  // namespace

// A bounding-box tree over the triangles (copied, in leaf order), for point distance and ray parity.
class TriangleTree {
 public:
  explicit TriangleTree(const TriangleMesh& mesh) {
    std::vector<int> order(mesh.triangles.size());
    std::iota(order.begin(), order.end(), 0);
    std::vector<Eigen::Vector3d> centroids;
    centroids.reserve(order.size());
    for (const auto& t : mesh.triangles) {
      centroids.push_back((mesh.vertices_B[t[0]] + mesh.vertices_B[t[1]] + mesh.vertices_B[t[2]]) / 3.0);
    }
    nodes_.reserve(2 * order.size() / kLeafSize + 2);
    build(mesh, order, centroids, 0, static_cast<int>(order.size()));
    triangles_.reserve(order.size());
    for (int t : order) {
      const auto& tri = mesh.triangles[t];
      triangles_.push_back({mesh.vertices_B[tri[0]], mesh.vertices_B[tri[1]], mesh.vertices_B[tri[2]]});
    }
  }

  // The distance from p to the surface, and the nearest surface point.
  double nearest(const Eigen::Vector3d& p, Eigen::Vector3d& q) const {
    double best = std::numeric_limits<double>::infinity();
    if (nodes_.empty()) return best;
    std::array<int, 128> stack;
    int top = 0;
    stack[top++] = 0;
    while (top > 0) {
      const Node& node = nodes_[stack[--top]];
      if (node.box.squaredExteriorDistance(p) >= best * best) continue;
      if (node.left < 0) {
        for (int i = node.first; i < node.first + node.count; ++i) {
          const Triangle3& t = triangles_[i];
          const Eigen::Vector3d c = closest_on_triangle(p, t[0], t[1], t[2]);
          const double d = (p - c).norm();
          if (d < best) {
            best = d;
            q = c;
          }
        }
        continue;
      }
      // The nearer child last, so that it is visited first.
      const double dl = nodes_[node.left].box.squaredExteriorDistance(p);
      const double dr = nodes_[node.right].box.squaredExteriorDistance(p);
      stack[top++] = dl < dr ? node.right : node.left;
      stack[top++] = dl < dr ? node.left : node.right;
    }
    return best;
  }

  int crossings(const Eigen::Vector3d& origin, const Eigen::Vector3d& d) const {
    if (nodes_.empty()) return 0;
    const Eigen::Vector3d inverse = d.cwiseInverse();
    int count = 0;
    std::array<int, 128> stack;
    int top = 0;
    stack[top++] = 0;
    while (top > 0) {
      const Node& node = nodes_[stack[--top]];
      if (!ray_meets_box(origin, inverse, node.box)) continue;
      if (node.left < 0) {
        for (int i = node.first; i < node.first + node.count; ++i)
          count += ray_crosses(origin, d, triangles_[i]);
        continue;
      }
      stack[top++] = node.left;
      stack[top++] = node.right;
    }
    return count;
  }

 private:
  static constexpr int kLeafSize = 4;
  struct Node {
    Eigen::AlignedBox3d box;
    int left = -1, right = -1;  // children, -1 for a leaf
    int first = 0, count = 0;   // a leaf's triangles
  };

  // Builds the node of order[first, last) and returns its index (median split on the widest axis).
  int build(const TriangleMesh& mesh, std::vector<int>& order, const std::vector<Eigen::Vector3d>& centroids,
            int first, int last) {
    const int index = static_cast<int>(nodes_.size());
    nodes_.emplace_back();
    Eigen::AlignedBox3d box, centre_box;
    for (int i = first; i < last; ++i) {
      const auto& t = mesh.triangles[order[i]];
      for (int k = 0; k < 3; ++k) box.extend(mesh.vertices_B[t[k]]);
      centre_box.extend(centroids[order[i]]);
    }
    nodes_[index].box = box;
    if (last - first <= kLeafSize) {
      nodes_[index].first = first;
      nodes_[index].count = last - first;
      return index;
    }
    int axis = 0;
    centre_box.sizes().maxCoeff(&axis);
    const int middle = first + (last - first) / 2;
    std::nth_element(order.begin() + first, order.begin() + middle, order.begin() + last,
                     [&](int x, int y) { return centroids[x][axis] < centroids[y][axis]; });
    const int left = build(mesh, order, centroids, first, middle);
    const int right = build(mesh, order, centroids, middle, last);
    nodes_[index].left = left;
    nodes_[index].right = right;
    return index;
  }

  std::vector<Node> nodes_;
  std::vector<Triangle3> triangles_;
};

// A surface eroded by a distance: its moved vertices, its triangles and their FCL hierarchy.
struct ErodedModel {
  double distance = 0.0;
  std::vector<Eigen::Vector3d> vertices_B;
  std::vector<Eigen::Vector3d> inwards_B;  // unit direction each vertex moved in (zero if it did not)
  const std::vector<Eigen::Vector3i>* triangles = nullptr;  // the surface's, which the model outlives
  std::shared_ptr<Bvh> bvh;
};

struct CollisionModel {
  TriangleMesh surface;                // the coarse surface, eroded on demand
  std::unique_ptr<TriangleTree> tree;  // over the full mesh, for the exact queries
  // Eroded meshes, by distance, made on first use.
  mutable std::mutex mutex;
  mutable std::vector<std::shared_ptr<const ErodedModel>> eroded;

  std::shared_ptr<const ErodedModel> eroded_by(double distance) const {
    const std::lock_guard<std::mutex> lock(mutex);
    for (const auto& e : eroded) {
      if (e->distance == distance) return e;
    }
    auto model = std::make_shared<ErodedModel>();
    model->distance = distance;
    model->vertices_B = eroded_vertices(surface, distance);
    model->inwards_B.resize(surface.vertices_B.size(), Eigen::Vector3d::Zero());
    for (std::size_t v = 0; v < surface.vertices_B.size(); ++v) {
      const Eigen::Vector3d moved = model->vertices_B[v] - surface.vertices_B[v];
      if (moved.norm() > 0.0) model->inwards_B[v] = moved.normalized();
    }
    model->triangles = &surface.triangles;
    model->bvh = make_bvh(model->vertices_B, surface);
    // A few tolerances at most are ever used; keep the cache small all the same.
    if (eroded.size() >= 4) eroded.erase(eroded.begin());
    eroded.push_back(model);
    return model;
  }
};

std::shared_ptr<const CollisionModel> make_collision_model(const TriangleMesh& mesh, TriangleMesh surface) {
  auto model = std::make_shared<CollisionModel>();
  model->surface = std::move(surface);
  model->surface.notes.clear();
  model->tree = std::make_unique<TriangleTree>(mesh);
  return model;
}

std::shared_ptr<const CollisionModel> make_collision_model(const TriangleMesh& mesh) {
  return make_collision_model(mesh, mesh);
}

const TriangleMesh& eroded_surface(const CollisionModel& model) { return model.surface; }

std::vector<Eigen::Vector3d> eroded_vertices(const TriangleMesh& mesh, double distance) {
  // The distinct unit face normals around each vertex.
  std::vector<std::vector<Eigen::Vector3d>> normals(mesh.vertices_B.size());
  for (const auto& t : mesh.triangles) {
    const Eigen::Vector3d& a = mesh.vertices_B[static_cast<std::size_t>(t[0])];
    const Eigen::Vector3d n = (mesh.vertices_B[static_cast<std::size_t>(t[1])] - a)
                                  .cross(mesh.vertices_B[static_cast<std::size_t>(t[2])] - a);
    if (!(n.norm() > 0.0)) continue;
    const Eigen::Vector3d unit = n.normalized();
    for (int k = 0; k < 3; ++k) {
      auto& around = normals[static_cast<std::size_t>(t[k])];
      const bool known = std::any_of(around.begin(), around.end(),
                                     [&](const Eigen::Vector3d& m) { return m.dot(unit) > 1.0 - 1e-9; });
      if (!known) around.push_back(unit);
    }
  }
  // Each vertex: the minimum-norm least-squares d with n_i . d = -distance (normal equations, 3x3).
  std::vector<Eigen::Vector3d> vertices = mesh.vertices_B;
  for (std::size_t v = 0; v < vertices.size(); ++v) {
    const auto& around = normals[v];
    if (around.empty()) continue;
    Eigen::Matrix3d NtN = Eigen::Matrix3d::Zero();
    Eigen::Vector3d Ntb = Eigen::Vector3d::Zero();
    for (const Eigen::Vector3d& n : around) {
      NtN += n * n.transpose();
      Ntb -= distance * n;
    }
    Eigen::JacobiSVD<Eigen::Matrix3d> svd(NtN, Eigen::ComputeFullU | Eigen::ComputeFullV);
    svd.setThreshold(1e-9);
    const Eigen::Vector3d d = svd.solve(Ntb);
    // A saddle vertex can ask for a long move; never more than a few times the distance.
    vertices[v] += d.norm() > 4.0 * distance ? Eigen::Vector3d(d.normalized() * 4.0 * distance) : d;
  }
  return vertices;
}

double distance_to_surface(const CollisionModel& model, const Eigen::Vector3d& p_B) {
  Eigen::Vector3d q_B;
  return model.tree->nearest(p_B, q_B);
}

double nearest_on_surface(const CollisionModel& model, const Eigen::Vector3d& p_B, Eigen::Vector3d& q_B) {
  return model.tree->nearest(p_B, q_B);
}

bool inside(const CollisionModel& model, const Eigen::Vector3d& p_B) {
  // Three generic directions: a ray through an edge or a vertex miscounts, two of three never do at once.
  static const std::array<Eigen::Vector3d, 3> kDirections = {
      Eigen::Vector3d(0.5773, 0.5774, 0.5775).normalized(),
      Eigen::Vector3d(-0.6123, 0.3071, 0.7297).normalized(),
      Eigen::Vector3d(0.2311, -0.8849, 0.4043).normalized()};
  int votes = 0;
  for (const auto& d : kDirections) votes += model.tree->crossings(p_B, d) % 2;
  return votes >= 2;
}

}  // namespace detail

namespace {

using detail::CollisionModel;
using detail::ErodedModel;
using Triangle3 = std::array<Eigen::Vector3d, 3>;

// Where two triangles meet: the segment they share, if they cross or touch along it (nullopt when they
// are apart or coplanar).
std::optional<std::array<Eigen::Vector3d, 2>> triangle_intersection(const Triangle3& a, const Triangle3& b) {
  const Eigen::Vector3d n_b = (b[1] - b[0]).cross(b[2] - b[0]);
  const double n_norm = n_b.norm();
  if (!(n_norm > 0.0)) return std::nullopt;
  const Eigen::Vector3d u_b = n_b / n_norm;
  const double scale = std::max({(a[1] - a[0]).norm(), (a[2] - a[0]).norm(), (b[1] - b[0]).norm(), 1e-300});
  const double eps = 1e-12 * scale;
  std::array<double, 3> h;
  for (int i = 0; i < 3; ++i) h[i] = u_b.dot(a[i] - b[0]);
  if ((h[0] > eps && h[1] > eps && h[2] > eps) || (h[0] < -eps && h[1] < -eps && h[2] < -eps))
    return std::nullopt;
  if (std::abs(h[0]) <= eps && std::abs(h[1]) <= eps && std::abs(h[2]) <= eps) return std::nullopt;
  // The part of a on b's plane: vertices on it and edges crossing it.
  std::vector<Eigen::Vector3d> on;
  on.reserve(3);
  for (int i = 0; i < 3; ++i) {
    const int j = (i + 1) % 3;
    if (std::abs(h[i]) <= eps) on.push_back(a[i]);
    if ((h[i] > eps && h[j] < -eps) || (h[i] < -eps && h[j] > eps)) {
      on.push_back(a[i] + (h[i] / (h[i] - h[j])) * (a[j] - a[i]));
    }
  }
  if (on.empty()) return std::nullopt;
  Eigen::Vector3d s0 = on[0], s1 = on[0];
  for (const auto& p : on) {
    if ((p - s0).squaredNorm() > (s1 - s0).squaredNorm()) s1 = p;
  }
  // Clipped to b: inside each edge's half-plane (b counterclockwise about n_b).
  double lo = 0.0, hi = 1.0;
  for (int k = 0; k < 3; ++k) {
    const Eigen::Vector3d m = u_b.cross(b[(k + 1) % 3] - b[k]);
    const double g0 = m.dot(s0 - b[k]), g1 = m.dot(s1 - b[k]);
    const double slope = g1 - g0;
    const double slack = eps * m.norm();
    if (std::abs(slope) <= 1e-300) {
      if (g0 < -slack) return std::nullopt;
      continue;
    }
    const double t = -g0 / slope;
    if (slope > 0)
      lo = std::max(lo, t - slack / slope);
    else
      hi = std::min(hi, t - slack / slope);
  }
  if (lo > hi) return std::nullopt;
  return std::array<Eigen::Vector3d, 2>{s0 + lo * (s1 - s0), s0 + hi * (s1 - s0)};
}

// One solid placed, for the exact queries: its model and pose.
struct Placed {
  const CollisionModel& model;
  Eigen::Isometry3d X_PW;
};

// A point and its clearance min(dA, dB): the distance to the nearer of the two surfaces.
struct Found {
  Eigen::Vector3d p_W;
  double clearance = 0.0;
};

double clearance_at(const Placed& a, const Placed& b, const Eigen::Vector3d& p_W) {
  return std::min(detail::distance_to_surface(a.model, a.X_PW * p_W),
                  detail::distance_to_surface(b.model, b.X_PW * p_W));
}

// The point of largest clearance along the ray from `start` in the unit direction u_W. It marches by the
// clearance (the ball of that radius is free of both surfaces, so the march never leaves the region it
// starts in) until the clearance falls well below the best seen, then refines between the best sample's
// neighbours by golden section.
Found line_search(const Placed& a, const Placed& b, const Found& start, const Eigen::Vector3d& u_W,
                  double min_step) {
  auto clearance = [&](double t) { return clearance_at(a, b, start.p_W + t * u_W); };
  double t = 0.0, value = start.clearance;
  double best_t = 0.0, best = value, before = 0.0, after = 0.0;
  for (int step = 0; step < 64; ++step) {
    const double next_t = t + std::max(value, min_step);
    const double next = clearance(next_t);
    if (next > best) {
      best = next;
      best_t = next_t;
      before = t;
      after = next_t;
    } else if (t == best_t) {
      after = next_t;
    }
    t = next_t;
    value = next;
    if (value < 0.25 * best || value < min_step) break;
  }
  double lo = before, hi = std::max(after, best_t);
  constexpr double kGolden = 0.6180339887498949;
  double x1 = hi - kGolden * (hi - lo), x2 = lo + kGolden * (hi - lo);
  double f1 = clearance(x1), f2 = clearance(x2);
  for (int i = 0; i < 60 && hi - lo > 1e-6 * min_step; ++i) {
    if (f1 < f2) {
      lo = x1;
      x1 = x2;
      f1 = f2;
      x2 = lo + kGolden * (hi - lo);
      f2 = clearance(x2);
    } else {
      hi = x2;
      x2 = x1;
      f2 = f1;
      x1 = hi - kGolden * (hi - lo);
      f1 = clearance(x1);
    }
  }
  if (f1 > best) {
    best = f1;
    best_t = x1;
  }
  if (f2 > best) {
    best = f2;
    best_t = x2;
  }
  return {start.p_W + best_t * u_W, best};
}

// Climbs from `start` to a point of locally largest clearance by compass search: steps away from the
// nearest point of each surface, along their bisector and the line both keep, and along 26 fixed
// directions (the clearance is not smooth where two faces are equally near); the best step that gains is
// taken, and the step halves when none does.
Found climb(const Placed& a, const Placed& b, Found found, double min_step) {
  static const std::vector<Eigen::Vector3d> kFixed = [] {
    std::vector<Eigen::Vector3d> directions;
    for (int x = -1; x <= 1; ++x)
      for (int y = -1; y <= 1; ++y)
        for (int z = -1; z <= 1; ++z)
          if (x != 0 || y != 0 || z != 0) directions.push_back(Eigen::Vector3d(x, y, z).normalized());
    return directions;
  }();
  double h = std::max(0.5 * found.clearance, min_step);
  std::vector<Eigen::Vector3d> directions;
  for (int iteration = 0; iteration < 400 && h > 1e-5 * min_step; ++iteration) {
    Eigen::Vector3d q_A, q_B;
    const Eigen::Vector3d p_A = a.X_PW * found.p_W, p_B = b.X_PW * found.p_W;
    detail::nearest_on_surface(a.model, p_A, q_A);
    detail::nearest_on_surface(b.model, p_B, q_B);
    const Eigen::Vector3d g_A = a.X_PW.linear().transpose() * (p_A - q_A).normalized();
    const Eigen::Vector3d g_B = b.X_PW.linear().transpose() * (p_B - q_B).normalized();
    directions = {g_A, g_B, g_A + g_B, g_A.cross(g_B), -g_A.cross(g_B)};
    directions.insert(directions.end(), kFixed.begin(), kFixed.end());
    Found best = found;
    for (const auto& d : directions) {
      const double norm = d.norm();
      if (!d.allFinite() || norm < 1e-6) continue;
      const Eigen::Vector3d p_W = found.p_W + (h / norm) * d;
      const double value = clearance_at(a, b, p_W);
      if (value > best.clearance) best = {p_W, value};
    }
    if (best.clearance > found.clearance) {
      found = best;
      h *= 1.5;
    } else {
      h *= 0.5;
    }
  }
  return found;
}

// A point where the eroded solids meet and the direction into both, from which to search.
struct Probe {
  Eigen::Vector3d x_W;
  Eigen::Vector3d u_W;
};

// The probes: where the eroded surfaces cross (FCL, at most kMaxProbes pairs), or with no crossing, eroded
// vertices of one solid inside the other (one solid within the other).
std::vector<Probe> probes(const Polyhedron& a, const Eigen::Isometry3d& X_WA, const ErodedModel& eroded_a,
                          const Polyhedron& b, const Eigen::Isometry3d& X_WB, const ErodedModel& eroded_b) {
  constexpr std::size_t kMaxProbes = 64;
  std::vector<Probe> out;
  fcl::CollisionObjectd object_a(eroded_a.bvh, fcl::Transform3d(X_WA.matrix()));
  fcl::CollisionObjectd object_b(eroded_b.bvh, fcl::Transform3d(X_WB.matrix()));
  fcl::CollisionRequestd request(kMaxProbes, false);
  fcl::CollisionResultd collisions;
  fcl::collide(&object_a, &object_b, request, collisions);
  auto triangle = [](const ErodedModel& e, const Eigen::Isometry3d& X_WP, int t) {
    const auto& tri = (*e.triangles)[static_cast<std::size_t>(t)];
    return Triangle3{X_WP * e.vertices_B[tri[0]], X_WP * e.vertices_B[tri[1]], X_WP * e.vertices_B[tri[2]]};
  };
  auto normal = [](const Triangle3& t) -> Eigen::Vector3d {
    return (t[1] - t[0]).cross(t[2] - t[0]).normalized();
  };
  for (std::size_t k = 0; k < collisions.numContacts(); ++k) {
    const fcl::Contactd& contact = collisions.getContact(k);
    const Triangle3 ta = triangle(eroded_a, X_WA, static_cast<int>(contact.b1));
    const Triangle3 tb = triangle(eroded_b, X_WB, static_cast<int>(contact.b2));
    const Eigen::Vector3d n_a = normal(ta), n_b = normal(tb);
    if (!n_a.allFinite() || !n_b.allFinite()) continue;
    const Eigen::Vector3d into = -(n_a + n_b);
    if (const auto segment = triangle_intersection(ta, tb)) {
      if (into.norm() < 1e-9) continue;  // opposite faces: they touch, nothing lies behind both
      out.push_back({0.5 * ((*segment)[0] + (*segment)[1]), into.normalized()});
    } else if (n_a.dot(n_b) > 0.0) {
      // Coplanar and facing the same way: the solids share the space behind; start at a's centre.
      out.push_back({(ta[0] + ta[1] + ta[2]) / 3.0, -n_a});
    }
  }
  if (collisions.numContacts() > 0) return out;
  // No crossing: a few eroded vertices of each solid that lie inside the other's box.
  for (int pass = 0; pass < 2; ++pass) {
    const Polyhedron& outer = pass == 0 ? b : a;
    const ErodedModel& eroded = pass == 0 ? eroded_a : eroded_b;
    const Eigen::Isometry3d& X_WI = pass == 0 ? X_WA : X_WB;
    const Eigen::Isometry3d X_OW = (pass == 0 ? X_WB : X_WA).inverse();
    const std::size_t n = std::min<std::size_t>(4, eroded.vertices_B.size());
    for (std::size_t v = 0; v < n; ++v) {
      const Eigen::Vector3d x_W = X_WI * eroded.vertices_B[v];
      if (!outer.box_B.contains(X_OW * x_W)) continue;
      out.push_back({x_W, X_WI.linear() * eroded.inwards_B[v]});
    }
  }
  return out;
}

Penetration search(const Polyhedron& a, const Eigen::Isometry3d& X_WA, const Polyhedron& b,
                   const Eigen::Isometry3d& X_WB, double tolerance, bool stop_at_first) {
  if (!(tolerance > 0.0)) throw std::invalid_argument("find_penetration: the tolerance must be positive");
  const auto eroded_a = a.collision->eroded_by(0.5 * tolerance);
  const auto eroded_b = b.collision->eroded_by(0.5 * tolerance);
  const Placed placed_a{*a.collision, X_WA.inverse()};
  const Placed placed_b{*b.collision, X_WB.inverse()};
  const double min_step = 1e-3 * tolerance;
  auto certified = [&](const Found& f) {
    return f.clearance > 0.0 && detail::inside(placed_a.model, placed_a.X_PW * f.p_W) &&
           detail::inside(placed_b.model, placed_b.X_PW * f.p_W);
  };
  // The deepest point along each probe's ray, kept when inside both solids (the march never leaves the
  // region it starts in, so a point outside means a probe that did not start inside both).
  std::vector<Found> found;
  for (const Probe& probe : probes(a, X_WA, *eroded_a, b, X_WB, *eroded_b)) {
    if (probe.u_W.norm() < 0.5) continue;
    const Found start{probe.x_W, clearance_at(placed_a, placed_b, probe.x_W)};
    if (!certified(start)) continue;
    const Found along = line_search(placed_a, placed_b, start, probe.u_W, min_step);
    if (!certified(along)) continue;
    found.push_back(along);
    if (stop_at_first && 2.0 * along.clearance > tolerance) return {true, 2.0 * along.clearance, along.p_W};
  }
  // The best few climbed to a local maximum, and certified again.
  std::sort(found.begin(), found.end(),
            [](const Found& x, const Found& y) { return x.clearance > y.clearance; });
  Penetration result;
  for (std::size_t k = 0; k < found.size() && k < 3; ++k) {
    const Found top = climb(placed_a, placed_b, found[k], min_step);
    if (2.0 * top.clearance > result.depth && certified(top)) {
      result.depth = 2.0 * top.clearance;
      result.p_W = top.p_W;
    }
    if (stop_at_first && result.depth > tolerance) break;
  }
  result.penetrating = result.depth > tolerance;
  if (!result.penetrating) result = Penetration{};
  return result;
}

}  // namespace

Penetration find_penetration(const Polyhedron& a, const Eigen::Isometry3d& X_WA, const Polyhedron& b,
                             const Eigen::Isometry3d& X_WB, double tolerance) {
  return search(a, X_WA, b, X_WB, tolerance, false);
}

bool penetrates(const Polyhedron& a, const Eigen::Isometry3d& X_WA, const Polyhedron& b,
                const Eigen::Isometry3d& X_WB, double tolerance) {
  return search(a, X_WA, b, X_WB, tolerance, true).penetrating;
}

}  // namespace apo::geometry
