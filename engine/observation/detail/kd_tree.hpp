// The k-d tree over a vector of points that plane segmentation and the pose fit share: nanoflann's
// single-index tree through a view of std::vector<Eigen::Vector3d>. Internal to engine/observation.
#pragma once

#include <Eigen/Core>
#include <cstdint>
#include <nanoflann.hpp>
#include <vector>

namespace apo::observation::detail {

/// The nanoflann view of a vector of points (which must outlive the tree built on it).
struct PointsAdaptor {
  const std::vector<Eigen::Vector3d>* points = nullptr;
  std::size_t kdtree_get_point_count() const { return points->size(); }
  double kdtree_get_pt(std::size_t i, std::size_t dim) const { return (*points)[i][static_cast<int>(dim)]; }
  template <class BBox>
  bool kdtree_get_bbox(BBox&) const {
    return false;
  }
};

/// A 3-d tree of points, Euclidean (squared) distances, 32-bit indices.
using KdTree = nanoflann::KDTreeSingleIndexAdaptor<nanoflann::L2_Simple_Adaptor<double, PointsAdaptor>,
                                                   PointsAdaptor, 3, std::uint32_t>;

}  // namespace apo::observation::detail
