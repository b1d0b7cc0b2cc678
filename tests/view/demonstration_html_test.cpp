// The HTML page of a robot program on a timeline: the key frames it embeds (docs/pictures.md), and in
// headless Chromium the held part drawn orange where the timeline puts it: at its start pose at #t=0,
// half-way between its two key frames at #t=0.5 (interpolated by the page) and at its goal at #t=1; the
// gripper drawn yellow where its fingers are while it holds the part, and the task's contacts in its post
// world: one Gaussian sphere per task with a point per contact group, the contact face's group colour
// where the face projects.
#include "engine/view/demonstration_html.hpp"

#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <nlohmann/json.hpp>
#include <set>
#include <string>

#include "engine/view/scene_html.hpp"
#include "tests/support/chromium.hpp"
#include "tests/support/html_scene.hpp"
#include "tests/support/scratch_folder.hpp"
#include "tests/support/svg_reader.hpp"
#include "tests/support/test_solids.hpp"
#include "tests/support/test_world.hpp"

namespace {

using apo::testing::VoxelSolid;
using Eigen::Vector3d;
using nlohmann::json;

apo::world::WorldObject object_of(const std::string& name, const VoxelSolid& solid, const Vector3d& at) {
  return apo::testing::world_object_of(name, solid, Eigen::Isometry3d(Eigen::Translation3d(at)));
}

// A 12 x 4 cm slab (top at z = 0) and a 2 cm cube on its left end.
apo::world::World start_world() {
  apo::world::World w;
  w.name = "slide";
  w.objects.push_back(object_of("slab", VoxelSolid{}.fill(0, 12, 0, 4, -1, 0), Vector3d(-0.06, -0.02, 0)));
  w.objects.push_back(object_of("cube", VoxelSolid{}.fill(0, 2, 0, 2, 0, 2), Vector3d(-0.05, -0.01, 0)));
  return w;
}

// The cube lifted 2 cm (a via pose) and set down on the slab's right end.
std::vector<apo::view::TimelineTask> slide_tasks() {
  apo::view::TimelineTask task;
  task.instance = "S-to-S#1";
  task.task_model = "S-to-S";
  task.transition = "S -> S";
  task.object = "cube";
  const Eigen::Isometry3d X_start(Eigen::Translation3d(-0.05, -0.01, 0));
  task.keys = {{"start", X_start, false, std::nullopt},
               {"move", Eigen::Isometry3d(Eigen::Translation3d(0.03, -0.01, 0)), false, std::nullopt}};
  return {task};
}

TEST(DemonstrationHtml, EmbedsEachTasksKeyFramesAndATimeline) {
  const std::string html = apo::view::demonstration_html(start_world(), slide_tasks(), {}, {}, "slide.yaml");
  const json scene = apo::testing::html_scene(html);
  ASSERT_EQ(scene["timeline"]["tasks"].size(), 1u);
  const json& task = scene["timeline"]["tasks"][0];
  EXPECT_EQ(task["instance"], "S-to-S#1");
  EXPECT_EQ(task["transition"], "S -> S");
  EXPECT_EQ(task["object"], "cube");
  ASSERT_EQ(task["keys"].size(), 2u);
  EXPECT_EQ(task["keys"][1]["command"], "move");
  EXPECT_NEAR(apo::testing::pose_of_matrix(task["keys"][1]["X_WB"]).translation().x(), 0.03, 1e-12);
  EXPECT_EQ(scene["highlight_colour"], apo::view::kHighlightColour);
  EXPECT_NE(html.find("<input id=\"timeline\" type=\"range\""), std::string::npos);
  EXPECT_NE(html.find("id=\"play\""), std::string::npos);
}

bool orange(const apo::testing::Rgb& c) { return c.r > 120 && c.r > c.g + 30 && c.g > c.b + 30; }

TEST(DemonstrationHtml, InTheBrowserTheHeldPartIsWhereTheTimelinePutsIt) {
  if (apo::testing::chromium_binary().empty()) GTEST_SKIP() << "no chromium installed (scripts/setup.sh)";
  const apo::testing::ScratchFolder scratch("demonstration-html");
  const std::string html = apo::view::demonstration_html(start_world(), slide_tasks(), {}, {}, "slide.yaml");
  const auto page = scratch.write("slide.html", html);
  const json scene = apo::testing::html_scene(html);
  const int width = 1400, height = 700;  // wide: the slab's ends clear of the panel
  // The cube's centre, (1, 1, 1) cm in its body frame, at x = -4, 0 and +4 cm.
  for (const auto& [fragment, x] :
       {std::pair<std::string, double>{"#t=0", -0.04}, {"#t=0.5", 0.0}, {"#t=1", 0.04}}) {
    const auto shot = apo::testing::screenshot(page.string() + fragment, width, height);
    const Eigen::Vector2d p = apo::testing::pixel_of(scene["camera"], Vector3d(x, 0, 0.01), width, height);
    ASSERT_LT(p.x(), width - 360);
    int around = 0, magenta = 0;
    for (int dv = -2; dv <= 2; ++dv)
      for (int du = -2; du <= 2; ++du)
        around += orange(shot.at(static_cast<int>(p.x()) + du, static_cast<int>(p.y()) + dv));
    for (int v = 0; v < height; ++v)
      for (int u = 0; u < width - 360; ++u)
        magenta += shot.at(u, v).near(apo::testing::rgb_of("#ff00ff"), 10);
    EXPECT_EQ(magenta, 0) << fragment << ": the page had a script error";
    EXPECT_GE(around, 13) << fragment << " at " << p.transpose();
  }
}

// The cube of slide_tasks() set down against a 1 cm high wall at the slab's right end: in the post world
// it rests on the slab (contact direction +z) and touches the wall with its +x face (-x): two groups.
apo::world::World wall_world(const Vector3d& cube_at) {
  apo::world::World w;
  w.name = "wall";
  w.objects.push_back(object_of("slab", VoxelSolid{}.fill(0, 12, 0, 4, -1, 0), Vector3d(-0.06, -0.02, 0)));
  w.objects.push_back(object_of("wall", VoxelSolid{}.fill(0, 1, 0, 4, 0, 1), Vector3d(0.05, -0.02, 0)));
  w.objects.push_back(object_of("cube", VoxelSolid{}.fill(0, 2, 0, 2, 0, 2), cube_at));
  return w;
}

const Vector3d kCubeStart(-0.05, -0.01, 0), kCubeGoal(0.03, -0.01, 0), kCubeLifted(-0.01, -0.01, 0.03);

// A parallel-jaw grasp from above at the cube's centre, closing along y, 2 cm wide.
apo::view::TimelineGripper top_grasp() {
  apo::view::TimelineGripper g;
  g.name = "standard-jaw";
  g.grasp = "top-y";
  g.X_BG = Eigen::Isometry3d::Identity();
  g.X_BG.linear().col(0) = Vector3d::UnitY();   // closing
  g.X_BG.linear().col(1) = Vector3d::UnitX();   // approach x closing
  g.X_BG.linear().col(2) = -Vector3d::UnitZ();  // approach
  g.X_BG.translation() = Vector3d(0.01, 0.01, 0.01);
  g.width = 0.02;
  g.max_opening = 0.06;
  return g;
}

// Grasped where it waits, lifted to a via pose, set down against the wall, released.
std::vector<apo::view::TimelineTask> wall_tasks() {
  apo::view::TimelineTask task;
  task.instance = "A-to-C#1";
  task.task_model = "A-to-C";
  task.transition = "A -> C";
  task.object = "cube";
  task.observation = 1;
  task.gripper = top_grasp();
  const auto key = [&](const char* command, const Vector3d& at, bool held) {
    const Eigen::Isometry3d X_WB{Eigen::Translation3d(at)};
    return apo::view::KeyPose{command, X_WB, held, X_WB * task.gripper->X_BG};
  };
  task.keys = {key("start", kCubeStart, false), key("grasp", kCubeStart, true),
               key("move via", kCubeLifted, true), key("move", kCubeGoal, true),
               key("release", kCubeGoal, false)};
  return {task};
}

std::string wall_page() {
  return apo::view::demonstration_html(wall_world(kCubeStart), wall_tasks(),
                                       {wall_world(kCubeStart), wall_world(kCubeGoal)}, {}, "wall.yaml");
}

TEST(DemonstrationHtml, EmbedsEachTasksGripperAndItsContactsInThePostWorldWithOneSpherePerTask) {
  const std::string html = wall_page();
  const json task = apo::testing::html_scene(html)["timeline"]["tasks"][0];
  EXPECT_EQ(task["gripper"]["kind"], "parallel-jaw");
  EXPECT_DOUBLE_EQ(task["gripper"]["width"].get<double>(), 0.02);
  EXPECT_FALSE(task["keys"][0]["held"]);
  EXPECT_TRUE(task["keys"][2]["held"]);
  ASSERT_TRUE(task["keys"][2].contains("X_WG"));
  // The contacts of the cube where the post world has it: on the slab and against the wall.
  ASSERT_FALSE(task["contacts"].is_null());
  EXPECT_EQ(task["contacts"]["groups"], 2);
  std::set<std::string> with;
  for (const json& c : task["contacts"]["contacts"]) with.insert(c["with"]);
  EXPECT_EQ(with, (std::set<std::string>{"slab", "wall"}));
  // The Gaussian sphere of the task beside the scene: a point per contact group.
  const std::size_t from = html.find("<div class=\"task-contacts\" data-task=\"0\"");
  ASSERT_NE(from, std::string::npos);
  const std::size_t open = html.find("<svg", from), close = html.find("</svg>", from);
  ASSERT_NE(close, std::string::npos);
  const auto svg = apo::testing::parse_xml(html.substr(open, close + 6 - open));
  EXPECT_EQ(svg.with_class("contact-normal").size(), 2u);
}

TEST(DemonstrationHtml, ATaskWhosePostWorldIsNotGivenHasNoContactsAndNoSphere) {
  const std::string html = apo::view::demonstration_html(wall_world(kCubeStart), wall_tasks(),
                                                         {wall_world(kCubeStart)}, {}, "wall.yaml");
  EXPECT_TRUE(apo::testing::html_scene(html)["timeline"]["tasks"][0]["contacts"].is_null());
  EXPECT_EQ(html.find("class=\"task-contacts\""), std::string::npos);
}

bool yellow(const apo::testing::Rgb& c) {
  return c.r > 100 && c.g > 100 && std::abs(c.r - c.g) < 30 && c.b < 70;
}

TEST(DemonstrationHtml, InTheBrowserTheGripperHoldsThePartAndTheContactFaceHasItsGroupsColour) {
  if (apo::testing::chromium_binary().empty()) GTEST_SKIP() << "no chromium installed (scripts/setup.sh)";
  const apo::testing::ScratchFolder scratch("demonstration-html");
  const std::string html = wall_page();
  const auto page = scratch.write("wall.html", html);
  const json scene = apo::testing::html_scene(html);
  const int width = 1400, height = 700;
  const auto count_near = [](const apo::testing::Screenshot& shot, const Eigen::Vector2d& p, int half,
                             const auto& is) {
    int n = 0;
    for (int dv = -half; dv <= half; ++dv)
      for (int du = -half; du <= half; ++du)
        n += is(shot.at(static_cast<int>(p.x()) + du, static_cast<int>(p.y()) + dv));
    return n;
  };
  // #t=0.5: the via key (the third of five), held. The -y finger (towards the viewer) lies 1.5 cm from
  // the grasp point along -closing, its middle 2.5 cm back from it along the approach: above the cube.
  {
    const auto shot = apo::testing::screenshot(page.string() + "#t=0.5", width, height);
    const Eigen::Isometry3d X_WG = Eigen::Isometry3d(Eigen::Translation3d(kCubeLifted)) * top_grasp().X_BG;
    const Vector3d finger_W = X_WG * Vector3d(-(0.5 * 0.02 + 0.5 * 0.01), 0, -0.025);
    const Eigen::Vector2d p = apo::testing::pixel_of(scene["camera"], finger_W, width, height);
    ASSERT_LT(p.x(), width - 360);
    EXPECT_GE(count_near(shot, p, 2, yellow), 13) << "no gripper at " << p.transpose();
    // Not where the gripper is not: at the cube's start (it left it).
    const Eigen::Vector2d away =
        apo::testing::pixel_of(scene["camera"], kCubeStart + Vector3d(0.01, -0.005, 0.035), width, height);
    EXPECT_EQ(count_near(shot, away, 2, yellow), 0);
  }
  // #t=1: released against the wall. The +x face (towards the viewer) in its group's colour above the
  // wall's top (1 cm): the contact centroid's part the wall does not hide.
  {
    const auto shot = apo::testing::screenshot(page.string() + "#t=1", width, height);
    const json& contacts = scene["timeline"]["tasks"][0]["contacts"];
    std::string colour;
    for (const json& c : contacts["contacts"])
      if (c["with"] == "wall")
        for (const json& f : contacts["faces"])
          if (f["group"] == c["group"]) colour = f["colour"];
    ASSERT_FALSE(colour.empty());
    const auto rgb = apo::testing::rgb_of(colour);
    const Vector3d face_W = kCubeGoal + Vector3d(0.02, 0.01, 0.015);
    const Eigen::Vector2d p = apo::testing::pixel_of(scene["camera"], face_W, width, height);
    EXPECT_GE(count_near(shot, p, 2, [&](const apo::testing::Rgb& c) { return c.near(rgb, 20); }), 13)
        << "no " << colour << " at " << p.transpose();
  }
}

}  // namespace
