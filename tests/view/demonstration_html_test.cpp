// The HTML page of a robot program on a timeline: the key frames it embeds (docs/pictures.md), and in
// headless Chromium the held part drawn orange where the timeline puts it: at its start pose at #t=0,
// half-way between its two key frames at #t=0.5 (interpolated by the page) and at its goal at #t=1.
#include "engine/view/demonstration_html.hpp"

#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <nlohmann/json.hpp>
#include <string>

#include "engine/view/scene_html.hpp"
#include "tests/support/chromium.hpp"
#include "tests/support/html_scene.hpp"
#include "tests/support/scratch_folder.hpp"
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
  task.keys = {{"start", X_start}, {"move", Eigen::Isometry3d(Eigen::Translation3d(0.03, -0.01, 0))}};
  return {task};
}

TEST(DemonstrationHtml, EmbedsEachTasksKeyFramesAndATimeline) {
  const std::string html = apo::view::demonstration_html(start_world(), slide_tasks(), "slide.yaml");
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
  const std::string html = apo::view::demonstration_html(start_world(), slide_tasks(), "slide.yaml");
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

}  // namespace
