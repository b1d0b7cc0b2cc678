// Triangle meshes: reading them through assimp (OBJ, STL, PLY, OFF, glTF and whatever else assimp reads),
// joining identical vertices, and checking that a mesh bounds a solid: closed (T-junctions as CAD exports
// have them are allowed), consistently oriented with outward normals (an inconsistent or inverted
// orientation is fixed and reported), and finite. Vertices are in the mesh's body frame B, in metres.
#pragma once

#include <Eigen/Core>
#include <filesystem>
#include <string>
#include <vector>

namespace apo::geometry {

/// An indexed triangle mesh in body frame B; triangles wind counter-clockwise seen from outside.
struct TriangleMesh {
  std::vector<Eigen::Vector3d> vertices_B;  ///< Metres.
  std::vector<Eigen::Vector3i> triangles;   ///< Indices into vertices_B.
  /// What was repaired while loading (re-oriented triangles, dropped degenerate ones), one sentence each.
  std::vector<std::string> notes;
};

/// Reads a mesh file through assimp, scales it by `scale` (metres per mesh unit), triangulates polygons,
/// welds vertices closer than 1e-9 of the bounding-box diagonal and checks it with validate_solid().
/// Throws apo::InputError naming the file when it cannot be read, holds no triangle, has a non-finite
/// coordinate, is not closed, or encloses no volume.
TriangleMesh load_mesh(const std::filesystem::path& path, double scale = 1.0);

/// Joins vertices closer than `tolerance` (metres), drops triangles that become degenerate (two equal
/// indices) and vertices no triangle uses. Returns the number of vertices removed.
int weld_vertices(TriangleMesh& mesh, double tolerance);

/// Checks that `mesh` bounds a solid and makes its orientation consistent and outward, adding a note for
/// each repair. `source` names the mesh in messages (a file name). Throws apo::InputError (at `source`)
/// when a coordinate is not finite, when the mesh is not closed (an edge bounds one triangle only, once
/// T-junctions are accounted for), or when the enclosed volume is not positive.
void validate_solid(TriangleMesh& mesh, const std::string& source);

/// The signed volume enclosed by the mesh (positive when outward oriented), in cubic metres.
double signed_volume(const TriangleMesh& mesh);

/// The total area of the mesh's triangles, in square metres.
double surface_area(const TriangleMesh& mesh);

namespace detail {

/// A directed edge of a mesh, between vertex ids.
struct DirectedEdge {
  int a, b;
};

/// The T-junctions of CAD exports: each edge split at the end points of the edges given that lie strictly
/// inside it, within `tolerance` (metres), in order along it. `origin[k]` is the index of the edge that
/// piece k comes from.
std::vector<DirectedEdge> split_at_t_junctions(const std::vector<DirectedEdge>& edges,
                                               const std::vector<Eigen::Vector3d>& vertices_B,
                                               double tolerance, std::vector<int>& origin);

}  // namespace detail

}  // namespace apo::geometry
