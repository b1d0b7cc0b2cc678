// Suction grasps: one candidate per planar face whose area and inscribed circle take the cup, the cup at
// the circle's centre approaching along the inward normal; and, planned, a cup that collides is refused
// and the sentence of no feasible grasp gives each gripper's reasons.
#include "engine/demons/suction.hpp"

#include <gtest/gtest.h>

#include "engine/demons/task_environment.hpp"
#include "tests/planning/plan_fixture.hpp"

namespace apo::demons {
namespace {

using planning::testing::Shipped;

Gripper cup(double radius, double min_area = 0.0009) {
  Gripper g;
  g.name = "cup";
  g.kind = recognition::GripperKind::kSuction;
  g.cup.radius = radius;
  g.cup.min_area = min_area;
  return g;
}

std::shared_ptr<const geometry::Polyhedron> model(const std::string& name) {
  return geometry::load_polyhedron(std::string(APO_SOURCE_DIR) + "/models/" + name + ".obj");
}

// The 0.04 m cube (origin at the centre of its bottom face): every face holds a 15 mm cup at its centre.
TEST(Suction, EveryFaceOfTheCubeHoldsTheCupAtItsCentreApproachingAlongTheInwardNormal) {
  const SuctionCandidates c = suction_grasps(*model("cube"), cup(0.015));
  ASSERT_EQ(c.grasps.size(), 6u);
  EXPECT_TRUE(c.why_none.empty());
  for (std::size_t k = 0; k < c.grasps.size(); ++k) {
    const Grasp& g = c.grasps[k];
    EXPECT_EQ(g.name, "suction-face-" + std::to_string(k));
    EXPECT_EQ(g.gripper, "cup");
    EXPECT_EQ(g.kind, recognition::GripperKind::kSuction);
    // Independently: a face centre of the cube is 0.02 m from its centre (0, 0, 0.02) along one axis,
    // and the approach points from there back to the centre.
    const Eigen::Vector3d from_centre = g.p_BG - Eigen::Vector3d(0, 0, 0.02);
    EXPECT_NEAR(from_centre.norm(), 0.02, 1e-6) << g.name;
    EXPECT_TRUE(g.approach_B.isApprox(-from_centre.normalized(), 1e-6)) << g.name;
    EXPECT_NEAR(g.approach_B.dot(g.closing_B), 0.0, 1e-9) << g.name;
    // The grasp frame is a rotation with z along the approach.
    EXPECT_TRUE(g.X_BG().linear().col(2).isApprox(g.approach_B, 1e-9));
  }
}

TEST(Suction, ACupLargerThanEveryFaceOrAnAreaAboveEveryFaceGivesNoCandidateAndSaysWhy) {
  const SuctionCandidates wide = suction_grasps(*model("cube"), cup(0.021));
  EXPECT_TRUE(wide.grasps.empty());
  EXPECT_NE(wide.why_none.find("no face holds the cup of cup (radius 21.0 mm"), std::string::npos)
      << wide.why_none;
  EXPECT_NE(wide.why_none.find("a radius of 20.0 mm"), std::string::npos) << wide.why_none;
  const SuctionCandidates small = suction_grasps(*model("cube"), cup(0.01, 0.002));
  EXPECT_TRUE(small.grasps.empty());
  EXPECT_NE(small.why_none.find("a face of at least 0.002 m^2; the largest face has 0.0016 m^2"),
            std::string::npos)
      << small.why_none;
}

// The corner fixture: the floor's free top (0.18 m square at z = 0.02) takes the cup at its centre; the
// L-shaped wall tops, 0.02 m wide, take no 15 mm cup however long they are.
TEST(Suction, TheCupGoesWhereTheInscribedCircleIsNotWhereTheFaceIsLargest) {
  const SuctionCandidates c = suction_grasps(*model("corner"), cup(0.015));
  bool floor = false;
  for (const Grasp& g : c.grasps) {
    EXPECT_GT(std::abs(g.p_BG.z() - 0.04), 1e-6) << g.name << " is on a wall top";
    if (g.approach_B.isApprox(-Eigen::Vector3d::UnitZ(), 1e-9) && std::abs(g.p_BG.z() - 0.02) < 1e-9) {
      floor = true;
      EXPECT_NEAR(g.p_BG.x(), 0.11, 1e-4);
      EXPECT_NEAR(g.p_BG.y(), 0.11, 1e-4);
    }
  }
  EXPECT_TRUE(floor);
}

// The observed task of examples/corner-suction, optionally with `extra` standing on the work table in
// both observations.
struct CornerTask {
  planning::Demonstration demonstration = Shipped::get().example("corner-suction");
  ObservedTask observed;
  explicit CornerTask(const std::optional<world::WorldObject>& extra = std::nullopt) {
    if (extra) {
      for (world::World& w : demonstration.observations) w.objects.push_back(*extra);
    }
    observed = observe_task(demonstration.observations[0], demonstration.observations[1],
                            &demonstration.warehouse, Shipped::get().graph, Shipped::get().parameters);
  }
  GraspChoice choose(const PlanningParameters& parameters) const {
    const GripperCandidates all =
        gripper_candidates(observed.object(), {"standard-jaw", "standard-suction"}, parameters);
    return choose_grasp(observed, all.grasps, Eigen::Vector3d::UnitX(), parameters, all.without);
  }
};

const GraspEvaluation& evaluation(const GraspChoice& c, const std::string& name) {
  for (const GraspEvaluation& e : c.evaluations) {
    if (e.grasp.name == name) return e;
  }
  throw std::runtime_error("no candidate " + name);
}

TEST(Suction, InTheTallCornerEveryJawGraspCollidesAndTheCupOnTheFreeSideHolds) {
  const CornerTask t;
  ASSERT_EQ(t.observed.status, ObservedStatus::kFound) << t.observed.explanation;
  const GraspChoice c = t.choose(Shipped::get().parameters);
  ASSERT_TRUE(c.found) << c.explanation;
  for (const char* jaw : {"top-x", "top-y", "side-x"}) {
    EXPECT_FALSE(evaluation(c, jaw).feasible);
    EXPECT_NE(evaluation(c, jaw).why.find("a finger collides with corner1"), std::string::npos);
  }
  EXPECT_EQ(c.grasp.gripper, "standard-suction");
  // The cup on the +x face (approach -x), pushing the cube into the corner.
  EXPECT_TRUE(c.grasp.approach_B.isApprox(-Eigen::Vector3d::UnitX(), 1e-9)) << c.grasp.name;
}

TEST(Suction, ACupThatCollidesIsRefusedAndAnotherFaceIsTaken) {
  // A second cube 1 cm beyond cube1's +x face: the 61 mm of lip and stem there reach into it.
  world::WorldObject block = *Shipped::get().example("corner-suction").observations[1].find("cube1");
  block.name = "cube2";
  block.X_WB = Eigen::Translation3d(0.05, 0, 0) * block.X_WB;
  const CornerTask t(block);
  ASSERT_EQ(t.observed.status, ObservedStatus::kFound) << t.observed.explanation;
  const GraspChoice c = t.choose(Shipped::get().parameters);
  ASSERT_TRUE(c.found) << c.explanation;
  bool refused = false;
  for (const GraspEvaluation& e : c.evaluations) {
    if (e.grasp.approach_B.isApprox(-Eigen::Vector3d::UnitX(), 1e-9) &&
        e.grasp.gripper == "standard-suction") {
      EXPECT_FALSE(e.feasible);
      EXPECT_EQ(e.why, "the suction cup collides with cube2 at the goal of S-to-A");
      refused = true;
    }
  }
  EXPECT_TRUE(refused);
  EXPECT_EQ(c.grasp.gripper, "standard-suction");
  EXPECT_FALSE(c.grasp.approach_B.isApprox(-Eigen::Vector3d::UnitX(), 1e-9));
}

TEST(Suction, NoFeasibleGraspOfAnyGripperListsEachGrippersReasons) {
  const CornerTask t;
  PlanningParameters parameters = Shipped::get().parameters;
  for (Gripper& g : parameters.grippers) {
    if (g.name == "standard-suction") g.cup.radius = 0.025;  // Larger than every face of the cube.
  }
  const GraspChoice c = t.choose(parameters);
  EXPECT_FALSE(c.found);
  EXPECT_EQ(
      c.explanation.rfind("no grasp of cube1 is feasible: with standard-jaw (3 candidate(s); top-x: a finger "
                          "collides with corner1 at the goal of S-to-A;",
                          0),
      0u)
      << c.explanation;
  EXPECT_NE(c.explanation.find(
                "; with standard-suction (no face holds the cup of standard-suction (radius 25.0 mm"),
            std::string::npos)
      << c.explanation;
}

}  // namespace
}  // namespace apo::demons
