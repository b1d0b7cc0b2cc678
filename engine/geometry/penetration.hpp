// Whether two placed polyhedra interpenetrate beyond a tolerance. FCL's mesh-mesh collision query gives
// the pairs of crossing triangles; the depth of a pair is how far each triangle reaches behind the other
// within the other's prism (the smaller of the two), so that faces merely touching, side by side or
// edge on face, have depth zero.
#pragma once

#include <Eigen/Geometry>
#include <memory>

#include "engine/geometry/mesh.hpp"
#include "engine/geometry/polyhedron.hpp"

namespace apo::geometry {

/// The deepest crossing found between two polyhedra.
struct Penetration {
  bool penetrating = false;                       ///< depth > the tolerance given.
  double depth = 0.0;                             ///< Metres; 0 when no triangles cross.
  Eigen::Vector3d p_W = Eigen::Vector3d::Zero();  ///< A point of the deepest crossing, world frame.
  int triangle_a = -1, triangle_b = -1;           ///< The crossing triangles (mesh indices).
};

/// Tests polyhedron `a` at pose X_WA against `b` at X_WB; `tolerance` in metres. At most 200000 crossing
/// triangle pairs are examined (FCL's contact limit), which bounds the time on huge touching meshes.
Penetration find_penetration(const Polyhedron& a, const Eigen::Isometry3d& X_WA, const Polyhedron& b,
                             const Eigen::Isometry3d& X_WB, double tolerance);

namespace detail {
/// The FCL bounding-volume hierarchy of a mesh (built once per polyhedron).
std::shared_ptr<const CollisionModel> make_collision_model(const TriangleMesh& mesh);
}  // namespace detail

}  // namespace apo::geometry
