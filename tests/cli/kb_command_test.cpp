// End-to-end tests of `apo kb` against the fixture knowledge bases of tests/frames/data.
#include <gtest/gtest.h>

#include <nlohmann/json.hpp>
#include <sstream>

#include "tests/cli/run_apo.hpp"

using apo::testing::run_apo;
using nlohmann::json;

namespace {

const std::string kSound = "tests/frames/data/sound";
const std::string kBad = "tests/frames/data/bad";

std::vector<std::string> lines(const std::string& text) {
  std::vector<std::string> out;
  std::stringstream ss(text);
  for (std::string line; std::getline(ss, line);) out.push_back(line);
  return out;
}

TEST(KbCommand, ListPrintsFrameNamesSorted) {
  const auto r = run_apo({"kb", "list", "--kb", kSound});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_EQ(lines(r.out),
            (std::vector<std::string>{"A", "A-to-A-slide", "A-to-B", "B", "S", "S-to-A", "motion-macro",
                                      "move", "move-to-contact", "relation", "task-model"}));
  const auto q = run_apo({"kb", "list", "--kb", kSound, "--is-a", "task-model"});
  EXPECT_EQ(lines(q.out), (std::vector<std::string>{"A-to-A-slide", "A-to-B", "S-to-A"}));
  const auto j = run_apo({"kb", "list", "--kb", kSound, "--is-a", "A-to-B", "--json"});
  ASSERT_EQ(j.exit_code, 0) << j.err;
  EXPECT_EQ(json::parse(j.out), json::parse(R"([{"frame": "A-to-A-slide", "is-a": ["A-to-B"],
                                               "where": "tests/frames/data/sound/tasks.yaml:36:8"}])"));
}

TEST(KbCommand, ShowJsonGivesLinearisationAndWhereEachSlotComesFrom) {
  const auto r = run_apo({"kb", "show", "A-to-A-slide", "--kb", kSound, "--json"});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const json j = json::parse(r.out);
  EXPECT_EQ(j["frame"], "A-to-A-slide");
  EXPECT_EQ(j["is-a"], json::parse(R"(["A-to-A-slide", "A-to-B", "task-model"])"));
  const json& s = j["slots"];
  EXPECT_EQ(s["end-relation"]["value"], "A");
  EXPECT_EQ(s["end-relation"]["from"], "A-to-A-slide");
  EXPECT_EQ(s["start-relation"]["value"], "A");
  EXPECT_EQ(s["start-relation"]["from"], "A-to-B");
  EXPECT_EQ(s["approach-distance"]["default"], 0.05);
  EXPECT_EQ(s["approach-distance"]["from"], "A-to-A-slide");
  EXPECT_EQ(s["approach-distance"]["type"], "number");
  EXPECT_EQ(s["goal"]["if-needed"], "copy");
  EXPECT_EQ(s["goal"]["from"], "task-model");
  EXPECT_EQ(s["goal"]["args"], json::parse(R"({"from": "start-relation"})"));
  EXPECT_EQ(s.size(), 5u);
}

TEST(KbCommand, ShowTextNamesTheOriginOfEachSlot) {
  const auto r = run_apo({"kb", "show", "S-to-A", "--kb", kSound});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_NE(r.out.find("is-a: task-model\n"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("  approach-distance: default 0.03  type number  from task-model "
                       "(tests/frames/data/sound/tasks.yaml:15:3)\n"),
            std::string::npos)
      << r.out;
}

TEST(KbCommand, UnknownFrameAndMissingKbAreBadInput) {
  const auto r = run_apo({"kb", "show", "nope", "--kb", kSound});
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("unknown frame 'nope'"), std::string::npos) << r.err;
  EXPECT_EQ(run_apo({"kb", "list", "--kb", "no/such/dir"}).exit_code, 2);
  EXPECT_EQ(run_apo({"kb"}).exit_code, 2);
  // A broken knowledge base: the first problem with its place, and the count of the others.
  const auto b = run_apo({"kb", "list", "--kb", kBad});
  EXPECT_EQ(b.exit_code, 2);
  EXPECT_EQ(b.err.rfind(
                "tests/frames/data/bad/frames.yaml:8:7: unknown parent 'task-modle' of frame 'child' (and 5 "
                "more problems: run 'apo kb check')",
                0),
            0u)
      << b.err;
}

TEST(KbCommand, QueryFindsFramesByInheritedAndDefaultValues) {
  const auto r = run_apo({"kb", "query", "--kb", kSound, "--is-a", "task-model", "--where", "end-relation=A",
                          "--select", "action,approach-distance", "--json"});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_EQ(json::parse(r.out), json::parse(R"([
    {"frame": "A-to-A-slide", "action": "move", "approach-distance": 0.05},
    {"frame": "S-to-A", "action": "move-to-contact", "approach-distance": 0.03}])"));
  const auto t =
      run_apo({"kb", "query", "--kb", kSound, "--is-a", "task-model", "--where", "start-relation=A",
               "--where", "approach-distance=0.03", "--select", "end-relation"});
  ASSERT_EQ(t.exit_code, 0) << t.err;
  EXPECT_EQ(t.out, "A-to-B\tB\n");
  EXPECT_EQ(run_apo({"kb", "query", "--kb", kSound, "--where", "oops"}).exit_code, 2);
}

TEST(KbCommand, InstantiateFiresDemonsAndHonoursSet) {
  const auto r = run_apo({"kb", "instantiate", "S-to-A", "--kb", kSound, "--get", "goal,twice", "--json"});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_EQ(json::parse(r.out),
            json::parse(R"({"instance": "S-to-A#1", "slots": {"goal": "S", "twice": 0.06}})"));
  const auto s = run_apo(
      {"kb", "instantiate", "S-to-A", "--kb", kSound, "--set", "approach-distance=0.1", "--get", "twice"});
  ASSERT_EQ(s.exit_code, 0) << s.err;
  EXPECT_EQ(s.out, "S-to-A#1.twice = 0.2\n");
  const auto bad = run_apo({"kb", "instantiate", "S-to-A", "--kb", kSound, "--set", "approach-distance=far"});
  EXPECT_EQ(bad.exit_code, 2);
  EXPECT_EQ(bad.err,
            "--set approach-distance=far: value far of slot 'approach-distance' of S-to-A#1 is not of type "
            "'number' (type from frame 'task-model' at tests/frames/data/sound/tasks.yaml:15:44)\n");
  EXPECT_EQ(run_apo({"kb", "instantiate", "S-to-A", "--kb", kSound, "--get", "nope"}).exit_code, 2);
}

TEST(KbCommand, TraceTreeJsonAndWhyGoToStandardError) {
  const auto tree = run_apo({"kb", "instantiate", "S-to-A", "--kb", kSound, "--get", "twice", "--trace"});
  ASSERT_EQ(tree.exit_code, 0) << tree.err;
  const auto tl = lines(tree.err);
  ASSERT_GE(tl.size(), 4u) << tree.err;
  EXPECT_EQ(tl[0], "#1 instance S-to-A#1 of S-to-A");
  EXPECT_EQ(tl[1], "#2 enter sum for S-to-A#1.twice (of=[\"approach-distance\",\"approach-distance\"])");
  EXPECT_EQ(tl[2], "  #3 set S-to-A#1.approach-distance = 0.03 [default of task-model]");
  const auto js = run_apo({"kb", "instantiate", "S-to-A", "--kb", kSound, "--get", "twice", "--trace=json"});
  ASSERT_EQ(js.exit_code, 0) << js.err;
  int n = 0;
  for (const auto& line : lines(js.err)) {
    const json e = json::parse(line);
    EXPECT_EQ(e["seq"], ++n);
    EXPECT_TRUE(e.contains("cause") && e.contains("depth") && e.contains("event"));
  }
  EXPECT_GE(n, 4);
  const auto why = run_apo({"kb", "instantiate", "S-to-A", "--kb", kSound, "--why", "S-to-A#1.twice"});
  ASSERT_EQ(why.exit_code, 0) << why.err;
  EXPECT_EQ(lines(why.err).at(0), "S-to-A#1.twice = 0.06: computed by demon sum (#2)");
  EXPECT_EQ(lines(why.err).at(1),
            "  S-to-A#1.approach-distance = 0.03: default of frame task-model "
            "(tests/frames/data/sound/tasks.yaml:15:3)");
}

TEST(KbCommand, TraceJsonMayBeGivenAsASeparateWord) {
  const auto joined =
      run_apo({"kb", "instantiate", "S-to-A", "--kb", kSound, "--get", "twice", "--trace=json"});
  const auto spaced =
      run_apo({"kb", "instantiate", "S-to-A", "--trace", "json", "--kb", kSound, "--get", "twice"});
  ASSERT_EQ(spaced.exit_code, 0) << spaced.err;
  ASSERT_EQ(joined.exit_code, 0) << joined.err;
  EXPECT_EQ(spaced.out, joined.out);
  // Durations differ from run to run: compare the events without them.
  const auto strip = [](const std::string& err) {
    std::vector<json> events;
    for (const auto& line : lines(err)) {
      json e = json::parse(line);
      e.erase("duration_us");
      events.push_back(e);
    }
    return events;
  };
  EXPECT_EQ(strip(spaced.err), strip(joined.err));
  EXPECT_FALSE(strip(spaced.err).empty());
}

TEST(KbCommand, TraceIsPrintedAsItHappensSoAFailedRunStillShowsIt) {
  const auto r =
      run_apo({"kb", "instantiate", "S-to-A", "--kb", kSound, "--set", "approach-distance=far", "--trace"});
  EXPECT_EQ(r.exit_code, 2);
  const auto l = lines(r.err);
  ASSERT_GE(l.size(), 2u) << r.err;
  EXPECT_EQ(l.front(), "#1 instance S-to-A#1 of S-to-A");
  EXPECT_EQ(l.back().rfind("--set approach-distance=far: value far", 0), 0u) << l.back();
}

TEST(KbCommand, CheckOfASoundKbIsSilentButOneSummaryLine) {
  const auto r = run_apo({"kb", "check", "--kb", kSound});
  EXPECT_EQ(r.exit_code, 0) << r.err;
  EXPECT_EQ(r.err, "");
  EXPECT_EQ(r.out, "kb tests/frames/data/sound: 11 frames in 2 files, 0 warnings\n");
}

TEST(KbCommand, CheckReportsEveryProblemWithItsPlaceAndExitsTwo) {
  const auto r = run_apo({"kb", "check", "--kb", kBad});
  EXPECT_EQ(r.exit_code, 2);
  const auto l = lines(r.err);
  ASSERT_EQ(l.size(), 12u) << r.err;
  EXPECT_EQ(l[0].rfind("tests/frames/data/bad/frames.yaml:5:16: unknown type 'strng'", 0), 0u) << l[0];
  EXPECT_EQ(l[3], "tests/frames/data/bad/frames.yaml:19:7: is-a cycle: loop-a -> loop-b -> loop-a");
  EXPECT_EQ(
      l[8],
      "tests/frames/data/bad/frames.yaml:29:34: demon 'copy' takes no argument 'extra' (it takes: from)");
  EXPECT_EQ(l[10].rfind("tests/frames/data/bad/more.yaml:12:8: warning: frame 'both' inherits slot 'x'", 0),
            0u);
  EXPECT_EQ(l[11],
            "tests/frames/data/bad/syntax.yaml:4:4: YAML syntax error: end of sequence flow not found");
  const auto j = run_apo({"kb", "check", "--kb", kBad, "--json"});
  EXPECT_EQ(j.exit_code, 2);
  const json a = json::parse(j.out);
  ASSERT_EQ(a.size(), 12u);
  EXPECT_EQ(a[1], json::parse(R"({"file": "tests/frames/data/bad/frames.yaml", "line": 8, "column": 7,
    "severity": "error", "message": "unknown parent 'task-modle' of frame 'child'"})"));
  EXPECT_EQ(a[10]["severity"], "warning");
}

TEST(KbCommand, GraphDrawsOneEdgePerTaskModel) {
  const auto r = run_apo({"kb", "graph", "--kb", kSound});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_EQ(r.out,
            "digraph procedure {\n"
            "  \"A\";\n"
            "  \"B\";\n"
            "  \"S\";\n"
            "  \"A\" -> \"A\" [label=\"A-to-A-slide\\nmove\"];\n"
            "  \"A\" -> \"B\" [label=\"A-to-B\\nmove\"];\n"
            "  \"S\" -> \"A\" [label=\"S-to-A\\nmove-to-contact\"];\n"
            "}\n");
}

// A pose given with --set is read in the grammar of world files (rpy in degrees, or a quaternion) by
// the demons that use it; both rotations, or an rpy of two numbers, exit 2 naming the key and the value.
TEST(KbCommand, SetPoseTakesRpyOrQuaternionAsWorldFilesDo) {
  auto approach = [](const std::string& goal) {
    return run_apo({"kb", "instantiate", "S-to-E", "--set", "goal-configuration=" + goal, "--set",
                    "approach-direction=[0, 0, 1]", "--set", "approach-distance=0.05", "--get",
                    "approach-configuration", "--json"});
  };
  const auto rpy = approach("{position: [0.1, 0.2, 0.3], rpy: [0, 0, 90]}");
  ASSERT_EQ(rpy.exit_code, 0) << rpy.err;
  const auto quaternion =
      approach("{position: [0.1, 0.2, 0.3], quaternion: [0.7071067811865476, 0, 0, 0.7071067811865476]}");
  ASSERT_EQ(quaternion.exit_code, 0) << quaternion.err;
  EXPECT_EQ(json::parse(rpy.out), json::parse(quaternion.out));
  EXPECT_EQ(
      json::parse(rpy.out)["slots"]["approach-configuration"],
      json::parse(R"({"position": [0.1, 0.2, 0.35], "quaternion": [0.707106781, 0.0, 0.0, 0.707106781]})"));
  const auto both = approach("{position: [0, 0, 0], rpy: [0, 0, 0], quaternion: [1, 0, 0, 0]}");
  EXPECT_EQ(both.exit_code, 2);
  EXPECT_NE(both.err.find("pose has both rpy and quaternion"), std::string::npos) << both.err;
  const auto short_rpy = approach("{position: [0, 0, 0], rpy: [0, 90]}");
  EXPECT_EQ(short_rpy.exit_code, 2);
  EXPECT_NE(short_rpy.err.find("rpy must be a list of 3 numbers, not 2, got [0,90]"), std::string::npos)
      << short_rpy.err;
}

}  // namespace
