#include "engine/geometry/mesh.hpp"

#include <assimp/postprocess.h>
#include <assimp/scene.h>

#include <Eigen/Geometry>
#include <algorithm>
#include <assimp/Importer.hpp>
#include <cmath>
#include <cstdint>
#include <functional>
#include <queue>
#include <sstream>
#include <unordered_map>

#include "engine/frames/source_error.hpp"

namespace apo::geometry {

namespace {

std::string format_point(const Eigen::Vector3d& p) {
  std::ostringstream s;
  s << "(" << p.x() << ", " << p.y() << ", " << p.z() << ")";
  return s.str();
}

double bounding_diagonal(const std::vector<Eigen::Vector3d>& points) {
  if (points.empty()) return 0.0;
  Eigen::AlignedBox3d box;
  for (const auto& p : points) box.extend(p);
  return box.diagonal().norm();
}

// One side of an edge: the edge a->b as triangle `triangle` winds it.
struct HalfEdge {
  int a = 0, b = 0, triangle = 0;
  std::uint64_t key() const {
    const auto lo = static_cast<std::uint64_t>(std::min(a, b)),
               hi = static_cast<std::uint64_t>(std::max(a, b));
    return (lo << 32) | hi;
  }
};

// Two triangles sharing an edge; `same_direction` when both wind it the same way (inconsistent).
struct Adjacency {
  int t1 = 0, t2 = 0;
  bool same_direction = false;
};

// Groups half-edges by undirected edge: pairs become adjacencies, unpaired ones are returned.
std::vector<HalfEdge> match_half_edges(std::vector<HalfEdge> half_edges, std::vector<Adjacency>& adjacency) {
  std::sort(half_edges.begin(), half_edges.end(),
            [](const HalfEdge& x, const HalfEdge& y) { return x.key() < y.key(); });
  std::vector<HalfEdge> unmatched;
  for (std::size_t i = 0; i < half_edges.size();) {
    std::size_t j = i;
    while (j < half_edges.size() && half_edges[j].key() == half_edges[i].key()) ++j;
    const std::size_t count = j - i;
    if (count == 2) {
      adjacency.push_back(
          {half_edges[i].triangle, half_edges[i + 1].triangle, half_edges[i].a == half_edges[i + 1].a});
    } else if (count % 2 == 1) {
      // A boundary edge, or a non-manifold edge with an odd number of sides: all of them are unresolved.
      for (std::size_t k = i; k < j; ++k) unmatched.push_back(half_edges[k]);
    }
    i = j;
  }
  return unmatched;
}

// Splits each unmatched half-edge at the end points of other unmatched half-edges that lie on it (the
// T-junctions of CAD exports), so that the pieces can be matched.
std::vector<HalfEdge> split_at_t_junctions(const std::vector<HalfEdge>& unmatched,
                                           const std::vector<Eigen::Vector3d>& vertices, double tolerance) {
  std::vector<detail::DirectedEdge> edges;
  edges.reserve(unmatched.size());
  for (const auto& h : unmatched) edges.push_back({h.a, h.b});
  std::vector<int> origin;
  std::vector<HalfEdge> pieces;
  const auto split = detail::split_at_t_junctions(edges, vertices, tolerance, origin);
  pieces.reserve(split.size());
  for (std::size_t k = 0; k < split.size(); ++k)
    pieces.push_back({split[k].a, split[k].b, unmatched[origin[k]].triangle});
  return pieces;
}

}  // namespace

namespace detail {

std::vector<DirectedEdge> split_at_t_junctions(const std::vector<DirectedEdge>& edges,
                                               const std::vector<Eigen::Vector3d>& vertices_B,
                                               double tolerance, std::vector<int>& origin) {
  std::vector<int> ends;
  for (const auto& e : edges) {
    ends.push_back(e.a);
    ends.push_back(e.b);
  }
  std::sort(ends.begin(), ends.end());
  ends.erase(std::unique(ends.begin(), ends.end()), ends.end());
  std::vector<DirectedEdge> pieces;
  origin.clear();
  for (std::size_t i = 0; i < edges.size(); ++i) {
    const DirectedEdge& e = edges[i];
    const Eigen::Vector3d p = vertices_B[e.a], pq = vertices_B[e.b] - p;
    const double length2 = pq.squaredNorm();
    // The end points strictly inside the segment, by their parameter along it.
    std::vector<std::pair<double, int>> inside;
    for (int v : ends) {
      if (v == e.a || v == e.b) continue;
      const double t = (vertices_B[v] - p).dot(pq) / length2;
      if (t <= 1e-9 || t >= 1.0 - 1e-9) continue;
      if ((p + t * pq - vertices_B[v]).norm() <= tolerance) inside.push_back({t, v});
    }
    std::sort(inside.begin(), inside.end());
    int from = e.a;
    for (const auto& [t, v] : inside) {
      pieces.push_back({from, v});
      origin.push_back(static_cast<int>(i));
      from = v;
    }
    pieces.push_back({from, e.b});
    origin.push_back(static_cast<int>(i));
  }
  return pieces;
}

}  // namespace detail

int weld_vertices(TriangleMesh& mesh, double tolerance) {
  const int n = static_cast<int>(mesh.vertices_B.size());
  std::vector<int> representative(n, -1);
  std::vector<Eigen::Vector3d> kept;
  if (tolerance > 0.0) {
    // Hash grid of cell `tolerance`: a vertex joins the first kept vertex within tolerance in the 27 cells.
    struct CellHash {
      std::size_t operator()(const Eigen::Vector3<std::int64_t>& c) const {
        return static_cast<std::size_t>(c.x() * 73856093LL ^ c.y() * 19349663LL ^ c.z() * 83492791LL);
      }
    };
    std::unordered_map<Eigen::Vector3<std::int64_t>, std::vector<int>, CellHash> grid;
    for (int i = 0; i < n; ++i) {
      const Eigen::Vector3d& p = mesh.vertices_B[i];
      const Eigen::Vector3<std::int64_t> cell = (p / tolerance).array().floor().cast<std::int64_t>();
      int found = -1;
      for (int dx = -1; dx <= 1 && found < 0; ++dx)
        for (int dy = -1; dy <= 1 && found < 0; ++dy)
          for (int dz = -1; dz <= 1 && found < 0; ++dz) {
            auto it = grid.find(cell + Eigen::Vector3<std::int64_t>(dx, dy, dz));
            if (it == grid.end()) continue;
            for (int k : it->second)
              if ((kept[k] - p).norm() <= tolerance) {
                found = k;
                break;
              }
          }
      if (found < 0) {
        found = static_cast<int>(kept.size());
        kept.push_back(p);
        grid[cell].push_back(found);
      }
      representative[i] = found;
    }
  } else {
    kept = mesh.vertices_B;
    for (int i = 0; i < n; ++i) representative[i] = i;
  }
  // Re-index the triangles, dropping those that lost a corner.
  std::vector<Eigen::Vector3i> triangles;
  triangles.reserve(mesh.triangles.size());
  for (const auto& t : mesh.triangles) {
    const Eigen::Vector3i r(representative[t[0]], representative[t[1]], representative[t[2]]);
    if (r[0] != r[1] && r[1] != r[2] && r[0] != r[2]) triangles.push_back(r);
  }
  // Drop unused vertices.
  std::vector<int> new_index(kept.size(), -1);
  std::vector<Eigen::Vector3d> used;
  for (auto& t : triangles)
    for (int c = 0; c < 3; ++c) {
      if (new_index[t[c]] < 0) {
        new_index[t[c]] = static_cast<int>(used.size());
        used.push_back(kept[t[c]]);
      }
      t[c] = new_index[t[c]];
    }
  const int removed = n - static_cast<int>(used.size());
  mesh.vertices_B = std::move(used);
  mesh.triangles = std::move(triangles);
  return removed;
}

double signed_volume(const TriangleMesh& mesh) {
  double six_volume = 0.0;
  for (const auto& t : mesh.triangles) {
    six_volume += mesh.vertices_B[t[0]].dot(mesh.vertices_B[t[1]].cross(mesh.vertices_B[t[2]]));
  }
  return six_volume / 6.0;
}

double surface_area(const TriangleMesh& mesh) {
  double area = 0.0;
  for (const auto& t : mesh.triangles) {
    area += 0.5 * (mesh.vertices_B[t[1]] - mesh.vertices_B[t[0]])
                      .cross(mesh.vertices_B[t[2]] - mesh.vertices_B[t[0]])
                      .norm();
  }
  return area;
}

void validate_solid(TriangleMesh& mesh, const std::string& source) {
  const SourceLocation where{source};
  // Finite coordinates and valid indices.
  for (std::size_t i = 0; i < mesh.vertices_B.size(); ++i) {
    if (!mesh.vertices_B[i].allFinite()) {
      throw InputError(where, "vertex " + std::to_string(i + 1) + " has a non-finite coordinate " +
                                  format_point(mesh.vertices_B[i]));
    }
  }
  for (const auto& t : mesh.triangles) {
    for (int c = 0; c < 3; ++c) {
      if (t[c] < 0 || t[c] >= static_cast<int>(mesh.vertices_B.size())) {
        throw InputError(where, "a triangle refers to vertex " + std::to_string(t[c] + 1) + " of " +
                                    std::to_string(mesh.vertices_B.size()));
      }
    }
  }
  if (mesh.triangles.empty()) throw InputError(where, "the mesh holds no triangle");
  const double diagonal = bounding_diagonal(mesh.vertices_B);

  // Drop triangles of (numerically) zero area: they carry no face and no orientation.
  {
    const double min_double_area = 1e-14 * diagonal * diagonal;
    std::vector<Eigen::Vector3i> kept;
    for (const auto& t : mesh.triangles) {
      const double double_area = (mesh.vertices_B[t[1]] - mesh.vertices_B[t[0]])
                                     .cross(mesh.vertices_B[t[2]] - mesh.vertices_B[t[0]])
                                     .norm();
      if (double_area > min_double_area) kept.push_back(t);
    }
    if (kept.size() != mesh.triangles.size()) {
      mesh.notes.push_back("dropped " + std::to_string(mesh.triangles.size() - kept.size()) +
                           " degenerate triangles of zero area");
      mesh.triangles = std::move(kept);
    }
    if (mesh.triangles.empty()) throw InputError(where, "the mesh holds no triangle of non-zero area");
  }

  // Match the sides of every edge; the unmatched ones must pair up once split at T-junctions.
  const int triangle_count = static_cast<int>(mesh.triangles.size());
  std::vector<HalfEdge> half_edges;
  half_edges.reserve(3 * mesh.triangles.size());
  for (int t = 0; t < triangle_count; ++t) {
    for (int c = 0; c < 3; ++c)
      half_edges.push_back({mesh.triangles[t][c], mesh.triangles[t][(c + 1) % 3], t});
  }
  std::vector<Adjacency> adjacency;
  std::vector<HalfEdge> unmatched = match_half_edges(std::move(half_edges), adjacency);
  if (!unmatched.empty()) {
    constexpr std::size_t kMaxBoundary = 20000;
    if (unmatched.size() <= kMaxBoundary) {
      unmatched =
          match_half_edges(split_at_t_junctions(unmatched, mesh.vertices_B, 1e-7 * diagonal), adjacency);
    }
    if (!unmatched.empty()) {
      throw InputError(where, "the mesh is not closed: " + std::to_string(unmatched.size()) +
                                  " edges bound one triangle only, e.g. from " +
                                  format_point(mesh.vertices_B[unmatched[0].a]) + " to " +
                                  format_point(mesh.vertices_B[unmatched[0].b]));
    }
  }

  // Orient each edge-connected component consistently (breadth first from its first triangle).
  std::vector<std::vector<std::pair<int, bool>>> neighbours(triangle_count);
  for (const auto& a : adjacency) {
    neighbours[a.t1].push_back({a.t2, a.same_direction});
    neighbours[a.t2].push_back({a.t1, a.same_direction});
  }
  std::vector<int> component(triangle_count, -1);
  std::vector<bool> flip(triangle_count, false);
  int component_count = 0;
  for (int seed = 0; seed < triangle_count; ++seed) {
    if (component[seed] >= 0) continue;
    std::queue<int> queue;
    queue.push(seed);
    component[seed] = component_count;
    while (!queue.empty()) {
      const int t = queue.front();
      queue.pop();
      for (const auto& [u, same] : neighbours[t]) {
        const bool wanted = same ? !flip[t] : flip[t];
        if (component[u] < 0) {
          component[u] = component_count;
          flip[u] = wanted;
          queue.push(u);
        } else if (flip[u] != wanted) {
          throw InputError(where,
                           "the mesh cannot be oriented consistently (it is not orientable, or two "
                           "of its shells cross)");
        }
      }
    }
    ++component_count;
  }
  auto corner = [&](int t, int c) { return mesh.vertices_B[mesh.triangles[t][c]]; };
  // Each component's volume and box, after the consistent orientation.
  std::vector<double> volume(component_count, 0.0);
  std::vector<Eigen::AlignedBox3d> box(component_count);
  for (int t = 0; t < triangle_count; ++t) {
    const double v = corner(t, 0).dot(corner(t, 1).cross(corner(t, 2))) / 6.0;
    volume[component[t]] += flip[t] ? -v : v;
    for (int c = 0; c < 3; ++c) box[component[t]].extend(corner(t, c));
  }
  // A component of negative volume that no other component encloses is inside out: turn it over. One
  // enclosed by another is a cavity and keeps its inward orientation.
  std::vector<bool> turn(component_count, false);
  for (int k = 0; k < component_count; ++k) {
    if (volume[k] >= 0.0) continue;
    bool enclosed = false;
    for (int other = 0; other < component_count && !enclosed; ++other) {
      enclosed = other != k && box[other].contains(box[k]) && !box[k].contains(box[other]);
    }
    turn[k] = !enclosed;
  }
  int reoriented = 0;
  for (int t = 0; t < triangle_count; ++t) {
    if (flip[t] != turn[component[t]]) {
      std::swap(mesh.triangles[t][1], mesh.triangles[t][2]);
      ++reoriented;
    }
  }
  if (reoriented > 0) {
    mesh.notes.push_back("re-oriented " + std::to_string(reoriented) + " of " +
                         std::to_string(triangle_count) +
                         " triangles to make the orientation consistent and outward");
  }
  const double enclosed_volume = signed_volume(mesh);
  if (!(enclosed_volume > 1e-12 * diagonal * diagonal * diagonal)) {
    throw InputError(where,
                     "the mesh encloses no volume (signed volume " + std::to_string(enclosed_volume) + ")");
  }
}

TriangleMesh load_mesh(const std::filesystem::path& path, double scale) {
  const SourceLocation where{path.string()};
  if (!(std::isfinite(scale) && scale > 0.0)) {
    throw InputError(where, "mesh scale " + std::to_string(scale) + " is not a positive number");
  }
  std::error_code error;
  if (!std::filesystem::is_regular_file(path, error)) throw InputError(where, "no such mesh file");

  // Read with assimp: polygons triangulated, node transforms applied, per-vertex attributes dropped so
  // that identical positions are joined.
  Assimp::Importer importer;
  importer.SetPropertyInteger(AI_CONFIG_PP_RVC_FLAGS,
                              aiComponent_NORMALS | aiComponent_TANGENTS_AND_BITANGENTS | aiComponent_COLORS |
                                  aiComponent_TEXCOORDS | aiComponent_BONEWEIGHTS | aiComponent_ANIMATIONS |
                                  aiComponent_TEXTURES | aiComponent_LIGHTS | aiComponent_CAMERAS |
                                  aiComponent_MATERIALS);
  const aiScene* scene =
      importer.ReadFile(path.string(), aiProcess_RemoveComponent | aiProcess_Triangulate |
                                           aiProcess_JoinIdenticalVertices | aiProcess_PreTransformVertices);
  if (scene == nullptr || (scene->mFlags & AI_SCENE_FLAGS_INCOMPLETE) != 0) {
    throw InputError(where, std::string("cannot read the mesh: ") + importer.GetErrorString());
  }

  // Gather the triangles of every mesh of the scene (points and lines are not surfaces).
  TriangleMesh mesh;
  for (unsigned m = 0; m < scene->mNumMeshes; ++m) {
    const aiMesh* part = scene->mMeshes[m];
    const int base = static_cast<int>(mesh.vertices_B.size());
    for (unsigned v = 0; v < part->mNumVertices; ++v) {
      const aiVector3D& p = part->mVertices[v];
      mesh.vertices_B.emplace_back(scale * static_cast<double>(p.x), scale * static_cast<double>(p.y),
                                   scale * static_cast<double>(p.z));
    }
    for (unsigned f = 0; f < part->mNumFaces; ++f) {
      const aiFace& face = part->mFaces[f];
      if (face.mNumIndices != 3) continue;
      mesh.triangles.emplace_back(base + static_cast<int>(face.mIndices[0]),
                                  base + static_cast<int>(face.mIndices[1]),
                                  base + static_cast<int>(face.mIndices[2]));
    }
  }
  for (std::size_t i = 0; i < mesh.vertices_B.size(); ++i) {
    if (!mesh.vertices_B[i].allFinite()) {
      throw InputError(where, "vertex " + std::to_string(i + 1) + " has a non-finite coordinate " +
                                  format_point(mesh.vertices_B[i]));
    }
  }
  if (mesh.triangles.empty()) throw InputError(where, "the mesh holds no triangle");
  weld_vertices(mesh, 1e-9 * bounding_diagonal(mesh.vertices_B));
  validate_solid(mesh, path.string());
  return mesh;
}

}  // namespace apo::geometry
