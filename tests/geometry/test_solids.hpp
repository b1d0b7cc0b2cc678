// Solids for the tests, built from unit voxels on a grid of cell size h (metres): a box, a block with a
// through hole, a blind hole, a U channel, a corner... The surface of a voxel set is closed and outward
// oriented by construction, and the contact area between two voxel solids can be counted square by
// square: an independent check of face merging and contact extraction. Plain std types only, so that the
// end-to-end tests can write OBJ files without Eigen.
#pragma once

#include <array>
#include <cstdio>
#include <fstream>
#include <map>
#include <set>
#include <string>
#include <tuple>
#include <vector>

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

}  // namespace apo::testing
