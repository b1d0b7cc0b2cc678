// Solids for the tests, built from unit voxels on a grid of cell size h (metres): a box, a block with a
// through hole, a blind hole, a U channel, a corner... The surface of a voxel set is closed and outward
// oriented by construction, and the contact area between two voxel solids can be counted square by
// square: an independent check of face merging and contact extraction. Below them, the same solids as
// the geometry module's TriangleMesh and Polyhedron, a few hand-made meshes (a box with T-junctions, a
// faceted cylinder), and random poses and motions for invariance checks.
#pragma once

#include <Eigen/Geometry>
#include <array>
#include <cstdio>
#include <fstream>
#include <map>
#include <memory>
#include <random>
#include <set>
#include <string>
#include <tuple>
#include <vector>

#include "engine/geometry/angle.hpp"
#include "engine/geometry/mesh.hpp"
#include "engine/geometry/polyhedron.hpp"

namespace apo::testing {

using Cell = std::array<int, 3>;

struct SimpleMesh {
  std::vector<std::array<double, 3>> vertices;
  std::vector<std::array<int, 3>> triangles;  // 0-based
};

/// A set of filled voxels; cell (i, j, k) spans [i, i+1] x [j, j+1] x [k, k+1] times h.
struct VoxelSolid {
  double h = 0.01;
  std::set<Cell> cells;

  /// Fills the box of cells [x0, x1) x [y0, y1) x [z0, z1).
  VoxelSolid& fill(int x0, int x1, int y0, int y1, int z0, int z1) {
    for (int i = x0; i < x1; ++i)
      for (int j = y0; j < y1; ++j)
        for (int k = z0; k < z1; ++k) cells.insert({i, j, k});
    return *this;
  }
  /// Empties the box of cells [x0, x1) x [y0, y1) x [z0, z1).
  VoxelSolid& carve(int x0, int x1, int y0, int y1, int z0, int z1) {
    for (int i = x0; i < x1; ++i)
      for (int j = y0; j < y1; ++j)
        for (int k = z0; k < z1; ++k) cells.erase({i, j, k});
    return *this;
  }
  bool filled(const Cell& c) const { return cells.count(c) > 0; }

  /// A boundary square: the cell it belongs to and its outward direction (axis 0..2, sign +-1).
  struct Square {
    Cell cell;
    int axis;
    int sign;
    bool operator<(const Square& o) const {
      return std::tie(cell, axis, sign) < std::tie(o.cell, o.axis, o.sign);
    }
  };
  std::vector<Square> boundary() const {
    std::vector<Square> squares;
    for (const auto& c : cells)
      for (int axis = 0; axis < 3; ++axis)
        for (int sign : {-1, 1}) {
          Cell n = c;
          n[axis] += sign;
          if (!filled(n)) squares.push_back({c, axis, sign});
        }
    return squares;
  }

  /// The closed, outward-oriented surface: two triangles per boundary square, lattice points shared.
  SimpleMesh mesh() const {
    SimpleMesh out;
    std::map<Cell, int> index;
    auto vertex = [&](const Cell& p) {
      auto [it, added] = index.emplace(p, static_cast<int>(out.vertices.size()));
      if (added) out.vertices.push_back({p[0] * h, p[1] * h, p[2] * h});
      return it->second;
    };
    for (const auto& s : boundary()) {
      // Tangent axes u, v with u x v = the outward normal.
      const int a = s.axis;
      int u = (a + 1) % 3, v = (a + 2) % 3;
      if (s.sign < 0) std::swap(u, v);
      Cell base = s.cell;
      if (s.sign > 0) base[a] += 1;
      Cell p1 = base, p2 = base, p3 = base;
      p1[u] += 1;
      p2[u] += 1;
      p2[v] += 1;
      p3[v] += 1;
      const int i0 = vertex(base), i1 = vertex(p1), i2 = vertex(p2), i3 = vertex(p3);
      out.triangles.push_back({i0, i1, i2});
      out.triangles.push_back({i0, i2, i3});
    }
    return out;
  }
};

/// The area (m^2) over which `a`'s surface touches `b`'s surface with a's outward normal along
/// (axis, sign): boundary squares of a whose neighbour cell is a filled cell of b. Both on one grid.
inline double voxel_contact_area(const VoxelSolid& a, const VoxelSolid& b, int axis, int sign) {
  double area = 0.0;
  for (const auto& s : a.boundary()) {
    if (s.axis != axis || s.sign != sign) continue;
    Cell n = s.cell;
    n[axis] += sign;
    if (b.filled(n)) area += a.h * a.h;
  }
  return area;
}

/// Writes a mesh as Wavefront OBJ (1-based indices).
inline void write_obj(const SimpleMesh& mesh, const std::string& path) {
  std::ofstream out(path);
  out.precision(17);
  for (const auto& v : mesh.vertices) out << "v " << v[0] << " " << v[1] << " " << v[2] << "\n";
  for (const auto& t : mesh.triangles) out << "f " << t[0] + 1 << " " << t[1] + 1 << " " << t[2] + 1 << "\n";
}

/// Writes a mesh as OFF (0-based indices).
inline void write_off(const SimpleMesh& mesh, const std::string& path) {
  std::ofstream out(path);
  out.precision(17);
  out << "OFF\n" << mesh.vertices.size() << " " << mesh.triangles.size() << " 0\n";
  for (const auto& v : mesh.vertices) out << v[0] << " " << v[1] << " " << v[2] << "\n";
  for (const auto& t : mesh.triangles) out << "3 " << t[0] << " " << t[1] << " " << t[2] << "\n";
}

/// A mesh of plain std types as the geometry module's TriangleMesh.
inline geometry::TriangleMesh to_mesh(const SimpleMesh& simple) {
  geometry::TriangleMesh mesh;
  for (const auto& v : simple.vertices) mesh.vertices_B.emplace_back(v[0], v[1], v[2]);
  for (const auto& t : simple.triangles) mesh.triangles.emplace_back(t[0], t[1], t[2]);
  return mesh;
}

/// The polyhedron of a voxel solid's surface, validated as a solid.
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
