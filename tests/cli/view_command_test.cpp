// `apo view` end to end: the page of an example world with one object highlighted, its binary glTF read
// back by assimp, the paper demonstration's page with its program on a timeline (in headless Chromium at
// the timeline's start and end), and the exit status 2 with nothing written for an unknown object, a
// program that does not belong to the demonstration, a path that cannot be written and the world file
// itself.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <map>
#include <nlohmann/json.hpp>
#include <set>
#include <string>

#include "engine/geometry/angle.hpp"
#include "engine/geometry/mesh.hpp"
#include "tests/cli/run_apo.hpp"
#include "tests/support/chromium.hpp"
#include "tests/support/glb_reader.hpp"
#include "tests/support/html_scene.hpp"
#include "tests/support/scratch_folder.hpp"

namespace {

namespace fs = std::filesystem;
using apo::testing::read_text;
using apo::testing::run_apo;
using nlohmann::json;

const std::string kCorner = APO_SOURCE_DIR "/examples/corner/after.yaml";

json scene_json(const std::string& html) { return apo::testing::html_scene(html); }

TEST(ViewCommand, WritesThePageOfAWorldWithTheObjectsContacts) {
  const apo::testing::ScratchFolder scratch("view-command");
  const fs::path out = scratch / "corner.html";
  const auto r = run_apo({"view", kCorner, "--object", "cube1", "--out", out.string()});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_EQ(r.out, "");
  const std::string html = read_text(out);
  const json scene = scene_json(html);
  ASSERT_EQ(scene["objects"].size(), 3u);  // table, corner1, cube1
  EXPECT_TRUE(scene["objects"][2]["highlighted"]);
  // As `apo contacts` finds them: cube1 sits in the corner on three faces, three contact groups.
  const json contacts = json::parse(run_apo({"contacts", kCorner, "--object", "cube1", "--json"}).out);
  ASSERT_EQ(scene["contacts"].size(), contacts["contacts"].size());
  for (std::size_t i = 0; i < contacts["contacts"].size(); ++i)
    EXPECT_EQ(scene["contacts"][i]["with"], contacts["contacts"][i]["with"]) << i;
  EXPECT_LT(html.size(), 3u << 20);  // under 3 MB
}

// The pose a world file writes as position and rpy (degrees about fixed x, y, z: R = Rz Ry Rx).
Eigen::Isometry3d pose_of(const Eigen::Vector3d& p, double roll, double pitch, double yaw) {
  using apo::geometry::radians;
  return Eigen::Translation3d(p) * Eigen::AngleAxisd(radians(yaw), Eigen::Vector3d::UnitZ()) *
         Eigen::AngleAxisd(radians(pitch), Eigen::Vector3d::UnitY()) *
         Eigen::AngleAxisd(radians(roll), Eigen::Vector3d::UnitX());
}

TEST(ViewCommand, WritesBinaryGltfWithANodePerObjectAtItsPoseForAGlbPath) {
  const apo::testing::ScratchFolder scratch("view-command");
  const fs::path world = scratch / "tilted.yaml";
  const std::string models = APO_SOURCE_DIR "/models/";
  {
    std::ofstream(world) << "world: tilted\nobjects:\n"
                         << "  - {name: table, mesh: " << models << "table.obj, pose: {position: [0, 0, 0], "
                         << "rpy: [0, 0, 0]}}\n"
                         << "  - {name: cube1, mesh: " << models << "cube.obj, pose: {position: [0.1, -0.05, "
                         << "0.2], rpy: [10, -20, 35]}}\n";
  }
  const fs::path out = scratch / "tilted.glb";
  const auto r = run_apo({"view", world.string(), "--out", out.string()});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_EQ(r.out, "");
  const apo::testing::GlbScene scene = apo::testing::read_glb(read_text(out));
  ASSERT_EQ(scene.order, (std::vector<std::string>{"table", "cube1"}));
  const Eigen::Isometry3d X_WC = pose_of({0.1, -0.05, 0.2}, 10, -20, 35);
  const apo::testing::GlbNode& cube = scene.nodes.at("cube1");
  EXPECT_LT((cube.X_WB.matrix() - X_WC.matrix()).cwiseAbs().maxCoeff(), 1e-6);
  EXPECT_LT((scene.nodes.at("table").X_WB.matrix() - Eigen::Matrix4d::Identity()).cwiseAbs().maxCoeff(),
            1e-6);
  // The mesh as the project's loader reads the model file: as many vertices, the same box (metres).
  for (const char* name : {"table", "cube1"}) {
    const apo::geometry::TriangleMesh mesh =
        apo::geometry::load_mesh(models + (std::string(name) == "table" ? "table.obj" : "cube.obj"));
    Eigen::AlignedBox3d box;
    for (const Eigen::Vector3d& p : mesh.vertices_B) box.extend(p);
    const apo::testing::GlbNode& node = scene.nodes.at(name);
    EXPECT_EQ(node.vertex_count, mesh.vertices_B.size()) << name;
    EXPECT_LT((node.box_B.min() - box.min()).norm(), 1e-6) << name;
    EXPECT_LT((node.box_B.max() - box.max()).norm(), 1e-6) << name;
  }
}

// The paper's demonstration: the castle, the block and the stick come from the warehouse one by one.
TEST(ViewCommand, ADemonstrationsGlbAnimatesThePartsFromTheWarehouseToThePostWorldsPoses) {
  const apo::testing::ScratchFolder scratch("view-command");
  const fs::path out = scratch / "paper.glb";
  const auto r =
      run_apo({"view", APO_SOURCE_DIR "/examples/paper/demonstration.yaml", "--out", out.string()});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const apo::testing::GlbScene scene = apo::testing::read_glb(read_text(out));
  // The parts, then a gripper node per grasp the program holds (docs/pictures.md).
  ASSERT_EQ(scene.order,
            (std::vector<std::string>{"table", "castle1", "block1", "stick1", "gripper castle1 top-x",
                                      "gripper block1 top-x", "gripper stick1 top-x"}));
  ASSERT_EQ(scene.animation_names, (std::vector<std::string>{"observations", "program"}));
  EXPECT_FALSE(scene.nodes.at("table").X_WB_last_key.has_value());  // it never moves
  // As examples/paper/warehouse.yaml and after-stick.yaml write them (no rotation).
  const std::map<std::string, std::pair<Eigen::Vector3d, Eigen::Vector3d>> waiting_and_post{
      {"castle1", {{0.85, -0.15, 0}, {0.1, 0.05, 0}}},
      {"block1", {{1.0, 0.15, 0}, {0.1, 0.05, 0.06}}},
      {"stick1", {{1.15, -0.15, 0}, {0.1, 0.05, 0.07}}}};
  for (const auto& [name, poses] : waiting_and_post) {
    const apo::testing::GlbNode& node = scene.nodes.at(name);
    ASSERT_TRUE(node.X_WB_last_key.has_value()) << name;
    EXPECT_EQ(node.key_count, 4u) << name;  // one key frame per observation
    // clang 14 (the sanitizer build) cannot capture a structured binding: the name is copied.
    const auto expect_at = [&, name = name](const Eigen::Isometry3d& X_WB, const Eigen::Vector3d& p_W,
                                            const char* which) {
      EXPECT_LT((X_WB.translation() - p_W).norm(), 1e-6) << name << " " << which;
      EXPECT_LT((X_WB.linear() - Eigen::Matrix3d::Identity()).norm(), 1e-6) << name << " " << which;
    };
    expect_at(*node.X_WB_first_key, poses.first, "first key");
    expect_at(*node.X_WB_last_key, poses.second, "last key");
    expect_at(node.X_WB, poses.second, "node");
  }
}

const std::string kPaper = APO_SOURCE_DIR "/examples/paper/demonstration.yaml";
const std::string kPaperProgram = APO_SOURCE_DIR "/examples/paper/expected/program.json";

// The program's animation in the .glb: a key frame per key frame of the program (the page's timeline),
// the last at the post world's poses; planned or given, the same.
TEST(ViewCommand, ADemonstrationsGlbAnimatesItsProgramToThePostWorldsPoses) {
  const apo::testing::ScratchFolder scratch("view-command");
  const fs::path planned = scratch / "planned.glb", given = scratch / "given.glb",
                 page = scratch / "paper.html";
  ASSERT_EQ(run_apo({"view", kPaper, "--out", planned.string()}).exit_code, 0);
  ASSERT_EQ(run_apo({"view", kPaper, "--program", kPaperProgram, "--out", given.string()}).exit_code, 0);
  ASSERT_EQ(run_apo({"view", kPaper, "--out", page.string()}).exit_code, 0);
  std::size_t keys = 0;
  const json timeline = apo::testing::html_scene(read_text(page))["timeline"];
  for (const json& task : timeline["tasks"]) keys += task["keys"].size();
  EXPECT_EQ(read_text(planned), read_text(given));
  const apo::testing::GlbScene scene = apo::testing::read_glb(read_text(given));
  ASSERT_EQ(scene.animation_names.size(), 2u);
  EXPECT_EQ(scene.animation_names[1], "program");
  EXPECT_FALSE(scene.nodes.at("table").animations.contains("program"));
  for (const auto& [name, poses] : std::map<std::string, std::pair<Eigen::Vector3d, Eigen::Vector3d>>{
           {"castle1", {{0.85, -0.15, 0}, {0.1, 0.05, 0}}},
           {"block1", {{1.0, 0.15, 0}, {0.1, 0.05, 0.06}}},
           {"stick1", {{1.15, -0.15, 0}, {0.1, 0.05, 0.07}}}}) {
    ASSERT_TRUE(scene.nodes.at(name).animations.contains("program")) << name;
    const apo::testing::GlbKeys& program = scene.nodes.at(name).animations.at("program");
    EXPECT_EQ(program.count, keys) << name;
    EXPECT_LT((program.X_WB_first.translation() - poses.first).norm(), 1e-6) << name;
    EXPECT_LT((program.X_WB_last.translation() - poses.second).norm(), 1e-6) << name;
    EXPECT_LT((program.X_WB_last.linear() - Eigen::Matrix3d::Identity()).norm(), 1e-6) << name;
  }
}

// The paper's parts in the warehouse and after the last observation, as the example's files write them.
const std::map<std::string, std::pair<Eigen::Vector3d, Eigen::Vector3d>> kPaperWaitingAndPost{
    {"castle1", {{0.85, -0.15, 0}, {0.1, 0.05, 0}}},
    {"block1", {{1.0, 0.15, 0}, {0.1, 0.05, 0.06}}},
    {"stick1", {{1.15, -0.15, 0}, {0.1, 0.05, 0.07}}}};

TEST(ViewCommand, ADemonstrationsPageTakesEachPartFromTheWarehouseToItsPostWorldPoseTaskByTask) {
  const apo::testing::ScratchFolder scratch("view-command");
  const fs::path out = scratch / "paper.html";
  const auto r = run_apo({"view", kPaper, "--out", out.string()});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_EQ(r.out, "");
  const std::string html = read_text(out);
  EXPECT_LT(html.size(), 3u << 20);  // under 3 MB
  EXPECT_NE(html.find("type=\"range\""), std::string::npos);
  const json scene = scene_json(html);
  // The start scene: the first observation and the warehouse, the parts among them.
  std::set<std::string> names;
  for (const json& o : scene["objects"]) names.insert(o["name"]);
  for (const char* name : {"table", "castle1", "block1", "stick1"}) EXPECT_EQ(names.count(name), 1u) << name;
  const json& tasks = scene["timeline"]["tasks"];
  const json program = json::parse(read_text(kPaperProgram));
  ASSERT_EQ(tasks.size(), program["tasks"].size());  // lift, transport, place for each part
  std::map<std::string, Eigen::Vector3d> at;         // where each part is so far
  for (const auto& [name, poses] : kPaperWaitingAndPost) at[name] = poses.first;
  for (std::size_t i = 0; i < tasks.size(); ++i) {
    const json& task = tasks[i];
    const json& written = program["tasks"][i];
    EXPECT_EQ(task["instance"], written["instance"]);
    EXPECT_EQ(task["task_model"], written["task-model"]);
    EXPECT_EQ(task["object"], written["object"]);
    EXPECT_EQ(task["transition"], written["slots"]["start-relation"].get<std::string>() + " -> " +
                                      written["slots"]["end-relation"].get<std::string>());
    // A key frame per command after the start (more for the via poses and an insert's from), the first
    // where the previous task left the part.
    ASSERT_GT(task["keys"].size(), written["commands"].size());
    const std::string name = task["object"];
    const Eigen::Isometry3d first = apo::testing::pose_of_matrix(task["keys"].front()["X_WB"]);
    EXPECT_LT((first.translation() - at.at(name)).norm(), 1e-6) << task["instance"];
    at[name] = apo::testing::pose_of_matrix(task["keys"].back()["X_WB"]).translation();
    EXPECT_EQ(task["keys"].back()["command"], written["commands"].back()["command"]);
  }
  // At the end every part is where the last observation has it.
  for (const auto& [name, poses] : kPaperWaitingAndPost)
    EXPECT_LT((at.at(name) - poses.second).norm(), 1e-6) << name;
}

// Per task the page shows the Gaussian sphere `apo contacts --svg` writes for its part in the task's post
// world, and the gripper of the grasp the part is held by.
TEST(ViewCommand, ADemonstrationsPageShowsEachTasksSphereAsApoContactsWritesItAndItsGripper) {
  const apo::testing::ScratchFolder scratch("view-command");
  const fs::path out = scratch / "paper.html";
  ASSERT_EQ(run_apo({"view", kPaper, "--out", out.string()}).exit_code, 0);
  const std::string html = read_text(out);
  const json& tasks = scene_json(html)["timeline"]["tasks"];
  const std::vector<std::string> observations{"before.yaml", "after-castle.yaml", "after-block.yaml",
                                              "after-stick.yaml"};  // as the demonstration lists them
  for (std::size_t i = 0; i < tasks.size(); ++i) {
    const json& task = tasks[i];
    const std::string object = task["object"];
    const fs::path svg = scratch / ("task" + std::to_string(i) + ".svg");
    const auto contacts =
        run_apo({"contacts", APO_SOURCE_DIR "/examples/paper/" + observations.at(task["observation"]),
                 "--object", object, "--svg", svg.string()});
    ASSERT_EQ(contacts.exit_code, 0) << contacts.err;
    std::string written = read_text(svg);
    written.erase(0, written.find("<svg"));
    const std::size_t div = html.find("<div class=\"task-contacts\" data-task=\"" + std::to_string(i) + "\"");
    ASSERT_NE(div, std::string::npos) << task["instance"];
    const std::size_t from = html.find("<svg", div);
    EXPECT_EQ(html.substr(from, written.size()), written) << task["instance"];
    // Each part is held by a parallel jaw closing across its width: the castle 10 cm, the block 8 cm,
    // the stick 2 cm (examples/paper/expected/program.json).
    ASSERT_FALSE(task["gripper"].is_null()) << task["instance"];
    EXPECT_EQ(task["gripper"]["kind"], "parallel-jaw");
    const std::map<std::string, double> width{{"castle1", 0.1}, {"block1", 0.08}, {"stick1", 0.02}};
    EXPECT_DOUBLE_EQ(task["gripper"]["width"].get<double>(), width.at(object)) << task["instance"];
  }
}

TEST(ViewCommand, ADemonstrationsPageFromItsOwnProgramIsThePlannedOne) {
  const apo::testing::ScratchFolder scratch("view-command");
  const auto planned = run_apo({"view", kPaper, "--out", (scratch / "planned.html").string()});
  const auto given =
      run_apo({"view", kPaper, "--program", kPaperProgram, "--out", (scratch / "given.html").string()});
  ASSERT_EQ(planned.exit_code, 0) << planned.err;
  ASSERT_EQ(given.exit_code, 0) << given.err;
  EXPECT_EQ(scene_json(read_text(scratch / "planned.html"))["timeline"],
            scene_json(read_text(scratch / "given.html"))["timeline"]);
}

TEST(ViewCommand, AProgramNamingAnObjectTheDemonstrationLacksExitsTwoAndWritesNothing) {
  const apo::testing::ScratchFolder scratch("view-command");
  std::string text = read_text(kPaperProgram);
  for (std::size_t at = text.find("stick1"); at != std::string::npos; at = text.find("stick1", at))
    text.replace(at, 6, "stick9");
  const fs::path program = scratch.write("program.json", text);
  const fs::path out = scratch / "x.html";
  const auto r = run_apo({"view", kPaper, "--program", program.string(), "--out", out.string()});
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("stick9"), std::string::npos) << r.err;
  EXPECT_FALSE(fs::exists(out));
}

TEST(ViewCommand, AProgramThatDoesNotReproduceTheDemonstrationExitsTwoAndWritesNothing) {
  const apo::testing::ScratchFolder scratch("view-command");
  json text = json::parse(read_text(kPaperProgram));
  text["tasks"].erase(2);  // the stick is never inserted
  const fs::path program = scratch.write("program.json", text.dump(2));
  const fs::path out = scratch / "x.html";
  const auto r = run_apo({"view", kPaper, "--program", program.string(), "--out", out.string()});
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("does not reproduce"), std::string::npos) << r.err;
  EXPECT_FALSE(fs::exists(out));
}

// A demonstration that nothing moves in has no program: exit 1 with the planner's sentence, no page.
TEST(ViewCommand, ADemonstrationWithoutAProgramExitsOneSayingWhyAndWritesNothing) {
  const apo::testing::ScratchFolder scratch("view-command");
  const std::string table = "  - {name: table, model: table, pose: {position: [0, 0, 0], rpy: [0, 0, 0]}}\n";
  scratch.write("warehouse.yaml",
                "world: warehouse\nobjects:\n  - {name: warehouse-table, model: "
                "warehouse-table, pose: {position: [1.0, 0, 0], rpy: [0, 0, 0]}}\n");
  scratch.write("before.yaml", "world: before\nobjects:\n" + table);
  scratch.write("after.yaml", "world: after\nobjects:\n" + table);
  const fs::path demo = scratch.write(
      "demo.yaml",
      "demonstration: still\nwarehouse: warehouse.yaml\nobservations: [before.yaml, after.yaml]\n");
  const fs::path out = scratch / "x.html";
  const auto r = run_apo({"view", demo.string(), "--out", out.string()});
  EXPECT_EQ(r.exit_code, 1) << r.err;
  EXPECT_NE(r.out.find("no program: "), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("observation 1"), std::string::npos) << r.out;
  EXPECT_FALSE(fs::exists(out));
}

TEST(ViewCommand, AProgramForAWorldExitsTwoAndWritesNothing) {
  const apo::testing::ScratchFolder scratch("view-command");
  const auto world =
      run_apo({"view", kCorner, "--program", kPaperProgram, "--out", (scratch / "x.html").string()});
  EXPECT_EQ(world.exit_code, 2);
  EXPECT_NE(world.err.find("needs a demonstration"), std::string::npos) << world.err;
  EXPECT_TRUE(fs::is_empty(scratch.path()));
}

bool orange(const apo::testing::Rgb& c) { return c.r > 120 && c.r > c.g + 30 && c.g > c.b + 30; }

// The middle of an object's box in its body frame, from the page's own vertices.
Eigen::Vector3d body_centre(const json& object) {
  Eigen::AlignedBox3d box;
  const json& v = object["vertices"];
  for (std::size_t i = 0; i + 2 < v.size(); i += 3) box.extend(Eigen::Vector3d(v[i], v[i + 1], v[i + 2]));
  return box.center();
}

TEST(ViewCommand, InTheBrowserTheHeldPartIsOrangeWhereItsEntryAndGoalPosesProject) {
  if (apo::testing::chromium_binary().empty()) GTEST_SKIP() << "no chromium installed (scripts/setup.sh)";
  const apo::testing::ScratchFolder scratch("view-command");
  const fs::path out = scratch / "paper.html";
  ASSERT_EQ(run_apo({"view", kPaper, "--out", out.string()}).exit_code, 0);
  const json scene = scene_json(read_text(out));
  const json& tasks = scene["timeline"]["tasks"];
  const int width = 1000, height = 700;
  // #t=0: the first task's part where it waits; #t=1: the last task's part at its goal.
  for (const bool end : {false, true}) {
    const json& task = end ? tasks.back() : tasks.front();
    const json& key = end ? task["keys"].back() : task["keys"].front();
    json object;
    for (const json& o : scene["objects"])
      if (o["name"] == task["object"]) object = o;
    ASSERT_FALSE(object.is_null());
    const Eigen::Vector3d centre_W = apo::testing::pose_of_matrix(key["X_WB"]) * body_centre(object);
    // The fragment rides on the file URL the browser is given (file:///.../paper.html#t=1).
    // The part is orange, but where its faces touch another in the task's post world they have their
    // contact group's colour (the stick's four sides in the block's hole at the goal).
    std::vector<apo::testing::Rgb> contact_colours;
    if (!task["contacts"].is_null())
      for (const json& face : task["contacts"]["faces"])
        contact_colours.push_back(apo::testing::rgb_of(face["colour"]));
    const auto part = [&](const apo::testing::Rgb& c) {
      if (orange(c)) return true;
      for (const apo::testing::Rgb& contact : contact_colours)
        if (c.near(contact, 20)) return true;
      return false;
    };
    const fs::path page = out.string() + (end ? "#t=1" : "#t=0");
    const auto shot = apo::testing::screenshot(page, width, height);
    const auto magenta = apo::testing::rgb_of("#ff00ff"), white = apo::testing::rgb_of("#ffffff");
    int drawn = 0, errors = 0, lit = 0;
    for (int v = 0; v < height; ++v) {
      for (int u = 0; u < width - 360; ++u) {  // left of the panel
        drawn += !shot.at(u, v).near(white, 3);
        errors += shot.at(u, v).near(magenta, 10);
        lit += part(shot.at(u, v));
      }
    }
    EXPECT_EQ(errors, 0) << "the page had a script error";
    EXPECT_GT(drawn, 5000) << "the canvas is blank";
    EXPECT_GT(lit, 10) << "nothing is highlighted";
    const Eigen::Vector2d p = apo::testing::pixel_of(scene["camera"], centre_W, width, height);
    ASSERT_LT(p.x(), width - 360);
    // Most of the 5 x 5 pixels around it (a drawn edge may cross the centre).
    int around = 0;
    for (int dv = -2; dv <= 2; ++dv)
      for (int du = -2; du <= 2; ++du)
        around += part(shot.at(static_cast<int>(p.x()) + du, static_cast<int>(p.y()) + dv));
    EXPECT_GE(around, 13) << task["object"] << " at " << p.transpose();
  }
}

// The 38-block wall of shared/realdata (compas_assembly's, the meshes read where they are): its page
// loads without a script error and draws the wall. How fast it draws is bench/view/frame_time.sh's.
TEST(ViewCommand, TheCompasWallsPageLoadsWithoutAScriptErrorAndIsNotBlank) {
  const fs::path wall = fs::path(APO_REALDATA_DIR) / "compas-wall";
  if (!fs::is_directory(wall)) GTEST_SKIP() << "no " << wall.string();
  if (apo::testing::chromium_binary().empty()) GTEST_SKIP() << "no chromium installed (scripts/setup.sh)";
  const apo::testing::ScratchFolder scratch("view-command");
  std::string world = "world: compas-wall\nobjects:\n";
  std::set<fs::path> meshes;
  for (const auto& entry : fs::directory_iterator(wall))
    if (entry.path().extension() == ".obj") meshes.insert(entry.path());
  ASSERT_EQ(meshes.size(), 38u);
  for (const fs::path& mesh : meshes)
    world += "  - {name: " + mesh.stem().string() + ", mesh: " + fs::absolute(mesh).string() +
             ", pose: {position: [0, 0, 0], rpy: [0, 0, 0]}}\n";
  const fs::path file = scratch.write("wall.yaml", world), out = scratch / "wall.html";
  const auto r = run_apo({"view", file.string(), "--out", out.string()});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_EQ(scene_json(read_text(out))["objects"].size(), 38u);
  const int width = 1000, height = 700;
  const apo::testing::CanvasPixels pixels =
      apo::testing::canvas_pixels(apo::testing::screenshot(out, width, height));
  EXPECT_EQ(pixels.script_error, 0) << "the page had a script error";
  EXPECT_GT(pixels.drawn, 20000) << "the wall is not drawn";
}

TEST(ViewCommand, HighlightingAnObjectInGltfExitsTwoAndWritesNothing) {
  const apo::testing::ScratchFolder scratch("view-command");
  const auto r = run_apo({"view", kCorner, "--object", "cube1", "--out", (scratch / "x.glb").string()});
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("--object cube1"), std::string::npos) << r.err;
  EXPECT_TRUE(fs::is_empty(scratch.path()));
}

TEST(ViewCommand, AGlbPathThatCannotBeWrittenExitsTwoAndLeavesNothing) {
  const apo::testing::ScratchFolder scratch("view-command");
  const auto r = run_apo({"view", kCorner, "--out", (scratch / "missing" / "x.glb").string()});
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("missing"), std::string::npos) << r.err;
  EXPECT_TRUE(fs::is_empty(scratch.path()));
}

TEST(ViewCommand, AnUnknownObjectExitsTwoNamingItAndWritesNothing) {
  const apo::testing::ScratchFolder scratch("view-command");
  const fs::path out = scratch / "x.html";
  const auto r = run_apo({"view", kCorner, "--object", "cube9", "--out", out.string()});
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("cube9"), std::string::npos) << r.err;
  EXPECT_FALSE(fs::exists(out));
}

TEST(ViewCommand, AnUnwritablePathExitsTwoAndLeavesNothing) {
  const apo::testing::ScratchFolder scratch("view-command");
  const auto r = run_apo({"view", kCorner, "--out", (scratch / "missing" / "x.html").string()});
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("missing"), std::string::npos) << r.err;
  EXPECT_TRUE(fs::is_empty(scratch.path()));
}

TEST(ViewCommand, TheWorldFileIsNeverWrittenOver) {
  const apo::testing::ScratchFolder scratch("view-command");
  const fs::path world = scratch / "after.yaml";
  fs::copy_file(kCorner, world);
  // The copy names its models from the knowledge base, so it loads from anywhere.
  const std::string before = read_text(world);
  const auto r = run_apo({"view", world.string(), "--out", world.string()});
  EXPECT_EQ(r.exit_code, 2) << r.err;
  EXPECT_EQ(read_text(world), before);
}

}  // namespace
