#include "engine/geometry/penetration.hpp"

#include <fcl/geometry/bvh/BVH_model.h>
#include <fcl/math/bv/OBBRSS.h>
#include <fcl/narrowphase/collision.h>
#include <fcl/narrowphase/collision_object.h>

#include <algorithm>
#include <array>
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

// Clips a convex polygon to the half-space {p : m . (p - o) >= 0}.
std::vector<Eigen::Vector3d> clip(const std::vector<Eigen::Vector3d>& polygon, const Eigen::Vector3d& m,
                                  const Eigen::Vector3d& o) {
  std::vector<Eigen::Vector3d> out;
  for (std::size_t i = 0; i < polygon.size(); ++i) {
    const Eigen::Vector3d& p = polygon[i];
    const Eigen::Vector3d& q = polygon[(i + 1) % polygon.size()];
    const double sp = m.dot(p - o), sq = m.dot(q - o);
    if (sp >= 0.0) out.push_back(p);
    if ((sp >= 0.0) != (sq >= 0.0)) out.push_back(p + (sp / (sp - sq)) * (q - p));
  }
  return out;
}

// How far triangle `a` reaches behind triangle `b`'s plane (into b's solid) within b's prism, and where.
double depth_behind(const Triangle3& a, const Triangle3& b, Eigen::Vector3d& deepest) {
  const Eigen::Vector3d n_b = (b[1] - b[0]).cross(b[2] - b[0]).normalized();
  std::vector<Eigen::Vector3d> polygon(a.begin(), a.end());
  for (int i = 0; i < 3 && !polygon.empty(); ++i) {
    polygon = clip(polygon, n_b.cross(b[(i + 1) % 3] - b[i]), b[i]);
  }
  double depth = 0.0;
  for (const auto& p : polygon) {
    const double d = -n_b.dot(p - b[0]);
    if (d > depth) {
      depth = d;
      deepest = p;
    }
  }
  return depth;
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

  // The depth of each crossing pair, in the world frame.
  auto triangle = [](const Polyhedron& p, const Eigen::Isometry3d& X_WP, int t) {
    const auto& tri = p.mesh.triangles[t];
    return Triangle3{X_WP * p.mesh.vertices_B[tri[0]], X_WP * p.mesh.vertices_B[tri[1]],
                     X_WP * p.mesh.vertices_B[tri[2]]};
  };
  for (const auto& contact : contacts) {
    const int ta = static_cast<int>(contact.b1), tb = static_cast<int>(contact.b2);
    const Triangle3 tri_a = triangle(a, X_WA, ta), tri_b = triangle(b, X_WB, tb);
    Eigen::Vector3d p_ab = Eigen::Vector3d::Zero(), p_ba = Eigen::Vector3d::Zero();
    const double d_ab = depth_behind(tri_a, tri_b, p_ab);
    const double d_ba = depth_behind(tri_b, tri_a, p_ba);
    const double depth = std::min(d_ab, d_ba);
    if (depth > result.depth) {
      result.depth = depth;
      result.p_W = d_ab <= d_ba ? p_ab : p_ba;
      result.triangle_a = ta;
      result.triangle_b = tb;
    }
  }
  result.penetrating = result.depth > tolerance;
  return result;
}

}  // namespace apo::geometry
