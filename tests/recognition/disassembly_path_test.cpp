#include "engine/recognition/disassembly_path.hpp"

#include <gtest/gtest.h>

#include <map>
#include <memory>
#include <random>
#include <string>
#include <vector>

#include "engine/frames/knowledge_base.hpp"
#include "engine/geometry/polyhedron.hpp"

namespace apo::recognition {
namespace {

using geometry::Relation;

const ProcedureGraph& graph() {
  static const frames::KnowledgeBase kb = frames::KnowledgeBase::load(APO_SOURCE_DIR "/kb");
  static const ProcedureGraph g = ProcedureGraph::from_knowledge_base(kb);
  return g;
}

std::shared_ptr<const geometry::Polyhedron> model(const std::string& name) {
  static std::map<std::string, std::shared_ptr<const geometry::Polyhedron>> cache;
  auto& slot = cache[name];
  if (!slot) slot = geometry::load_polyhedron(APO_SOURCE_DIR "/models/" + name + ".obj");
  return slot;
}

Eigen::Isometry3d at(double x, double y, double z) {
  return Eigen::Isometry3d(Eigen::Translation3d(x, y, z));
}

// A scene: the manipulated object and its environment, each a model placed in W.
struct Scene {
  std::string manipulated_model;
  Eigen::Isometry3d X_WB;
  std::vector<std::pair<std::string, Eigen::Isometry3d>> environment;
};

DisassemblyPath run(const Scene& scene, const Eigen::Isometry3d& X_motion = Eigen::Isometry3d::Identity()) {
  std::vector<geometry::PlacedPolyhedron> environment;
  std::vector<std::string> names;
  for (const auto& [name, X_WE] : scene.environment) {
    environment.push_back({model(name).get(), X_motion * X_WE});
    names.push_back(name);
  }
  const geometry::PlacedPolyhedron manipulated{model(scene.manipulated_model).get(), X_motion * scene.X_WB};
  return find_disassembly_path(manipulated, environment, names, graph());
}

std::string spelled(const DisassemblyPath& path) {
  std::string text;
  for (const TaskArc* arc : path.arcs) text += (text.empty() ? "" : " ") + arc->task_model;
  return text;
}

std::string notes(const DisassemblyPath& path) {
  std::string text = path.explanation + "\n";
  for (const std::string& note : path.notes) text += note + "\n";
  return text;
}

// The scenes of examples/: the observed configurations and the paths the geometry shows.
//
//    paper stick:        stepped hole (one tall wall):   channel end:
//       |s|                 |#|s                          |  s  |   (walls lower than s)
//     __|s|__               |#|s|_                        |__s__|
//    |blk|blk|            |_|_|s|_|                         end wall at -y
//    |__castle__|             s  (through hole)
const std::vector<std::pair<std::string, Scene>>& scenes() {
  static const std::vector<std::pair<std::string, Scene>> all = {
      {"S-to-A", {"castle", at(0.1, 0.05, 0), {{"table", at(0, 0, 0)}}}},
      {"S-to-E",
       {"stick",
        at(0.1, 0.05, 0.07),
        {{"table", at(0, 0, 0)}, {"castle", at(0.1, 0.05, 0)}, {"block", at(0.1, 0.05, 0.06)}}}},
      {"S-to-A A-to-C C-to-F",
       {"cube", at(-0.06, -0.06, 0.02), {{"table", at(0, 0, 0)}, {"corner", at(-0.1, -0.1, 0)}}}},
      {"S-to-B B-to-D", {"cube", at(0, 0.02, 0.02), {{"table", at(0, 0, 0)}, {"channel", at(0, -0.1, 0)}}}},
      {"S-to-B B-to-D D-to-G",
       {"cube", at(0, -0.06, 0.02), {{"table", at(0, 0, 0)}, {"channel", at(0, -0.1, 0)}}}},
      {"S-to-A A-to-B",
       {"cube",
        at(0, 0, 0.03),
        {{"table", at(0, 0, 0)}, {"plate-tall", at(-0.03, 0, 0)}, {"plate-short", at(0.03, 0, 0)}}}},
      {"S-to-E E-to-H", {"stick", at(0, 0, 0.01), {{"table", at(0, 0, 0)}, {"socket", at(0, 0, 0)}}}},
      {"S-to-A A-to-E", {"stick", at(0, 0, 0.01), {{"table", at(0, 0, 0)}, {"hole-wall-1", at(0, 0, 0)}}}},
      {"S-to-B B-to-E",
       {"stick", at(0, 0, 0.01), {{"table", at(0, 0, 0)}, {"hole-walls-opposite", at(0, 0, 0)}}}},
      {"S-to-A A-to-C C-to-E",
       {"stick", at(0, 0, 0.01), {{"table", at(0, 0, 0)}, {"hole-walls-adjacent", at(0, 0, 0)}}}},
      {"S-to-B B-to-D D-to-E",
       {"stick", at(0, 0, 0.01), {{"table", at(0, 0, 0)}, {"hole-walls-3", at(0, 0, 0)}}}},
  };
  return all;
}

class ExampleScenes : public ::testing::TestWithParam<std::size_t> {};

TEST_P(ExampleScenes, TheSweepPicksThePathTheGeometryShows) {
  const auto& [expected, scene] = scenes()[GetParam()];
  const DisassemblyPath path = run(scene);
  ASSERT_EQ(path.status, DisassemblyStatus::kFound) << notes(path);
  EXPECT_EQ(spelled(path), expected) << notes(path);
}

TEST_P(ExampleScenes, StagesAreFreeTranslationsAndHoldTheirRelations) {
  const auto& [expected, scene] = scenes()[GetParam()];
  const DisassemblyPath path = run(scene);
  ASSERT_EQ(path.status, DisassemblyStatus::kFound) << notes(path);
  ASSERT_EQ(path.stages.size(), path.arcs.size() + 1);
  EXPECT_TRUE(path.stages.front().X_WB.isApprox(scene.X_WB));
  EXPECT_EQ(path.stages.back().relation, Relation::S);
  for (std::size_t i = 0; i + 1 < path.stages.size(); ++i) {
    const DisassemblyStage& stage = path.stages[i];
    const DisassemblyStage& next = path.stages[i + 1];
    // The next configuration is this one moved by `distance` along the unit d_W, orientation kept.
    EXPECT_NEAR(stage.d_W.norm(), 1.0, 1e-12);
    EXPECT_GT(stage.distance, 0.0);
    EXPECT_TRUE(next.X_WB.rotation().isApprox(stage.X_WB.rotation()));
    EXPECT_TRUE(
        next.X_WB.translation().isApprox(stage.X_WB.translation() + stage.d_W * stage.distance, 1e-12));
    // The motion is admissible for the contacts it leaves: no contact normal points against it.
    for (const auto& pair : stage.contacts) EXPECT_GE(pair.n_W.dot(stage.d_W), -1e-6);
    // The arc joins the two relations, and the DOF triple of each sums to three.
    const TaskArc* arc = path.arcs[path.arcs.size() - 1 - i];
    EXPECT_EQ(arc->start, next.relation);
    EXPECT_EQ(arc->end, stage.relation);
    const geometry::Dof dof = geometry::relation_dof(stage.relation);
    EXPECT_EQ(dof.maintaining + dof.detaching + dof.constraining, 3);
  }
}

// The path does not depend on where the scene stands: seeded random rigid motions of the whole scene.
TEST_P(ExampleScenes, APathIsUnchangedByARigidMotionOfTheScene) {
  const auto& [expected, scene] = scenes()[GetParam()];
  std::mt19937 random(static_cast<unsigned>(7 + GetParam()));
  std::uniform_real_distribution<double> offset(-1.0, 1.0), angle(-3.14159, 3.14159);
  for (int trial = 0; trial < 2; ++trial) {
    Eigen::Vector3d axis(offset(random), offset(random), offset(random));
    const Eigen::Isometry3d X_motion = Eigen::Translation3d(offset(random), offset(random), offset(random)) *
                                       Eigen::AngleAxisd(angle(random), axis.normalized());
    const DisassemblyPath path = run(scene, X_motion);
    ASSERT_EQ(path.status, DisassemblyStatus::kFound) << notes(path);
    EXPECT_EQ(spelled(path), expected) << notes(path);
  }
}

INSTANTIATE_TEST_SUITE_P(Examples, ExampleScenes, ::testing::Range<std::size_t>(0, 11));

TEST(DisassemblyPath, StickInThePapersBlockLeavesUpwardsBecauseTheCastleIsBelow) {
  const DisassemblyPath path = run(scenes()[1].second);
  ASSERT_EQ(path.status, DisassemblyStatus::kFound) << notes(path);
  EXPECT_TRUE(path.stages.front().d_W.isApprox(Eigen::Vector3d::UnitZ(), 1e-9));
  // The four walls end at the block's top, 0.03 m above the stick's bottom: one event, then clearance.
  EXPECT_NEAR(path.stages.front().distance, 0.03 + 0.002, 1e-9);
}

TEST(DisassemblyPath, AnObjectInFreeSpaceHasNoTaskModel) {
  const Scene floating{"cube", at(0, 0, 0.2), {{"table", at(0, 0, 0)}}};
  const DisassemblyPath path = run(floating);
  // S is the start already: an empty path.
  EXPECT_EQ(path.status, DisassemblyStatus::kFound);
  EXPECT_TRUE(path.arcs.empty());
}

TEST(DisassemblyPath, InterpenetrationIsReported) {
  const Scene sunk{"cube", at(0, 0, -0.01), {{"table", at(0, 0, 0)}}};
  const DisassemblyPath path = run(sunk);
  EXPECT_EQ(path.status, DisassemblyStatus::kInterpenetrating);
  EXPECT_NE(path.explanation.find("table"), std::string::npos) << path.explanation;
}

// A second socket upside down over the stick in a blind hole:
//      ____
//     |_  _|  upper socket (hole opening down)
//       |s|
//      _|s|_
//     |_____| lower socket
Scene wedged_stick(double upper_socket_z) {
  Eigen::Isometry3d X_upper = at(0, 0, upper_socket_z);
  X_upper.rotate(Eigen::AngleAxisd(3.14159265358979323846, Eigen::Vector3d::UnitX()));
  return Scene{"stick", at(0, 0, 0.01), {{"socket", at(0, 0, 0)}, {"socket", X_upper}}};
}

TEST(DisassemblyPath, AStickLockedBetweenTwoHoleBottomsIsIWithNoTaskModel) {
  // The upper hole's bottom touches the stick's top: both bottoms and eight walls, relation I.
  const DisassemblyPath path = run(wedged_stick(0.10));
  EXPECT_EQ(path.status, DisassemblyStatus::kNoTaskModel) << notes(path);
  ASSERT_FALSE(path.stages.empty());
  EXPECT_EQ(path.stages.back().relation, Relation::I);
}

TEST(DisassemblyPath, AStickWithNoFreeWayOutHasNoMotion) {
  // The upper hole's bottom 1 mm above the stick: H, but leaving the lower bottom runs into the upper one.
  const DisassemblyPath path = run(wedged_stick(0.101));
  EXPECT_EQ(path.status, DisassemblyStatus::kNoMotion) << notes(path);
  ASSERT_FALSE(path.stages.empty());
  EXPECT_EQ(path.stages.back().relation, Relation::H);
}

}  // namespace
}  // namespace apo::recognition
