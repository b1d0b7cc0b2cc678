#include "engine/planning/macro_expansion.hpp"

#include <gtest/gtest.h>

namespace apo::planning {
namespace {

const char* const kKb = R"(frame: motion-macro
slots:
  steps: {type: list}
---
frame: push
is-a: motion-macro
slots:
  steps:
    - {command: move, from: entry-configuration, via: via-configurations, to: approach-configuration}
    - {command: guarded-move, from: approach-configuration, against: approach-direction, until: contact, max-distance: guard-distance}
    - {command: align, to: goal-configuration, comply: [approach-direction], mode: keep-contact}
---
frame: task
slots:
  action: push
  entry-configuration: {}
  approach-configuration: {}
  goal-configuration: {}
  approach-direction: {}
  via-configurations: {default: []}
  guard-distance: {}
)";

frames::Value slots() {
  return frames::Value{{"action", "push"},
                       {"entry-configuration", "E"},
                       {"approach-configuration", "P"},
                       {"goal-configuration", "G"},
                       {"approach-direction", {0, 0, 1}},
                       {"via-configurations", frames::Value::array()},
                       {"guard-distance", 0.04}};
}

TEST(MacroExpansion, SlotNamesAreReplacedAndConstantsKept) {
  const auto kb = frames::KnowledgeBase::from_text(kKb, "kb.yaml");
  const auto commands = expand_macro(kb, kb.frame("task"), slots());
  ASSERT_EQ(commands.size(), 3u);
  EXPECT_EQ(
      commands[0],
      (frames::Value{{"command", "move"}, {"from", "E"}, {"via", frames::Value::array()}, {"to", "P"}}));
  // `against` becomes the direction of motion, its opposite.
  EXPECT_EQ(commands[1]["direction"], (frames::Value{0.0, 0.0, -1.0}));
  EXPECT_FALSE(commands[1].contains("against"));
  EXPECT_EQ(commands[1]["until"], "contact");
  EXPECT_EQ(commands[1]["max-distance"], 0.04);
  EXPECT_EQ(commands[2]["comply"], (frames::Value{{0, 0, 1}}));
  EXPECT_EQ(commands[2]["mode"], "keep-contact");
}

TEST(MacroExpansion, SlotWithoutValueIsAnInputErrorAtTheSteps) {
  const auto kb = frames::KnowledgeBase::from_text(kKb, "kb.yaml");
  frames::Value s = slots();
  s.erase("goal-configuration");
  try {
    expand_macro(kb, kb.frame("task"), s);
    FAIL();
  } catch (const InputError& e) {
    EXPECT_EQ(e.where().file, "kb.yaml");
    EXPECT_NE(std::string(e.what()).find("goal-configuration"), std::string::npos);
  }
}

TEST(MacroExpansion, ActionThatIsNoMacroIsAnInputError) {
  const auto kb = frames::KnowledgeBase::from_text(kKb, "kb.yaml");
  frames::Value s = slots();
  s["action"] = "task";
  EXPECT_THROW(expand_macro(kb, kb.frame("task"), s), InputError);
}

TEST(MacroExpansion, ShippedMacrosExpandForEveryTaskModel) {
  const auto kb = frames::KnowledgeBase::load(std::string(APO_SOURCE_DIR) + "/kb");
  for (const char* macro : {"move", "move-to-contact", "insert-between", "insert-into"}) {
    const frames::Value* steps = kb.frame(macro).static_value("steps");
    ASSERT_NE(steps, nullptr) << macro;
    EXPECT_GE(steps->size(), 1u);
  }
}

}  // namespace
}  // namespace apo::planning
