// The surface of a polyhedron with as few triangles as its planar faces need: each exactly planar face's
// triangles replaced by a triangulation of its boundary loops (ear clipping, holes bridged), keeping only the
// boundary vertices where the surface turns, so that a ridged plate of 101,000 triangles (contact_bench)
// becomes 1,600. It bounds the same solid (every vertex is a vertex of the mesh; a vertex dropped lies within
// 1e-9 of the bounding diagonal of the surface kept: inside a face on its plane, or on an edge within 1e-10
// of the straight edge kept), is closed wherever the mesh is, and is what the interpenetration test erodes
// and crosses (penetration.hpp).
#pragma once

#include <Eigen/Geometry>
#include <array>
#include <optional>
#include <span>
#include <vector>

#include "engine/geometry/detail/face_polygon.hpp"
#include "engine/geometry/mesh.hpp"

namespace apo::geometry {

/// One planar face as coarse_surface() needs it.
struct FaceBoundary {
  std::span<const int> triangles;  ///< The mesh triangles merged into the face.
  Eigen::Isometry3d X_BF;          ///< The face frame: z the outward normal, origin on the face plane.
  /// The boundary loops (vertex ids), counter-clockwise about z for outer rings, clockwise for holes.
  std::vector<std::vector<int>> loops;
};

/// The coarse surface of the closed, outward-oriented `mesh` whose triangles are partitioned into
/// `faces`. A face whose vertices are not all on its plane (within 1e-9 of the bounding diagonal), or
/// whose loops do not triangulate into exactly its region, keeps its own triangles (and every vertex of
/// them). When the result would not enclose the same volume or would open an edge, `mesh` is returned.
TriangleMesh coarse_surface(const TriangleMesh& mesh, std::span<const FaceBoundary> faces);

namespace detail {

/// The boundary of a set of triangles: half-edges whose reverse is not in the set, after splitting at
/// T-junction vertices that lie within `tolerance` (metres) on other boundary edges.
std::vector<DirectedEdge> boundary_edges(const TriangleMesh& mesh, std::span<const int> triangles,
                                         double tolerance);

/// Chains directed edges into closed loops of vertex ids; false when some edge cannot be closed.
bool chain_loops(const std::vector<DirectedEdge>& edges, std::vector<std::vector<int>>& loops);

/// The signed area of a ring of points (first point not repeated), positive when counter-clockwise.
double ring_signed_area(const std::vector<Point2>& ring);

/// Triangulates a polygon with holes given as rings of points (the outer ring counter-clockwise, holes
/// clockwise and inside it, none closed by a repeated point). A triangle is three (ring, index) pairs,
/// counter-clockwise. Every ring corner is used, collinear ones too. nullopt when it cannot (rings that
/// cross, no ear left, more than 4,000 corners, or too long a search for ears).
std::optional<std::vector<std::array<std::array<int, 2>, 3>>> triangulate_polygon(
    const std::vector<std::vector<Point2>>& rings);

}  // namespace detail

}  // namespace apo::geometry
