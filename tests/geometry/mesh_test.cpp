// Reading meshes: every format through assimp gives the same solid; bad meshes are clear errors naming
// the file; orientation problems are fixed and reported.
#include "engine/geometry/mesh.hpp"

#include <assimp/postprocess.h>
#include <assimp/scene.h>
#include <gtest/gtest.h>
#include <unistd.h>

#include <assimp/Exporter.hpp>
#include <assimp/Importer.hpp>
#include <filesystem>
#include <fstream>

#include "engine/frames/source_error.hpp"
#include "engine/geometry/polyhedron.hpp"
#include "tests/geometry/geometry_test_util.hpp"

namespace apo::geometry {
namespace {

namespace fs = std::filesystem;
using testing::VoxelSolid;

class MeshFiles : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() / ("apo-mesh-test-" + std::to_string(::getpid()));
    fs::create_directories(dir_);
  }
  void TearDown() override { fs::remove_all(dir_); }
  std::string path(const std::string& name) const { return (dir_ / name).string(); }
  void write(const std::string& name, const std::string& text) const { std::ofstream(path(name)) << text; }
  fs::path dir_;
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

TEST(Mesh, WeldJoinsNearVerticesOnly) {
  TriangleMesh mesh;
  mesh.vertices_B = {{0, 0, 0}, {1e-12, 0, 0}, {1, 0, 0}, {0, 1, 0}, {0.5, 0.5, 0}};
  mesh.triangles = {{0, 2, 3}, {1, 2, 4}};
  EXPECT_EQ(weld_vertices(mesh, 1e-9), 1);
  EXPECT_EQ(mesh.vertices_B.size(), 4u);
  EXPECT_EQ(mesh.triangles[0][0], mesh.triangles[1][0]);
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

TEST(MeshRealData, TopoLitePolygonFacesLoad) {
  const fs::path dir = fs::path(APO_REALDATA_DIR) / "topolite-cube";
  if (!fs::exists(dir)) GTEST_SKIP() << "no real data at " << dir;
  for (int part = 1; part <= 9; ++part) {
    const auto p = load_polyhedron(dir / ("part_" + std::to_string(part) + ".obj"));
    EXPECT_GT(p->volume, 0.0) << part;
    double area = 0.0;
    for (const auto& f : p->faces) area += f.area;
    EXPECT_NEAR(area, surface_area(p->mesh), 1e-9) << part;
  }
}

}  // namespace
}  // namespace apo::geometry
