// A planar face of a polyhedron: a polygon with holes lying in its own face frame F, whose z axis is the
// outward normal and whose origin is on the face plane. The polygons themselves are Boost.Geometry
// polygons in F's x-y plane, kept behind a pointer so that this header (which every module after
// geometry reaches through polyhedron.hpp) includes no Boost: geometry's own .cpp files and tests read
// them through detail/face_polygon.hpp's polygon_F(face).
#pragma once

#include <Eigen/Geometry>
#include <memory>
#include <vector>

namespace apo::geometry {

namespace detail {
struct FaceRegion;  // The face's Boost.Geometry polygons (detail/face_polygon.hpp).
}  // namespace detail

/// One planar face of a polyhedron in body frame B.
struct PlanarFace {
  /// The face frame F in B: origin at the area centroid, z = outward normal.
  Eigen::Isometry3d X_BF = Eigen::Isometry3d::Identity();
  /// Outward unit normal in B (the z axis of X_BF).
  Eigen::Vector3d n_B = Eigen::Vector3d::UnitZ();
  /// Plane offset: n_B . p_B == offset for points p_B of the face (metres).
  double offset = 0.0;
  /// Area in square metres (of the region).
  double area = 0.0;
  /// The face region in F's x-y plane (one polygon per connected piece, holes included); read it with
  /// polygon_F(face) of detail/face_polygon.hpp. Shared, read-only.
  std::shared_ptr<const detail::FaceRegion> region_F;
  /// The polygon corners in B (every ring of every piece, without the closing repeat).
  std::vector<Eigen::Vector3d> corners_B;
  /// Bounding box of the face in B.
  Eigen::AlignedBox3d box_B;
  /// Indices of the mesh triangles merged into this face.
  std::vector<int> triangles;
  /// Largest distance of the face's polygon from the centroid (metres), a bounding radius in F.
  double radius = 0.0;
};

/// The rings of `face`'s region in F's x-y plane (metres), for modules after geometry that must not see
/// Boost: each piece's outer ring (counter-clockwise seen from outside) followed by its holes
/// (clockwise), every ring closed (first point repeated last). Empty for a default PlanarFace.
std::vector<std::vector<Eigen::Vector2d>> rings_F(const PlanarFace& face);

}  // namespace apo::geometry
