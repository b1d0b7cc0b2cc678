// Eigen-side helpers of the geometry tests: voxel solids as TriangleMesh and Polyhedron, random poses.
#pragma once

#include <Eigen/Geometry>
#include <numbers>
#include <random>

#include "engine/geometry/mesh.hpp"
#include "engine/geometry/polyhedron.hpp"
#include "tests/geometry/test_solids.hpp"

namespace apo::testing {

inline geometry::TriangleMesh to_mesh(const SimpleMesh& simple) {
  geometry::TriangleMesh mesh;
  for (const auto& v : simple.vertices) mesh.vertices_B.emplace_back(v[0], v[1], v[2]);
  for (const auto& t : simple.triangles) mesh.triangles.emplace_back(t[0], t[1], t[2]);
  return mesh;
}

inline std::shared_ptr<const geometry::Polyhedron> polyhedron_of(const VoxelSolid& solid) {
  auto mesh = to_mesh(solid.mesh());
  geometry::validate_solid(mesh, "voxels");
  return geometry::build_polyhedron(std::move(mesh));
}

/// A uniformly random rotation and a translation within `reach` metres.
inline Eigen::Isometry3d random_pose(std::mt19937& rng, double reach) {
  std::normal_distribution<double> normal(0.0, 1.0);
  std::uniform_real_distribution<double> uniform(-reach, reach);
  Eigen::Quaterniond q(normal(rng), normal(rng), normal(rng), normal(rng));
  q.normalize();
  Eigen::Isometry3d X = Eigen::Isometry3d::Identity();
  X.linear() = q.toRotationMatrix();
  X.translation() = Eigen::Vector3d(uniform(rng), uniform(rng), uniform(rng));
  return X;
}

/// A small motion: a rotation of `angle` radians about a random axis and a translation of `distance`
/// metres in a random direction.
inline Eigen::Isometry3d small_motion(std::mt19937& rng, double distance, double angle) {
  std::normal_distribution<double> normal(0.0, 1.0);
  const Eigen::Vector3d axis = Eigen::Vector3d(normal(rng), normal(rng), normal(rng)).normalized();
  const Eigen::Vector3d direction = Eigen::Vector3d(normal(rng), normal(rng), normal(rng)).normalized();
  Eigen::Isometry3d X = Eigen::Isometry3d::Identity();
  X.linear() = Eigen::AngleAxisd(angle, axis).toRotationMatrix();
  X.translation() = distance * direction;
  return X;
}

}  // namespace apo::testing

namespace apo::testing {

/// A prism of `n` facets approximating a cylinder of radius r along x from 0 to `length`, with facet 0's
/// normal at angle `phase` (radians) from -z about x.
inline geometry::TriangleMesh cylinder_mesh(int n, double r, double length, double phase) {
  geometry::TriangleMesh mesh;
  for (int i = 0; i < n; ++i) {
    // Corner i lies half a facet before facet i's normal.
    const double a = -0.5 * std::numbers::pi + phase + 2.0 * std::numbers::pi * (i - 0.5) / n;
    mesh.vertices_B.emplace_back(0.0, r * std::cos(a), r * std::sin(a));
    mesh.vertices_B.emplace_back(length, r * std::cos(a), r * std::sin(a));
  }
  const int centre = static_cast<int>(mesh.vertices_B.size());
  mesh.vertices_B.emplace_back(0, 0, 0);
  mesh.vertices_B.emplace_back(length, 0, 0);
  for (int i = 0; i < n; ++i) {
    const int j = (i + 1) % n;
    mesh.triangles.emplace_back(2 * i, 2 * j, 2 * j + 1);
    mesh.triangles.emplace_back(2 * i, 2 * j + 1, 2 * i + 1);
    mesh.triangles.emplace_back(centre, 2 * j, 2 * i);
    mesh.triangles.emplace_back(centre + 1, 2 * i + 1, 2 * j + 1);
  }
  geometry::validate_solid(mesh, "cylinder");
  return mesh;
}

}  // namespace apo::testing
