// `apo contacts` end to end: world files and meshes written by the test, the JSON contract, the text
// output, tolerance flags, models from a knowledge base, and the exit codes of bad input (2) and of
// interpenetrating objects (1).
#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>

#include "tests/cli/run_apo.hpp"
#include "tests/support/scratch_folder.hpp"
#include "tests/support/stated_sphere_view.hpp"
#include "tests/support/svg_reader.hpp"
#include "tests/support/test_solids.hpp"

namespace {

namespace fs = std::filesystem;
using apo::testing::run_apo;
using apo::testing::VoxelSolid;
using nlohmann::json;

class ContactsCommand : public ::testing::Test {
 protected:
  void SetUp() override {
    // Meshes in their own body frames, 1 cm cells: slab 6 x 6 x 1 with its top at z = 0, a 2 cm cube,
    // a block with a 1 cm square through hole and a 1 x 1 x 4 stick.
    apo::testing::write_obj(VoxelSolid{}.fill(0, 6, 0, 6, -1, 0).mesh(), file("slab.obj"));
    apo::testing::write_obj(VoxelSolid{}.fill(0, 2, 0, 2, 0, 2).mesh(), file("cube.obj"));
    apo::testing::write_obj(VoxelSolid{}.fill(0, 3, 0, 3, 0, 2).carve(1, 2, 1, 2, 0, 2).mesh(),
                            file("block.obj"));
    apo::testing::write_obj(VoxelSolid{}.fill(0, 1, 0, 1, 0, 4).mesh(), file("stick.obj"));
  }
  std::string file(const std::string& name) const { return (dir_ / name).string(); }
  std::string world(const std::string& name, const std::string& objects) const {
    std::ofstream(file(name)) << "world: " << name << "\nobjects:\n" << objects;
    return file(name);
  }
  std::string cube_on_slab(double height) const {
    return world("cube-on-slab.yaml",
                 "  - {name: slab, mesh: slab.obj, pose: {position: [0, 0, 0], rpy: [0, 0, 0]}}\n"
                 "  - {name: cube, mesh: cube.obj, pose: {position: [0.02, 0.01, " +
                     std::to_string(height) + "], rpy: [0, 0, 15]}}\n");
  }
  const apo::testing::ScratchFolder scratch_{"contacts-test"};
  const fs::path dir_ = scratch_.path();
};

TEST_F(ContactsCommand, CubeOnSlabIsAWithOneContact) {
  const auto r = run_apo({"contacts", cube_on_slab(0.0), "--object", "cube", "--json"});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const json j = json::parse(r.out);
  EXPECT_EQ(j["object"], "cube");
  EXPECT_EQ(j["relation"], "A");
  EXPECT_EQ(j["dof"]["maintaining"], 2);
  EXPECT_EQ(j["dof"]["detaching"], 1);
  EXPECT_EQ(j["dof"]["constraining"], 0);
  ASSERT_EQ(j["contacts"].size(), 1u);
  const json& c = j["contacts"][0];
  EXPECT_EQ(c["with"], "slab");
  EXPECT_TRUE(c.contains("object_face") && c.contains("with_face"));
  EXPECT_NEAR(c["normal"][2].get<double>(), 1.0, 1e-12);
  EXPECT_NEAR(c["area"].get<double>(), 4e-4, 1e-10);
  EXPECT_EQ(j["region"]["kind"], "hemisphere");
}

TEST_F(ContactsCommand, TextOutputNamesTheRelation) {
  const auto r = run_apo({"contacts", cube_on_slab(0.0), "--object", "cube"});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_NE(r.out.find("cube: relation A (maintaining 2, detaching 1, constraining 0)"), std::string::npos)
      << r.out;
  EXPECT_NE(r.out.find("of slab"), std::string::npos) << r.out;
}

TEST_F(ContactsCommand, StickThroughHoleIsEAndEveryObjectIsListedWithoutObject) {
  const std::string w =
      world("stick.yaml",
            "  - {name: block, mesh: block.obj, pose: {position: [0, 0, 0], rpy: [0, 0, 0]}}\n"
            "  - {name: stick, mesh: stick.obj, pose: {position: [0.01, 0.01, -0.01], rpy: [0, 0, 0]}}\n");
  const auto one = run_apo({"contacts", w, "--object", "stick", "--json"});
  ASSERT_EQ(one.exit_code, 0) << one.err;
  EXPECT_EQ(json::parse(one.out)["relation"], "E");
  EXPECT_EQ(json::parse(one.out)["contacts"].size(), 4u);
  const auto all = run_apo({"contacts", w, "--json"});
  ASSERT_EQ(all.exit_code, 0) << all.err;
  const json j = json::parse(all.out);
  ASSERT_TRUE(j.is_array());
  ASSERT_EQ(j.size(), 2u);
  EXPECT_EQ(j[0]["object"], "block");
  EXPECT_EQ(j[0]["relation"], "E");  // the block about the stick: the same four walls, turned over
}

TEST_F(ContactsCommand, DistanceToleranceFlagInMetres) {
  const std::string w = cube_on_slab(0.0015);
  EXPECT_EQ(json::parse(run_apo({"contacts", w, "--object", "cube", "--json"}).out)["relation"], "S");
  const auto r = run_apo({"contacts", w, "--object", "cube", "--json", "--distance-tolerance", "0.002"});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_EQ(json::parse(r.out)["relation"], "A");
  EXPECT_EQ(run_apo({"contacts", w, "--object", "cube", "--distance-tolerance", "-1"}).exit_code, 2);
}

//      ____
//  ___/    |    the cube tilted 2.5 degrees about its bottom edge: its face is within 1 mm of the slab
//  =========    everywhere (0.87 mm at the far edge) but beyond the 2 degree angle tolerance
TEST_F(ContactsCommand, AngleAndAreaFlagsDecideThePair) {
  const std::string tilted =
      world("tilted.yaml",
            "  - {name: slab, mesh: slab.obj, pose: {position: [0, 0, 0], rpy: [0, 0, 0]}}\n"
            "  - {name: cube, mesh: cube.obj, pose: {position: [0.02, 0.01, 0], rpy: [0, -2.5, 0]}}\n");
  EXPECT_EQ(json::parse(run_apo({"contacts", tilted, "--object", "cube", "--json"}).out)["relation"], "S");
  const auto wide = run_apo({"contacts", tilted, "--object", "cube", "--json", "--angle-tolerance", "3"});
  ASSERT_EQ(wide.exit_code, 0) << wide.err;
  EXPECT_EQ(json::parse(wide.out)["relation"], "A");
  // The flat cube overlaps the slab by 4 cm^2: no pair when 5 cm^2 are asked for.
  const std::string flat = cube_on_slab(0.0);
  EXPECT_EQ(
      json::parse(
          run_apo({"contacts", flat, "--object", "cube", "--json", "--min-area", "5e-4"}).out)["relation"],
      "S");
  EXPECT_EQ(
      json::parse(
          run_apo({"contacts", flat, "--object", "cube", "--json", "--min-area", "3e-4"}).out)["relation"],
      "A");
  EXPECT_EQ(run_apo({"contacts", flat, "--object", "cube", "--angle-tolerance", "90"}).exit_code, 2);
  EXPECT_EQ(run_apo({"contacts", flat, "--object", "cube", "--min-area", "-1"}).exit_code, 2);
}

// A duplicate object name and a mesh that is not there: exit 2 at the line and column of the entry.
TEST_F(ContactsCommand, BadWorldEntriesExitTwoAtTheirPlace) {
  const std::string duplicate = world("duplicate.yaml",
                                      "  - {name: cube, mesh: cube.obj, pose: {position: [0, 0, 0]}}\n"
                                      "  - {name: cube, mesh: cube.obj, pose: {position: [0.1, 0, 0]}}\n");
  const auto d = run_apo({"contacts", duplicate, "--object", "cube", "--json"});
  EXPECT_EQ(d.exit_code, 2);
  EXPECT_NE(d.err.find("duplicate.yaml:4:"), std::string::npos) << d.err;
  EXPECT_NE(d.err.find("duplicate object name 'cube'"), std::string::npos) << d.err;
  EXPECT_TRUE(d.out.empty()) << d.out;
  const std::string missing =
      world("missing.yaml", "  - {name: cube, mesh: no-such-mesh.obj, pose: {position: [0, 0, 0]}}\n");
  const auto m = run_apo({"contacts", missing, "--object", "cube"});
  EXPECT_EQ(m.exit_code, 2);
  EXPECT_NE(m.err.find("missing.yaml:3:"), std::string::npos) << m.err;
  EXPECT_NE(m.err.find("no-such-mesh.obj"), std::string::npos) << m.err;
}

TEST_F(ContactsCommand, InterpenetrationExitsOneWithASentence) {
  const auto r = run_apo({"contacts", cube_on_slab(-0.004), "--object", "cube"});
  EXPECT_EQ(r.exit_code, 1) << r.out << r.err;
  EXPECT_NE(r.out.find("interpenetrate"), std::string::npos) << r.out;
  const auto j = run_apo({"contacts", cube_on_slab(-0.004), "--object", "cube", "--json"});
  EXPECT_EQ(j.exit_code, 1);
  EXPECT_EQ(json::parse(j.out)["status"], "interpenetrating");
}

TEST_F(ContactsCommand, MissingWorldFileExitsTwoAndNamesIt) {
  const auto r = run_apo({"contacts", file("no-such-world.yaml"), "--object", "cube", "--json"});
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("no-such-world.yaml"), std::string::npos) << r.err;
}

TEST_F(ContactsCommand, MalformedPoseExitsTwoAtItsLine) {
  const std::string w =
      world("bad.yaml", "  - {name: a, mesh: slab.obj, pose: {position: [0, 0], rpy: [0, 0, 0]}}\n");
  const auto r = run_apo({"contacts", w, "--object", "a", "--json"});
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("bad.yaml:3:"), std::string::npos) << r.err;
}

TEST_F(ContactsCommand, UnknownObjectExitsTwo) {
  const auto r = run_apo({"contacts", cube_on_slab(0.0), "--object", "sphere"});
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("no object 'sphere'"), std::string::npos) << r.err;
}

TEST_F(ContactsCommand, ModelsComeFromTheKnowledgeBase) {
  fs::create_directories(dir_ / "kb" / "objects");
  std::ofstream(dir_ / "kb" / "objects" / "cube.yaml") << "frame: cube\nslots:\n  mesh: ../../cube.obj\n";
  std::ofstream(dir_ / "kb" / "parameters.yaml")
      << "frame: parameters\nslots:\n  contact-distance-tolerance: {value: 0.002}\n";
  const std::string w = world("models.yaml",
                              "  - {name: slab, mesh: slab.obj, pose: {position: [0, 0, 0]}}\n"
                              "  - {name: cube1, model: cube, pose: {position: [0.01, 0.01, 0.0015]}}\n");
  // The KB's 2 mm tolerance makes the 1.5 mm gap a contact.
  const auto r = run_apo({"contacts", w, "--object", "cube1", "--json", "--kb", (dir_ / "kb").string()});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_EQ(json::parse(r.out)["relation"], "A");
  const std::string unknown =
      world("unknown.yaml", "  - {name: ball, model: sphere, pose: {position: [0, 0, 0]}}\n");
  const auto u = run_apo({"contacts", unknown, "--object", "ball", "--kb", (dir_ / "kb").string()});
  EXPECT_EQ(u.exit_code, 2);
  EXPECT_NE(u.err.find("unknown.yaml:3:"), std::string::npos) << u.err;
  EXPECT_NE(u.err.find("sphere"), std::string::npos) << u.err;
}

// The shared sample of the contract check, when it is there: the cube on the slab, turned 15 degrees.
TEST(ContactsSample, CubeOnSlabSampleIsA) {
  const fs::path sample = "/work/shared/tools/sample/after.yaml";
  if (!fs::exists(sample)) GTEST_SKIP() << "no sample at " << sample;
  const auto r = run_apo({"contacts", sample.string(), "--object", "cube", "--json"});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_EQ(json::parse(r.out)["relation"], "A");
}

}  // namespace

// The shipped examples against the relations their README states (with the shipped knowledge base).
TEST(ContactsExamples, RelationsOfTheShippedExamples) {
  const fs::path examples = fs::path(APO_SOURCE_DIR) / "examples";
  const fs::path kb = fs::path(APO_SOURCE_DIR) / "kb";
  if (!fs::exists(examples / "paper")) GTEST_SKIP() << "no examples at " << examples;
  const std::vector<std::tuple<std::string, std::string, std::string>> cases = {
      {"paper/after-castle.yaml", "castle1", "A"},   {"paper/after-block.yaml", "block1", "A"},
      {"paper/after-stick.yaml", "stick1", "E"},     {"corner/after.yaml", "cube1", "F"},
      {"channel/after-middle.yaml", "cube1", "D"},   {"channel/after-end.yaml", "cube2", "G"},
      {"plates/after.yaml", "cube1", "B"},           {"blind-hole/after.yaml", "stick1", "H"},
      {"stepped-holes/after-4.yaml", "stick4", "E"},
  };
  for (const auto& [file, object, relation] : cases) {
    const auto r =
        run_apo({"contacts", (examples / file).string(), "--object", object, "--json", "--kb", kb.string()});
    ASSERT_EQ(r.exit_code, 0) << file << ": " << r.err;
    EXPECT_EQ(json::parse(r.out)["relation"], relation) << file << " " << object;
  }
}

namespace {

// Issue 14: a byte that is not UTF-8 in a name reached the JSON output and made it exit 3. A world file
// is YAML, which is UTF-8 text: it is refused at the byte (exit 2, file:line:column), whatever the output.
TEST_F(ContactsCommand, ANameThatIsNotUtf8IsBadInputAtTheByte) {
  const std::string w = scratch_
                            .write("bad-name.yaml",
                                   "world: w\xff\nobjects:\n"
                                   "  - {name: slab, mesh: slab.obj, pose: {position: [0, 0, 0]}}\n"
                                   "  - {name: cube, mesh: cube.obj, pose: {position: [0.02, 0.01, 0]}}\n")
                            .string();
  const auto r = run_apo({"contacts", w, "--json"});
  EXPECT_EQ(r.exit_code, 2) << r.err;
  EXPECT_NE(r.err.find(w + ":1:9: byte \\xff is not UTF-8"), std::string::npos) << r.err;
  EXPECT_EQ(r.out, "");
  EXPECT_EQ(run_apo({"contacts", w}).exit_code, 2);
}

// --svg: the Gaussian sphere of each object, its contact-normal points the JSON's directions (one per
// contact group) at their projections under the view the SVG states.
TEST_F(ContactsCommand, SvgDrawsOnePointPerContactDirectionAtItsProjection) {
  const std::string w =
      world("stick-in-block.yaml",
            "  - {name: slab, mesh: slab.obj, pose: {position: [0, 0, 0], rpy: [0, 0, 0]}}\n"
            "  - {name: block, mesh: block.obj, pose: {position: [0, 0, 0], rpy: [0, 0, 0]}}\n"
            "  - {name: stick, mesh: stick.obj, pose: {position: [0.01, 0.01, 0], rpy: [0, 0, 0]}}\n");
  const std::string svg = file("stick.svg");
  const auto r = run_apo({"contacts", w, "--object", "stick", "--json", "--svg", svg});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const json j = json::parse(r.out);
  const auto root = apo::testing::parse_xml(apo::testing::read_text(svg));
  const auto spheres = root.with_class("gaussian-sphere");
  ASSERT_EQ(spheres.size(), 1u);
  EXPECT_EQ(spheres.front()->attribute("data-relation"), j["relation"].get<std::string>());
  const apo::testing::StatedSphereView view(*spheres.front());
  const auto points = spheres.front()->with_class("contact-normal");
  ASSERT_EQ(points.size(), j["directions"].size());
  ASSERT_GE(points.size(), 4u);  // four walls of the hole and the slab below
  for (std::size_t i = 0; i < points.size(); ++i) {
    const json& d = j["directions"][i];
    const Eigen::Vector2d p = view.project(Eigen::Vector3d(d[0], d[1], d[2]));
    EXPECT_NEAR(points[i]->number("cx"), p.x(), 0.006) << i;
    EXPECT_NEAR(points[i]->number("cy"), p.y(), 0.006) << i;
  }
  EXPECT_EQ(root.with_class("admissible").size(), 1u);
}

TEST_F(ContactsCommand, SvgOfEveryObjectHasOneSphereEach) {
  const std::string svg = file("all.svg");
  const auto r = run_apo({"contacts", cube_on_slab(0.0), "--svg", svg});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const auto root = apo::testing::parse_xml(apo::testing::read_text(svg));
  const auto spheres = root.with_class("gaussian-sphere");
  ASSERT_EQ(spheres.size(), 2u);
  for (const auto* s : spheres) {
    EXPECT_EQ(s->attribute("data-relation"), "A");
    EXPECT_EQ(s->with_class("contact-normal").size(), 1u);
  }
}

TEST_F(ContactsCommand, SvgToAFolderThatDoesNotExistExitsTwoPrintingAndWritingNothing) {
  const std::string svg = file("no-such-folder/s.svg");
  const auto r = run_apo({"contacts", cube_on_slab(0.0), "--object", "cube", "--svg", svg});
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("no-such-folder"), std::string::npos) << r.err;
  EXPECT_EQ(r.out, "");
  EXPECT_FALSE(fs::exists(file("no-such-folder")));
}

TEST_F(ContactsCommand, SvgOverTheWorldFileExitsTwoAndLeavesItAlone) {
  const std::string w = cube_on_slab(0.0);
  const std::string before = apo::testing::read_text(w);
  const auto entries = [&] { return std::distance(fs::directory_iterator(dir_), fs::directory_iterator()); };
  const auto files_before = entries();
  const auto r = run_apo({"contacts", w, "--object", "cube", "--svg", w});
  EXPECT_EQ(r.exit_code, 2) << r.err;
  EXPECT_EQ(apo::testing::read_text(w), before);
  EXPECT_EQ(entries(), files_before);  // no temporary left beside it
}

TEST_F(ContactsCommand, SvgOfAnInterpenetratingObjectIsNotWritten) {
  const std::string svg = file("deep.svg");
  const auto r = run_apo({"contacts", cube_on_slab(-0.004), "--object", "cube", "--svg", svg});
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_FALSE(fs::exists(svg));
  EXPECT_NE(r.err.find("no picture"), std::string::npos) << r.err;
}

}  // namespace
