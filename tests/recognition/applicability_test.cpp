#include "engine/recognition/applicability.hpp"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include "engine/core/input_error.hpp"
#include "tests/recognition/test_kb.hpp"
#include "tests/support/scratch_folder.hpp"

namespace apo::recognition {
namespace {

namespace fs = std::filesystem;
using geometry::Relation;

using testing::from_texts;

// Object frames the conditions read: a peg with a small clearance, a loose pin, a block without one.
const char* const kObjects =
    "frame: part\n"
    "slots:\n"
    "  hole-clearance: {type: length, doc: per side}\n"
    "  mass: {type: number, doc: kg}\n"
    "  finish: {type: string, doc: surface}\n"
    "---\n"
    "frame: peg\n"
    "is-a: part\n"
    "slots: {hole-clearance: 0.0002, mass: 0.5, finish: ground}\n"
    "---\n"
    "frame: loose-peg\n"
    "is-a: peg\n"
    "slots: {hole-clearance: 0.002}\n"
    "---\n"
    "frame: block\n"
    "is-a: part\n"
    "slots: {mass: 2}\n";

// A knowledge base of kObjects and one frame `model` whose applies-when is `conditions` (YAML flow).
struct Kb {
  frames::KnowledgeBase kb;
  explicit Kb(const std::string& conditions)
      : kb(from_texts({{"objects.yaml", kObjects},
                       {"model.yaml",
                        "frame: model\nslots:\n  applies-when: {type: map, value: " + conditions + "}\n"}})) {
  }
  Applicability applicability() const { return Applicability::of(kb.frame("model"), kb); }
  ApplicabilityContext object(const std::string& frame) const {
    ApplicabilityContext c;
    c.object = frame + "1";
    c.object_frame = kb.find(frame);
    return c;
  }
};

bool holds(const Applicability& a, const ApplicabilityContext& c, std::string* why = nullptr) {
  std::string ignored;
  return a.holds(c, why != nullptr ? why : &ignored);
}

TEST(Applicability, NoConditionAlwaysHolds) {
  const frames::KnowledgeBase kb = frames::KnowledgeBase::from_text("frame: model\n");
  const Applicability a = Applicability::of(kb.frame("model"), kb);
  EXPECT_TRUE(a.always());
  ApplicabilityContext mesh_object;  // Given by a mesh: no frame at all.
  mesh_object.object = "cube1";
  std::string why;
  EXPECT_TRUE(a.holds(mesh_object, &why));
  EXPECT_EQ(why, "no applies-when condition");
}

TEST(Applicability, ObjectIsAHoldsForTheClassAndItsDescendantsOnly) {
  const Kb kb("{object-is-a: peg}");
  const Applicability a = kb.applicability();
  EXPECT_TRUE(holds(a, kb.object("peg")));
  EXPECT_TRUE(holds(a, kb.object("loose-peg")));
  std::string why;
  EXPECT_FALSE(holds(a, kb.object("block"), &why));
  EXPECT_EQ(why, "object block1 (block) is not a peg");
  // A list is any of its classes.
  EXPECT_TRUE(holds(Kb("{object-is-a: [block, peg]}").applicability(), kb.object("block")));
}

TEST(Applicability, SlotComparisonsHoldOnlyOnTheirSideOfTheBound) {
  const Kb kb("{}");
  struct Case {
    const char* conditions;
    bool peg;  // peg: hole-clearance 0.0002, mass 0.5, finish ground.
  };
  const Case cases[] = {
      {"{object-slots: {hole-clearance: {below: 0.0005}}}", true},
      {"{object-slots: {hole-clearance: {below: 0.0002}}}", false},
      {"{object-slots: {hole-clearance: {at-most: 0.0002}}}", true},
      {"{object-slots: {mass: {above: 0.5}}}", false},
      {"{object-slots: {mass: {at-least: 0.5}}}", true},
      {"{object-slots: {mass: {above: 0.1, below: 0.4}}}", false},
      {"{object-slots: {mass: {above: 0.1, below: 0.6}}}", true},
      {"{object-slots: {mass: {equals: 0.5}}}", true},
      {"{object-slots: {finish: {equals: ground}}}", true},
      {"{object-slots: {finish: {equals: rough}}}", false},
  };
  for (const Case& c : cases) {
    EXPECT_EQ(holds(Kb(c.conditions).applicability(), kb.object("peg")), c.peg) << c.conditions;
  }
  std::string why;
  EXPECT_FALSE(holds(Kb("{object-slots: {hole-clearance: {below: 0.0005}}}").applicability(),
                     kb.object("loose-peg"), &why));
  EXPECT_EQ(why, "object loose-peg1 (loose-peg) has hole-clearance 0.002, not below 0.0005");
}

TEST(Applicability, AnObjectWithoutTheSlotOrWithoutAFrameFails) {
  const Kb kb("{object-slots: {hole-clearance: {below: 0.0005}}}");
  std::string why;
  EXPECT_FALSE(holds(kb.applicability(), kb.object("block"), &why));
  EXPECT_EQ(why, "object block1 (block) has no value for slot hole-clearance");
  ApplicabilityContext mesh_object;
  mesh_object.object = "cube1";
  EXPECT_FALSE(holds(kb.applicability(), mesh_object, &why));
  EXPECT_NE(why.find("cube1 is given by a mesh"), std::string::npos) << why;
}

TEST(Applicability, TouchesIsAReadsTheObjectsTouchedAtTheGoal) {
  const Kb kb("{touches-is-a: block}");
  ApplicabilityContext c = kb.object("peg");
  std::string why;
  EXPECT_FALSE(holds(kb.applicability(), c, &why));
  EXPECT_EQ(why, "object peg1 (peg) touches no block at the task's goal");
  c.touching = {{"table", nullptr}, {"peg2", kb.kb.find("peg")}};
  EXPECT_FALSE(holds(kb.applicability(), c, &why));
  EXPECT_EQ(why, "object peg1 (peg) touches no block at the task's goal (it touches table, peg2)");
  c.touching.push_back({"block7", kb.kb.find("block")});
  EXPECT_TRUE(holds(kb.applicability(), c, &why));
  EXPECT_EQ(why, "object peg1 (peg) touches block7 (block), a block");
}

TEST(Applicability, ObservedRelationsMustBeAmongTheLettersGiven) {
  const Kb kb("{observed-before: S, observed-after: [E, H]}");
  ApplicabilityContext c = kb.object("peg");
  c.observed_before = Relation::S;
  c.observed_after = Relation::H;
  EXPECT_TRUE(holds(kb.applicability(), c));
  c.observed_after = Relation::A;
  std::string why;
  EXPECT_FALSE(holds(kb.applicability(), c, &why));
  EXPECT_EQ(why, "the object's relation after the observed task is A, not E, H");
  c.observed_after = Relation::E;
  c.observed_before = Relation::A;
  EXPECT_FALSE(holds(kb.applicability(), c, &why));
}

TEST(Applicability, AtomsAreTheSameForTheSameConditionsWrittenInAnotherOrder) {
  const auto a =
      Kb("{object-is-a: [peg, block], object-slots: {mass: {below: 3, above: 0.1}}}").applicability();
  const auto b =
      Kb("{object-slots: {mass: {above: 0.1, below: 3}}, object-is-a: [block, peg]}").applicability();
  EXPECT_EQ(a.atoms(), b.atoms());
  EXPECT_EQ(a.atoms().size(), 3u);
  EXPECT_NE(a.atoms(), Kb("{object-is-a: peg}").applicability().atoms());
}

// A bad condition in a file on disk: an InputError at the key or value at fault.
class BadCondition : public ::testing::Test {
 protected:
  void SetUp() override { std::ofstream(dir_ / "objects.yaml") << kObjects; }
  // Line 4 of model.yaml holds `value:`, the conditions follow from line 5, indented by 6.
  InputError error_of(const std::string& conditions) {
    std::ofstream(dir_ / "model.yaml") << "frame: model\n"
                                          "slots:\n"
                                          "  applies-when:\n"
                                          "    value:\n"
                                       << conditions;
    const frames::KnowledgeBase kb = frames::KnowledgeBase::load(dir_);
    try {
      Applicability::of(kb.frame("model"), kb);
    } catch (const InputError& e) {
      return e;
    }
    ADD_FAILURE() << "no InputError for " << conditions;
    return InputError({}, "");
  }
  const apo::testing::ScratchFolder scratch_{"applicability"};
  const fs::path& dir_ = scratch_.path();
};

TEST_F(BadCondition, AnUnknownKeyIsAnErrorAtTheKey) {
  const InputError e = error_of("      object-is-a: peg\n      objct-slots: {mass: {below: 1}}\n");
  EXPECT_EQ(e.where().file, (dir_ / "model.yaml").string());
  EXPECT_EQ(e.where().line, 6);
  EXPECT_EQ(e.where().column, 7);
  EXPECT_NE(e.message().find("task model model: applies-when has no condition 'objct-slots'"),
            std::string::npos)
      << e.message();
  EXPECT_NE(e.message().find("object-slots"), std::string::npos) << e.message();
}

TEST_F(BadCondition, ANonNumericThresholdIsAnErrorAtTheValue) {
  const InputError e = error_of("      object-slots:\n        hole-clearance: {below: small}\n");
  EXPECT_EQ(e.where().line, 6);
  EXPECT_EQ(e.where().column, 33);
  EXPECT_NE(e.message().find("object-slots.hole-clearance.below must be a number, found \"small\""),
            std::string::npos)
      << e.message();
}

TEST_F(BadCondition, AnUnknownClassIsAnErrorAtItsName) {
  const InputError e = error_of("      object-is-a: [peg, pegg]\n");
  EXPECT_EQ(e.where().line, 5);
  EXPECT_EQ(e.where().column, 26);
  EXPECT_NE(e.message().find("object-is-a names no frame of the knowledge base: 'pegg'"), std::string::npos)
      << e.message();
}

TEST_F(BadCondition, AnUnknownOperatorSlotOrLetterIsAnError) {
  InputError e = error_of("      object-slots: {mass: {under: 1}}\n");
  EXPECT_EQ(e.where().line, 5);
  EXPECT_NE(e.message().find("unknown operator 'under'"), std::string::npos) << e.message();
  e = error_of("      object-slots: {weight: {below: 1}}\n");
  EXPECT_NE(e.message().find("no frame of the knowledge base declares slot 'weight'"), std::string::npos)
      << e.message();
  e = error_of("      observed-after: [E, Q]\n");
  EXPECT_EQ(e.where().column, 27);
  EXPECT_NE(e.message().find("observed-after must be relation letters (S, A, ..., I), found \"Q\""),
            std::string::npos)
      << e.message();
}

TEST(Applicability, ConditionsThatAreNoMapAreAnError) {
  const frames::KnowledgeBase kb = frames::KnowledgeBase::from_text(
      "frame: model\nslots:\n  applies-when: {value: [object-is-a, peg]}\n", "model.yaml");
  try {
    Applicability::of(kb.frame("model"), kb);
    FAIL() << "expected an InputError";
  } catch (const InputError& e) {
    EXPECT_EQ(e.where().line, 3);
    EXPECT_NE(e.message().find("must be a map of conditions"), std::string::npos) << e.message();
  }
}

}  // namespace
}  // namespace apo::recognition
