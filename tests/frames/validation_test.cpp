#include "engine/frames/validation.hpp"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include "engine/frames/demon_context.hpp"

namespace apo::frames {
namespace {

DemonRegistry registry() {
  DemonRegistry r;
  r.add({"copy", {{"from"}}, "", [](DemonContext& c) { return c.arg("from"); }});
  r.add({"sum", {{"of"}}, "", [](DemonContext&) { return Value(0); }});
  r.add({"offset", {{"from"}, {"distance"}, {"label", false}}, "", [](DemonContext&) { return Value(); }});
  return r;
}

std::vector<std::string> strings(const std::vector<Diagnostic>& d) {
  std::vector<std::string> out;
  for (const auto& x : d) out.push_back(x.str());
  return out;
}

std::vector<std::string> check_text(const std::string& yaml) {
  std::vector<Diagnostic> d;
  const auto kb = KnowledgeBase::from_texts({{"kb/x.yaml", yaml}}, d);
  EXPECT_TRUE(d.empty()) << d.front().str();
  return strings(check(kb, registry()));
}

TEST(Validation, SoundKnowledgeBaseHasNoProblems) {
  EXPECT_TRUE(check_directory("tests/frames/data/sound", registry()).empty());
}

// Every problem of every file, in one run, sorted by place.
TEST(Validation, ReportsEveryProblemOfADirectoryWithItsPlace) {
  const std::string d = "tests/frames/data/bad/";
  const std::string types =
      " (types: number, integer, string, boolean, list, map, any, frame, length, path, pose, direction, "
      "grasp, or a "
      "frame name)";
  const std::string undeclared =
      "gives it a type; declare it with type and doc in the frame that introduces it";
  EXPECT_EQ(
      strings(check_directory("tests/frames/data/bad", registry())),
      (std::vector<std::string>{
          d + "frames.yaml:5:16: unknown type 'strng' of slot 'name' in frame 'base'" + types +
              "; did you mean string?",
          d + "frames.yaml:8:7: unknown parent 'task-modle' of frame 'child'",
          d +
              "frames.yaml:10:3: slot 'size' of frame 'child' is declared nowhere: no frame of its is-a "
              "chain " +
              undeclared,
          d + "frames.yaml:12:8: duplicate frame 'base' (first defined at " + d + "frames.yaml:1:8)",
          d + "frames.yaml:19:7: is-a cycle: loop-a -> loop-b -> loop-a",
          d + "frames.yaml:24:10: unknown facet 'defualt' in slot 'size' of frame 'faceted' (facets: value, "
              "default, if-needed, if-added, type, doc, required, units, args); did you mean default?",
          d + "frames.yaml:25:18: value 2.5 of slot 'count' in frame 'faceted' is not of type 'integer' "
              "(type from frame 'base')",
          d +
              "frames.yaml:26:3: slot 'goal' of frame 'faceted' is declared nowhere: no frame of its is-a "
              "chain (base) " +
              undeclared,
          d + "frames.yaml:26:21: unknown demon 'no-such-demon' (slot 'goal' of frame 'faceted') (registered "
              "demons: copy, offset, sum)",
          d +
              "frames.yaml:27:3: slot 'other' of frame 'faceted' is declared nowhere: no frame of its is-a "
              "chain (base) " +
              undeclared,
          d + "frames.yaml:29:18: argument 'from' of slot 'other' in frame 'faceted' names 'nowhere', which "
              "is no slot of frame 'faceted'",
          d + "frames.yaml:29:34: demon 'copy' takes no argument 'extra' (it takes: from)",
          d + "more.yaml:2:1: unknown key 'colour' in frame 'unknown-key' (keys: frame, is-a, doc, abstract, "
              "slots)",
          d + "more.yaml:6:3: slot 'x' of frame 'left' is declared nowhere: no frame of its is-a chain " +
              undeclared,
          d + "more.yaml:10:3: slot 'x' of frame 'right' is declared nowhere: no frame of its is-a chain " +
              undeclared,
          d + "more.yaml:12:8: warning: frame 'both' inherits slot 'x' from both 'left' (default: 1) and "
              "'right' (default: 2), neither more specific; 'left' wins by is-a order: define the slot in "
              "'both' to choose",
          d + "syntax.yaml:4:4: YAML syntax error: end of sequence flow not found",
      }));
}

TEST(Validation, MissingArgumentsAndArgsWithoutDemon) {
  EXPECT_EQ(
      check_text("frame: f\nslots:\n  a: {if-needed: offset, args: {from: b}, type: any}\n  b: {value: 1, "
                 "type: number}\n  c: {value: 2, args: {x: b}, type: number}\n"),
      (std::vector<std::string>{"kb/x.yaml:3:18: demon 'offset' needs argument 'distance': bind it in "
                                "args of slot 'a' or give frame "
                                "'f' a slot 'distance'",
                                "kb/x.yaml:5:27: 'args' in slot 'c' of frame 'f' but the slot names no "
                                "demon (if-needed or if-added)"}));
  // An unbound argument is found as the slot of the same name; optional ones may be missing.
  EXPECT_TRUE(
      check_text(
          "frame: f\nslots:\n  a: {if-needed: offset, args: {from: b}, type: any}\n  b: {value: 1, type: "
          "number}\n  distance: {value: 2, type: number}\n")
          .empty());
}

TEST(Validation, ValuesAreCheckedAgainstTheTypeInForce) {
  // A child that types an inherited value; a frame-name type.
  EXPECT_EQ(
      check_text(R"(frame: relation
---
{frame: A, is-a: relation}
---
{frame: macro}
---
{frame: parent, slots: {s: {value: text, type: any}, r: {type: relation}}}
---
{frame: child, is-a: parent, slots: {s: {type: number}, r: A}}
---
{frame: wrong, is-a: parent, slots: {r: macro}}
)"),
      (std::vector<std::string>{
          "kb/x.yaml:9:48: inherited value text of slot 's' in frame 'child' is not of type 'number' (type "
          "from frame 'child')",
          "kb/x.yaml:11:41: value macro of slot 'r' in frame 'wrong' is not of type 'relation' (type from "
          "frame "
          "'parent')"}));
}

TEST(Validation, CrossedInheritanceWarnsOnceWhereTheLinesMeet) {
  const auto d = check_text(R"(frame: top
slots: {x: {default: 0, type: number}}
---
{frame: left, is-a: top, slots: {x: {default: 1}}}
---
{frame: right, is-a: top, slots: {x: {if-needed: copy, args: {from: y}}, y: {value: 1, type: number}}}
---
{frame: same-l, slots: {z: {value: 1, type: number}}}
---
{frame: same-r, slots: {z: {value: 1, type: number}}}
---
{frame: join, is-a: [left, right, same-l, same-r]}
---
{frame: below, is-a: join}
---
{frame: decided, is-a: [left, right], slots: {x: {default: 2}}}
)");
  ASSERT_EQ(d.size(), 1u) << ::testing::PrintToString(d);
  EXPECT_EQ(
      d[0],
      "kb/x.yaml:12:9: warning: frame 'join' inherits slot 'x' from both 'left' (default: 1) and 'right' "
      "(if-needed: copy, args.from: y), neither more specific; 'left' wins by is-a order: define the "
      "slot in 'join' to choose");
}

// The S-to-E of the issue: a variant that misspells the inherited approach-distance.
TEST(Validation, SlotThatNoFrameOfTheChainDeclaresIsAnErrorWithTheNearestDeclaredName) {
  EXPECT_EQ(
      check_text(R"(frame: task-model
slots:
  approach-distance: {type: length, default: 0.03}
  approach-direction: {type: direction}
---
{frame: S-to-E, is-a: task-model}
---
frame: S-to-E-deep
is-a: S-to-E
slots:
  aproach-distance: 0.05
  brand-new: {type: number, default: 1}
)"),
      (std::vector<std::string>{
          "kb/x.yaml:11:3: slot 'aproach-distance' of frame 'S-to-E-deep' is declared nowhere: no frame "
          "of its is-a chain (S-to-E, task-model) gives it a type; declare it with type and doc in the "
          "frame that introduces it; did you mean approach-distance?"}));
  // A slot introduced without a type in the root frame is an error there, not in its descendants.
  EXPECT_EQ(check_text("{frame: top, slots: {x: 1}}\n---\n{frame: below, is-a: top, slots: {x: 2}}\n"),
            (std::vector<std::string>{"kb/x.yaml:1:22: slot 'x' of frame 'top' is declared nowhere: no frame "
                                      "of its is-a chain gives it a type; declare it with type and doc in "
                                      "the frame that introduces it"}));
}

// 10^5 slots that no frame declares, under a parent of 100 typed ones: each is reported once, and the
// misspelt one still gets its suggestion. (Listing the frame's slots again for each message made this
// quadratic; bench/frames/large_input_bench.cpp measures how it grows.)
TEST(Validation, HundredThousandUndeclaredSlotsAreEachReportedWithTheirSuggestion) {
  std::string yaml = "frame: p\nslots:\n";
  for (int i = 0; i < 100; ++i) yaml += "  slot-" + std::to_string(i) + ": {type: number, doc: d}\n";
  yaml += "---\nframe: f\nis-a: p\nslots:\n  slot_42: 1\n";
  for (int i = 0; i < 100000; ++i) yaml += "  s" + std::to_string(i) + ": 1\n";
  const auto found = check_text(yaml);
  ASSERT_EQ(found.size(), 100001u);
  EXPECT_EQ(found.front().rfind("kb/x.yaml:107:3: slot 'slot_42' of frame 'f' is declared nowhere", 0), 0u)
      << found.front();
  EXPECT_NE(found.front().find("; did you mean slot-42?"), std::string::npos) << found.front();
  EXPECT_EQ(found.back().rfind("kb/x.yaml:100107:3: slot 's99999' of frame 'f' is declared nowhere", 0), 0u)
      << found.back();
}

TEST(Validation, ConcreteFrameMissingARequiredSlotIsAnErrorAtItsOwnFrameLine) {
  // S-to-E has a variant, and is still concrete: it is instantiated itself when the variant does not apply.
  EXPECT_EQ(check_text(R"(frame: task-model
abstract: true
slots:
  end-relation: {type: string, required: true}
  kind: {type: string, required: true, default: assembly}
---
frame: S-to-E
is-a: task-model
---
frame: S-to-E-deep
is-a: S-to-E
slots: {end-relation: E}
---
frame: computed
is-a: task-model
slots:
  end-relation: {if-needed: copy, args: {from: kind}}
---
frame: template
is-a: task-model
abstract: true
)"),
            (std::vector<std::string>{
                "kb/x.yaml:7:8: frame 'S-to-E' does not fill required slot 'end-relation' (required by frame "
                "'task-model' at kb/x.yaml:4:42): give it a value, a default or an if-needed demon, or mark "
                "the frame 'abstract: true'"}));
}

TEST(Validation, EnumeratedTypeRefusesAValueOutsideItsValuesAndNamesThem) {
  const std::string kb = R"(frame: enumeration
slots: {values: {type: list}}
---
{frame: letter, is-a: enumeration, slots: {values: [S, A, E]}}
---
{frame: task-model, slots: {end-relation: {type: letter}}}
---
{frame: S-to-E, is-a: task-model, slots: {end-relation: E}}
---
{frame: S-to-Q, is-a: task-model, slots: {end-relation: Q}}
)";
  EXPECT_EQ(check_text(kb), (std::vector<std::string>{
                                "kb/x.yaml:10:57: value Q of slot 'end-relation' in frame 'S-to-Q' is not of "
                                "type 'letter' (type from frame 'task-model'); one of: S, A, E"}));
  const auto loaded = KnowledgeBase::from_text(kb);
  EXPECT_TRUE(fits_type(loaded, "letter", Value("A")));
  EXPECT_FALSE(fits_type(loaded, "letter", Value("Q")));
  EXPECT_FALSE(fits_type(loaded, "letter", Value("letter"))) << "an enumeration is not its frame's names";
  ASSERT_NE(enumeration_values(loaded, "letter"), nullptr);
  EXPECT_EQ(enumeration_values(loaded, "task-model"), nullptr);
}

TEST(Validation, PathValueMustNameAFileRelativeToTheFileOfTheFrame) {
  // kb/objects/o.yaml names ../models/here.obj (present) and ../models/gone.obj (absent).
  const std::filesystem::path dir = std::filesystem::path(::testing::TempDir()) / "validation_path_kb";
  std::filesystem::remove_all(dir);
  std::filesystem::create_directories(dir / "kb" / "objects");
  std::filesystem::create_directories(dir / "models");
  std::ofstream(dir / "models" / "here.obj") << "v 0 0 0\n";
  std::filesystem::create_directories(dir / "models" / "folder.obj");
  std::ofstream(dir / "kb" / "objects" / "o.yaml") << R"(frame: object
slots: {mesh: {type: path}}
---
{frame: here, is-a: object, slots: {mesh: ../../models/here.obj}}
---
{frame: gone, is-a: object, slots: {mesh: ../../models/gone.obj}}
---
{frame: folder, is-a: object, slots: {mesh: ../../models/folder.obj}}
)";
  const std::string file = (dir / "kb" / "objects" / "o.yaml").string();
  const auto d = strings(check_directory(dir / "kb", registry()));
  ASSERT_EQ(d.size(), 2u) << ::testing::PrintToString(d);
  EXPECT_EQ(d[0],
            file + ":6:43: file '../../models/gone.obj' of slot 'mesh' in frame 'gone' does not exist " +
                "(looked for " + (dir / "models" / "gone.obj").string() + ", relative to the frame's file)");
  EXPECT_EQ(d[1].rfind(file + ":8:45: file '../../models/folder.obj'", 0), 0u) << d[1];
}

TEST(Validation, UnknownDemonAndArgumentSlotSuggestTheNearestNames) {
  EXPECT_EQ(check_text(R"(frame: f
slots:
  start-relation: {type: string, default: S}
  a: {type: string, if-needed: cpy, args: {from: start-relaton}}
  b: {type: string, if-needed: my-new-demon}
)"),
            (std::vector<std::string>{
                "kb/x.yaml:4:32: unknown demon 'cpy' (slot 'a' of frame 'f'); did you mean copy?",
                "kb/x.yaml:4:50: argument 'from' of slot 'a' in frame 'f' names 'start-relaton', which is no "
                "slot of frame 'f'; did you mean start-relation?",
                "kb/x.yaml:5:32: unknown demon 'my-new-demon' (slot 'b' of frame 'f') (registered demons: "
                "copy, offset, sum)"}));
}

TEST(Validation, TypesFitTheirValues) {
  const auto kb =
      KnowledgeBase::from_text("{frame: relation}\n---\n{frame: A, is-a: relation}\n---\n{frame: Q}\n");
  EXPECT_TRUE(fits_type(kb, "number", Value(1.5)));
  EXPECT_FALSE(fits_type(kb, "number", Value("1.5")));
  EXPECT_TRUE(fits_type(kb, "integer", Value(2.0)));
  EXPECT_FALSE(fits_type(kb, "integer", Value(2.5)));
  EXPECT_TRUE(fits_type(kb, "direction", Value::array({0, 0, 1})));
  EXPECT_FALSE(fits_type(kb, "direction", Value::array({0, 1})));
  EXPECT_TRUE(fits_type(kb, "pose", Value::object()));
  EXPECT_TRUE(fits_type(kb, "relation", Value("A")));
  EXPECT_TRUE(fits_type(kb, "relation", Value("relation")));
  EXPECT_FALSE(fits_type(kb, "relation", Value("Q")));
  EXPECT_FALSE(fits_type(kb, "relation", Value("missing")));
  EXPECT_TRUE(fits_type(kb, "frame", Value("Q")));
  EXPECT_TRUE(fits_type(kb, "boolean", Value(nullptr))) << "null fits every type";
  EXPECT_TRUE(known_type(kb, "relation"));
  EXPECT_FALSE(known_type(kb, "strng"));
}

}  // namespace
}  // namespace apo::frames
