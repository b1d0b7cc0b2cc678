// Reading meshes: every format through assimp gives the same solid; bad meshes are clear errors naming
// the file; orientation problems are fixed and reported.
#include "engine/geometry/mesh.hpp"

#include <assimp/postprocess.h>
#include <assimp/scene.h>
#include <gtest/gtest.h>
#include <sys/stat.h>

#include <array>
#include <assimp/Exporter.hpp>
#include <assimp/Importer.hpp>
#include <filesystem>
#include <fstream>
#include <map>
#include <random>
#include <sstream>

#include "engine/core/input_error.hpp"
#include "engine/geometry/contact.hpp"
#include "engine/geometry/polyhedron.hpp"
#include "engine/geometry/relation.hpp"
#include "tests/support/scratch_folder.hpp"
#include "tests/support/test_solids.hpp"

namespace apo::geometry {
namespace {

namespace fs = std::filesystem;
using testing::VoxelSolid;

class MeshFiles : public ::testing::Test {
 protected:
  std::string path(const std::string& name) const { return (dir_ / name).string(); }
  void write(const std::string& name, const std::string& text) const { std::ofstream(path(name)) << text; }
  testing::ScratchFolder scratch_{"mesh-test"};
  const fs::path& dir_ = scratch_.path();
};

// Block with a through hole: 4 x 4 x 2 cells of 1 cm, hole 2 x 2.
VoxelSolid holed_block() { return VoxelSolid{}.fill(0, 4, 0, 4, 0, 2).carve(1, 3, 1, 3, 0, 2); }

TEST_F(MeshFiles, EveryFormatGivesTheSameFaces) {
  testing::write_obj(holed_block().mesh(), path("block.obj"));
  testing::write_off(holed_block().mesh(), path("block.off"));
  Assimp::Importer importer;
  const aiScene* scene = importer.ReadFile(path("block.obj"), aiProcess_Triangulate);
  ASSERT_NE(scene, nullptr) << importer.GetErrorString();
  Assimp::Exporter exporter;
  const std::vector<std::pair<std::string, std::string>> formats = {
      {"stl", "block.stl"},         {"stlb", "block-binary.stl"}, {"ply", "block.ply"},
      {"plyb", "block-binary.ply"}, {"gltf2", "block.gltf"},      {"glb2", "block.glb"}};
  for (const auto& [format, name] : formats) {
    ASSERT_EQ(exporter.Export(scene, format.c_str(), path(name)), AI_SUCCESS)
        << format << exporter.GetErrorString();
  }
  const auto reference = load_polyhedron(path("block.obj"));
  ASSERT_EQ(reference->faces.size(), 10u);
  EXPECT_NEAR(reference->volume, (32 - 8) * 1e-6, 1e-10);  // assimp keeps floats
  std::vector<std::string> names = {"block.off"};
  for (const auto& [format, name] : formats) names.push_back(name);
  for (const auto& name : names) {
    SCOPED_TRACE(name);
    const auto p = load_polyhedron(path(name));
    ASSERT_EQ(p->faces.size(), reference->faces.size());
    EXPECT_NEAR(p->volume, reference->volume, 1e-9);
    for (std::size_t i = 0; i < p->faces.size(); ++i)
      EXPECT_NEAR(p->faces[i].area, reference->faces[i].area, 1e-9);
  }
}

TEST_F(MeshFiles, ScaleGivesMetres) {
  testing::VoxelSolid solid = holed_block();
  solid.h = 10.0;  // millimetres
  testing::write_obj(solid.mesh(), path("mm.obj"));
  const TriangleMesh mesh = load_mesh(path("mm.obj"), 0.001);
  EXPECT_NEAR(signed_volume(mesh), 24e-6, 1e-12);
}

TEST_F(MeshFiles, MissingFileIsAnInputErrorNamingIt) {
  try {
    load_mesh(path("nowhere.obj"));
    FAIL() << "no exception";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("nowhere.obj"), std::string::npos) << e.what();
  }
}

TEST_F(MeshFiles, UnreadableFileIsAnInputError) {
  write("junk.stl", "this is not a mesh\n\x01\x02\x03");
  EXPECT_THROW(load_mesh(path("junk.stl")), InputError);
}

TEST_F(MeshFiles, NonFiniteCoordinateIsAnInputError) {
  auto mesh = testing::to_mesh(holed_block().mesh());
  mesh.vertices_B[3].y() = std::numeric_limits<double>::quiet_NaN();
  try {
    validate_solid(mesh, "nan.obj");
    FAIL() << "no exception";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("nan.obj"), std::string::npos);
    EXPECT_NE(std::string(e.what()).find("non-finite"), std::string::npos) << e.what();
  }
  auto infinite = testing::to_mesh(holed_block().mesh());
  infinite.vertices_B[0].x() = std::numeric_limits<double>::infinity();
  EXPECT_THROW(validate_solid(infinite, "inf.obj"), InputError);
}

TEST_F(MeshFiles, NanInAnObjFileIsRejected) {
  write("nan.obj", "v 0 0 0\nv 1 0 0\nv 0 1 0\nv 0 0 nan\nf 1 3 2\nf 1 2 4\nf 2 3 4\nf 3 1 4\n");
  EXPECT_THROW(load_mesh(path("nan.obj")), InputError);
}

TEST_F(MeshFiles, OpenMeshIsAnInputError) {
  auto simple = holed_block().mesh();
  simple.triangles.pop_back();  // one triangle short: three edges bound a single triangle
  testing::write_obj(simple, path("open.obj"));
  try {
    load_mesh(path("open.obj"));
    FAIL() << "no exception";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("open.obj"), std::string::npos);
    EXPECT_NE(std::string(e.what()).find("not closed"), std::string::npos) << e.what();
  }
}

TEST_F(MeshFiles, InsideOutMeshIsTurnedOverAndReported) {
  auto simple = holed_block().mesh();
  for (auto& t : simple.triangles) std::swap(t[1], t[2]);
  testing::write_obj(simple, path("inverted.obj"));
  const TriangleMesh mesh = load_mesh(path("inverted.obj"));
  EXPECT_NEAR(signed_volume(mesh), 24e-6, 1e-10);
  ASSERT_FALSE(mesh.notes.empty());
  EXPECT_NE(mesh.notes.back().find("re-oriented"), std::string::npos);
}

TEST_F(MeshFiles, InconsistentTrianglesAreReorientedAndReported) {
  auto mesh = testing::to_mesh(holed_block().mesh());
  for (std::size_t t = 0; t < mesh.triangles.size(); t += 7)
    std::swap(mesh.triangles[t][1], mesh.triangles[t][2]);
  validate_solid(mesh, "mixed");
  EXPECT_NEAR(signed_volume(mesh), 24e-6, 1e-12);
  ASSERT_FALSE(mesh.notes.empty());
  EXPECT_EQ(build_polyhedron(mesh)->faces.size(), 10u);
}

// A hollow box (a closed cavity inside): the inner shell faces the cavity and must stay that way.
TEST_F(MeshFiles, CavityKeepsItsInwardOrientation) {
  auto mesh = testing::to_mesh(VoxelSolid{}.fill(0, 5, 0, 5, 0, 5).carve(1, 4, 1, 4, 1, 4).mesh());
  validate_solid(mesh, "hollow");
  EXPECT_NEAR(signed_volume(mesh), (125 - 27) * 1e-6, 1e-12);
  EXPECT_TRUE(mesh.notes.empty());
  EXPECT_EQ(build_polyhedron(mesh)->faces.size(), 12u);
}

// The message of the InputError that `load` throws, or a failure.
template <class Load>
std::string error_of(Load load) {
  try {
    load();
  } catch (const InputError& e) {
    return e.what();
  }
  ADD_FAILURE() << "no InputError";
  return "";
}

// A unit cube of side `side` as OBJ text, with its six faces as quads (counter-clockwise from outside).
std::string cube_obj(double side) {
  std::ostringstream obj;
  obj.precision(17);
  for (int k = 0; k < 8; ++k)
    obj << "v " << side * (k & 1) << " " << side * ((k >> 1) & 1) << " " << side * ((k >> 2) & 1) << "\n";
  obj << "f 1 3 4 2\nf 5 6 8 7\nf 1 2 6 5\nf 3 7 8 4\nf 1 5 7 3\nf 2 4 8 6\n";
  return obj.str();
}

TEST_F(MeshFiles, QuadFacesTriangulateToTheCube) {
  write("cube.obj", cube_obj(0.02));
  const TriangleMesh mesh = load_mesh(path("cube.obj"));
  EXPECT_EQ(mesh.triangles.size(), 12u);
  EXPECT_NEAR(signed_volume(mesh), 8e-6, 1e-11);  // assimp keeps floats
  EXPECT_NEAR(surface_area(mesh), 6 * 4e-4, 1e-9);
}

// A prism whose two end faces are one concave 10-corner polygon each, the TopoLite pieces' kind: a
// staircase in x-y, extruded along z. Ear clipping covers each end exactly once (area 0.0006 m^2 + the
// sides); a fan or a wrong ear would overlap or leave a hole.
//     y
//   3 +---+
//     |   |
//   2 +   +---+
//     |       |
//   1 +---+   +---+
//     |           |
//   0 +---+-------+  x (0..4 at 0.01 m)
TEST_F(MeshFiles, ConcavePolygonFacesCoverTheirAreaOnce) {
  const std::vector<std::array<double, 2>> ring = {{0, 0}, {1, 0}, {4, 0}, {4, 1}, {3, 1},
                                                   {3, 2}, {2, 2}, {1, 2}, {1, 3}, {0, 3}};
  // Its area by the shoelace formula (8 squares of 1 cm^2).
  double twice = 0.0;
  for (std::size_t i = 0; i < ring.size(); ++i) {
    const auto& p = ring[i];
    const auto& q = ring[(i + 1) % ring.size()];
    twice += p[0] * q[1] - q[0] * p[1];
  }
  const double end_area = 0.5 * twice * 1e-4;
  ASSERT_NEAR(end_area, 8e-4, 1e-15);
  std::ostringstream obj;
  const int n = static_cast<int>(ring.size());
  for (int z = 0; z < 2; ++z)
    for (const auto& p : ring) obj << "v " << 0.01 * p[0] << " " << 0.01 * p[1] << " " << 0.01 * z << "\n";
  obj << "f";
  for (int i = n; i >= 1; --i) obj << " " << i;  // bottom, seen from below
  obj << "\nf";
  for (int i = 1; i <= n; ++i) obj << " " << n + i;
  obj << "\n";
  for (int i = 0; i < n; ++i) {
    const int a = i + 1, b = (i + 1) % n + 1;
    obj << "f " << a << " " << b << " " << n + b << " " << n + a << "\n";
  }
  write("stairs.obj", obj.str());
  const TriangleMesh mesh = load_mesh(path("stairs.obj"));
  EXPECT_NEAR(signed_volume(mesh), end_area * 0.01, 1e-11);  // assimp keeps floats
  double side_area = 0.0;
  for (int i = 0; i < n; ++i) {
    const auto& p = ring[i];
    const auto& q = ring[(i + 1) % n];
    side_area += std::hypot(q[0] - p[0], q[1] - p[1]) * 1e-4;
  }
  EXPECT_NEAR(surface_area(mesh), 2 * end_area + side_area, 1e-9);
  EXPECT_TRUE(mesh.notes.empty());
}

// PLY files that crashed assimp's post-processing: indices are checked before any step runs.
TEST_F(MeshFiles, PlyFaceIndexOutOfRangeIsAnInputError) {
  write("bad-index.ply",
        "ply\nformat ascii 1.0\nelement vertex 4\nproperty float x\nproperty float y\nproperty float z\n"
        "element face 4\nproperty list uchar int vertex_indices\nend_header\n"
        "0 0 0\n1 0 0\n0 1 0\n0 0 1\n3 0 2 1\n3 0 1 3\n3 1 2 3\n3 2 0 4000000\n");
  const std::string message = error_of([&] { load_mesh(path("bad-index.ply")); });
  EXPECT_NE(message.find("bad-index.ply"), std::string::npos) << message;
}

TEST_F(MeshFiles, BinaryPlyFaceLongerThanItsDataIsAnInputError) {
  std::string ply =
      "ply\nformat binary_little_endian 1.0\nelement vertex 4\nproperty float x\nproperty float y\n"
      "property float z\nelement face 2\nproperty list uchar int vertex_indices\nend_header\n";
  const float vertices[12] = {0, 0, 0, 1, 0, 0, 0, 1, 0, 0, 0, 1};
  ply.append(reinterpret_cast<const char*>(vertices), sizeof vertices);
  const std::int32_t face[3] = {0, 2, 1};
  ply += static_cast<char>(3);
  ply.append(reinterpret_cast<const char*>(face), sizeof face);
  ply += static_cast<char>(250);  // 250 indices announced, 2 given: the file ends
  ply.append(reinterpret_cast<const char*>(face), 8);
  std::ofstream(path("short-face.ply"), std::ios::binary) << ply;
  const std::string message = error_of([&] { load_mesh(path("short-face.ply")); });
  EXPECT_NE(message.find("short-face.ply"), std::string::npos) << message;
}

TEST_F(MeshFiles, CoordinateBeyondTheRangeIsAnInputErrorNamingTheFile) {
  write("huge.obj", cube_obj(1e20));
  const std::string message = error_of([&] { load_mesh(path("huge.obj")); });
  EXPECT_NE(message.find("huge.obj"), std::string::npos) << message;
  EXPECT_NE(message.find("out of range"), std::string::npos) << message;
  // Within the range it loads.
  write("large.obj", cube_obj(0.5 * kMaxMeshCoordinate));
  EXPECT_NO_THROW(load_mesh(path("large.obj")));
}

TEST_F(MeshFiles, ScaleThatPutsCoordinatesOutOfRangeSaysSo) {
  write("cube.obj", cube_obj(1.0));
  const std::string message = error_of([&] { load_mesh(path("cube.obj"), 1e300); });
  EXPECT_NE(message.find("out of range"), std::string::npos) << message;
  EXPECT_NE(message.find("scale 1e+300"), std::string::npos) << message;
}

TEST_F(MeshFiles, DirectoryAndFifoAreNotMeshes) {
  fs::create_directories(dir_ / "folder.obj");
  EXPECT_NE(error_of([&] { load_mesh(dir_ / "folder.obj"); }).find("mesh file is a directory"),
            std::string::npos);
  ASSERT_EQ(::mkfifo(path("fifo.stl").c_str(), 0600), 0);
  EXPECT_NE(error_of([&] { load_mesh(path("fifo.stl")); }).find("not a regular file (a FIFO)"),
            std::string::npos);
}

TEST_F(MeshFiles, EmptyFileHasAMessage) {
  write("empty.stl", "");
  const std::string message = error_of([&] { load_mesh(path("empty.stl")); });
  EXPECT_NE(message.find("empty.stl: "), std::string::npos) << message;
  // Something is said after "cannot read the mesh:".
  const auto colon = message.find("cannot read the mesh:");
  if (colon != std::string::npos) {
    EXPECT_GT(message.size(), colon + 23) << message;
  }
}

// A glTF buffer is read only from the mesh's own folder: one whose URI climbs out (here to a file of
// secret text beside the folder) is refused, and none of its bytes reach the message.
TEST_F(MeshFiles, GltfBufferOutsideTheMeshFolderIsNotRead) {
  testing::write_obj(holed_block().mesh(), path("block.obj"));
  Assimp::Importer importer;
  const aiScene* scene = importer.ReadFile(path("block.obj"), aiProcess_Triangulate);
  ASSERT_NE(scene, nullptr);
  fs::create_directories(dir_ / "mesh");
  ASSERT_EQ(Assimp::Exporter().Export(scene, "gltf2", (dir_ / "mesh" / "block.gltf").string()), AI_SUCCESS);
  // The exported mesh loads with its buffer beside it.
  EXPECT_NO_THROW(load_mesh(dir_ / "mesh" / "block.gltf"));
  // Its buffer moved out of the folder, and the URI pointed there.
  std::string gltf;
  {
    std::ifstream in(dir_ / "mesh" / "block.gltf");
    std::stringstream text;
    text << in.rdbuf();
    gltf = text.str();
  }
  const std::string bin = "block.bin";
  const auto at = gltf.find("\"" + bin + "\"");
  ASSERT_NE(at, std::string::npos) << gltf;
  gltf.replace(at + 1, bin.size(), "../secret.bin");
  write("mesh/block.gltf", gltf);
  fs::rename(dir_ / "mesh" / "block.bin", dir_ / "secret.bin");
  const std::string message = error_of([&] { load_mesh(dir_ / "mesh" / "block.gltf"); });
  EXPECT_NE(message.find("not a regular file in the mesh's own folder"), std::string::npos) << message;
  // And a system file: refused, nothing of it printed.
  gltf.replace(gltf.find("../secret.bin"), 13, "../../../../../../../../etc/passwd");
  write("mesh/block.gltf", gltf);
  const std::string system = error_of([&] { load_mesh(dir_ / "mesh" / "block.gltf"); });
  EXPECT_EQ(system.find("root:"), std::string::npos) << system;
  EXPECT_NE(system.find("not read"), std::string::npos) << system;
}

// The index of the vertex at `p` (which must be there).
int vertex_at(const TriangleMesh& mesh, const Eigen::Vector3d& p) {
  for (std::size_t i = 0; i < mesh.vertices_B.size(); ++i)
    if ((mesh.vertices_B[i] - p).norm() < 1e-12) return static_cast<int>(i);
  ADD_FAILURE() << "no vertex at " << p.transpose();
  return 0;
}

// Two cubes touching along one edge, as TopoLite's voxel pieces do: four triangles meet there in two
// pairs facing each other, and the mesh is a solid of both volumes.
//   +---+
//   | B |
//   +---+---+
//       | A |
//       +---+
TEST_F(MeshFiles, CubesTouchingAlongAnEdgeAreOneSolid) {
  auto mesh = testing::to_mesh(VoxelSolid{}.fill(1, 2, 0, 1, 0, 1).fill(0, 1, 1, 2, 0, 1).mesh());
  validate_solid(mesh, "edge.obj");
  EXPECT_NEAR(signed_volume(mesh), 2e-6, 1e-15);
}

// A wall inside a 2 x 1 x 1 box at x = 1 cm: each edge of the wall bounds three triangles.
TEST_F(MeshFiles, InternalWallIsRefusedAsNotManifold) {
  auto mesh = testing::to_mesh(VoxelSolid{}.fill(0, 2, 0, 1, 0, 1).mesh());
  const int a = vertex_at(mesh, {0.01, 0, 0}), b = vertex_at(mesh, {0.01, 0.01, 0}),
            c = vertex_at(mesh, {0.01, 0.01, 0.01}), d = vertex_at(mesh, {0.01, 0, 0.01});
  mesh.triangles.emplace_back(a, b, c);
  mesh.triangles.emplace_back(a, c, d);
  const std::string message = error_of([&] { validate_solid(mesh, "wall.obj"); });
  EXPECT_NE(message.find("wall.obj"), std::string::npos) << message;
  EXPECT_NE(message.find("not manifold"), std::string::npos) << message;
  EXPECT_NE(message.find("bounds 3 triangles"), std::string::npos) << message;
}

// A fin on a cube's edge: two triangles back to back, a sheet without volume.
TEST_F(MeshFiles, FinOnAnEdgeIsRefused) {
  auto mesh = testing::to_mesh(VoxelSolid{}.fill(0, 1, 0, 1, 0, 1).mesh());
  const int a = vertex_at(mesh, {0.01, 0, 0}), b = vertex_at(mesh, {0.01, 0, 0.01});
  mesh.vertices_B.emplace_back(0.02, -0.01, 0.005);
  const int tip = static_cast<int>(mesh.vertices_B.size()) - 1;
  mesh.triangles.emplace_back(a, b, tip);
  mesh.triangles.emplace_back(b, a, tip);
  const std::string message = error_of([&] { validate_solid(mesh, "fin.obj"); });
  EXPECT_NE(message.find("a shell of the mesh encloses no volume"), std::string::npos) << message;
}

// Two cubes of 2 cm as separate shells of one mesh, the second shifted by (13, 7, 5) mm into the first.
TEST_F(MeshFiles, CrossingShellsAreRefused) {
  auto mesh = testing::to_mesh(VoxelSolid{}.fill(0, 2, 0, 2, 0, 2).mesh());
  const int n = static_cast<int>(mesh.vertices_B.size());
  const auto triangles = mesh.triangles;
  for (int v = 0; v < n; ++v)
    mesh.vertices_B.push_back(mesh.vertices_B[v] + Eigen::Vector3d(0.013, 0.007, 0.005));
  for (const auto& t : triangles) mesh.triangles.push_back(t + Eigen::Vector3i::Constant(n));
  auto apart = mesh;
  const std::string message = error_of([&] { validate_solid(mesh, "crossing.obj"); });
  EXPECT_NE(message.find("two shells of the mesh cross"), std::string::npos) << message;
  // The same two shells 1 mm apart are a solid of two pieces.
  for (int v = n; v < 2 * n; ++v) apart.vertices_B[v].x() += 0.02 - 0.013 + 0.001;
  for (int v = n; v < 2 * n; ++v) apart.vertices_B[v].y() -= 0.007;
  EXPECT_NO_THROW(validate_solid(apart, "apart.obj"));
  EXPECT_NEAR(signed_volume(apart), 2 * 8e-6, 1e-15);
}

TEST(Mesh, WeldJoinsNearVerticesOnly) {
  TriangleMesh mesh;
  mesh.vertices_B = {{0, 0, 0}, {1e-12, 0, 0}, {1, 0, 0}, {0, 1, 0}, {0.5, 0.5, 0}};
  mesh.triangles = {{0, 2, 3}, {1, 2, 4}};
  EXPECT_EQ(weld_vertices(mesh, 1e-9), 1);
  EXPECT_EQ(mesh.vertices_B.size(), 4u);
  EXPECT_EQ(mesh.triangles[0][0], mesh.triangles[1][0]);
}

// The T-junction split tests the end points near each edge (a grid); it must find what testing every end
// point finds, in the same order: long edges (more cells than end points), short ones, points off the
// edges by less and by more than the tolerance.
TEST(Mesh, SplitAtTJunctionsFindsWhatTestingEveryEndPointFinds) {
  std::mt19937 random(15);
  std::uniform_int_distribution<int> coordinate(0, 40);
  std::vector<Eigen::Vector3d> vertices;
  for (int i = 0; i < 600; ++i) {
    const double off = (i % 7 == 0) ? 4e-10 : (i % 11 == 0 ? 3e-9 : 0.0);
    vertices.push_back(Eigen::Vector3d(coordinate(random), coordinate(random) % 3, 0.0) * 1e-3 +
                       Eigen::Vector3d(0, off, off));
  }
  std::vector<detail::DirectedEdge> edges;
  std::uniform_int_distribution<int> vertex(0, static_cast<int>(vertices.size()) - 1);
  for (int k = 0; k < 800; ++k) {
    const int a = vertex(random), b = vertex(random);
    if (a != b) edges.push_back({a, b});
  }
  const double tolerance = 1e-9;
  // What every end point tested against every edge gives.
  std::vector<int> ends;
  for (const auto& e : edges) ends.insert(ends.end(), {e.a, e.b});
  std::sort(ends.begin(), ends.end());
  ends.erase(std::unique(ends.begin(), ends.end()), ends.end());
  std::vector<std::pair<int, int>> expected;
  std::vector<int> expected_origin;
  for (std::size_t i = 0; i < edges.size(); ++i) {
    const Eigen::Vector3d p = vertices[edges[i].a], pq = vertices[edges[i].b] - p;
    std::vector<std::pair<double, int>> inside;
    for (int v : ends) {
      if (v == edges[i].a || v == edges[i].b) continue;
      const double t = (vertices[v] - p).dot(pq) / pq.squaredNorm();
      if (t > 1e-9 && t < 1.0 - 1e-9 && (p + t * pq - vertices[v]).norm() <= tolerance)
        inside.push_back({t, v});
    }
    std::sort(inside.begin(), inside.end());
    int from = edges[i].a;
    for (const auto& [t, v] : inside) {
      expected.push_back({from, v});
      expected_origin.push_back(static_cast<int>(i));
      from = v;
    }
    expected.push_back({from, edges[i].b});
    expected_origin.push_back(static_cast<int>(i));
  }
  ASSERT_GT(expected.size(), edges.size() + 100);  // Many T-junctions, so the test means something.
  std::vector<int> origin;
  const auto split = detail::split_at_t_junctions(edges, vertices, tolerance, origin);
  std::vector<std::pair<int, int>> got;
  for (const auto& e : split) got.push_back({e.a, e.b});
  EXPECT_EQ(got, expected);
  EXPECT_EQ(origin, expected_origin);
}

// Welding looks a vertex up in a hash grid of its own; it must join each vertex to the first kept vertex
// within tolerance in the 27 cells around it (cells in x, y, z order, a cell's vertices in the order kept).
TEST(Mesh, WeldJoinsEachVertexToTheFirstKeptWithinToleranceInCellOrder) {
  std::mt19937 random(15);
  std::uniform_int_distribution<int> site(0, 7);
  std::uniform_real_distribution<double> jitter(-1.2e-9, 1.2e-9);
  TriangleMesh mesh;
  const int n = 3000;
  for (int i = 0; i < n; ++i)
    mesh.vertices_B.push_back(Eigen::Vector3d(site(random), site(random), site(random)) * 1e-8 +
                              Eigen::Vector3d(jitter(random), jitter(random), jitter(random)));
  for (int i = 0; i + 2 < n; i += 3) mesh.triangles.push_back({i, i + 1, i + 2});
  const double tolerance = 1e-9;
  // The same rule, searched through the kept vertices of each of the 27 cells (a std::map from a cell to
  // its kept vertices in the order kept; a scan of every kept vertex made this test take 7 minutes in
  // the unoptimised sanitizer build).
  using Cell = std::array<std::int64_t, 3>;
  auto cell_of = [&](const Eigen::Vector3d& p) {
    return Cell{static_cast<std::int64_t>(std::floor(p.x() / tolerance)),
                static_cast<std::int64_t>(std::floor(p.y() / tolerance)),
                static_cast<std::int64_t>(std::floor(p.z() / tolerance))};
  };
  std::vector<Eigen::Vector3d> kept;
  std::map<Cell, std::vector<int>> kept_in;
  std::vector<int> representative;
  for (const Eigen::Vector3d& p : mesh.vertices_B) {
    const Cell cell = cell_of(p);
    int found = -1;
    for (int dx = -1; dx <= 1 && found < 0; ++dx)
      for (int dy = -1; dy <= 1 && found < 0; ++dy)
        for (int dz = -1; dz <= 1 && found < 0; ++dz) {
          const auto near = kept_in.find(Cell{cell[0] + dx, cell[1] + dy, cell[2] + dz});
          if (near == kept_in.end()) continue;
          for (const int k : near->second)
            if (found < 0 && (kept[k] - p).norm() <= tolerance) found = k;
        }
    if (found < 0) {
      found = static_cast<int>(kept.size());
      kept.push_back(p);
      kept_in[cell].push_back(found);
    }
    representative.push_back(found);
  }
  TriangleMesh expected = mesh;
  for (auto& t : expected.triangles)
    for (int c = 0; c < 3; ++c) t[c] = representative[t[c]];
  ASSERT_LT(kept.size(), 5u * n / 6);  // Many vertices joined, so the test means something.
  weld_vertices(mesh, tolerance);
  // Compare triangles by the positions of their corners (welding drops and renumbers vertices).
  std::vector<std::array<double, 9>> want, got;
  for (const auto& t : expected.triangles)
    if (t[0] != t[1] && t[1] != t[2] && t[0] != t[2])
      want.push_back({kept[t[0]].x(), kept[t[0]].y(), kept[t[0]].z(), kept[t[1]].x(), kept[t[1]].y(),
                      kept[t[1]].z(), kept[t[2]].x(), kept[t[2]].y(), kept[t[2]].z()});
  for (const auto& t : mesh.triangles) {
    const auto& v = mesh.vertices_B;
    got.push_back({v[t[0]].x(), v[t[0]].y(), v[t[0]].z(), v[t[1]].x(), v[t[1]].y(), v[t[1]].z(), v[t[2]].x(),
                   v[t[2]].y(), v[t[2]].z()});
  }
  EXPECT_EQ(got, want);
}

// Real CAD exports, when the shared data is there: the AGH pegs and boxes (ASCII STL in millimetres).
TEST(MeshRealData, AghPegsAndBoxesLoad) {
  const fs::path dir = fs::path(APO_REALDATA_DIR) / "agh-peg-in-hole";
  if (!fs::exists(dir)) GTEST_SKIP() << "no real data at " << dir;
  for (int sides : {4, 6, 8}) {
    const auto peg = load_polyhedron(dir / (std::to_string(sides) + "gon_peg.stl"), 0.001);
    EXPECT_EQ(peg->faces.size(), static_cast<std::size_t>(sides + 2)) << sides;
    const auto box = load_polyhedron(dir / (std::to_string(sides) + "gon_box_t5mm.stl"), 0.001);
    // 6 outer faces plus the hole's sides; genus one.
    EXPECT_EQ(box->faces.size(), static_cast<std::size_t>(6 + sides)) << sides;
    EXPECT_GT(box->volume, 0.0);
    EXPECT_LT(box->volume, 0.06 * 0.06 * 0.05);
  }
}

// The polygons of an OBJ file read here, independently of assimp and of the loader: each face's area by
// Newell's formula (half the norm of the sum of p_i x p_(i+1) over its corners).
std::vector<double> obj_polygon_areas(const fs::path& file) {
  std::vector<Eigen::Vector3d> vertices;
  std::vector<double> areas;
  std::ifstream in(file);
  std::string line;
  while (std::getline(in, line)) {
    std::istringstream fields(line);
    std::string kind;
    fields >> kind;
    if (kind == "v") {
      Eigen::Vector3d p;
      fields >> p.x() >> p.y() >> p.z();
      vertices.push_back(p);
    } else if (kind == "f") {
      std::vector<Eigen::Vector3d> corners;
      std::string corner;
      while (fields >> corner) {
        const int index = std::stoi(corner.substr(0, corner.find('/')));
        corners.push_back(vertices[index > 0 ? index - 1 : static_cast<int>(vertices.size()) + index]);
      }
      Eigen::Vector3d twice = Eigen::Vector3d::Zero();
      for (std::size_t i = 0; i < corners.size(); ++i)
        twice += corners[i].cross(corners[(i + 1) % corners.size()]);
      areas.push_back(0.5 * twice.norm());
    }
  }
  return areas;
}

// TopoLite's pieces have concave 10-corner faces: the triangles must cover each polygon exactly (assimp's
// own triangulation made part 1's surface 1.24 instead of 1.20).
TEST(MeshRealData, TopoLiteTrianglesCoverThePolygonsOfTheFile) {
  const fs::path dir = fs::path(APO_REALDATA_DIR) / "topolite-cube";
  if (!fs::exists(dir)) GTEST_SKIP() << "no real data at " << dir;
  for (int part = 1; part <= 9; ++part) {
    SCOPED_TRACE(part);
    const fs::path file = dir / ("part_" + std::to_string(part) + ".obj");
    double polygons = 0.0;
    for (double a : obj_polygon_areas(file)) polygons += a;
    const auto p = load_polyhedron(file);
    EXPECT_GT(p->volume, 0.0);
    // assimp reads floats: 1e-8 relative. A wrong triangle is 1e-2 off.
    EXPECT_NEAR(surface_area(p->mesh), polygons, 1e-6);
    double faces = 0.0;
    for (const auto& f : p->faces) faces += f.area;
    EXPECT_NEAR(faces, polygons, 1e-6);
  }
}

// The interlocking cube, each piece against the eight others in their assembled poses: the key piece
// part_1 can leave one way only (H), every other piece is locked (I).
TEST(MeshRealData, TopoLiteKeyPieceIsHAndTheOthersI) {
  const fs::path dir = fs::path(APO_REALDATA_DIR) / "topolite-cube";
  if (!fs::exists(dir)) GTEST_SKIP() << "no real data at " << dir;
  std::vector<std::shared_ptr<const Polyhedron>> parts;
  for (int part = 1; part <= 9; ++part)
    parts.push_back(load_polyhedron(dir / ("part_" + std::to_string(part) + ".obj")));
  for (int m = 0; m < 9; ++m) {
    std::vector<PlacedPolyhedron> environment;
    for (int e = 0; e < 9; ++e)
      if (e != m) environment.push_back({parts[e].get(), Eigen::Isometry3d::Identity()});
    const ContactReport report =
        find_contacts({parts[m].get(), Eigen::Isometry3d::Identity()}, environment, ContactTolerances{});
    ASSERT_EQ(report.status, ContactStatus::kOk) << "part " << m + 1;
    const auto normals = contact_normals(report.pairs);
    EXPECT_EQ(relation_letter(classify(normals).relation), m == 0 ? 'H' : 'I') << "part " << m + 1;
  }
}

}  // namespace
}  // namespace apo::geometry
