// The HTML view of a world: the scene JSON it embeds (objects, the highlighted object's contacts by
// group, the camera), that it needs no network (three.js inlined with its licence), and in headless
// Chromium: no script error, a canvas that is not blank, and the highlighted object's colour at the pixel
// where its centre projects with the page's own camera (and not there when nothing is highlighted).
#include "engine/view/scene_html.hpp"

#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <cmath>
#include <nlohmann/json.hpp>
#include <regex>
#include <string>

#include "engine/geometry/angle.hpp"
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
  return apo::testing::world_object_of(
      name, solid,
      Eigen::Translation3d(at) * Eigen::AngleAxisd(apo::geometry::radians(20.0), Vector3d::UnitZ()));
}

// A 2 cm cube on a 6 x 6 x 1 cm slab (top at z = 0), off the slab's middle.
apo::world::World cube_on_slab() {
  apo::world::World w;
  w.name = "cube-on-slab";
  w.objects.push_back(object_of("slab", VoxelSolid{}.fill(0, 6, 0, 6, -1, 0), Vector3d(-0.03, -0.03, 0)));
  w.objects.push_back(object_of("cube", VoxelSolid{}.fill(0, 2, 0, 2, 0, 2), Vector3d(0.0, -0.01, 0)));
  return w;
}

json scene_json(const std::string& html) { return apo::testing::html_scene(html); }

std::string page(const std::string& highlighted) {
  apo::view::SceneOptions options;
  options.highlighted = highlighted;
  return apo::view::world_html(cube_on_slab(), options);
}

TEST(SceneHtml, EmbedsEveryObjectAndTheHighlightedObjectsContactsByGroup) {
  const json scene = scene_json(page("cube"));
  ASSERT_EQ(scene["objects"].size(), 2u);
  EXPECT_EQ(scene["objects"][0]["name"], "slab");
  EXPECT_FALSE(scene["objects"][0]["highlighted"]);
  EXPECT_TRUE(scene["objects"][1]["highlighted"]);
  EXPECT_EQ(scene["objects"][1]["colour"], apo::view::kHighlightColour);
  // The cube's bottom face on the slab: one contact, one coloured face, one arrow along +z.
  ASSERT_EQ(scene["contacts"].size(), 1u);
  EXPECT_EQ(scene["contacts"][0]["with"], "slab");
  EXPECT_EQ(scene["contacts"][0]["group"], 0);
  ASSERT_EQ(scene["objects"][1]["contact_faces"].size(), 1u);
  EXPECT_EQ(scene["objects"][1]["contact_faces"][0]["triangles"].size(), 24u);  // 2 x 2 squares, 8 triangles
  ASSERT_EQ(scene["arrows"].size(), 1u);
  EXPECT_NEAR(scene["arrows"][0]["direction"][2].get<double>(), 1.0, 1e-9);
  // Poses as column-major 4 x 4 matrices: the translation is the last column.
  const json& X = scene["objects"][1]["X_WB"];
  EXPECT_DOUBLE_EQ(X[12].get<double>(), 0.0);
  EXPECT_DOUBLE_EQ(X[13].get<double>(), -0.01);
  EXPECT_DOUBLE_EQ(X[15].get<double>(), 1.0);
}

TEST(SceneHtml, WithoutAHighlightNothingIsHighlightedAndThereAreNoContacts) {
  const json scene = scene_json(page(""));
  for (const json& o : scene["objects"]) EXPECT_FALSE(o["highlighted"]);
  EXPECT_TRUE(scene["contacts"].empty());
  EXPECT_TRUE(scene["arrows"].empty());
}

TEST(SceneHtml, IsSelfContainedWithThreeJsAndItsLicenceInline) {
  const std::string html = page("cube");
  // Nothing the browser would fetch: no script, style sheet, image or frame from elsewhere.
  EXPECT_FALSE(std::regex_search(html, std::regex("<(script|link|img|iframe)[^>]*(src|href)=")));
  EXPECT_NE(html.find("Upstream-Name: three.js"), std::string::npos);
  EXPECT_NE(html.find("License: Expat"), std::string::npos);
  EXPECT_NE(html.find("THREE.OrbitControls"), std::string::npos);
  EXPECT_NE(html.find("class=\"gaussian-sphere\""), std::string::npos);  // the sphere beside the scene
}

TEST(SceneHtml, ScriptTextInANameCannotCloseTheSceneElement) {
  apo::world::World w = cube_on_slab();
  w.objects[1].name = "</script><b>";
  apo::view::SceneOptions options;
  options.highlighted = w.objects[1].name;
  const std::string html = apo::view::world_html(w, options);
  EXPECT_EQ(scene_json(html)["objects"][1]["name"], "</script><b>");
}

bool orange(const apo::testing::Rgb& c) { return c.r > 120 && c.r > c.g + 30 && c.g > c.b + 30; }

TEST(SceneHtml, InTheBrowserTheHighlightedObjectIsOrangeWhereItsCentreProjects) {
  if (apo::testing::chromium_binary().empty()) GTEST_SKIP() << "no chromium installed (scripts/setup.sh)";
  const apo::testing::ScratchFolder scratch("scene-browser");
  const int width = 1000, height = 700;
  // The cube's centre: (1, 1, 1) cm in its body frame.
  const apo::world::World w = cube_on_slab();
  const Vector3d centre_W = w.objects[1].X_WB * Vector3d(0.01, 0.01, 0.01);
  for (const bool lit : {true, false}) {
    const std::string html = page(lit ? "cube" : "");
    const auto shot =
        apo::testing::screenshot(scratch.write(lit ? "lit.html" : "plain.html", html), width, height);
    const apo::testing::CanvasPixels pixels = apo::testing::canvas_pixels(shot);
    EXPECT_EQ(pixels.script_error, 0) << "the page had a script error";
    EXPECT_GT(pixels.drawn, 5000) << "the canvas is blank";
    const Eigen::Vector2d p = apo::testing::pixel_of(scene_json(html)["camera"], centre_W, width, height);
    ASSERT_LT(p.x(), width - 360);
    const auto colour = shot.at(static_cast<int>(p.x()), static_cast<int>(p.y()));
    EXPECT_EQ(orange(colour), lit) << "at " << p.transpose() << ": " << colour.r << " " << colour.g << " "
                                   << colour.b;
  }
}

}  // namespace
