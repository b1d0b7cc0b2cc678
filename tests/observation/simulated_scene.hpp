// Test support for the sensor simulator's tests and benchmarks (boxes: geometry::box_mesh): poses on the
// table, and the simulated demonstration in which blocks are carried onto a table one after the other.
#pragma once

#include <Eigen/Geometry>
#include <string>
#include <vector>

#include "engine/geometry/box_mesh.hpp"
#include "engine/observation/sensor_simulator.hpp"

namespace apo::observation::testing {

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
