// A planar face of a polyhedron: a polygon with holes lying in its own face frame F, whose z axis is the
// outward normal and whose origin is on the face plane. Polygons are Boost.Geometry polygons in F's x-y
// plane, outer ring counter-clockwise seen from outside (along -z_F), holes clockwise.
#pragma once

#include <Eigen/Geometry>
#include <boost/geometry/geometries/multi_polygon.hpp>
#include <boost/geometry/geometries/point_xy.hpp>
#include <boost/geometry/geometries/polygon.hpp>
#include <vector>

namespace apo::geometry {

/// A point of a face frame's x-y plane, metres.
using Point2 = boost::geometry::model::d2::point_xy<double>;
/// A polygon with holes: counter-clockwise outer ring, closed rings (first point repeated last).
using Polygon2 = boost::geometry::model::polygon<Point2, /*ClockWise=*/false, /*Closed=*/true>;
/// Several polygons with holes.
using MultiPolygon2 = boost::geometry::model::multi_polygon<Polygon2>;

/// One planar face of a polyhedron in body frame B.
struct PlanarFace {
  /// The face frame F in B: origin at the area centroid, z = outward normal.
  Eigen::Isometry3d X_BF = Eigen::Isometry3d::Identity();
  /// Outward unit normal in B (the z axis of X_BF).
  Eigen::Vector3d n_B = Eigen::Vector3d::UnitZ();
  /// Plane offset: n_B . p_B == offset for points p_B of the face (metres).
  double offset = 0.0;
  /// Area in square metres (of `polygon_F`).
  double area = 0.0;
  /// The face region in F's x-y plane (one polygon per connected piece, holes included).
  MultiPolygon2 polygon_F;
  /// The polygon corners in B (every ring of every piece, without the closing repeat).
  std::vector<Eigen::Vector3d> corners_B;
  /// Bounding box of the face in B.
  Eigen::AlignedBox3d box_B;
  /// Indices of the mesh triangles merged into this face.
  std::vector<int> triangles;
  /// Largest distance of the face's polygon from the centroid (metres), a bounding radius in F.
  double radius = 0.0;
};

}  // namespace apo::geometry
