// Whether the manipulated object, placed somewhere along a disassembly motion, reaches into an environment
// object by more than a tolerance: a thin layer over geometry::penetrates(), which treats faces that merely
// touch (the contacts being left, or slid along) and overlaps within the tolerance as contact.
#pragma once

#include <Eigen/Geometry>
#include <span>
#include <vector>

#include "engine/geometry/contact.hpp"

namespace apo::recognition::detail {

class InterpenetrationChecker {
 public:
  /// Prepares the checks of `manipulated` (its pose is ignored) against `environment` (placed); the
  /// polyhedra must outlive the checker. `tolerance` in metres (> 0, else std::invalid_argument).
  InterpenetrationChecker(const geometry::Polyhedron& manipulated,
                          std::span<const geometry::PlacedPolyhedron> environment, double tolerance);

  /// The index of an environment object that the manipulated object at X_WB reaches into (its overlap
  /// holds a ball wider than the tolerance), or -1. Only the objects in `candidates` (indices) are
  /// tested, all when it is empty.
  int penetrated(const Eigen::Isometry3d& X_WB, std::span<const std::size_t> candidates = {}) const;

 private:
  const geometry::Polyhedron& manipulated_;
  std::vector<geometry::PlacedPolyhedron> environment_;
  double tolerance_;
};

}  // namespace apo::recognition::detail
