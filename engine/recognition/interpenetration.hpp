// Whether the manipulated object, placed somewhere along a disassembly motion, reaches into an environment
// object by more than a tolerance. Faces that merely touch (the contacts being left, or slid along) must not
// count, so the manipulated object's mesh is eroded by half the tolerance (each vertex moved inwards so
// that every face through it moves by that distance) and tested with FCL's boolean mesh-mesh collision
// against the environment meshes as they are.
//
// This stands in for geometry::find_penetration(), whose depth measure reports touching faces that meet at
// an edge (a stick's side face against the rim of the hole it stands in) as crossing.
#pragma once

#include <Eigen/Geometry>
#include <memory>
#include <span>
#include <vector>

#include "engine/geometry/contact.hpp"

namespace apo::recognition::detail {

class InterpenetrationChecker {
 public:
  /// Prepares the checks of `manipulated` (its pose is ignored) against `environment` (placed); the
  /// polyhedra must outlive the checker. `tolerance` in metres (> 0).
  InterpenetrationChecker(const geometry::Polyhedron& manipulated,
                          std::span<const geometry::PlacedPolyhedron> environment, double tolerance);
  ~InterpenetrationChecker();

  /// The index of an environment object that the manipulated object at X_WO reaches into, or -1. Only the
  /// objects in `candidates` (indices) are tested, all when it is empty.
  int penetrated(const Eigen::Isometry3d& X_WO, std::span<const std::size_t> candidates = {}) const;

 private:
  struct Models;
  std::unique_ptr<Models> models_;
};

}  // namespace apo::recognition::detail
