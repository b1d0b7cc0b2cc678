// Whether two placed polyhedra interpenetrate beyond a tolerance, and how deep.
//
// The depth of an overlap is the diameter of the largest ball inside both solids (the thickness of their
// common volume): 0 for solids that only touch (face on face, edge on face, vertex on face), the sunk
// distance for a box pressed into a slab, the plate's thickness for a stick crossing a plate. It never
// exceeds the shortest translation that separates the two, and equals it for those cases.
//
// Two solids overlap by more than t exactly when their erosions by t/2 meet. So both surfaces are eroded by
// half the tolerance (each vertex moved inwards so that every face plane through it moves by that
// distance; cached per polyhedron and tolerance), and FCL's mesh-mesh collision query finds where the
// eroded surfaces cross (or, with no crossing, a vertex of one eroded solid inside the other). The
// surfaces eroded are the coarse ones (coarse_surface.hpp: a few triangles a planar face, the same
// solid), so that the query does not descend to every small triangle where two large meshes lie a
// tolerance apart. Touching faces are then a tolerance apart and never cross. Each crossing proposes a point
// and the direction into both solids; from there the deepest point along that ray is searched, and it is
// certified exactly on the original meshes: inside both (ray parity) and at distances dA, dB from their
// surfaces; its depth is 2 min(dA, dB). A depth is therefore always attained by a real ball in the overlap:
// no false penetration.
#pragma once

#include <Eigen/Geometry>
#include <memory>

#include "engine/geometry/mesh.hpp"
#include "engine/geometry/polyhedron.hpp"

namespace apo::geometry {

/// The deepest overlap found between two polyhedra.
struct Penetration {
  bool penetrating = false;  ///< depth > the tolerance given.
  /// Metres: the diameter of the largest ball found inside both solids; 0 when the overlap is no thicker
  /// than the tolerance (overlaps within the tolerance are contact, and their depth is not measured).
  double depth = 0.0;
  Eigen::Vector3d p_W = Eigen::Vector3d::Zero();  ///< The centre of that ball, world frame.
};

/// Tests polyhedron `a` at pose X_WA against `b` at X_WB; `tolerance` in metres (> 0, else
/// std::invalid_argument). At most 64 crossings of the eroded surfaces are examined, which bounds the
/// time; the depth is the deepest of them (a lower bound of the true thickness, exact for slabs and
/// crossing bars).
Penetration find_penetration(const Polyhedron& a, const Eigen::Isometry3d& X_WA, const Polyhedron& b,
                             const Eigen::Isometry3d& X_WB, double tolerance);

/// Whether find_penetration() would report `penetrating`, stopping at the first certified overlap
/// (cheaper when the answer is yes).
bool penetrates(const Polyhedron& a, const Eigen::Isometry3d& X_WA, const Polyhedron& b,
                const Eigen::Isometry3d& X_WB, double tolerance);

namespace detail {

/// A box tree over `mesh` for exact distance and inside queries, and the meshes eroded from `surface`
/// (the same solid, as coarse_surface() makes it) with their FCL bounding-volume hierarchies, made once
/// per tolerance on first use.
std::shared_ptr<const CollisionModel> make_collision_model(const TriangleMesh& mesh, TriangleMesh surface);

/// make_collision_model(mesh, mesh): the mesh eroded as it is.
std::shared_ptr<const CollisionModel> make_collision_model(const TriangleMesh& mesh);

/// The surface that the model erodes (the `surface` given to make_collision_model()).
const TriangleMesh& eroded_surface(const CollisionModel& model);

/// The vertices of `mesh` moved inwards so that each face plane through a vertex moves by `distance`
/// (metres): the least-squares (minimum-norm) displacement d with n_i . d = -distance over the distinct
/// face normals n_i around the vertex, never longer than 4 distance.
std::vector<Eigen::Vector3d> eroded_vertices(const TriangleMesh& mesh, double distance);

/// The distance (metres) from p_B to the mesh's surface, through the model's box tree.
double distance_to_surface(const CollisionModel& model, const Eigen::Vector3d& p_B);

/// The distance (metres) from p_B to the mesh's surface, and the nearest surface point q_B.
double nearest_on_surface(const CollisionModel& model, const Eigen::Vector3d& p_B, Eigen::Vector3d& q_B);

/// Whether p_B is inside the closed mesh (parity of ray crossings, the majority of three rays).
bool inside(const CollisionModel& model, const Eigen::Vector3d& p_B);

}  // namespace detail

}  // namespace apo::geometry
