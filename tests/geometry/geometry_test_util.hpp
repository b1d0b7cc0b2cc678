// Eigen-side helpers of the geometry tests: voxel solids as TriangleMesh and Polyhedron, random poses.
#pragma once

#include <Eigen/Geometry>
#include <random>

#include "engine/geometry/angle.hpp"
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

//  top face of a 2 x 1 box:   +-------+---+
//                             |       |   |   the left square is two triangles; the right square is
//                             |       +---+   split in two, so (1, 0.5, 1) is a T-junction on the
//                             |       |   |   left square's edge
//                             +-------+---+
/// A 2 x 1 x 1 cm box whose top face has T-junctions, as CAD exports have them (not yet validated).
inline geometry::TriangleMesh t_junction_box() {
  geometry::TriangleMesh mesh;
  auto v = [&](double x, double y, double z) {
    mesh.vertices_B.emplace_back(0.01 * x, 0.01 * y, 0.01 * z);
    return static_cast<int>(mesh.vertices_B.size()) - 1;
  };
  auto quad = [&](int a, int b, int c, int d) {  // counter-clockwise seen from outside
    mesh.triangles.emplace_back(a, b, c);
    mesh.triangles.emplace_back(a, c, d);
  };
  const int b00 = v(0, 0, 0), b20 = v(2, 0, 0), b21 = v(2, 1, 0), b01 = v(0, 1, 0);
  const int t00 = v(0, 0, 1), t10 = v(1, 0, 1), t20 = v(2, 0, 1), t21 = v(2, 1, 1), t11 = v(1, 1, 1),
            t01 = v(0, 1, 1), tm = v(1, 0.5, 1), t2m = v(2, 0.5, 1);
  quad(b00, b01, b21, b20);  // bottom
  quad(t00, t10, t11, t01);  // top, left square (its edge t10-t11 holds the T-junction tm)
  quad(t10, t20, t2m, tm);   // top, right square, lower half
  quad(tm, t2m, t21, t11);   // top, right square, upper half
  // Sides: front (y = 0) is b00 b20 t20 t10 t00; the others plain quads.
  mesh.triangles.emplace_back(b00, b20, t20);
  mesh.triangles.emplace_back(b00, t20, t10);
  mesh.triangles.emplace_back(b00, t10, t00);
  mesh.triangles.emplace_back(b21, b01, t01);
  mesh.triangles.emplace_back(b21, t01, t11);
  mesh.triangles.emplace_back(b21, t11, t21);
  quad(b01, b00, t00, t01);                    // x = 0
  mesh.triangles.emplace_back(b20, b21, t21);  // x = 2, with t2m on its edge t20-t21 as well
  mesh.triangles.emplace_back(b20, t21, t2m);
  mesh.triangles.emplace_back(b20, t2m, t20);
  return mesh;
}

}  // namespace apo::testing

namespace apo::testing {

/// A prism of `n` facets approximating a cylinder of radius r along x from 0 to `length`, with facet 0's
/// normal at angle `phase` (radians) from -z about x.
inline geometry::TriangleMesh cylinder_mesh(int n, double r, double length, double phase) {
  geometry::TriangleMesh mesh;
  for (int i = 0; i < n; ++i) {
    // Corner i lies half a facet before facet i's normal.
    const double a = -0.5 * geometry::kPi + phase + 2.0 * geometry::kPi * (i - 0.5) / n;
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
