#include "engine/recognition/interpenetration.hpp"

#include <fcl/geometry/bvh/BVH_model.h>
#include <fcl/math/bv/OBBRSS.h>
#include <fcl/narrowphase/collision.h>
#include <fcl/narrowphase/collision_object.h>

#include <Eigen/SVD>
#include <stdexcept>

namespace apo::recognition::detail {

namespace {

using Bvh = fcl::BVHModel<fcl::OBBRSSd>;

std::shared_ptr<Bvh> make_bvh(const std::vector<Eigen::Vector3d>& vertices,
                              const geometry::TriangleMesh& mesh) {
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

// The mesh's vertices moved inwards so that each plane through a vertex moves by `distance`: the
// least-squares displacement d with n_i . d = -distance for the distinct normals n_i around the vertex.
std::vector<Eigen::Vector3d> eroded_vertices(const geometry::TriangleMesh& mesh, double distance) {
  std::vector<std::vector<Eigen::Vector3d>> normals(mesh.vertices_B.size());
  for (const auto& t : mesh.triangles) {
    const Eigen::Vector3d& a = mesh.vertices_B[static_cast<std::size_t>(t[0])];
    const Eigen::Vector3d n = (mesh.vertices_B[static_cast<std::size_t>(t[1])] - a)
                                  .cross(mesh.vertices_B[static_cast<std::size_t>(t[2])] - a);
    if (n.norm() <= 0.0) continue;
    for (int k = 0; k < 3; ++k) {
      auto& around = normals[static_cast<std::size_t>(t[k])];
      const Eigen::Vector3d unit = n.normalized();
      bool known = false;
      for (const Eigen::Vector3d& m : around) known = known || m.dot(unit) > 1.0 - 1e-9;
      if (!known) around.push_back(unit);
    }
  }
  std::vector<Eigen::Vector3d> vertices = mesh.vertices_B;
  for (std::size_t v = 0; v < vertices.size(); ++v) {
    const auto& around = normals[v];
    if (around.empty()) continue;
    Eigen::MatrixX3d N(static_cast<Eigen::Index>(around.size()), 3);
    for (std::size_t i = 0; i < around.size(); ++i)
      N.row(static_cast<Eigen::Index>(i)) = around[i].transpose();
    const Eigen::VectorXd rhs = Eigen::VectorXd::Constant(N.rows(), -distance);
    const Eigen::Vector3d d = N.jacobiSvd(Eigen::ComputeThinU | Eigen::ComputeThinV).solve(rhs);
    // A saddle vertex can ask for a long move; never more than a few times the distance.
    vertices[v] += d.norm() > 4.0 * distance ? Eigen::Vector3d(d.normalized() * 4.0 * distance) : d;
  }
  return vertices;
}

}  // namespace

struct InterpenetrationChecker::Models {
  std::shared_ptr<Bvh> manipulated;
  std::vector<std::shared_ptr<Bvh>> environment;
  std::vector<Eigen::Isometry3d> X_WE;
};

InterpenetrationChecker::InterpenetrationChecker(const geometry::Polyhedron& manipulated,
                                                 std::span<const geometry::PlacedPolyhedron> environment,
                                                 double tolerance)
    : models_(std::make_unique<Models>()) {
  if (!(tolerance > 0.0))
    throw std::invalid_argument("InterpenetrationChecker: the tolerance must be positive");
  models_->manipulated = make_bvh(eroded_vertices(manipulated.mesh, 0.5 * tolerance), manipulated.mesh);
  for (const geometry::PlacedPolyhedron& placed : environment) {
    models_->environment.push_back(make_bvh(placed.polyhedron->mesh.vertices_B, placed.polyhedron->mesh));
    models_->X_WE.push_back(placed.X_WB);
  }
}

InterpenetrationChecker::~InterpenetrationChecker() = default;

int InterpenetrationChecker::penetrated(const Eigen::Isometry3d& X_WO,
                                        std::span<const std::size_t> candidates) const {
  const fcl::CollisionObjectd object(models_->manipulated, fcl::Transform3d(X_WO.matrix()));
  auto test = [&](std::size_t e) {
    const fcl::CollisionObjectd other(models_->environment[e], fcl::Transform3d(models_->X_WE[e].matrix()));
    fcl::CollisionRequestd request;
    fcl::CollisionResultd result;
    fcl::collide(&object, &other, request, result);
    return result.isCollision();
  };
  if (candidates.empty()) {
    for (std::size_t e = 0; e < models_->environment.size(); ++e) {
      if (test(e)) return static_cast<int>(e);
    }
  } else {
    for (std::size_t e : candidates) {
      if (test(e)) return static_cast<int>(e);
    }
  }
  return -1;
}

}  // namespace apo::recognition::detail
