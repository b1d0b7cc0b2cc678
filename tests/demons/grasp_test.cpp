#include "engine/demons/grasp.hpp"

#include <gtest/gtest.h>

#include <optional>
#include <random>
#include <set>

#include "tests/support/test_solids.hpp"
#include "tests/support/scratch_folder.hpp"

namespace apo::demons {
namespace {

std::shared_ptr<const geometry::Polyhedron> load(const std::string& name) {
  return geometry::load_polyhedron(std::string(APO_SOURCE_DIR) + "/models/" + name);
}

TEST(Grasp, FrameHasApproachAsZAndClosingAsX) {
  Grasp g;
  g.p_BG = {0.0, 0.0, 0.03};
  g.approach_B = {0, 0, -1};
  g.closing_B = {1, 0, 0};
  const Eigen::Isometry3d X = g.X_BG();
  EXPECT_TRUE(X.linear().col(2).isApprox(Eigen::Vector3d(0, 0, -1)));
  EXPECT_TRUE(X.linear().col(0).isApprox(Eigen::Vector3d(1, 0, 0)));
  EXPECT_NEAR(X.linear().determinant(), 1.0, 1e-12);
}

TEST(Grasp, ValueRoundTripAndValidation) {
  const frames::Value v = frames::Value::parse(
      R"({"name": "top", "position": [0, 0, 0.03], "approach": [0, 0, -1], "closing": [1, 0, 0], "width": 0.04})");
  const Grasp g = grasp_from_value(v);
  EXPECT_EQ(g.name, "top");
  EXPECT_EQ(grasp_to_value(g), v);
  frames::Value bad = v;
  bad["closing"] = {0, 0.5, -1};  // Not perpendicular to the approach.
  EXPECT_THROW(grasp_from_value(bad), InputError);
  bad = v;
  bad["width"] = -1;
  EXPECT_THROW(grasp_from_value(bad), InputError);
  bad = v;
  bad.erase("position");
  EXPECT_THROW(grasp_from_value(bad), InputError);
}

// A grasp written in a frame file is refused at the line and column of the field at fault, not at the
// place of the demon that reads it.
TEST(Grasp, AMalformedGraspIsAnInputErrorAtItsFieldInTheFile) {
  const apo::testing::ScratchFolder folder("grasp-test");
  //                 1         2         3         4         5         6
  //        123456789012345678901234567890123456789012345678901234567890123456
  const std::string line3 =
      "  - {name: top, position: [0, 0, 0.03], approach: [0, 0, -1], closing: [0, 0, 1], width: 0.04}";
  const auto file = folder.write("block.yaml", "frame: block\ngrasps:\n" + line3 + "\n");
  const frames::Value v = frames::Value::parse(
      R"({"name": "top", "position": [0, 0, 0.03], "approach": [0, 0, -1], "closing": [0, 0, 1], "width": 0.04})");
  try {
    grasp_from_value(v, SourceLocation{file.string(), 3, 5});
    FAIL() << "a closing direction along the approach was accepted";
  } catch (const InputError& e) {
    EXPECT_EQ(e.where().file, file.string());
    EXPECT_EQ(e.where().line, 3);
    EXPECT_EQ(e.where().column, static_cast<int>(line3.find("[0, 0, 1]")) + 1) << e.what();
    EXPECT_NE(e.message().find("grasp top: closing direction is not perpendicular"), std::string::npos)
        << e.message();
  }
}

// The 0.04 m cube: three opposite face pairs, each with four faces perpendicular to its closing
// direction to approach from, so twelve grasps, each 0.04 wide, pads on the faces.
TEST(Grasp, CubeGivesTwelveSynthesisedGraspsWithPadsOnOppositeFaces) {
  const auto cube = load("cube.obj");
  const std::vector<Grasp> grasps = synthesise_grasps(*cube, FingerGeometry{});
  ASSERT_EQ(grasps.size(), 12u);
  std::set<std::string> names;
  for (const Grasp& g : grasps) {
    names.insert(g.name);
    EXPECT_TRUE(g.synthesised);
    EXPECT_NEAR(g.width, 0.04, 1e-9);
    EXPECT_NEAR(g.approach_B.dot(g.closing_B), 0.0, 1e-9);
    // The pads p +- w/2 closing lie on the cube's faces: |x|, |y| = 0.02 or z in {0, 0.04}.
    for (double side : {-0.5, 0.5}) {
      const Eigen::Vector3d pad = g.p_BG + side * g.width * g.closing_B;
      const bool on_face = std::abs(std::abs(pad.x()) - 0.02) < 1e-9 ||
                           std::abs(std::abs(pad.y()) - 0.02) < 1e-9 || std::abs(pad.z()) < 1e-9 ||
                           std::abs(pad.z() - 0.04) < 1e-9;
      EXPECT_TRUE(on_face) << g.name;
    }
    // Inside the cube, a quarter finger (0.01 m) below the face approached.
    EXPECT_LE(g.p_BG.cwiseAbs().head<2>().maxCoeff(), 0.02 + 1e-9);
    const Eigen::Vector3d centre(0, 0, 0.02);
    EXPECT_NEAR((g.p_BG - centre).dot(-g.approach_B), 0.01, 1e-9) << g.name;
  }
  EXPECT_EQ(names.size(), 12u);
}

TEST(Grasp, NothingFitsAGripperThatOpensTooLittle) {
  FingerGeometry narrow;
  narrow.max_opening = 0.03;
  EXPECT_TRUE(synthesise_grasps(*load("cube.obj"), narrow).empty());
}

// The shipped meshes go through assimp, which reads coordinates as single-precision floats: 0.04 becomes
// 0.039999999105930328, so the centre comes out 4.5e-10 m low. The bound is float precision on these
// sizes (1e-7 m), not a relative 1e-9, which no float-read mesh can meet.
TEST(Grasp, CentreOfMassOfCubeAndStickWithinFloatPrecisionOfTheMeshFile) {
  const Eigen::Vector3d cube = centre_of_mass(*load("cube.obj"));
  const Eigen::Vector3d stick = centre_of_mass(*load("stick.obj"));
  EXPECT_LT((cube - Eigen::Vector3d(0, 0, 0.02)).norm(), 1e-7) << cube.transpose();
  EXPECT_LT((stick - Eigen::Vector3d(0, 0, 0.04)).norm(), 1e-7) << stick.transpose();
}

// Seeded random L shapes (voxel solids of tests/support/test_solids.hpp, two boxes of cells), built in
// double precision, each moved by a random rigid motion: the centre of mass equals the mean of the
// voxel centres (an independent count), moved by the same motion.
//
//   +--+
//   |  |        a column of cells on a slab of cells; cell size h
//   |  +-----+
//   +--------+
TEST(Grasp, CentreOfMassOfRandomVoxelSolidsIsTheMeanOfTheirCellCentres) {
  std::mt19937 rng(20261213);
  std::uniform_int_distribution<int> cells(1, 4);
  std::uniform_real_distribution<double> unit(-1.0, 1.0);
  for (int trial = 0; trial < 20; ++trial) {
    SCOPED_TRACE(trial);
    testing::VoxelSolid solid;
    solid.h = 0.01;
    const int nx = cells(rng) + 1, ny = cells(rng), nz = cells(rng);
    solid.fill(0, nx, 0, ny, 0, 1).fill(0, 1, 0, ny, 1, 1 + nz);
    // The mean of the cell centres.
    Eigen::Vector3d expected_B = Eigen::Vector3d::Zero();
    for (const testing::Cell& c : solid.cells) {
      expected_B += solid.h * (Eigen::Vector3d(c[0], c[1], c[2]) + Eigen::Vector3d::Constant(0.5));
    }
    expected_B /= static_cast<double>(solid.cells.size());
    // The mesh moved by X.
    const Eigen::Isometry3d X =
        Eigen::Translation3d(0.1 * unit(rng), 0.1 * unit(rng), 0.1 * unit(rng)) *
        Eigen::AngleAxisd(3.0 * unit(rng), Eigen::Vector3d(unit(rng), unit(rng), unit(rng)).normalized());
    const testing::SimpleMesh simple = solid.mesh();
    geometry::TriangleMesh mesh;
    for (const auto& v : simple.vertices) mesh.vertices_B.push_back(X * Eigen::Vector3d(v[0], v[1], v[2]));
    for (const auto& t : simple.triangles) mesh.triangles.emplace_back(t[0], t[1], t[2]);
    const auto polyhedron = geometry::build_polyhedron(std::move(mesh));
    const Eigen::Vector3d got = centre_of_mass(*polyhedron);
    EXPECT_LT((got - X * expected_B).norm(), 1e-12)
        << got.transpose() << " vs " << (X * expected_B).transpose();
  }
}

// The tie rule: equal best scores (to 1e-9) go to the first candidate in order, whatever the noise
// below the tolerance; a strictly better later candidate still wins; nothing feasible is no choice.
TEST(Grasp, BestGraspBreaksTiesByCandidateOrderAndListsTheTied) {
  const std::optional<double> none;
  const BestGrasp tie = best_grasp({0.5, 0.882, none, 0.882 + 1e-12, 0.882 - 1e-12});
  EXPECT_EQ(tie.best, 1);
  EXPECT_EQ(tie.tied, (std::vector<std::size_t>{1, 3, 4}));
  // The later candidate is higher by more than the tolerance: no tie.
  const BestGrasp clear = best_grasp({0.882, 0.882 + 1e-6});
  EXPECT_EQ(clear.best, 1);
  EXPECT_EQ(clear.tied, (std::vector<std::size_t>{1}));
  // Order decides, not the value: swapping two tied candidates swaps the choice.
  EXPECT_EQ(best_grasp({0.882 + 1e-12, 0.882}).best, 0);
  EXPECT_EQ(best_grasp({0.882, 0.882 + 1e-12}).best, 0);
  EXPECT_EQ(best_grasp({none, none}).best, -1);
  EXPECT_TRUE(best_grasp({}).tied.empty());
}

}  // namespace
}  // namespace apo::demons
