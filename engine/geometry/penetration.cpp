#include "engine/geometry/penetration.hpp"

#include <fcl/geometry/bvh/BVH_model.h>
#include <fcl/math/bv/OBBRSS.h>
#include <fcl/narrowphase/collision.h>
#include <fcl/narrowphase/collision_object.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <map>
#include <optional>
#include <vector>

namespace apo::geometry {

namespace detail {
struct CollisionModel {
  std::shared_ptr<fcl::BVHModel<fcl::OBBRSSd>> bvh;
};

std::shared_ptr<const CollisionModel> make_collision_model(const TriangleMesh& mesh) {
  auto model = std::make_shared<CollisionModel>();
  model->bvh = std::make_shared<fcl::BVHModel<fcl::OBBRSSd>>();
  std::vector<fcl::Vector3d> points(mesh.vertices_B.begin(), mesh.vertices_B.end());
  std::vector<fcl::Triangle> triangles;
  triangles.reserve(mesh.triangles.size());
  for (const auto& t : mesh.triangles) triangles.emplace_back(t[0], t[1], t[2]);
  model->bvh->beginModel(static_cast<int>(triangles.size()), static_cast<int>(points.size()));
  model->bvh->addSubModel(points, triangles);
  model->bvh->endModel();
  return model;
}
}  // namespace detail

namespace {

using Triangle3 = std::array<Eigen::Vector3d, 3>;

// The parameter t in (0, 1) where segment p + t (q - p) crosses triangle t3, if it does (Moller-Trumbore).
std::optional<double> segment_crossing(const Eigen::Vector3d& p, const Eigen::Vector3d& q,
                                       const Triangle3& t3) {
  const Eigen::Vector3d d = q - p, e1 = t3[1] - t3[0], e2 = t3[2] - t3[0];
  const Eigen::Vector3d h = d.cross(e2);
  const double det = e1.dot(h);
  if (std::abs(det) <= 1e-12 * d.norm() * e1.norm() * e2.norm()) return std::nullopt;  // parallel
  const Eigen::Vector3d s = p - t3[0];
  const double u = s.dot(h) / det;
  if (u < 0.0 || u > 1.0) return std::nullopt;
  const Eigen::Vector3d r = s.cross(e1);
  const double v = d.dot(r) / det;
  if (v < 0.0 || u + v > 1.0) return std::nullopt;
  const double t = e2.dot(r) / det;
  if (t <= 0.0 || t >= 1.0) return std::nullopt;
  return t;
}

// How far `v` lies behind triangle t3's plane, if its projection falls inside t3 (else 0).
double depth_below(const Eigen::Vector3d& v, const Triangle3& t3) {
  const Eigen::Vector3d n = (t3[1] - t3[0]).cross(t3[2] - t3[0]).normalized();
  const double depth = -n.dot(v - t3[0]);
  if (depth <= 0.0) return 0.0;
  for (int i = 0; i < 3; ++i) {
    if (n.cross(t3[(i + 1) % 3] - t3[i]).dot(v - t3[i]) < 0.0) return 0.0;
  }
  return depth;
}

// Whether p_B is inside the closed mesh: parity of crossings of a ray in a fixed generic direction.
bool inside(const TriangleMesh& mesh, const Eigen::Vector3d& p_B) {
  const Eigen::Vector3d d = Eigen::Vector3d(0.5773, 0.5774, 0.5775).normalized();
  int crossings = 0;
  for (const auto& t : mesh.triangles) {
    const Eigen::Vector3d& a = mesh.vertices_B[t[0]];
    const Eigen::Vector3d e1 = mesh.vertices_B[t[1]] - a, e2 = mesh.vertices_B[t[2]] - a;
    const Eigen::Vector3d h = d.cross(e2);
    const double det = e1.dot(h);
    if (std::abs(det) < 1e-300) continue;
    const Eigen::Vector3d s = p_B - a;
    const double u = s.dot(h) / det;
    if (u < 0.0 || u > 1.0) continue;
    const Eigen::Vector3d q = s.cross(e1);
    const double v = d.dot(q) / det;
    if (v < 0.0 || u + v > 1.0) continue;
    if (e2.dot(q) / det > 0.0) ++crossings;
  }
  return crossings % 2 == 1;
}

// Distance from p to triangle abc (Ericson, Real-Time Collision Detection, 5.1.5).
double distance_to_triangle(const Eigen::Vector3d& p, const Eigen::Vector3d& a, const Eigen::Vector3d& b,
                            const Eigen::Vector3d& c) {
  const Eigen::Vector3d ab = b - a, ac = c - a, ap = p - a;
  const double d1 = ab.dot(ap), d2 = ac.dot(ap);
  if (d1 <= 0 && d2 <= 0) return (p - a).norm();
  const Eigen::Vector3d bp = p - b;
  const double d3 = ab.dot(bp), d4 = ac.dot(bp);
  if (d3 >= 0 && d4 <= d3) return (p - b).norm();
  const double vc = d1 * d4 - d3 * d2;
  if (vc <= 0 && d1 >= 0 && d3 <= 0) return (p - (a + d1 / (d1 - d3) * ab)).norm();
  const Eigen::Vector3d cp = p - c;
  const double d5 = ab.dot(cp), d6 = ac.dot(cp);
  if (d6 >= 0 && d5 <= d6) return (p - c).norm();
  const double vb = d5 * d2 - d1 * d6;
  if (vb <= 0 && d2 >= 0 && d6 <= 0) return (p - (a + d2 / (d2 - d6) * ac)).norm();
  const double va = d3 * d6 - d5 * d4;
  if (va <= 0 && (d4 - d3) >= 0 && (d5 - d6) >= 0)
    return (p - (b + (d4 - d3) / ((d4 - d3) + (d5 - d6)) * (c - b))).norm();
  const double denominator = 1.0 / (va + vb + vc);
  return (p - (a + ab * (vb * denominator) + ac * (vc * denominator))).norm();
}

double distance_to_surface(const TriangleMesh& mesh, const Eigen::Vector3d& p_B) {
  double best = std::numeric_limits<double>::infinity();
  for (const auto& t : mesh.triangles) {
    best = std::min(
        best, distance_to_triangle(p_B, mesh.vertices_B[t[0]], mesh.vertices_B[t[1]], mesh.vertices_B[t[2]]));
  }
  return best;
}

// With no crossing triangles, one solid is inside the other or they are apart: test a vertex of each.
void check_containment(const Polyhedron& a, const Eigen::Isometry3d& X_WA, const Polyhedron& b,
                       const Eigen::Isometry3d& X_WB, Penetration& result) {
  const Eigen::Isometry3d X_BA = X_WB.inverse() * X_WA;
  for (int pass = 0; pass < 2; ++pass) {
    const Polyhedron& inner = pass == 0 ? a : b;
    const Polyhedron& outer = pass == 0 ? b : a;
    const Eigen::Isometry3d X_OI = pass == 0 ? X_BA : X_BA.inverse();
    // The vertex farthest inside is the deepest point of the contained solid; try the first few.
    const int n = std::min<int>(8, static_cast<int>(inner.mesh.vertices_B.size()));
    for (int v = 0; v < n; ++v) {
      const Eigen::Vector3d p_O = X_OI * inner.mesh.vertices_B[v];
      if (!outer.box_B.contains(p_O) || !inside(outer.mesh, p_O)) continue;
      const double depth = distance_to_surface(outer.mesh, p_O);
      if (depth > result.depth) {
        result.depth = depth;
        result.p_W = (pass == 0 ? X_WB : X_WA) * p_O;
      }
    }
  }
}

}  // namespace

Penetration find_penetration(const Polyhedron& a, const Eigen::Isometry3d& X_WA, const Polyhedron& b,
                             const Eigen::Isometry3d& X_WB, double tolerance) {
  Penetration result;
  // FCL: all pairs of crossing triangles (up to the limit).
  fcl::CollisionObjectd object_a(a.collision->bvh, fcl::Transform3d(X_WA.matrix()));
  fcl::CollisionObjectd object_b(b.collision->bvh, fcl::Transform3d(X_WB.matrix()));
  fcl::CollisionRequestd request(200000, false);
  fcl::CollisionResultd collisions;
  fcl::collide(&object_a, &object_b, request, collisions);
  std::vector<fcl::Contactd> contacts;
  collisions.getContacts(contacts);

  // Candidate points of overlap from the crossing pairs: a vertex of one triangle behind the other
  // (within its outline), and points between successive crossings along each edge. Each is then checked
  // exactly: inside the other solid, and how far from its surface.
  auto triangle = [](const Polyhedron& p, const Eigen::Isometry3d& X_WP, int t) {
    const auto& tri = p.mesh.triangles[t];
    return Triangle3{X_WP * p.mesh.vertices_B[tri[0]], X_WP * p.mesh.vertices_B[tri[1]],
                     X_WP * p.mesh.vertices_B[tri[2]]};
  };
  struct Candidate {
    double estimate;
    Eigen::Vector3d p_W;
    int solid;  // the solid the point may be inside: 0 is b, 1 is a
  };
  std::vector<Candidate> candidates;
  std::map<std::array<int, 3>, std::vector<double>> edge_crossings;  // (side, triangle, edge) -> t
  for (const auto& contact : contacts) {
    const int ta = static_cast<int>(contact.b1), tb = static_cast<int>(contact.b2);
    const Triangle3 tri_a = triangle(a, X_WA, ta), tri_b = triangle(b, X_WB, tb);
    for (int i = 0; i < 3; ++i) {
      if (const double d = depth_below(tri_a[i], tri_b); d > 0.1 * tolerance)
        candidates.push_back({d, tri_a[i], 0});
      if (const double d = depth_below(tri_b[i], tri_a); d > 0.1 * tolerance)
        candidates.push_back({d, tri_b[i], 1});
      if (auto t = segment_crossing(tri_a[i], tri_a[(i + 1) % 3], tri_b))
        edge_crossings[{0, ta, i}].push_back(*t);
      if (auto t = segment_crossing(tri_b[i], tri_b[(i + 1) % 3], tri_a))
        edge_crossings[{1, tb, i}].push_back(*t);
    }
  }
  for (auto& [key, ts] : edge_crossings) {
    const Triangle3 tri = key[0] == 0 ? triangle(a, X_WA, key[1]) : triangle(b, X_WB, key[1]);
    const Eigen::Vector3d p = tri[key[2]], q = tri[(key[2] + 1) % 3];
    ts.push_back(0.0);
    ts.push_back(1.0);
    std::sort(ts.begin(), ts.end());
    for (std::size_t k = 0; k + 1 < ts.size(); ++k) {
      const double half = 0.5 * (ts[k + 1] - ts[k]) * (q - p).norm();
      if (half > 0.1 * tolerance) candidates.push_back({half, p + 0.5 * (ts[k] + ts[k + 1]) * (q - p), key[0]});
    }
  }
  // Check the most promising candidates exactly (each costs a pass over the other mesh).
  constexpr std::size_t kMaxChecked = 64;
  std::sort(candidates.begin(), candidates.end(),
            [](const Candidate& x, const Candidate& y) { return x.estimate > y.estimate; });
  if (candidates.size() > kMaxChecked) candidates.resize(kMaxChecked);
  for (const auto& c : candidates) {
    const Polyhedron& other = c.solid == 0 ? b : a;
    const Eigen::Vector3d p_O = (c.solid == 0 ? X_WB : X_WA).inverse() * c.p_W;
    if (!other.box_B.contains(p_O) || !inside(other.mesh, p_O)) continue;
    const double depth = distance_to_surface(other.mesh, p_O);
    if (depth > result.depth) {
      result.depth = depth;
      result.p_W = c.p_W;
    }
  }
  if (contacts.empty()) check_containment(a, X_WA, b, X_WB, result);
  result.penetrating = result.depth > tolerance;
  return result;
}

}  // namespace apo::geometry
