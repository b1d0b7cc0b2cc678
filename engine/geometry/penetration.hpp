// Whether two placed polyhedra interpenetrate beyond a tolerance. FCL's mesh-mesh collision query gives
// the pairs of crossing triangles; they propose points that may lie inside the other solid (a vertex
// behind the other triangle, the middle of an edge between two crossings), and each proposed point is
// checked exactly: inside the other solid (ray parity) and how far from its surface. Faces that merely
// touch, side by side or edge on face, give points on the surface: depth zero. With no crossing at all,
// a vertex of each is tested, which finds one solid wholly inside the other.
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
};

/// Tests polyhedron `a` at pose X_WA against `b` at X_WB; `tolerance` in metres. At most 200000 crossing
/// triangle pairs are examined (FCL's contact limit) and the 64 most promising points checked exactly,
/// which bounds the time on huge touching meshes.
Penetration find_penetration(const Polyhedron& a, const Eigen::Isometry3d& X_WA, const Polyhedron& b,
                             const Eigen::Isometry3d& X_WB, double tolerance);

namespace detail {
/// The FCL bounding-volume hierarchy of a mesh (built once per polyhedron).
std::shared_ptr<const CollisionModel> make_collision_model(const TriangleMesh& mesh);
}  // namespace detail

}  // namespace apo::geometry
