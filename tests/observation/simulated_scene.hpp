// Test support for the sensor simulator's tests and benchmarks: boxes as meshes, poses on the table, and
// the simulated demonstration in which blocks are carried onto a table one after the other.
#pragma once

#include <Eigen/Geometry>
#include <string>
#include <vector>

#include "engine/observation/sensor_simulator.hpp"

namespace apo::observation::testing {

/// The box [min, max] (body frame, metres) as 12 outward triangles.
inline TriangleMesh box_between(const Eigen::Vector3d& min, const Eigen::Vector3d& max) {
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

/// The pose at (x, y, z) metres turned by `yaw` radians about the world's z axis.
inline Eigen::Isometry3d at(double x, double y, double z, double yaw = 0) {
  Eigen::Isometry3d X = Eigen::Isometry3d::Identity();
  X.linear() = Eigen::AngleAxisd(yaw, Eigen::Vector3d::UnitZ()).toRotationMatrix();
  X.translation() = Eigen::Vector3d(x, y, z);
  return X;
}

/// A simulated demonstration: the scene before each task and after the last, and the tasks.
struct SimulatedDemonstration {
  std::vector<Scene> worlds;
  std::vector<TaskMotion> tasks;
};

/// The table (albedo 0.6), then `block` put on it at each of `X_WB` in turn (named block0, block1, ...,
/// albedo 0.9), each carried in from outside the view of `camera`. The meshes must outlive the result.
inline SimulatedDemonstration blocks_onto_table(const Camera& camera, const TriangleMesh& table,
                                                const TriangleMesh& block,
                                                const std::vector<Eigen::Isometry3d>& X_WB) {
  SimulatedDemonstration demonstration;
  demonstration.worlds = {{{"table", &table, Eigen::Isometry3d::Identity(), 0.6}}};
  for (std::size_t i = 0; i < X_WB.size(); ++i) {
    Scene next = demonstration.worlds.back();
    const std::string name = "block" + std::to_string(i);
    next.push_back({name, &block, X_WB[i], 0.9});
    demonstration.worlds.push_back(std::move(next));
    demonstration.tasks.push_back({name, start_outside_view(camera, block, X_WB[i])});
  }
  return demonstration;
}

}  // namespace apo::observation::testing
