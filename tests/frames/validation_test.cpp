#include "engine/frames/validation.hpp"

#include <gtest/gtest.h>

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
  EXPECT_EQ(
      strings(check_directory("tests/frames/data/bad", registry())),
      (std::vector<std::string>{
          d + "frames.yaml:5:16: unknown type 'strng' of slot 'name' in frame 'base'" + types,
          d + "frames.yaml:8:7: unknown parent 'task-modle' of frame 'child'",
          d + "frames.yaml:12:8: duplicate frame 'base' (first defined at " + d + "frames.yaml:1:8)",
          d + "frames.yaml:19:7: is-a cycle: loop-a -> loop-b -> loop-a",
          d + "frames.yaml:24:10: unknown facet 'defualt' in slot 'size' of frame 'faceted' (facets: value, "
              "default, if-needed, if-added, type, doc, args; write a map value as {value: {...}})",
          d + "frames.yaml:25:18: value 2.5 of slot 'count' in frame 'faceted' is not of type 'integer' "
              "(type "
              "from frame 'base')",
          d + "frames.yaml:26:21: unknown demon 'no-such-demon' (slot 'goal' of frame 'faceted')",
          d + "frames.yaml:29:18: argument 'from' of slot 'other' in frame 'faceted' names 'nowhere', which "
              "is "
              "no slot of frame 'faceted'",
          d + "frames.yaml:29:34: demon 'copy' takes no argument 'extra' (it takes: from)",
          d + "more.yaml:2:1: unknown key 'colour' in frame 'unknown-key' (keys: frame, is-a, doc, slots)",
          d + "more.yaml:12:8: warning: frame 'both' inherits slot 'x' from both 'left' (default: 1) and "
              "'right' "
              "(default: 2), neither more specific; 'left' wins by is-a order: define the slot in 'both' to "
              "choose",
          d + "syntax.yaml:4:4: YAML syntax error: end of sequence flow not found",
      }));
}

TEST(Validation, MissingArgumentsAndArgsWithoutDemon) {
  EXPECT_EQ(check_text("frame: f\nslots:\n  a: {if-needed: offset, args: {from: b}}\n  b: 1\n  c: {value: 2, "
                       "args: {x: b}}\n"),
            (std::vector<std::string>{"kb/x.yaml:3:18: demon 'offset' needs argument 'distance': bind it in "
                                      "args of slot 'a' or give frame "
                                      "'f' a slot 'distance'",
                                      "kb/x.yaml:5:27: 'args' in slot 'c' of frame 'f' but the slot names no "
                                      "demon (if-needed or if-added)"}));
  // An unbound argument is found as the slot of the same name; optional ones may be missing.
  EXPECT_TRUE(
      check_text("frame: f\nslots:\n  a: {if-needed: offset, args: {from: b}}\n  b: 1\n  distance: 2\n")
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
{frame: parent, slots: {s: text, r: {type: relation}}}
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
slots: {x: {default: 0}}
---
{frame: left, is-a: top, slots: {x: {default: 1}}}
---
{frame: right, is-a: top, slots: {x: {if-needed: copy, args: {from: y}}, y: 1}}
---
{frame: same-l, slots: {z: 1}}
---
{frame: same-r, slots: {z: 1}}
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
