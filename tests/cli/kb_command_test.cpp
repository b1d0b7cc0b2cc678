// End-to-end tests of `apo kb` against the fixture knowledge bases of tests/frames/data.
#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <regex>
#include <set>
#include <sstream>

#include "tests/cli/kb_copy.hpp"
#include "tests/cli/run_apo.hpp"
#include "tests/support/scratch_folder.hpp"
#include "tests/support/svg_reader.hpp"

using apo::testing::run_apo;
using nlohmann::json;

namespace {

const std::string kSound = "tests/frames/data/sound";
const std::string kBad = "tests/frames/data/bad";
const std::string kShipped = "kb";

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
                                               "where": "tests/frames/data/sound/tasks.yaml:37:8"}])"));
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
  EXPECT_EQ(tl[0], "#1 instance S-to-A#1 of S-to-A  [for: kb instantiate S-to-A]");
  EXPECT_EQ(tl[1],
            "#2 enter sum for S-to-A#1.twice (of=[\"approach-distance\",\"approach-distance\"])  [for: kb "
            "instantiate --get twice]");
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
  // Untimed (no --trace-times), nothing differs from run to run: the same lines.
  EXPECT_EQ(spaced.err, joined.err);
  EXPECT_GE(lines(spaced.err).size(), 4u) << spaced.err;
}

TEST(KbCommand, TraceTimesShowsEachDemonsDurationAndTraceAloneNone) {
  const std::vector<std::string> run = {"kb", "instantiate", "S-to-A", "--kb", kSound, "--get", "twice"};
  auto with = [&](std::vector<std::string> flags) {
    std::vector<std::string> args = run;
    args.insert(args.end(), flags.begin(), flags.end());
    return run_apo(args);
  };
  const std::regex ms(R"( \([0-9]+\.[0-9]{3} ms\)$)");
  const auto tree = with({"--trace"});
  const auto timed_tree = with({"--trace", "--trace-times"});
  ASSERT_EQ(tree.exit_code, 0) << tree.err;
  ASSERT_EQ(timed_tree.exit_code, 0) << timed_tree.err;
  const auto untimed_lines = lines(tree.err);
  const auto timed_lines = lines(timed_tree.err);
  ASSERT_EQ(untimed_lines.size(), timed_lines.size()) << timed_tree.err;
  int leaves = 0;
  for (std::size_t i = 0; i < timed_lines.size(); ++i) {
    const bool leave = timed_lines[i].find(" leave ") != std::string::npos;
    leaves += leave ? 1 : 0;
    EXPECT_EQ(std::regex_search(timed_lines[i], ms), leave) << timed_lines[i];
    EXPECT_FALSE(std::regex_search(untimed_lines[i], ms)) << untimed_lines[i];
    // The same line but for the duration.
    EXPECT_EQ(std::regex_replace(timed_lines[i], ms, ""), untimed_lines[i]);
  }
  EXPECT_GE(leaves, 1) << timed_tree.err;
  const auto js = with({"--trace=json"});
  const auto timed_js = with({"--trace", "json", "--trace-times"});
  ASSERT_EQ(js.exit_code, 0) << js.err;
  ASSERT_EQ(timed_js.exit_code, 0) << timed_js.err;
  for (const auto& line : lines(js.err)) EXPECT_FALSE(json::parse(line).contains("duration_us")) << line;
  int timed = 0;
  for (const auto& line : lines(timed_js.err)) {
    const json e = json::parse(line);
    EXPECT_EQ(e.contains("duration_us"), e["event"] == "leave") << line;
    if (e.contains("duration_us")) {
      EXPECT_GT(e["duration_us"].get<double>(), 0.0) << line;
      ++timed;
    }
  }
  EXPECT_EQ(timed, leaves);
  // Timing without a trace to show it is a usage error.
  const auto alone = with({"--trace-times"});
  EXPECT_EQ(alone.exit_code, 2);
  EXPECT_NE(alone.err.find("--trace-times requires --trace"), std::string::npos) << alone.err;
}

TEST(KbCommand, TraceIsPrintedAsItHappensSoAFailedRunStillShowsIt) {
  const auto r =
      run_apo({"kb", "instantiate", "S-to-A", "--kb", kSound, "--set", "approach-distance=far", "--trace"});
  EXPECT_EQ(r.exit_code, 2);
  const auto l = lines(r.err);
  ASSERT_GE(l.size(), 2u) << r.err;
  EXPECT_EQ(l.front(), "#1 instance S-to-A#1 of S-to-A  [for: kb instantiate S-to-A]");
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
  ASSERT_EQ(l.size(), 17u) << r.err;
  EXPECT_EQ(l[0].rfind("tests/frames/data/bad/frames.yaml:5:16: unknown type 'strng'", 0), 0u) << l[0];
  EXPECT_EQ(l[4], "tests/frames/data/bad/frames.yaml:19:7: is-a cycle: loop-a -> loop-b -> loop-a");
  EXPECT_EQ(
      l[11],
      "tests/frames/data/bad/frames.yaml:29:34: demon 'copy' takes no argument 'extra' (it takes: from)");
  EXPECT_EQ(l[15].rfind("tests/frames/data/bad/more.yaml:12:8: warning: frame 'both' inherits slot 'x'", 0),
            0u);
  EXPECT_EQ(l[16],
            "tests/frames/data/bad/syntax.yaml:4:4: YAML syntax error: end of sequence flow not found");
  const auto j = run_apo({"kb", "check", "--kb", kBad, "--json"});
  EXPECT_EQ(j.exit_code, 2);
  const json a = json::parse(j.out);
  ASSERT_EQ(a.size(), 17u);
  EXPECT_EQ(a[1], json::parse(R"({"file": "tests/frames/data/bad/frames.yaml", "line": 8, "column": 7,
    "severity": "error", "message": "unknown parent 'task-modle' of frame 'child'"})"));
  EXPECT_EQ(a[15]["severity"], "warning");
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

TEST(KbCommand, ShippedKbChecksClean) {
  const auto r = run_apo({"kb", "check", "--kb", kShipped});
  EXPECT_EQ(r.exit_code, 0) << r.err;
  EXPECT_EQ(r.err, "");
  EXPECT_NE(r.out.find(", 0 warnings\n"), std::string::npos) << r.out;
}

// The issue's new user: kb/ copied elsewhere (without models/), a variant with a misspelt slot, a task
// model without end-relation, one with end-relation Q. Every problem in one run, each where it is written.
TEST(KbCommand, CheckOfACopiedKbRefusesMisspeltSlotMissingRequiredUnknownLetterAndMissingMesh) {
  namespace fs = std::filesystem;
  const apo::testing::ScratchFolder scratch("kb-copied");
  const fs::path dir = scratch.path();
  fs::copy(kShipped, dir / "kb", fs::copy_options::recursive);
  std::ofstream(dir / "kb" / "tasks" / "variants.yaml") << R"(frame: S-to-E-deep
is-a: S-to-E
slots:
  aproach-distance: 0.05
---
frame: S-to-F
is-a: assembly-task-model
slots:
  start-relation: S
  action: move-to-contact
---
frame: S-to-Q
is-a: assembly-task-model
slots:
  start-relation: S
  end-relation: Q
  action: move-to-contact
)";
  const std::string variants = (dir / "kb" / "tasks" / "variants.yaml").string();
  const auto r = run_apo({"kb", "check", "--kb", (dir / "kb").string()});
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_EQ(r.out, "");
  const std::string stick = (dir / "kb" / "objects" / "stick.yaml").string();
  EXPECT_NE(r.err.find(stick + ":9:9: file '../../models/stick.obj' of slot 'mesh' in frame 'stick' does not "
                               "exist"),
            std::string::npos)
      << r.err;
  EXPECT_NE(r.err.find(variants + ":4:3: slot 'aproach-distance' of frame 'S-to-E-deep' is declared nowhere"),
            std::string::npos)
      << r.err;
  EXPECT_NE(r.err.find("; did you mean approach-distance"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find(variants + ":6:8: frame 'S-to-F' does not fill required slot 'end-relation'"),
            std::string::npos)
      << r.err;
  EXPECT_NE(
      r.err.find(variants + ":16:17: value Q of slot 'end-relation' in frame 'S-to-Q' is not of type "
                            "'relation-letter' (type from frame 'task-model'); one of: S, A, B, C, D, E, "
                            "F, G, H, I\n"),
      std::string::npos)
      << r.err;
  // The variant inherits every required slot from S-to-E, which fills them all.
  EXPECT_EQ(r.err.find("frame 'S-to-E-deep' does not fill"), std::string::npos) << r.err;
}

TEST(KbCommand, DemonsListsEachWithArgumentsTypesAndWhatItReturns) {
  const auto j = run_apo({"kb", "demons", "--json"});
  ASSERT_EQ(j.exit_code, 0) << j.err;
  const json all = json::parse(j.out);
  std::set<std::string> names;
  for (const json& d : all) {
    names.insert(d["demon"].get<std::string>());
    EXPECT_FALSE(d["doc"].get<std::string>().empty()) << d;
    EXPECT_FALSE(d["returns"]["doc"].get<std::string>().empty()) << d;
    for (const json& a : d["args"]) {
      EXPECT_FALSE(a["doc"].get<std::string>().empty()) << d;
    }
  }
  EXPECT_TRUE(names.count("copy")) << j.out;
  const auto one = run_apo({"kb", "demons", "offset-along", "--json"});
  ASSERT_EQ(one.exit_code, 0) << one.err;
  const json o = json::parse(one.out);
  EXPECT_EQ(o["demon"], "offset-along");
  EXPECT_EQ(o["returns"]["type"], "pose");
  EXPECT_EQ(o["args"][2], json::parse(R"({"name": "distance", "type": "length", "required": true,
                                         "doc": "how far to move, metres"})"));
  const auto text = run_apo({"kb", "demons", "kb-parameter"});
  ASSERT_EQ(text.exit_code, 0) << text.err;
  EXPECT_NE(text.out.find("kb-parameter -> any\n"), std::string::npos) << text.out;
  EXPECT_NE(text.out.find("  arg frame (frame, optional): the frame to read (default parameters)\n"),
            std::string::npos)
      << text.out;
  const auto unknown = run_apo({"kb", "demons", "insertion-axes"});
  EXPECT_EQ(unknown.exit_code, 2);
  EXPECT_EQ(unknown.err, "unknown demon 'insertion-axes'; did you mean insertion-axis?\n");
  const auto far = run_apo({"kb", "demons", "my-new-demon"});
  EXPECT_EQ(far.exit_code, 2);
  EXPECT_NE(far.err.find("(registered demons: arrival-pose, constraint-axis, contact-normal, copy, "),
            std::string::npos)
      << far.err;
}

TEST(KbCommand, DemonsMdIsTheTextGeneratedFromTheRegistry) {
  const auto r = run_apo({"kb", "demons", "--markdown"});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_EQ(apo::testing::read_text("kb/DEMONS.md"), r.out)
      << "kb/DEMONS.md is out of date: regenerate it with `apo kb demons --markdown > kb/DEMONS.md`";
  EXPECT_NE(r.out.find("| `copy` | `from` (any): "), std::string::npos) << r.out;
}

// Every if-needed / if-added facet of every shipped frame (own or shadowed) names a registered demon.
TEST(KbCommand, EveryDemonTheShippedKbNamesIsRegistered) {
  const auto d = run_apo({"kb", "demons", "--json"});
  ASSERT_EQ(d.exit_code, 0) << d.err;
  std::set<std::string> registered;
  for (const json& x : json::parse(d.out)) registered.insert(x["demon"].get<std::string>());
  const auto list = run_apo({"kb", "list", "--kb", kShipped});
  ASSERT_EQ(list.exit_code, 0) << list.err;
  std::set<std::string> named;
  for (const auto& frame : lines(list.out)) {
    const auto show = run_apo({"kb", "show", frame, "--kb", kShipped, "--json"});
    ASSERT_EQ(show.exit_code, 0) << show.err;
    const json shown = json::parse(show.out);
    for (const json& s : shown["slots"]) {
      for (const char* facet : {"if-needed", "if-added", "shadowed-if-needed"}) {
        if (s.contains(facet)) named.insert(s[facet].get<std::string>());
      }
    }
  }
  EXPECT_GE(named.size(), 15u);
  for (const auto& n : named) {
    EXPECT_TRUE(registered.count(n)) << "demon '" << n << "' is not registered";
  }
}

TEST(KbCommand, TraceValuesAreWholeUnlessTraceWidthIsGiven) {
  const std::string pose =
      "{position: [0.1234567, 0.2345678, 0.3456789], quaternion: [0.7071068, 0.0000001, 0.0000002, "
      "0.7071068]}";
  const std::string dumped =
      R"({"position":[0.1234567,0.2345678,0.3456789],"quaternion":[0.7071068,1e-07,2e-07,0.7071068]})";
  const auto whole = run_apo(
      {"kb", "instantiate", "S-to-A", "--kb", kShipped, "--set", "goal-configuration=" + pose, "--trace"});
  ASSERT_EQ(whole.exit_code, 0) << whole.err;
  EXPECT_NE(whole.err.find("#2 set S-to-A#1.goal-configuration = " + dumped +
                           " [user]  [for: kb instantiate --set goal-configuration="),
            std::string::npos)
      << whole.err;
  const auto cut = run_apo({"kb", "instantiate", "S-to-A", "--kb", kShipped, "--set",
                            "goal-configuration=" + pose, "--trace", "--trace-width", "20"});
  ASSERT_EQ(cut.exit_code, 0) << cut.err;
  EXPECT_NE(cut.err.find("#2 set S-to-A#1.goal-configuration = " + dumped.substr(0, 17) +
                         "... [user]  [for: kb instantiate --set goal-configuration="),
            std::string::npos)
      << cut.err;
  const auto js = run_apo({"kb", "instantiate", "S-to-A", "--kb", kShipped, "--set",
                           "goal-configuration=" + pose, "--trace=json", "--trace-width", "20"});
  ASSERT_EQ(js.exit_code, 0) << js.err;
  EXPECT_EQ(json::parse(lines(js.err).at(1))["value"], json::parse(dumped));
}

TEST(KbCommand, EveryRootFiringNamesWhatAskedForIt) {
  const auto tree =
      run_apo({"kb", "instantiate", "S-to-A", "--kb", kSound, "--get", "twice,goal", "--trace"});
  ASSERT_EQ(tree.exit_code, 0) << tree.err;
  const auto tl = lines(tree.err);
  EXPECT_EQ(tl.at(0), "#1 instance S-to-A#1 of S-to-A  [for: kb instantiate S-to-A]");
  EXPECT_EQ(tl.at(1),
            "#2 enter sum for S-to-A#1.twice (of=[\"approach-distance\",\"approach-distance\"])  [for: kb "
            "instantiate --get twice]");
  const auto js =
      run_apo({"kb", "instantiate", "S-to-A", "--kb", kSound, "--get", "twice,goal", "--trace=json"});
  ASSERT_EQ(js.exit_code, 0) << js.err;
  int roots = 0;
  for (const auto& line : lines(js.err)) {
    const json e = json::parse(line);
    if (e["depth"] == 0 && e["cause"] == 0) {
      ++roots;
      EXPECT_TRUE(e.contains("reason")) << line;
    }
    if (e["event"] == "enter" && e["slot"] == "goal") {
      EXPECT_EQ(e["reason"], "kb instantiate --get goal");
    }
  }
  EXPECT_EQ(roots, 3);
}

TEST(KbCommand, ShowGivesRequiredAndUnits) {
  const auto j = run_apo({"kb", "show", "S-to-E", "--kb", kShipped, "--json"});
  ASSERT_EQ(j.exit_code, 0) << j.err;
  const json s = json::parse(j.out)["slots"];
  EXPECT_EQ(s["end-relation"]["required"], true);
  EXPECT_EQ(s["end-relation"]["type"], "relation-letter");
  EXPECT_EQ(s["approach-distance"]["units"], "m");
  EXPECT_FALSE(s["grasp"].contains("required"));
  const auto t = run_apo({"kb", "show", "S-to-E", "--kb", kShipped});
  EXPECT_NE(t.out.find("  end-relation: value E  type relation-letter  required  from S-to-E"),
            std::string::npos)
      << t.out;
  EXPECT_NE(
      t.out.find("  approach-distance: if-needed kb-parameter {\"name\":\"approach-distance\"}  type length  "
                 "units m  from task-model"),
      std::string::npos)
      << t.out;
  const auto typo = run_apo({"kb", "show", "S-to-EE", "--kb", kShipped});
  EXPECT_EQ(typo.exit_code, 2);
  EXPECT_NE(typo.err.find("unknown frame 'S-to-EE'; did you mean S-to-E"), std::string::npos) << typo.err;
}

TEST(KbCommand, QuerySelectsByDemonAndFacetAndShowsTheFacetOfUnfilledSlots) {
  const auto r = run_apo({"kb", "query", "--kb", kShipped, "--uses-demon", "insertion-axis", "--select",
                          "end-relation,approach-direction"});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_EQ(r.out,
            "A-to-E\tE\tif-needed insertion-axis\tapproach-direction\n"
            "B-to-E\tE\tif-needed insertion-axis\tapproach-direction\n"
            "C-to-E\tE\tif-needed insertion-axis\tapproach-direction\n"
            "D-to-E\tE\tif-needed insertion-axis\tapproach-direction\n"
            "S-to-E\tE\tif-needed insertion-axis\tapproach-direction\n");
  const auto j =
      run_apo({"kb", "query", "--kb", kShipped, "--is-a", "task-model", "--where", "end-relation=S",
               "--has-facet", "if-needed", "--select", "goal-configuration", "--json"});
  ASSERT_EQ(j.exit_code, 0) << j.err;
  const json rows = json::parse(j.out);
  ASSERT_EQ(rows.size(), 2u) << j.out;
  EXPECT_EQ(rows[0]["frame"], "A-to-S");
  EXPECT_EQ(rows[0]["goal-configuration"], json::parse(R"({"if-needed": "offset-along"})"));
  EXPECT_NE(std::find(rows[0]["slots"].begin(), rows[0]["slots"].end(), "approach-distance"),
            rows[0]["slots"].end());
  const auto typo = run_apo({"kb", "query", "--kb", kShipped, "--where", "end-relaton=E"});
  EXPECT_EQ(typo.exit_code, 2);
  EXPECT_EQ(typo.err, "--where: no frame declares slot 'end-relaton'; did you mean end-relation?\n");
  const auto demon = run_apo({"kb", "query", "--kb", kShipped, "--uses-demon", "insertion-axes"});
  EXPECT_EQ(demon.exit_code, 2);
  EXPECT_EQ(demon.err, "--uses-demon: unknown demon 'insertion-axes'; did you mean insertion-axis?\n");
  const auto help = run_apo({"kb", "query", "--help"});
  EXPECT_NE(help.out.find("--uses-demon NAME"), std::string::npos) << help.out;
}

TEST(KbCommand, GraphDrawsAssemblyArcsUnlessAllAndPrintsJson) {
  const auto j = run_apo({"kb", "graph", "--kb", kShipped, "--json"});
  ASSERT_EQ(j.exit_code, 0) << j.err;
  const json g = json::parse(j.out);
  // The thirteen arcs of Table I and the S-to-A-fragile variant.
  EXPECT_EQ(g["edges"].size(), 14u);
  EXPECT_EQ(g["nodes"], json::parse(R"(["A", "B", "C", "D", "E", "F", "G", "H", "S"])"));
  for (const json& e : g["edges"]) {
    EXPECT_EQ(e["kind"], "assembly") << e;
  }
  EXPECT_EQ(g["edges"][0], json::parse(R"({"task-model": "A-to-B", "start": "A", "end": "B",
                                          "action": "move", "kind": "assembly"})"));
  const auto all = run_apo({"kb", "graph", "--kb", kShipped, "--json", "--all"});
  ASSERT_EQ(all.exit_code, 0) << all.err;
  EXPECT_EQ(json::parse(all.out)["edges"].size(), 16u);
  const auto dot = run_apo({"kb", "graph", "--kb", kShipped});
  EXPECT_EQ(dot.out.find("A-to-S"), std::string::npos) << dot.out;
  EXPECT_NE(run_apo({"kb", "graph", "--kb", kShipped, "--all"})
                .out.find("\"A\" -> \"S\" [label=\"A-to-S\\nmove\"]"),
            std::string::npos);
}

TEST(KbCommand, TreePrintsTheIsAHierarchyWithEachFramesDoc) {
  const auto r = run_apo({"kb", "tree", "--kb", kSound});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_EQ(r.out,
            "motion-macro\n"
            "  move\n"
            "  move-to-contact\n"
            "relation  -- A contact relation.\n"
            "  A\n"
            "  B\n"
            "  S\n"
            "task-model  -- An abstract task model.\n"
            "  A-to-B\n"
            "    A-to-A-slide\n"
            "  S-to-A  -- Put the object onto one face.\n");
  const auto j = run_apo({"kb", "tree", "--kb", kShipped, "--is-a", "task-model", "--json"});
  ASSERT_EQ(j.exit_code, 0) << j.err;
  const json t = json::parse(j.out);
  ASSERT_EQ(t.size(), 1u);
  EXPECT_EQ(t[0]["frame"], "task-model");
  EXPECT_EQ(t[0]["children"].size(), 3u);
  EXPECT_EQ(t[0]["children"][0]["frame"], "assembly-task-model");
  EXPECT_EQ(run_apo({"kb", "tree", "--kb", kShipped, "--is-a", "task-modle"}).exit_code, 2);
}

using apo::testing::ShippedKbCopy;

TEST(KbCommand, CheckRefusesTwoEquallySpecificTaskModelsNamingBoth) {
  const ShippedKbCopy copy("S-to-E-twin",
                           "frame: S-to-E-twin\nis-a: assembly-task-model\nslots:\n  start-relation: S\n"
                           "  end-relation: E\n  action: insert-into\n");
  const auto r = run_apo({"kb", "check", "--kb", copy.kb()});
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find(copy.task_file("S-to-E.yaml") + ":1:8: task models S-to-E (" +
                       copy.task_file("S-to-E.yaml") + ":1) and S-to-E-twin (" +
                       copy.task_file("S-to-E-twin.yaml") +
                       ":1) both achieve S to E with the same applies-when conditions"),
            std::string::npos)
      << r.err;
}

TEST(KbCommand, CheckReportsABadApplicabilityConditionAtItsKey) {
  const ShippedKbCopy copy("S-to-E-x",
                           "frame: S-to-E-x\nis-a: S-to-E\nslots:\n  applies-when:\n    value:\n"
                           "      object-slots: {max-contact-force: {below: light}}\n");
  const auto r = run_apo({"kb", "check", "--kb", copy.kb()});
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(
      r.err.find(copy.task_file("S-to-E-x.yaml") +
                 ":6:49: task model S-to-E-x: applies-when object-slots.max-contact-force.below must be a "
                 "number, found \"light\""),
      std::string::npos)
      << r.err;
}

TEST(KbCommand, CheckWarnsOfAnUnconditionalSiblingOfAConditionalVariant) {
  // S-to-A-deep and the shipped S-to-A-fragile are both is-a S-to-A: for a glass block both would apply.
  const ShippedKbCopy copy("S-to-A-deep",
                           "frame: S-to-A-deep\nis-a: S-to-A\nslots:\n  approach-distance: 0.05\n");
  const auto r = run_apo({"kb", "check", "--kb", copy.kb()});
  EXPECT_EQ(r.exit_code, 0) << r.err;
  EXPECT_NE(r.err.find(": warning: task models S-to-A-deep (" + copy.task_file("S-to-A-deep.yaml") +
                       ":1) and S-to-A-fragile (" + copy.task_file("S-to-A-fragile.yaml") +
                       ":6) both achieve S to A, neither is-a the other, and S-to-A-deep applies wherever "
                       "S-to-A-fragile does"),
            std::string::npos)
      << r.err;
}

// A gripper frame with an impossible size, and one whose opening range is empty: `kb check` refuses each
// at its value's file:line:col and exits 2; `apo plan` refuses the same knowledge base.
TEST(KbCommand, CheckRefusesAGripperWithANegativeSizeOrMinOpeningAboveMaxAtFileLineColumn) {
  const apo::testing::ShippedKbCopy copy("gripper-sizes");
  const auto [line, column] = copy.edit("grippers.yaml", "cup-radius: 0.015", "cup-radius: -0.015");
  ASSERT_GT(line, 0);
  const auto [min_line, min_column] = copy.edit("grippers.yaml", "min-opening: 0.005", "min-opening: 0.5");
  ASSERT_GT(min_line, 0);
  const std::string file = copy.kb() + "/grippers.yaml";
  const auto r = run_apo({"kb", "check", "--kb", copy.kb()});
  EXPECT_EQ(r.exit_code, 2) << r.err;
  EXPECT_EQ(r.out, "");
  EXPECT_NE(
      r.err.find(file + ":" + std::to_string(line) + ":" + std::to_string(column + 12) +
                 ": gripper standard-suction: slot 'cup-radius' must be a finite number above 0 (m), got "
                 "-0.015"),
      std::string::npos)
      << r.err;
  EXPECT_NE(
      r.err.find(file + ":" + std::to_string(min_line) + ":" + std::to_string(min_column + 13) +
                 ": gripper standard-jaw: slot 'min-opening' must not exceed max-opening (0.12 m), got 0.5"),
      std::string::npos)
      << r.err;
  const auto plan = run_apo(
      {"plan", std::string(APO_SOURCE_DIR) + "/examples/corner/demonstration.yaml", "--kb", copy.kb()});
  EXPECT_EQ(plan.exit_code, 2) << plan.err;
  EXPECT_NE(plan.err.find(file + ":"), std::string::npos) << plan.err;
}

TEST(KbCommand, CheckRefusesAnObjectListingAGripperThatDoesNotExist) {
  const apo::testing::ShippedKbCopy copy("gripper-names");
  const auto [line, column] =
      copy.edit("objects/cube.yaml", "[standard-jaw, standard-suction]", "[standard-jaw, vacuum]");
  ASSERT_GT(line, 0);
  const auto r = run_apo({"kb", "check", "--kb", copy.kb()});
  EXPECT_EQ(r.exit_code, 2) << r.err;
  EXPECT_NE(
      r.err.find(copy.kb() + "/objects/cube.yaml:" + std::to_string(line) + ":" + std::to_string(column) +
                 ": object cube: slot 'grippers' names \"vacuum\", which is no gripper"),
      std::string::npos)
      << r.err;
}

// kb graph --svg: Graphviz's drawing of the same edges as the JSON, one per task model, by id.
TEST(KbCommand, GraphSvgHasOneEdgePerTaskModelOfTheJson) {
  const apo::testing::ScratchFolder scratch("kb-graph-svg");
  for (const bool all : {false, true}) {
    const std::string svg = (scratch / (all ? "all.svg" : "graph.svg")).string();
    std::vector<std::string> args = {"kb", "graph", "--kb", kShipped, "--svg", svg};
    if (all) args.push_back("--all");
    const auto r = run_apo(args);
    ASSERT_EQ(r.exit_code, 0) << r.err;
    EXPECT_EQ(r.out, "");
    args.erase(args.begin() + 4, args.begin() + 6);
    args.push_back("--json");
    const json g = json::parse(run_apo(args).out);
    std::multiset<std::string> expected, drawn;
    for (const json& e : g["edges"]) expected.insert("arc-" + e["task-model"].get<std::string>());
    const auto root = apo::testing::parse_xml(apo::testing::read_text(svg));
    for (const auto* e : root.with_class("task-model-arc")) drawn.insert(e->attribute("id"));
    EXPECT_EQ(drawn, expected) << (all ? "--all" : "assembly arcs");
    EXPECT_EQ(drawn.size(), all ? 16u : 14u);
  }
}

TEST(KbCommand, GraphSvgToAFolderThatDoesNotExistExitsTwo) {
  const apo::testing::ScratchFolder scratch("kb-graph-svg");
  const auto r = run_apo({"kb", "graph", "--kb", kShipped, "--svg", (scratch / "no" / "g.svg").string()});
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_FALSE(std::filesystem::exists(scratch / "no"));
}

}  // namespace
