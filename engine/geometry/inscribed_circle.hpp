// The largest circle inside a planar region (a polygon with holes, or several): where a suction cup fits
// on a face. Found by the pole-of-inaccessibility search (Mapbox's "polylabel", 2016): square cells cover
// the region's bounding box; a cell whose centre lies at distance d from the boundary cannot hold a point
// farther than d + half its diagonal, so cells that cannot beat the best centre found are dropped and the
// others split in four, best bound first, until no cell can improve the radius by more than `precision`.
// Deterministic: cells are visited by bound, ties by creation order.
#pragma once

#include <Eigen/Core>
#include <vector>

#include "engine/geometry/planar_face.hpp"

namespace apo::geometry {

/// A circle in the plane of the rings (metres).
struct InscribedCircle {
  Eigen::Vector2d centre = Eigen::Vector2d::Zero();
  double radius = 0.0;  ///< 0 for an empty region.
};

/// The signed distance of `p` from the boundary of the region bounded by `rings` (closed or not; inside by
/// the even-odd rule, so outer rings and holes may be given in any orientation): positive inside.
double signed_boundary_distance(const std::vector<std::vector<Eigen::Vector2d>>& rings,
                                const Eigen::Vector2d& p);

/// The largest circle inside the region bounded by `rings` (as signed_boundary_distance reads them): its
/// radius is within `precision` (m) of the largest there is. An empty region (no ring with area) gives
/// radius 0.
InscribedCircle inscribed_circle(const std::vector<std::vector<Eigen::Vector2d>>& rings,
                                 double precision = 1e-5);

/// The largest circle inside `face`, in its face frame F's x-y plane (rings_F).
InscribedCircle inscribed_circle(const PlanarFace& face, double precision = 1e-5);

}  // namespace apo::geometry
