// The region of a planar face as Boost.Geometry polygons. Internal to geometry: included by its .cpp
// files and its tests only, so that Boost.Geometry's headers reach no translation unit of the modules
// after geometry (PlanarFace holds the region behind a pointer to the incomplete FaceRegion).
#pragma once

#include <boost/geometry/geometries/multi_polygon.hpp>
#include <boost/geometry/geometries/point_xy.hpp>
#include <boost/geometry/geometries/polygon.hpp>

#include "engine/geometry/planar_face.hpp"

namespace apo::geometry {

/// A point of a face frame's x-y plane, metres.
using Point2 = boost::geometry::model::d2::point_xy<double>;
/// A polygon with holes: counter-clockwise outer ring, closed rings (first point repeated last).
using Polygon2 = boost::geometry::model::polygon<Point2, /*ClockWise=*/false, /*Closed=*/true>;
/// Several polygons with holes.
using MultiPolygon2 = boost::geometry::model::multi_polygon<Polygon2>;

namespace detail {

/// The face region in F's x-y plane (one polygon per connected piece, holes included).
struct FaceRegion {
  MultiPolygon2 polygons;
};

}  // namespace detail

/// The region of `face` in its face frame F (outer rings counter-clockwise seen from outside, along -z_F;
/// holes clockwise). The face must come from build_polyhedron() (a default PlanarFace has no region).
inline const MultiPolygon2& polygon_F(const PlanarFace& face) { return face.region_F->polygons; }

}  // namespace apo::geometry
