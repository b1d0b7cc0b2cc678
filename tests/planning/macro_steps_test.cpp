#include "engine/planning/macro_steps.hpp"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include "tests/support/scratch_folder.hpp"

namespace apo::planning {
namespace {

namespace fs = std::filesystem;

// A knowledge base folder holding one macros file, so that diagnostics can be placed in it.
class MacroStepsFile : public ::testing::Test {
 protected:
  frames::KnowledgeBase load(const std::string& steps) {
    std::ofstream(dir_ / "macros.yaml") << "frame: motion-macro\nslots:\n  steps: {type: list, doc: Steps.}\n"
                                        << "---\nframe: push\nis-a: motion-macro\nslots:\n  steps:\n"
                                        << steps;
    return frames::KnowledgeBase::load(dir_);
  }
  std::string file() const { return (dir_ / "macros.yaml").string(); }
  const apo::testing::ScratchFolder scratch_{"macro-steps"};
  const fs::path& dir_ = scratch_.path();
};

// Line 9 of the file is the first step (frame motion-macro takes 3 lines, `---` 1, push 5).
TEST_F(MacroStepsFile, MisspeltKeyIsAnErrorAtItsPlaceNamingTheNearestKey) {
  const auto kb = load(
      "    - {command: move, from: a, to: b}\n"
      "    - {command: guarded-move, from: b, against: d, untill: contact, sped: 0.005}\n");
  const auto d = check_macro_steps(kb);
  ASSERT_EQ(d.size(), 2u);
  EXPECT_EQ(d[0].where.file, file());
  // Keys in the order the loaded map holds them (alphabetical): sped, then untill.
  EXPECT_EQ(d[0].where.line, 10);
  EXPECT_EQ(d[0].where.column, 69);
  EXPECT_NE(d[0].message.find("unknown key 'sped'; did you mean 'speed'?"), std::string::npos)
      << d[0].message;
  EXPECT_NE(d[0].message.find("step 2 of macro push"), std::string::npos) << d[0].message;
  EXPECT_EQ(d[1].where.line, 10);
  EXPECT_EQ(d[1].where.column, 52);
  EXPECT_NE(d[1].message.find("did you mean 'until'?"), std::string::npos) << d[1].message;
}

TEST_F(MacroStepsFile, KeyOfAnotherCommandIsUnknownToThisOne) {
  const auto kb = load("    - {command: move, from: a, to: b, contact-force: 5}\n");
  const auto d = check_macro_steps(kb);
  ASSERT_EQ(d.size(), 1u);
  EXPECT_EQ(d[0].where.line, 9);
  EXPECT_NE(d[0].message.find("unknown key 'contact-force'"), std::string::npos) << d[0].message;
  EXPECT_NE(d[0].message.find("move takes from, via, to, speed, acceleration"), std::string::npos)
      << d[0].message;
}

TEST_F(MacroStepsFile, UnknownCommandSuggestsTheNearest) {
  const auto kb = load("    - {command: guarded-mov, from: a}\n");
  const auto d = check_macro_steps(kb);
  ASSERT_EQ(d.size(), 1u);
  EXPECT_EQ(d[0].where.line, 9);
  EXPECT_EQ(d[0].where.column, 17);  // The command's value.
  EXPECT_NE(d[0].message.find("did you mean 'guarded-move'?"), std::string::npos) << d[0].message;
}

TEST_F(MacroStepsFile, ParameterConstantMustBePositive) {
  const auto kb = load(
      "    - command: insert\n"
      "      speed: -0.01\n"
      "      timeout: guard-timeout\n");
  const auto d = check_macro_steps(kb);
  ASSERT_EQ(d.size(), 1u);
  EXPECT_EQ(d[0].where.line, 10);
  EXPECT_EQ(d[0].where.column, 14);
  EXPECT_NE(d[0].message.find("'speed' must be a positive number (m/s)"), std::string::npos) << d[0].message;
  EXPECT_NE(d[0].message.find("-0.01"), std::string::npos) << d[0].message;
}

TEST_F(MacroStepsFile, KnownKeysGiveNoDiagnostic) {
  const auto kb = load(
      "    - {command: align, to: g, comply: perpendicular, mode: fit-axis, speed: 0.002, force-limit: 5,\n"
      "       compliance-gain: 100, timeout: 20, acceleration: 0.05}\n");
  EXPECT_TRUE(check_macro_steps(kb).empty());
}

TEST(MacroSteps, ShippedMacrosAreClean) {
  const auto kb = frames::KnowledgeBase::load(std::string(APO_SOURCE_DIR) + "/kb");
  for (const auto& d : check_macro_steps(kb)) ADD_FAILURE() << d.str();
}

TEST(MacroSteps, NearestKeyOnlyForATypo) {
  const std::vector<std::string> keys{"from", "to", "speed", "timeout"};
  EXPECT_EQ(nearest_key("timout", keys), "timeout");
  EXPECT_EQ(nearest_key("spead", keys), "speed");
  EXPECT_EQ(nearest_key("colour", keys), "");
  EXPECT_EQ(nearest_key("go", keys), "to");
}

TEST(MacroSteps, EveryMotionParameterReadsASlotOfTheShippedAssemblyTaskModel) {
  const auto kb = frames::KnowledgeBase::load(std::string(APO_SOURCE_DIR) + "/kb");
  const frames::Frame& task = kb.frame("assembly-task-model");
  const frames::Frame& parameters = kb.frame("parameters");
  for (const CommandSchema& s : command_schemas()) {
    for (const MotionParameter& p : s.parameters) {
      SCOPED_TRACE(s.command + " " + p.key);
      const frames::EffectiveSlot* slot = task.slot(p.slot);
      ASSERT_NE(slot, nullptr);
      EXPECT_NE(slot->type, nullptr);
      EXPECT_NE(slot->doc, nullptr);
      const frames::Value* v = parameters.static_value(p.slot);
      ASSERT_NE(v, nullptr);
      EXPECT_GT(v->get<double>(), 0.0);
    }
  }
}

}  // namespace
}  // namespace apo::planning
