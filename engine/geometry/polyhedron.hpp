// A polyhedron is its planar faces: the mesh's edge- or vertex-connected coplanar triangles merged
// (within angle and distance tolerances) into polygons with holes, each with its outward normal and area.
// T-junctions and duplicated vertices do not split a face. A tessellated curved region gives many small
// faces. Read-only once built: share it between objects and runs.
#pragma once

#include <Eigen/Geometry>
#include <memory>
#include <string>
#include <vector>

#include "engine/geometry/angle.hpp"
#include "engine/geometry/detail/broad_phase.hpp"
#include "engine/geometry/mesh.hpp"
#include "engine/geometry/planar_face.hpp"

namespace apo::geometry {

namespace detail {
struct CollisionModel;  // The mesh as an FCL bounding-volume hierarchy (penetration.cpp).
}  // namespace detail

/// When two triangles belong to one face.
struct MergeTolerances {
  /// Largest angle (radians) between a triangle's normal and the normal of the face's first triangle.
  double angle = radians(0.5);
  /// Largest distance (metres) of a triangle's corner from the plane of the face's first triangle.
  double distance = 1e-5;
};

/// A solid bounded by planar faces, in its body frame B.
struct Polyhedron {
  TriangleMesh mesh;              ///< The validated, outward-oriented mesh.
  std::vector<PlanarFace> faces;  ///< By decreasing area; a face's id is its index.
  FacePlaneIndex plane_index;     ///< The faces by plane (broad phase of contact extraction).
  Eigen::AlignedBox3d box_B;      ///< Bounding box of the mesh.
  double volume = 0.0;            ///< Cubic metres.
  std::shared_ptr<const detail::CollisionModel> collision;  ///< For penetration tests.
};

/// Merges the triangles of a closed, outward-oriented mesh (as load_mesh() or validate_solid() leave it)
/// into planar faces. Throws std::invalid_argument for a mesh without triangles.
std::shared_ptr<const Polyhedron> build_polyhedron(TriangleMesh mesh, const MergeTolerances& tolerances = {});

/// load_mesh() then build_polyhedron(): throws apo::InputError naming the file for a bad mesh.
std::shared_ptr<const Polyhedron> load_polyhedron(const std::filesystem::path& path, double scale = 1.0,
                                                  const MergeTolerances& tolerances = {});

}  // namespace apo::geometry
