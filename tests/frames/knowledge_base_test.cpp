#include "engine/frames/knowledge_base.hpp"

#include <gtest/gtest.h>
#include <sys/resource.h>
#include <sys/stat.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <iostream>

#include "engine/frames/frame_loader.hpp"
#include "engine/frames/limits.hpp"
#include "tests/support/sanitizer.hpp"
#include "tests/support/scratch_folder.hpp"

namespace apo::frames {
namespace {

std::vector<Diagnostic> problems(const std::string& yaml) {
  std::vector<Diagnostic> d;
  KnowledgeBase::from_texts({{"kb/x.yaml", yaml}}, d);
  return d;
}

std::vector<std::string> strings(const std::vector<Diagnostic>& d) {
  std::vector<std::string> out;
  for (const auto& x : d) out.push_back(x.str());
  return out;
}

TEST(KnowledgeBase, ReadsFacetsBareValuesAndTypedScalars) {
  const auto kb = KnowledgeBase::from_text(R"(frame: S-to-A
doc: Put it down.
slots:
  start-relation: S
  count: 3
  ratio: 0.5
  flag: true
  quoted: "3"
  nothing:
  list: [1, two]
  approach-distance: {default: 0.03, type: number, doc: metres}
  goal: {if-needed: pose-in-post-world}
  approach:
    if-needed: offset-along
    args: {from: goal, distance: 0.05, label: {value: goal}}
  map: {value: {position: [0, 0, 1]}}
)",
                                           "kb/t.yaml");
  const Frame& f = kb.frame("S-to-A");
  EXPECT_EQ(f.doc(), "Put it down.");
  EXPECT_EQ(f.where().str(), "kb/t.yaml:1:8");
  EXPECT_EQ(*f.static_value("start-relation"), Value("S"));
  EXPECT_TRUE(f.static_value("count")->is_number_integer());
  EXPECT_EQ(*f.static_value("ratio"), Value(0.5));
  EXPECT_EQ(*f.static_value("flag"), Value(true));
  EXPECT_EQ(*f.static_value("quoted"), Value("3"));
  EXPECT_EQ(f.static_value("nothing"), nullptr);
  ASSERT_NE(f.slot("nothing"), nullptr);
  EXPECT_EQ(*f.static_value("list"), Value::parse(R"([1, "two"])"));
  EXPECT_EQ(*f.static_value("approach-distance"), Value(0.03));
  EXPECT_EQ(*f.static_value("map"), Value::parse(R"({"position": [0, 0, 1]})"));
  const EffectiveSlot& a = *f.slot("approach");
  ASSERT_NE(a.if_needed, nullptr);
  EXPECT_EQ(a.if_needed->if_needed->demon, "offset-along");
  EXPECT_EQ(a.if_needed->if_needed->where.str(), "kb/t.yaml:14:16");
  const SlotDefinition& d = *a.if_needed;
  ASSERT_EQ(d.args.size(), 3u);
  EXPECT_TRUE(d.arg("from")->is_slot);
  EXPECT_EQ(d.arg("from")->slot, "goal");
  EXPECT_FALSE(d.arg("distance")->is_slot);
  EXPECT_EQ(d.arg("distance")->constant, Value(0.05));
  EXPECT_FALSE(d.arg("label")->is_slot);
  EXPECT_EQ(d.arg("label")->constant, Value("goal"));
  EXPECT_EQ(f.slot("approach-distance")->type->type->value, "number");
  EXPECT_EQ(f.slot("approach-distance")->doc->doc->value, "metres");
  EXPECT_EQ(f.slot("approach-distance")->first->where.str(), "kb/t.yaml:11:3");
}

TEST(KnowledgeBase, OwnSlotsComeFirstThenInheritedInLinearisationOrder) {
  const auto kb = KnowledgeBase::from_text(R"(
{frame: base, slots: {a: 1, b: 2}}
---
{frame: mid, is-a: base, slots: {c: 3, a: 10}}
---
{frame: leaf, is-a: mid, slots: {d: 4}}
)");
  std::vector<std::string> order;
  for (const auto& s : kb.frame("leaf").slots()) order.push_back(s.name);
  EXPECT_EQ(order, (std::vector<std::string>{"d", "c", "a", "b"}));
  EXPECT_EQ(*kb.frame("leaf").static_value("a"), Value(10));
  EXPECT_EQ(kb.frame("leaf").slot("a")->value->frame->name(), "mid");
  EXPECT_EQ(kb.frame("leaf").slot("b")->value->frame->name(), "base");
}

TEST(KnowledgeBase, FindsFramesAndDescendantsSortedByName) {
  const auto kb = KnowledgeBase::from_text(
      "{frame: t}\n---\n{frame: z, is-a: t}\n---\n{frame: m, is-a: z}\n---\n{frame: o}\n");
  EXPECT_EQ(kb.size(), 4u);
  EXPECT_EQ(kb.find("nope"), nullptr);
  EXPECT_THROW(kb.frame("nope"), InputError);
  const auto d = kb.descendants(kb.frame("t"));
  ASSERT_EQ(d.size(), 2u);
  EXPECT_EQ(d[0]->name(), "m");
  EXPECT_EQ(d[1]->name(), "z");
  EXPECT_EQ(kb.frames().front()->name(), "m");
}

TEST(KnowledgeBase, YamlSyntaxErrorNamesItsPlace) {
  EXPECT_EQ(strings(problems("frame: broken\nslots:\n  a: [1, 2\n  b: 3\n")),
            (std::vector<std::string>{"kb/x.yaml:4:4: YAML syntax error: end of sequence flow not found"}));
}

TEST(KnowledgeBase, UnknownParentIsReportedAtTheParentName) {
  EXPECT_EQ(strings(problems("frame: task-model\n---\nframe: S-to-Q\nis-a: [task-model, task-modle]\n")),
            (std::vector<std::string>{
                "kb/x.yaml:4:20: unknown parent 'task-modle' of frame 'S-to-Q'; did you mean task-model?"}));
}

TEST(KnowledgeBase, IsACycleNamesTheWholeChain) {
  EXPECT_EQ(strings(problems("frame: a\nis-a: c\n---\nframe: b\nis-a: a\n---\nframe: c\nis-a: b\n")),
            (std::vector<std::string>{"kb/x.yaml:5:7: is-a cycle: a -> c -> b -> a"}));
  EXPECT_EQ(strings(problems("frame: self\nis-a: self\n")),
            (std::vector<std::string>{"kb/x.yaml:2:7: is-a cycle: self -> self"}));
}

TEST(KnowledgeBase, DuplicateFrameNamesTheFirstDefinition) {
  std::vector<Diagnostic> d;
  KnowledgeBase::from_texts({{"kb/a.yaml", "frame: block\n"}, {"kb/b.yaml", "doc: x\nframe: block\n"}}, d);
  EXPECT_EQ(
      strings(d),
      (std::vector<std::string>{"kb/b.yaml:2:8: duplicate frame 'block' (first defined at kb/a.yaml:1:8)"}));
}

TEST(KnowledgeBase, UnknownFacetAndKeyAreReportedWhereWritten) {
  EXPECT_EQ(
      strings(problems("frame: f\ncolour: red\nslots:\n  size: {defualt: 2}\n")),
      (std::vector<std::string>{
          "kb/x.yaml:2:1: unknown key 'colour' in frame 'f' (keys: frame, is-a, doc, abstract, slots)",
          "kb/x.yaml:4:10: unknown facet 'defualt' in slot 'size' of frame 'f' (facets: value, default, "
          "if-needed, if-added, type, doc, required, units, args); did you mean default?"}));
  // Nothing near: the hint on map values instead.
  EXPECT_EQ(
      strings(problems("frame: f\nslots:\n  pose: {position: [0, 0, 0]}\n")),
      (std::vector<std::string>{
          "kb/x.yaml:3:10: unknown facet 'position' in slot 'pose' of frame 'f' (facets: value, default, "
          "if-needed, if-added, type, doc, required, units, args); write a map value as {value: {...}}"}));
}

TEST(KnowledgeBase, RequiredUnitsAndAbstractAreRead) {
  const auto kb = KnowledgeBase::from_text(R"(frame: task-model
abstract: true
slots:
  end-relation: {type: string, required: true}
  speed: {type: number, units: m/s, default: 0.01}
---
{frame: S-to-E, is-a: task-model, slots: {end-relation: E}}
)");
  EXPECT_TRUE(kb.frame("task-model").is_abstract());
  EXPECT_FALSE(kb.frame("S-to-E").is_abstract()) << "abstract is not inherited";
  const EffectiveSlot* end = kb.frame("S-to-E").slot("end-relation");
  ASSERT_NE(end->required, nullptr);
  EXPECT_TRUE(end->required->required->value);
  EXPECT_EQ(end->required->frame->name(), "task-model");
  const EffectiveSlot* speed = kb.frame("S-to-E").slot("speed");
  ASSERT_NE(speed->units, nullptr);
  EXPECT_EQ(speed->units->units->value, "m/s");
  EXPECT_EQ(speed->required, nullptr);
  EXPECT_EQ(
      strings(problems("frame: f\nabstract: maybe\nslots:\n  x: {required: yes-please}\n")),
      (std::vector<std::string>{"kb/x.yaml:2:11: 'abstract' of frame 'f' must be true or false",
                                "kb/x.yaml:4:17: facet 'required' of slot 'x' in frame 'f' must be true "
                                "or false, got yes-please"}));
}

TEST(KnowledgeBase, UnknownParentAndFrameSuggestTheNearestName) {
  EXPECT_EQ(strings(problems("frame: task-model\n---\nframe: S-to-E\nis-a: task-modle\n")),
            (std::vector<std::string>{
                "kb/x.yaml:4:7: unknown parent 'task-modle' of frame 'S-to-E'; did you mean task-model?"}));
  const auto kb = KnowledgeBase::from_text("frame: S-to-E\n---\nframe: S-to-A\n");
  try {
    kb.frame("S-to-F");
    FAIL() << "no error";
  } catch (const InputError& e) {
    EXPECT_EQ(std::string(e.what()), "unknown frame 'S-to-F'; did you mean S-to-A or S-to-E?");
  }
}

TEST(KnowledgeBase, BadShapesAreReported) {
  const auto d = strings(problems(R"(slots: {a: 1}
---
frame: f
is-a: {a: b}
slots: [1, 2]
---
frame: g
slots:
  a: {if-needed: [x]}
  a: 2
)"));
  EXPECT_EQ(d, (std::vector<std::string>{
                   "kb/x.yaml:1:1: a frame document needs 'frame: NAME'",
                   "kb/x.yaml:4:7: 'is-a' of frame 'f' must be a frame name or a list of names",
                   "kb/x.yaml:5:8: 'slots' of frame 'f' must be a map SLOT: VALUE-OR-FACETS",
                   "kb/x.yaml:9:18: facet 'if-needed' of slot 'a' in frame 'g' must name a demon",
                   "kb/x.yaml:10:3: duplicate slot 'a' in frame 'g'"}));
}

TEST(KnowledgeBase, LoadThrowsTheFirstProblemAndCountsTheRest) {
  const apo::testing::ScratchFolder dir("kb");
  dir.write("a.yaml", "frame: a\nis-a: nope\n");
  dir.write("sub/b.yaml", "frame: b\nis-a: nada\n");
  dir.write("ignored.txt", "not yaml: [");
  try {
    KnowledgeBase::load(dir.path());
    ADD_FAILURE() << "no throw";
  } catch (const InputError& e) {
    EXPECT_EQ(e.where().str(), (dir / "a.yaml").string() + ":2:7");
    EXPECT_EQ(e.message(), "unknown parent 'nope' of frame 'a' (and 1 more problems: run 'apo kb check')");
  }
  std::vector<Diagnostic> d;
  const auto kb = KnowledgeBase::load(dir.path(), d);
  EXPECT_EQ(d.size(), 2u);
  EXPECT_EQ(kb.size(), 2u);
  EXPECT_EQ(kb.files().size(), 2u);
  EXPECT_THROW(KnowledgeBase::load(dir / "missing"), InputError);
}

// The first problem of one frame file, as "file:line:column: message" ("" when it loads).
std::string first_problem(const std::string& yaml) {
  try {
    KnowledgeBase::from_text(yaml, "kb/x.yaml");
  } catch (const InputError& e) {
    return e.where().str() + ": " + e.message();
  }
  return "";
}

TEST(KnowledgeBase, RecursiveAliasInAFrameFileIsAnInputErrorAtTheAlias) {
  EXPECT_EQ(first_problem("frame: f\nslots:\n  x: &a [1, *a]\n"),
            "kb/x.yaml:3:13: an alias inside the node its anchor names (a recursive alias)");
  EXPECT_EQ(first_problem("frame: f\nslots: &s {x: *s}\n"),
            "kb/x.yaml:2:15: an alias inside the node its anchor names (a recursive alias)");
}

TEST(KnowledgeBase, BillionLaughsInAFrameFileIsRefusedAtOnce) {
  std::string yaml = "frame: f\nslots:\n  a0: &a0 [lol]\n";
  for (int level = 1; level <= 9; ++level) {
    yaml += "  a" + std::to_string(level) + ": &a" + std::to_string(level) + " [";
    for (int i = 0; i < 10; ++i) yaml += (i ? ", *a" : "*a") + std::to_string(level - 1);
    yaml += "]\n";
  }
  const std::string problem = first_problem(yaml);
  EXPECT_NE(problem.find("kb/x.yaml:8:"), std::string::npos) << problem;
  EXPECT_NE(problem.find("aliases expand to more than"), std::string::npos) << problem;
}

TEST(KnowledgeBase, DeepNestingInAFrameFileNamesThePlaceAndTheLimit) {
  const std::string problem = first_problem("frame: f\nslots:\n  x: " + std::string(50000, '[') + "\n");
  EXPECT_EQ(problem.substr(0, 12), "kb/x.yaml:3:") << problem;
  EXPECT_NE(problem.find("nested more than " + std::to_string(kMaxYamlNesting) + " deep"), std::string::npos)
      << problem;
}

// Issue 14: a byte that is not UTF-8 passed through yaml-cpp into names and made `apo kb list --json`
// exit 3; the file is refused at the byte.
TEST(KnowledgeBase, ByteThatIsNotUtf8IsRefusedAtItsPlace) {
  const std::string problem = first_problem("frame: f\nslots:\n  x: {doc: caf\xe9}\n");
  EXPECT_EQ(problem.rfind("kb/x.yaml:3:15: byte \\xe9 is not UTF-8 text", 0), 0u) << problem;
}

// Found by frames_fuzz: yaml-cpp's parser never returned on this text (a folded scalar holding NUL
// bytes); a control character is refused before any parse.
TEST(KnowledgeBase, NulByteIsRefusedBeforeYamlCppCanLoopOnIt) {
  const std::string text("frame: f\ndoc: >-\n  Translate al\0\0\0\0g-direct\n", 44);
  const std::string problem = first_problem(text);
  EXPECT_EQ(problem, "kb/x.yaml:3:15: byte \\x00 is a control character, which a YAML file may not hold");
}

// Found by frames_fuzz: yaml-cpp 0.7 reports an empty document at a ',' outside a flow collection
// without reading it, forever; the loader stops at the second document that starts in the same place.
TEST(KnowledgeBase, StrayCommaOutsideAFlowCollectionIsASyntaxErrorNotAHang) {
  EXPECT_EQ(first_problem(",frame: f\n"),
            "kb/x.yaml:1:1: YAML syntax error: unexpected ',' outside a flow collection");
  EXPECT_EQ(first_problem("frame: f\n---\n{frame: g}, \n"),
            "kb/x.yaml:3:11: YAML syntax error: unexpected ',' outside a flow collection");
  // Empty documents one after another are no such thing.
  EXPECT_EQ(first_problem("---\n---\n# nothing\n---\nframe: f\n"), "");
}

TEST(KnowledgeBase, MapKeyThatIsNotAStringIsRefusedAnywhereInAFrameFile) {
  EXPECT_EQ(first_problem("frame: f\nslots:\n  x: {value: {[1, 2]: 3}}\n"),
            "kb/x.yaml:3:15: a map key must be a string, got a list");
  EXPECT_EQ(first_problem("frame: f\nslots:\n  x:\n    if-needed: d\n    args: {{a: 1}: y}\n"),
            "kb/x.yaml:5:12: a map key must be a string, got a map");
  EXPECT_EQ(first_problem("? [frame]\n: f\n"), "kb/x.yaml:1:3: a map key must be a string, got a list");
}

TEST(KnowledgeBase, FrameTextPastTheSizeLimitIsRefusedBeforeParsing) {
  const std::string huge = "frame: \"" + std::string(kMaxFrameFileBytes, 'a') + "\"\n";
  std::vector<Diagnostic> d;
  KnowledgeBase::from_texts({{"kb/x.yaml", huge}}, d);
  ASSERT_EQ(d.size(), 1u);
  EXPECT_EQ(d[0].str(), "kb/x.yaml: the frame file is " + std::to_string(huge.size()) +
                            " bytes, more than the limit of " + std::to_string(kMaxFrameFileBytes));
}

TEST(KnowledgeBase, FrameFilePastTheSizeLimitIsRefusedBeforeReading) {
  const apo::testing::ScratchFolder dir("kb");
  const auto file =
      dir.write("big.yaml", "frame: f\ndoc: \"" + std::string(kMaxFrameFileBytes, 'a') + "\"\n");
  try {
    KnowledgeBase::load(dir.path());
    ADD_FAILURE() << "no throw";
  } catch (const InputError& e) {
    EXPECT_EQ(e.where().str(), file.string());
    EXPECT_NE(e.message().find("more than the limit of " + std::to_string(kMaxFrameFileBytes)),
              std::string::npos)
        << e.message();
  }
}

// "frame: f0", then "frame: fK / is-a: fK-1" for K up to n - 1: fK ends a chain of K + 1 frames.
std::string is_a_chain(std::size_t n) {
  std::string yaml = "frame: f0\n";
  for (std::size_t k = 1; k < n; ++k) {
    yaml += "---\nframe: f" + std::to_string(k) + "\nis-a: f" + std::to_string(k - 1) + "\n";
  }
  return yaml;
}

TEST(KnowledgeBase, IsAChainOfAHundredThousandFramesIsRefusedNamingTheFirstPastTheLimit) {
  const std::string problem = first_problem(is_a_chain(100000));
  EXPECT_EQ(problem, "kb/x.yaml:" + std::to_string(3 * kMaxIsADepth) + ":8: frame 'f" +
                         std::to_string(kMaxIsADepth) + "' ends an is-a chain of more than " +
                         std::to_string(kMaxIsADepth) + " frames (the limit of a knowledge base)");
}

// How the time of these loads grows with their size is measured in bench/frames/large_input_bench.cpp.
TEST(KnowledgeBase, IsAChainOfThreeThousandFramesIsRefused) {
  EXPECT_NE(first_problem(is_a_chain(3000)).find("ends an is-a chain of more than"), std::string::npos);
}

TEST(KnowledgeBase, IsAChainAtTheLimitLoadsInLinearisationOrder) {
  const auto kb = KnowledgeBase::from_text(is_a_chain(kMaxIsADepth));
  const Frame& last = kb.frame("f" + std::to_string(kMaxIsADepth - 1));
  ASSERT_EQ(last.linearisation().size(), kMaxIsADepth);
  EXPECT_EQ(last.linearisation()[1]->name(), "f" + std::to_string(kMaxIsADepth - 2));
  EXPECT_EQ(last.linearisation().back()->name(), "f0");
  EXPECT_TRUE(last.is_a(kb.frame("f0")));
  EXPECT_FALSE(kb.frame("f0").is_a(last));
}

TEST(KnowledgeBase, FrameOfAHundredThousandSlotsLoadsWithItsDuplicateNamed) {
  std::string yaml = "frame: f\nslots:\n";
  for (int i = 0; i < 100000; ++i) yaml += "  s" + std::to_string(i) + ": " + std::to_string(i) + "\n";
  yaml += "  s7: 0\n";
  std::vector<Diagnostic> d;
  const auto kb = KnowledgeBase::from_texts({{"kb/x.yaml", yaml}}, d);
  ASSERT_EQ(d.size(), 1u);
  EXPECT_EQ(d[0].str(), "kb/x.yaml:100003:3: duplicate slot 's7' in frame 'f'");
  EXPECT_EQ(kb.frame("f").slots().size(), 100000u);
  EXPECT_EQ(*kb.frame("f").static_value("s99999"), Value(99999));
}

// The peak memory of the process so far, in bytes.
std::size_t peak_memory() {
  struct rusage usage {};
  getrusage(RUSAGE_SELF, &usage);
  return static_cast<std::size_t>(usage.ru_maxrss) * 1024;
}

TEST(KnowledgeBase, KnowledgeBaseOfAHundredThousandFramesTakesMemoryInProportionToItsText) {
  if (apo::testing::kAddressSanitizer)
    GTEST_SKIP() << "resident memory is not the KB's under AddressSanitizer";
  std::string yaml;
  for (int i = 0; i < 100000; ++i) {
    yaml += "---\nframe: f" + std::to_string(i) + "\nis-a: " + (i == 0 ? "[]" : "f0") + "\n";
  }
  const std::size_t before = peak_memory();
  std::vector<Diagnostic> d;
  const auto kb = KnowledgeBase::from_texts({{"kb/x.yaml", yaml}}, d);
  const std::size_t grown = peak_memory() - before;
  EXPECT_TRUE(d.empty());
  EXPECT_EQ(kb.size(), 100000u);
  // A flag per pair of frames took 1.3 GB; what a frame holds now is a few hundred bytes.
  std::cout << grown / 1000000 << " MB for " << yaml.size() / 1000 << " kB of text\n";
  EXPECT_LT(grown, 100 * yaml.size()) << grown / 1000000 << " MB for " << yaml.size() / 1000 << " kB of text";
}

TEST(KnowledgeBase, SymbolicLinkLoopInTheFolderIsAnInputErrorNamingIt) {
  const apo::testing::ScratchFolder dir("kb");
  dir.write("a.yaml", "frame: a\n");
  std::filesystem::create_directory_symlink(dir.path(), dir / "again");
  try {
    KnowledgeBase::load(dir.path());
    ADD_FAILURE() << "no throw";
  } catch (const InputError& e) {
    EXPECT_EQ(e.where().str(), (dir / "again").string());
    EXPECT_NE(e.message().find("loop of symbolic links"), std::string::npos) << e.message();
  }
}

TEST(KnowledgeBase, FolderThatIsALinkToItselfIsAnInputErrorNamingIt) {
  const apo::testing::ScratchFolder dir("kb");
  std::filesystem::create_symlink(dir / "kb", dir / "kb");
  try {
    KnowledgeBase::load(dir / "kb");
    ADD_FAILURE() << "no throw";
  } catch (const InputError& e) {
    EXPECT_EQ(e.where().str(), (dir / "kb").string());
    EXPECT_EQ(e.message(), "the knowledge base folder is a loop of symbolic links");
  }
}

TEST(KnowledgeBase, FrameFileThatIsALinkToItselfIsAnInputErrorNamingIt) {
  const apo::testing::ScratchFolder dir("kb");
  std::filesystem::create_symlink(dir / "self.yaml", dir / "self.yaml");
  try {
    KnowledgeBase::load(dir.path());
    ADD_FAILURE() << "no throw";
  } catch (const InputError& e) {
    EXPECT_EQ(e.where().str(), (dir / "self.yaml").string());
    EXPECT_NE(e.message().find("loop of symbolic links"), std::string::npos) << e.message();
  }
}

TEST(KnowledgeBase, FrameFileThatIsAFifoIsAnInputErrorNotAHang) {
  const apo::testing::ScratchFolder dir("kb");
  ASSERT_EQ(::mkfifo((dir / "pipe.yaml").c_str(), 0600), 0);
  try {
    KnowledgeBase::load(dir.path());
    ADD_FAILURE() << "no throw";
  } catch (const InputError& e) {
    EXPECT_EQ(e.where().str(), (dir / "pipe.yaml").string());
    EXPECT_NE(e.message().find("FIFO"), std::string::npos) << e.message();
  }
}

TEST(KnowledgeBase, SlotNamesHaveIdsThatFindTheSameSlotAsTheName) {
  const KnowledgeBase kb = KnowledgeBase::from_text(R"(frame: base
slots:
  a: 1
  b: {default: 2}
---
frame: mid
is-a: base
slots:
  c: {if-needed: f, args: {x: a, y: elsewhere}}
---
frame: leaf
is-a: mid
slots:
  a: 10
---
frame: other
slots:
  d: 4
)");
  for (const Frame* f : kb.frames()) {
    for (std::size_t i = 0; i < f->slots().size(); ++i) {
      const EffectiveSlot& s = f->slots()[i];
      ASSERT_NE(s.id, kNoSlot) << f->name() << "." << s.name;
      EXPECT_EQ(kb.slot_id(s.name), s.id);
      EXPECT_EQ(kb.slot_name(s.id), s.name);
      EXPECT_EQ(f->slot_index(s.id), static_cast<int>(i)) << f->name() << "." << s.name;
      EXPECT_EQ(f->slot_index(s.name), static_cast<int>(i));
    }
  }
  EXPECT_EQ(kb.frame("leaf").slot_index(kb.slot_id("d")), -1);  // A slot of another frame.
  EXPECT_EQ(kb.frame("other").slot_index(kb.slot_id("a")), -1);
  EXPECT_EQ(kb.slot_id("nope"), kNoSlot);
  EXPECT_EQ(kb.frame("leaf").slot_index(kNoSlot), -1);
  // A slot a demon argument names is interned even when no frame has it (the demon fails at run time).
  const DemonArgumentBinding* y = kb.frame("mid").own_slots()[0].arg("y");
  ASSERT_NE(y, nullptr);
  EXPECT_EQ(y->slot_id, kb.slot_id("elsewhere"));
  EXPECT_NE(y->slot_id, kNoSlot);
  EXPECT_EQ(kb.frame("mid").own_slots()[0].arg("x")->slot_id, kb.slot_id("a"));
  EXPECT_EQ(kb.demon_call_count(), 1u);
}

TEST(KnowledgeBase, FrameWithManySlotsFindsEachById) {
  std::string yaml = "frame: wide\nslots:\n";
  for (int i = 0; i < 300; ++i) yaml += "  s" + std::to_string(i) + ": " + std::to_string(i) + "\n";
  const KnowledgeBase kb = KnowledgeBase::from_text(yaml);
  const Frame& f = kb.frame("wide");
  ASSERT_EQ(f.slots().size(), 300u);
  for (int i = 0; i < 300; ++i) {
    const std::string name = "s" + std::to_string(i);
    EXPECT_EQ(f.slot_index(kb.slot_id(name)), i) << name;
    EXPECT_EQ(*f.static_value(name), i);
  }
}

}  // namespace
}  // namespace apo::frames
