#include "engine/observation/plane_segmentation.hpp"

#include <Eigen/Eigenvalues>
#include <algorithm>
#include <cmath>
#include <iterator>
#include <random>

namespace apo::observation {

namespace {

// The spread of values between the 2nd and the 98th percentile.
double robust_extent(std::vector<double> values) {
  if (values.empty()) return 0.0;
  std::sort(values.begin(), values.end());
  const auto at = [&](double q) { return values[static_cast<std::size_t>(q * (values.size() - 1) + 0.5)]; };
  return at(0.98) - at(0.02);
}

}  // namespace

PlanarRegion fit_plane(const std::vector<Eigen::Vector3d>& points_W, const std::vector<int>& indices,
                       const Eigen::Vector3d& p_WV) {
  PlanarRegion region;
  // Centroid and scatter matrix of the points.
  Eigen::Vector3d centroid = Eigen::Vector3d::Zero();
  for (int i : indices) centroid += points_W[i];
  centroid /= static_cast<double>(indices.size());
  Eigen::Matrix3d scatter = Eigen::Matrix3d::Zero();
  for (int i : indices) {
    const Eigen::Vector3d d = points_W[i] - centroid;
    scatter += d * d.transpose();
  }
  // The normal is the direction of least spread; the major axis that of the largest.
  const Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> solver(scatter);
  Eigen::Vector3d normal = solver.eigenvectors().col(0);
  if (!p_WV.hasNaN() && normal.dot(p_WV - centroid) < 0.0) normal = -normal;
  Eigen::Vector3d major = solver.eigenvectors().col(2);
  region.normal_W = normal;
  region.centroid_W = centroid;
  region.major_axis_W = major;
  region.minor_axis_W = normal.cross(major);
  // Extents and RMS distance to the plane.
  std::vector<double> along_major, along_minor;
  double sum_sq = 0.0;
  for (int i : indices) {
    const Eigen::Vector3d d = points_W[i] - centroid;
    along_major.push_back(d.dot(region.major_axis_W));
    along_minor.push_back(d.dot(region.minor_axis_W));
    sum_sq += d.dot(normal) * d.dot(normal);
  }
  region.major_extent_m = robust_extent(std::move(along_major));
  region.minor_extent_m = robust_extent(std::move(along_minor));
  region.rms_m = std::sqrt(sum_sq / static_cast<double>(indices.size()));
  return region;
}

std::vector<PlanarRegion> segment_planes(const std::vector<Eigen::Vector3d>& points_W,
                                         const Eigen::Vector3d& p_WV,
                                         const PlaneSegmentationOptions& options) {
  std::vector<PlanarRegion> regions;
  std::vector<int> remaining(points_W.size());
  for (std::size_t i = 0; i < points_W.size(); ++i) remaining[i] = static_cast<int>(i);
  std::mt19937 random(options.seed);
  const double tolerance = options.distance_tolerance_m;

  // Inliers among `remaining` of the plane (n, c).
  const auto inliers_of = [&](const Eigen::Vector3d& n, const Eigen::Vector3d& c) {
    std::vector<int> inliers;
    for (int i : remaining) {
      if (std::abs(n.dot(points_W[i] - c)) <= tolerance) inliers.push_back(i);
    }
    return inliers;
  };

  while (static_cast<int>(regions.size()) < options.max_planes &&
         static_cast<int>(remaining.size()) >= std::max(3, options.min_points)) {
    // RANSAC: the plane through three sampled points with the most inliers.
    std::uniform_int_distribution<std::size_t> pick(0, remaining.size() - 1);
    int best_count = 0;
    Eigen::Vector3d best_n = Eigen::Vector3d::UnitZ(), best_c = Eigen::Vector3d::Zero();
    for (int iteration = 0; iteration < options.iterations; ++iteration) {
      const Eigen::Vector3d& a = points_W[remaining[pick(random)]];
      const Eigen::Vector3d& b = points_W[remaining[pick(random)]];
      const Eigen::Vector3d& c = points_W[remaining[pick(random)]];
      const Eigen::Vector3d cross = (b - a).cross(c - a);
      const double norm = cross.norm();
      if (norm < 1e-12) continue;
      const Eigen::Vector3d n = cross / norm;
      int count = 0;
      for (int i : remaining) count += std::abs(n.dot(points_W[i] - a)) <= tolerance ? 1 : 0;
      if (count > best_count) {
        best_count = count;
        best_n = n;
        best_c = a;
      }
    }
    if (best_count < std::max(3, options.min_points)) break;

    // Least-squares refit to the inliers, twice, gathering the inliers of the refitted plane.
    std::vector<int> members = inliers_of(best_n, best_c);
    for (int round = 0; round < 2 && static_cast<int>(members.size()) >= 3; ++round) {
      const PlanarRegion fitted = fit_plane(points_W, members, p_WV);
      std::vector<int> refit = inliers_of(fitted.normal_W, fitted.centroid_W);
      if (refit.size() < 3) break;
      members = std::move(refit);
    }
    if (static_cast<int>(members.size()) < options.min_points) break;
    PlanarRegion region = fit_plane(points_W, members, p_WV);
    region.members = members;

    // The members leave the pool.
    std::vector<int> rest;
    rest.reserve(remaining.size() - members.size());
    std::set_difference(remaining.begin(), remaining.end(), members.begin(), members.end(),
                        std::back_inserter(rest));
    remaining = std::move(rest);
    regions.push_back(std::move(region));
  }
  // Points near the edge between two faces went to whichever plane was found first: give each member
  // to the region whose plane is nearest, then refit.
  if (regions.size() > 1) {
    std::vector<std::vector<int>> members(regions.size());
    for (std::size_t r = 0; r < regions.size(); ++r) {
      for (int i : regions[r].members) {
        std::size_t nearest = r;
        double best = std::abs(regions[r].normal_W.dot(points_W[i] - regions[r].centroid_W));
        for (std::size_t other = 0; other < regions.size(); ++other) {
          const double distance =
              std::abs(regions[other].normal_W.dot(points_W[i] - regions[other].centroid_W));
          if (distance < best) {
            best = distance;
            nearest = other;
          }
        }
        members[nearest].push_back(i);
      }
    }
    std::vector<PlanarRegion> reassigned;
    for (auto& list : members) {
      if (static_cast<int>(list.size()) < std::max(3, options.min_points)) continue;
      std::sort(list.begin(), list.end());
      PlanarRegion region = fit_plane(points_W, list, p_WV);
      region.members = std::move(list);
      reassigned.push_back(std::move(region));
    }
    regions = std::move(reassigned);
  }
  std::stable_sort(regions.begin(), regions.end(), [](const PlanarRegion& x, const PlanarRegion& y) {
    return x.members.size() > y.members.size();
  });
  return regions;
}

}  // namespace apo::observation
