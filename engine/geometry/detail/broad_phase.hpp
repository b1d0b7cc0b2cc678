// The broad phase of contact extraction: an index of a polyhedron's faces by plane, so that a query
// plane (normal and offset in the polyhedron's body frame) returns only the faces whose normal is near
// the opposite direction and whose plane offset is near, instead of all faces.
#pragma once

#include <Eigen/Core>
#include <cstdint>
#include <span>
#include <unordered_map>
#include <vector>

#include "engine/geometry/planar_face.hpp"

namespace apo::geometry {

/// Faces bucketed by normal direction (a grid of cells on the unit sphere's bounding cube) and sorted
/// by plane offset within a bucket. Read-only once built.
class FacePlaneIndex {
 public:
  FacePlaneIndex() = default;
  /// Indexes `faces`; `max_angle` (radians) is the largest angle tolerance queries will use (a larger
  /// one makes the buckets coarser but stays correct up to that angle).
  explicit FacePlaneIndex(std::span<const PlanarFace> faces, double max_angle = 0.1);

  /// Appends to `out` the indices of faces whose normal n satisfies angle(n, -m_B) <= `angle` (radians,
  /// at most the max_angle given at construction) and whose offset lies within `offset_margin` of
  /// -`offset` (the plane n . p = -offset is the query plane turned over). Others may be appended too
  /// (the caller tests each exactly), never fewer.
  void query_opposite(const Eigen::Vector3d& m_B, double offset, double angle, double offset_margin,
                      std::vector<int>& out) const;

 private:
  struct Entry {
    double offset;
    int face;
  };
  struct CellHash {
    std::size_t operator()(std::int64_t key) const { return std::hash<std::int64_t>()(key); }
  };
  std::int64_t key_of(const Eigen::Vector3i& cell) const;
  Eigen::Vector3i cell_of(const Eigen::Vector3d& n) const;
  double cell_ = 0.1;
  std::unordered_map<std::int64_t, std::vector<Entry>, CellHash> buckets_;
};

}  // namespace apo::geometry
