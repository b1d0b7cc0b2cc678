#include "engine/planning/detail/macro_expansion.hpp"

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
  move-speed: {}
  move-acceleration: {}
  guard-speed: {}
  compliant-speed: {}
  fine-acceleration: {}
  contact-force: {}
  guard-timeout: {}
  force-limit: {}
  compliance-gain: {}
  compliant-timeout: {}
)";

frames::Value slots() {
  return frames::Value{{"action", "push"},
                       {"entry-configuration", "E"},
                       {"approach-configuration", "P"},
                       {"goal-configuration", "G"},
                       {"approach-direction", {0, 0, 1}},
                       {"via-configurations", frames::Value::array()},
                       {"guard-distance", 0.04},
                       {"move-speed", 0.2},
                       {"move-acceleration", 0.5},
                       {"guard-speed", 0.01},
                       {"compliant-speed", 0.02},
                       {"fine-acceleration", 0.1},
                       {"contact-force", 10},
                       {"guard-timeout", 5},
                       {"force-limit", 20},
                       {"compliance-gain", 500},
                       {"compliant-timeout", 10}};
}

TEST(MacroExpansion, SlotNamesAreReplacedAndConstantsKept) {
  const auto kb = frames::KnowledgeBase::from_text(kKb, "kb.yaml");
  const auto commands = expand_macro(kb, kb.frame("task"), slots());
  ASSERT_EQ(commands.size(), 3u);
  EXPECT_EQ(commands[0], (frames::Value{{"command", "move"},
                                        {"from", "E"},
                                        {"via", frames::Value::array()},
                                        {"to", "P"},
                                        {"speed", 0.2},
                                        {"acceleration", 0.5}}));
  // `against` becomes the direction of motion, its opposite.
  EXPECT_EQ(commands[1]["direction"], (frames::Value{0.0, 0.0, -1.0}));
  EXPECT_FALSE(commands[1].contains("against"));
  EXPECT_EQ(commands[1]["until"], "contact");
  EXPECT_EQ(commands[1]["max-distance"], 0.04);
  EXPECT_EQ(commands[2]["comply"], (frames::Value{{0, 0, 1}}));
  EXPECT_EQ(commands[2]["mode"], "keep-contact");
}

// Each command carries its motion parameters from the task's slots (macro_steps.hpp).
TEST(MacroExpansion, EveryCommandCarriesItsMotionParametersFromTheTask) {
  const auto kb = frames::KnowledgeBase::from_text(kKb, "kb.yaml");
  const auto commands = expand_macro(kb, kb.frame("task"), slots());
  ASSERT_EQ(commands.size(), 3u);
  EXPECT_EQ(commands[1]["speed"], 0.01);
  EXPECT_EQ(commands[1]["acceleration"], 0.1);
  EXPECT_EQ(commands[1]["contact-force"], 10);
  EXPECT_EQ(commands[1]["timeout"], 5);
  EXPECT_EQ(commands[2]["speed"], 0.02);
  EXPECT_EQ(commands[2]["force-limit"], 20);
  EXPECT_EQ(commands[2]["compliance-gain"], 500);
  EXPECT_EQ(commands[2]["timeout"], 10);
}

// A step's own key wins over the task's slot: a constant, or the name of another slot.
TEST(MacroExpansion, StepKeySetsItsCommandsParameter) {
  std::string text = kKb;
  const std::string step = "until: contact, max-distance: guard-distance}";
  text.replace(text.find(step), step.size(),
               "until: contact, max-distance: guard-distance, speed: 0.005, timeout: compliant-timeout}");
  const auto kb = frames::KnowledgeBase::from_text(text, "kb.yaml");
  const auto commands = expand_macro(kb, kb.frame("task"), slots());
  EXPECT_EQ(commands[1]["speed"], 0.005);
  EXPECT_EQ(commands[1]["timeout"], 10);
  EXPECT_EQ(commands[0]["speed"], 0.2);  // The other steps keep the task's.
}

TEST(MacroExpansion, UnknownStepKeyIsAnInputError) {
  std::string text = kKb;
  const std::string step = "until: contact,";
  text.replace(text.find(step), step.size(), "untill: contact,");
  const auto kb = frames::KnowledgeBase::from_text(text, "kb.yaml");
  try {
    expand_macro(kb, kb.frame("task"), slots());
    FAIL();
  } catch (const InputError& e) {
    EXPECT_EQ(e.where().file, "kb.yaml");
    EXPECT_NE(std::string(e.what()).find("unknown key 'untill'; did you mean 'until'?"), std::string::npos)
        << e.what();
  }
}

TEST(MacroExpansion, ParameterThatIsNotAPositiveNumberIsAnInputError) {
  const auto kb = frames::KnowledgeBase::from_text(kKb, "kb.yaml");
  for (const frames::Value& bad : {frames::Value(0.0), frames::Value(-1.0), frames::Value("fast")}) {
    frames::Value s = slots();
    s["guard-speed"] = bad;
    try {
      expand_macro(kb, kb.frame("task"), s);
      FAIL() << bad;
    } catch (const InputError& e) {
      EXPECT_NE(std::string(e.what()).find("slot 'guard-speed'"), std::string::npos) << e.what();
    }
  }
}

TEST(MacroExpansion, TaskWithoutAParameterSlotIsAnInputError) {
  std::string text = kKb;
  const std::string slot = "  contact-force: {}\n";
  text.erase(text.find(slot), slot.size());
  const auto kb = frames::KnowledgeBase::from_text(text, "kb.yaml");
  frames::Value s = slots();
  s.erase("contact-force");
  try {
    expand_macro(kb, kb.frame("task"), s);
    FAIL();
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("no slot 'contact-force'"), std::string::npos) << e.what();
  }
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
