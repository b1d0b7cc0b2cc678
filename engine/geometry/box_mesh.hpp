// The mesh of an axis-aligned box: the one box builder of the engine, its tests and benchmarks (the
// sensor simulator's hand, the test scenes' parts and tables).
#pragma once

#include <Eigen/Core>

#include "engine/geometry/mesh.hpp"

namespace apo::geometry {

/// The box [min, max] (body frame, metres) as 8 shared vertices and 12 outward-facing triangles: a
/// closed, outward-oriented mesh, as load_mesh() leaves one.
inline TriangleMesh box_mesh(const Eigen::Vector3d& min, const Eigen::Vector3d& max) {
  TriangleMesh mesh;
  for (int i = 0; i < 8; ++i) {
    mesh.vertices_B.emplace_back((i & 1) ? max.x() : min.x(), (i & 2) ? max.y() : min.y(),
                                 (i & 4) ? max.z() : min.z());
  }
  const int quads[6][4] = {{0, 2, 3, 1}, {4, 5, 7, 6}, {0, 1, 5, 4},
                           {2, 6, 7, 3}, {0, 4, 6, 2}, {1, 3, 7, 5}};
  for (const auto& q : quads) {
    mesh.triangles.emplace_back(q[0], q[1], q[2]);
    mesh.triangles.emplace_back(q[0], q[2], q[3]);
  }
  return mesh;
}

}  // namespace apo::geometry
