// `apo view` end to end: the page of an example world with one object highlighted, and the exit status 2
// with nothing written for an unknown object, a path that cannot be written and the world file itself.
#include <gtest/gtest.h>

#include <filesystem>
#include <nlohmann/json.hpp>
#include <string>

#include "tests/cli/run_apo.hpp"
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
