#include "engine/demons/instantiation.hpp"

#include <gtest/gtest.h>

#include "engine/demons/finger_check.hpp"
#include "engine/demons/grasp.hpp"
#include "engine/demons/pose_value.hpp"
#include "engine/demons/task_environment.hpp"
#include "engine/geometry/polyhedron.hpp"
#include "tests/planning/plan_fixture.hpp"

namespace apo::demons {
namespace {

using planning::testing::Shipped;

// examples/slide-to-wall, observation 1: box1 (the 0.08 m block) rests on the table at (0.08, 0.03),
// yawed 15 degrees, and is slid along -x into wall1 (A to C):
//
//        wall1 |            box1 before
//              |[box1]  <------  [ / ]
//   ---------------------------------------- table
struct SlideToWall {
  planning::Demonstration demonstration = Shipped::get().example("slide-to-wall");
  world::World pre = demonstration.observations[0];
  world::World post = demonstration.observations[1];

  // Four 0.04 m cubes around box1 where it rests, 5 mm from its faces (not touching it: its relation
  // stays A), in both worlds: every finger of every grasp lands in one of them at the pick-up.
  void box_in() {
    const world::WorldObject cube = *demonstration.observations[2].find("cube2");
    const double x = 0.08, y = 0.03, off = 0.04 + 0.005 + 0.02;
    const Eigen::Vector2d at[] = {{x + off, y}, {x - off, y}, {x, y + off}, {x, y - off}};
    for (int i = 0; i < 4; ++i) {
      world::WorldObject post_i = cube;
      post_i.name = "post" + std::to_string(i + 1);
      post_i.X_WB = Eigen::Translation3d(at[i].x(), at[i].y(), 0) * Eigen::Isometry3d::Identity();
      pre.objects.push_back(post_i);
      post.objects.push_back(post_i);
    }
    // box1 square to the posts.
    pre.objects[static_cast<std::size_t>(pre.index_of("box1"))].X_WB =
        Eigen::Translation3d(x, y, 0) * Eigen::Isometry3d::Identity();
  }

  // A 0.1 m cube hung over box1 where it rests, its bottom 30 mm above box1's top (z = 0.07), in both
  // worlds: 5 mm above the fingers of a top grasp where they close (their tops at z = 0.065), so only
  // their way in from above runs into it.
  void cover() {
    world::WorldObject lid;
    lid.name = "lid";
    lid.polyhedron = geometry::load_polyhedron(std::string(APO_SOURCE_DIR) + "/models/cube.obj", 2.5);
    lid.X_WB = Eigen::Translation3d(0.08, 0.03, 0.07) * Eigen::Isometry3d::Identity();
    pre.objects.push_back(lid);
    post.objects.push_back(lid);
  }

  ObservedTask observe() const {
    const Shipped& s = Shipped::get();
    return observe_task(pre, post, &demonstration.warehouse, s.graph, s.parameters);
  }
};

// `observed` instantiated as `apo plan` does, in a working state of its own whose run environment is
// still `env` (a test reads slots, then clears it).
struct Instantiated {
  explicit Instantiated(const ObservedTask& observed)
      : state(Shipped::get().kb, Shipped::get().model.demons(), true) {
    env.task = &observed;
    env.parameters = &Shipped::get().parameters;
    made = instantiate_task(state, env);
  }
  frames::WorkingState state;
  TaskEnvironment env;
  InstantiationResult made;
};

TEST(Instantiation, PartThatStartsInContactIsPickedUpInPlace) {
  SlideToWall slide;
  const ObservedTask observed = slide.observe();
  ASSERT_EQ(observed.status, ObservedStatus::kFound) << observed.explanation;
  EXPECT_TRUE(observed.in_place);
  EXPECT_EQ(observed.before, geometry::Relation::A);
  EXPECT_EQ(observed.after, geometry::Relation::C);
}

// No A-to-S and no S-to-S: only the path's task, entering at the pre-world pose, with a grasp whose
// fingers are clear of the pre world there.
TEST(Instantiation, InPlaceTaskHasNoDetachNorTransportAndStartsAtThePrePose) {
  SlideToWall slide;
  const ObservedTask observed = slide.observe();
  ASSERT_EQ(observed.status, ObservedStatus::kFound) << observed.explanation;
  Shipped& s = Shipped::get();
  Instantiated in(observed);
  auto& [state, env, made] = in;
  ASSERT_TRUE(made.found) << made.no_answer;
  ASSERT_EQ(made.tasks.size(), 1u);
  EXPECT_EQ(state.frame(made.tasks[0]).name(), "A-to-C");
  EXPECT_EQ(made.tasks, env.assembly);
  const Eigen::Isometry3d X_WB_entry = pose_from_value(state.get(made.tasks[0], "entry-configuration"));
  const Eigen::Isometry3d X_WB_pre = slide.pre.find("box1")->X_WB;
  EXPECT_TRUE(X_WB_entry.isApprox(X_WB_pre, 1e-9));
  const Grasp grasp = grasp_from_value(state.get(made.tasks[0], "grasp"));
  state.set_environment({});
  const Gripper* gripper = s.parameters.gripper(grasp.gripper);
  ASSERT_NE(gripper, nullptr);
  EXPECT_FALSE(check_gripper(grasp, *gripper, X_WB_pre, obstacles_of(slide.pre, "box1")).collides)
      << grasp.name;
}

// Boxed in where it rests, box1 has no grasp free in place: a non-answer naming each candidate's reason.
TEST(Instantiation, PartBoxedInWhereItRestsHasNoGraspAndSaysWhy) {
  SlideToWall slide;
  slide.box_in();
  const ObservedTask observed = slide.observe();
  ASSERT_EQ(observed.status, ObservedStatus::kFound) << observed.explanation;
  ASSERT_TRUE(observed.in_place);
  Instantiated in(observed);
  auto& [state, env, made] = in;
  state.set_environment({});
  EXPECT_FALSE(made.found);
  EXPECT_NE(made.no_answer.find("no grasp of box1 is feasible"), std::string::npos) << made.no_answer;
  EXPECT_NE(made.no_answer.find("top-y: a finger collides with post"), std::string::npos) << made.no_answer;
  EXPECT_NE(made.no_answer.find("at the pick-up pose in place (pre world)"), std::string::npos)
      << made.no_answer;
}

// Covered from above, box1 is not taken from the top: the fingers fit where they close, but not on
// their way down; the side grasp, coming in along x under the cover, holds it.
TEST(Instantiation, GraspInPlaceMustBeFreeAlongItsApproach) {
  SlideToWall slide;
  slide.cover();
  const ObservedTask observed = slide.observe();
  ASSERT_EQ(observed.status, ObservedStatus::kFound) << observed.explanation;
  ASSERT_TRUE(observed.in_place);
  Instantiated in(observed);
  auto& [state, env, made] = in;
  state.set_environment({});
  ASSERT_TRUE(made.found) << made.no_answer;
  ASSERT_TRUE(env.grasp.has_value());
  EXPECT_EQ(env.grasp->grasp.name, "side-x");
  bool top_y_refused = false;
  for (const GraspEvaluation& e : env.grasp->evaluations) {
    if (e.grasp.name != "top-y") continue;
    EXPECT_FALSE(e.feasible);
    top_y_refused = e.why.find("a finger collides with lid on its approach to the pick-up in place, ") == 0;
    EXPECT_TRUE(top_y_refused) << e.why;
  }
  EXPECT_TRUE(top_y_refused);
}

// A part from the warehouse keeps the detach and transport.
TEST(Instantiation, PartFromTheWarehouseIsDetachedAndTransported) {
  SlideToWall slide;
  Shipped& s = Shipped::get();
  const ObservedTask observed =
      observe_task(slide.demonstration.observations[1], slide.demonstration.observations[2],
                   &slide.demonstration.warehouse, s.graph, s.parameters);
  ASSERT_EQ(observed.status, ObservedStatus::kFound) << observed.explanation;
  EXPECT_FALSE(observed.in_place);
  Instantiated in(observed);
  auto& [state, env, made] = in;
  state.set_environment({});
  ASSERT_TRUE(made.found) << made.no_answer;
  std::vector<std::string> models;
  for (frames::InstanceId id : made.tasks) models.push_back(state.frame(id).name());
  EXPECT_EQ(models, (std::vector<std::string>{"A-to-S", "S-to-S", "S-to-A"}));
}

}  // namespace
}  // namespace apo::demons
