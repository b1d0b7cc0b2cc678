// Planar regions of a set of points (the faces of the newly appeared object that the sensor saw): planes
// found one after another by RANSAC, each refitted by least squares to its inliers.
#pragma once

#include <Eigen/Core>
#include <cstdint>
#include <vector>

namespace apo::observation {

/// How planes are searched for.
struct PlaneSegmentationOptions {
  double distance_tolerance_m = 0.003;  ///< A point within this distance of a plane is its inlier.
  int min_points = 15;                  ///< A plane with fewer inliers ends the search.
  int max_planes = 8;                   ///< At most this many planes.
  int iterations = 150;                 ///< RANSAC samples per plane.
  std::uint32_t seed = 1;               ///< Seed of the sampler: results are reproducible.
};

/// A planar region: its least-squares plane, the points on it, and its extent in the plane.
struct PlanarRegion {
  Eigen::Vector3d normal_W;      ///< Unit normal, pointing towards the viewpoint.
  Eigen::Vector3d centroid_W;    ///< Mean of the member points.
  Eigen::Vector3d major_axis_W;  ///< Unit in-plane direction of the largest spread.
  Eigen::Vector3d minor_axis_W;  ///< normal_W x major_axis_W.
  double major_extent_m = 0.0;   ///< Spread along major_axis_W (2nd to 98th percentile), metres.
  double minor_extent_m = 0.0;   ///< Spread along minor_axis_W, metres.
  double rms_m = 0.0;            ///< RMS distance of the members to the plane, metres.
  std::vector<int> members;      ///< Indices into the input points.
};

/// The least-squares plane of points (at least three, not all on a line): unit normal (towards
/// `p_WV` when it is given, i.e. non-NaN) and centroid, with in-plane axes and extents as in
/// PlanarRegion; `members` is left empty.
PlanarRegion fit_plane(const std::vector<Eigen::Vector3d>& points_W, const std::vector<int>& indices,
                       const Eigen::Vector3d& p_WV);

/// Segments points into planar regions, largest first, each with at least options.min_points members;
/// a point belongs to one region at most. Normals point towards the viewpoint p_WV (the camera).
std::vector<PlanarRegion> segment_planes(const std::vector<Eigen::Vector3d>& points_W,
                                         const Eigen::Vector3d& p_WV,
                                         const PlaneSegmentationOptions& options = {});

}  // namespace apo::observation
