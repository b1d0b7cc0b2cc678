// Triangle meshes: reading them through assimp (OBJ, STL, PLY, OFF, glTF and whatever else assimp reads),
// joining identical vertices, and checking that a mesh bounds a solid: closed (T-junctions as CAD exports
// have them are allowed), manifold (two triangles at every edge), orientable, with shells that do not
// cross, consistently oriented with outward normals (an inconsistent or inverted orientation is fixed and
// reported), and finite within a coordinate range. Vertices are in the mesh's body frame B, in metres.
#pragma once

#include <Eigen/Core>
#include <cstdint>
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

/// The largest coordinate of a mesh vertex (after scaling), metres: far beyond any assembly, and small
/// enough that squared lengths and areas keep their precision in every later step (at 1e20 the polygon
/// clipping of contact extraction fails).
inline constexpr double kMaxMeshCoordinate = 1e6;

/// The largest mesh file read, bytes (a binary STL of 20 million triangles).
inline constexpr std::uintmax_t kMaxMeshFileBytes = std::uintmax_t{1} << 30;

/// Reads a mesh file through assimp, scales it by `scale` (metres per mesh unit), triangulates polygon
/// faces by ear clipping in their plane, welds vertices closer than 1e-9 of the bounding-box diagonal and
/// checks it with validate_solid(). Only a regular file is read, and only files in the mesh's own folder
/// (glTF buffers, OBJ materials). Throws apo::InputError naming the file when it is not a regular file or
/// cannot be read, a face refers to a missing vertex or cannot be triangulated, a coordinate is not finite
/// or beyond kMaxMeshCoordinate, it holds no triangle, or it is not a solid (see validate_solid()).
TriangleMesh load_mesh(const std::filesystem::path& path, double scale = 1.0);

/// Joins vertices closer than `tolerance` (metres), drops triangles that become degenerate (two equal
/// indices) and vertices no triangle uses. Returns the number of vertices removed.
int weld_vertices(TriangleMesh& mesh, double tolerance);

/// Checks that `mesh` bounds a solid and makes its orientation consistent and outward, adding a note for
/// each repair. `source` names the mesh in messages (a file name). Throws apo::InputError (at `source`)
/// naming the first bad edge or triangle when a coordinate is not finite or beyond kMaxMeshCoordinate,
/// when the mesh is not closed (an edge bounds one triangle only, once T-junctions are accounted for),
/// not manifold (an edge bounds more than two triangles), not orientable, when two of its shells cross,
/// or when the enclosed volume is not positive.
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
