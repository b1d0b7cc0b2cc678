// The one reader of frame `parameters`: every slot's rule (a good value, one out of range, a wrong type,
// a missing one keeps the default) and the error's place and words.
#include "engine/recognition/parameters.hpp"

#include <gtest/gtest.h>

#include <functional>
#include <numbers>
#include <string>
#include <vector>

#include "engine/core/input_error.hpp"

namespace apo::recognition {
namespace {

constexpr double kDegree = std::numbers::pi / 180.0;

Parameters read(const std::string& slots) {
  return Parameters::from_knowledge_base(
      frames::KnowledgeBase::from_text("frame: parameters\nslots:\n" + slots, "p.yaml"));
}

// The InputError of reading `slots`, or a failure.
InputError error_of(const std::string& slots) {
  try {
    read(slots);
  } catch (const InputError& e) {
    return e;
  }
  ADD_FAILURE() << "no error for " << slots;
  return InputError({"none"}, "none");
}

// One number slot: a good value and what it reads as, a value out of range, the default.
struct NumberRule {
  std::string slot;
  std::string good;
  double good_read;  // in the struct's units (radians for degrees)
  std::string bad;   // out of range
  double fallback;
  std::function<double(const Parameters&)> field;
};

const std::vector<NumberRule>& number_rules() {
  static const std::vector<NumberRule> rules = {
      {"contact-distance-tolerance", "0.002", 0.002, "0", 1e-3, [](auto& p) { return p.contact.distance; }},
      {"contact-angle-tolerance", "3", 3 * kDegree, "-1", 2 * kDegree,
       [](auto& p) { return p.contact.angle; }},
      {"contact-min-area", "0", 0.0, "-0.5", 1e-6, [](auto& p) { return p.contact.min_area; }},
      {"approach-distance", "0.05", 0.05, "0", 0.03, [](auto& p) { return p.approach_distance; }},
      {"start-distance", "0.02", 0.02, "-0.01", 0.01, [](auto& p) { return p.start_distance; }},
      {"safe-height", "0.5", 0.5, "0", 0.30, [](auto& p) { return p.safe_height; }},
      {"pose-correction-threshold", "1.0e-5", 1e-5, "0", 1e-6,
       [](auto& p) { return p.correction_threshold; }},
      {"planner-seed", "42", 42, "0", 1, [](auto& p) { return static_cast<double>(p.planner_seed); }},
      {"planner-time-budget", "0.5", 0.5, "0", 5.0, [](auto& p) { return p.planner_time_budget; }},
      {"planner-sample-budget", "250", 250, "0", 1000,
       [](auto& p) { return static_cast<double>(p.planner_sample_budget); }},
      {"planner-clearance", "0", 0.0, "-0.001", 0.003, [](auto& p) { return p.planner_clearance; }},
  };
  return rules;
}

const char* const kMotionSlots[] = {
    "move-speed",    "move-acceleration", "guard-speed", "compliant-speed", "fine-acceleration",
    "contact-force", "guard-timeout",     "force-limit", "compliance-gain", "compliant-timeout"};

TEST(Parameters, ShippedKnowledgeBaseGivesThePapersValues) {
  const Parameters p = Parameters::from_knowledge_base(frames::KnowledgeBase::load(APO_SOURCE_DIR "/kb"));
  EXPECT_DOUBLE_EQ(p.approach_distance, 0.03);
  EXPECT_DOUBLE_EQ(p.start_distance, 0.01);
  EXPECT_DOUBLE_EQ(p.safe_height, 0.30);
  EXPECT_NEAR(p.contact.angle, 2 * kDegree, 1e-12);
  EXPECT_DOUBLE_EQ(p.contact.min_area, 1e-6);
  EXPECT_DOUBLE_EQ(p.pose_change.position, 0.001);
  EXPECT_NEAR(p.pose_change.angle, kDegree, 1e-12);
  EXPECT_DOUBLE_EQ(p.fingers.length, 0.04);  // standard-jaw's, from kb/grippers.yaml.
}

TEST(Parameters, EveryNumberSlotReadsAGoodValue) {
  for (const NumberRule& rule : number_rules()) {
    EXPECT_NEAR(rule.field(read("  " + rule.slot + ": " + rule.good + "\n")), rule.good_read, 1e-15)
        << rule.slot;
  }
}

TEST(Parameters, EveryNumberSlotRefusesAValueOutOfRangeAtTheValue) {
  for (const NumberRule& rule : number_rules()) {
    const InputError e = error_of("  " + rule.slot + ": " + rule.bad + "\n");
    EXPECT_EQ(e.where().file, "p.yaml") << rule.slot;
    EXPECT_EQ(e.where().line, 3) << rule.slot;
    EXPECT_EQ(e.where().column, static_cast<int>(rule.slot.size()) + 5) << rule.slot;
    EXPECT_NE(std::string(e.what()).find("'" + rule.slot + "'"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("got " + rule.bad), std::string::npos) << e.what();
  }
}

TEST(Parameters, EveryNumberSlotRefusesAString) {
  for (const NumberRule& rule : number_rules()) {
    const InputError e = error_of("  " + rule.slot + ": wide\n");
    EXPECT_EQ(e.where().line, 3) << rule.slot;
    EXPECT_NE(std::string(e.what()).find("'" + rule.slot + "' must be a finite number"), std::string::npos)
        << e.what();
    EXPECT_NE(std::string(e.what()).find("got \"wide\""), std::string::npos) << e.what();
  }
}

TEST(Parameters, EveryMissingNumberSlotKeepsItsDefault) {
  const Parameters p = read("  unrelated: 1\n");
  for (const NumberRule& rule : number_rules()) EXPECT_NEAR(rule.field(p), rule.fallback, 1e-15) << rule.slot;
}

TEST(Parameters, MissingFrameKeepsEveryDefault) {
  const Parameters p =
      Parameters::from_knowledge_base(frames::KnowledgeBase::from_text("frame: other\n", "o.yaml"));
  for (const NumberRule& rule : number_rules()) EXPECT_NEAR(rule.field(p), rule.fallback, 1e-15) << rule.slot;
  EXPECT_DOUBLE_EQ(p.pose_change.position, 1e-3);
}

TEST(Parameters, ContactAngleToleranceMustStayBelowTheClassifiersFortyFiveDegrees) {
  EXPECT_NEAR(read("  contact-angle-tolerance: 44\n").contact.angle, 44 * kDegree, 1e-15);
  EXPECT_NE(std::string(error_of("  contact-angle-tolerance: 45\n").what()).find("below 45 (deg)"),
            std::string::npos);
}

TEST(Parameters, PlannerSampleBudgetMustBeAWholeNumber) {
  EXPECT_NE(std::string(error_of("  planner-sample-budget: 10.5\n").what())
                .find("'planner-sample-budget' must be a whole number"),
            std::string::npos);
  EXPECT_NE(std::string(error_of("  planner-sample-budget: 3e9\n").what()).find("'planner-sample-budget'"),
            std::string::npos);
}

TEST(Parameters, PlannerSeedMustBeAWholeNumber) {
  EXPECT_NE(
      std::string(error_of("  planner-seed: 1.5\n").what()).find("'planner-seed' must be a whole number"),
      std::string::npos);
  EXPECT_NE(std::string(error_of("  planner-seed: 2147483648\n").what()).find("'planner-seed'"),
            std::string::npos);
}

TEST(Parameters, InfinityIsRefused) {
  EXPECT_NE(std::string(error_of("  safe-height: .inf\n").what()).find("'safe-height'"), std::string::npos);
}

TEST(Parameters, PoseChangeToleranceReadsBothKeys) {
  const Parameters p = read("  pose-change-tolerance: {value: {position: 0.002, angle: 3}}\n");
  EXPECT_DOUBLE_EQ(p.pose_change.position, 0.002);
  EXPECT_NEAR(p.pose_change.angle, 3 * kDegree, 1e-15);
}

TEST(Parameters, PoseChangeToleranceRefusesANonPositiveKeyNamingIt) {
  const InputError e = error_of("  pose-change-tolerance: {value: {position: 0.002, angle: 0}}\n");
  EXPECT_EQ(e.where().line, 3);
  EXPECT_NE(std::string(e.what()).find("'pose-change-tolerance.angle'"), std::string::npos) << e.what();
  EXPECT_NE(std::string(e.what()).find("got 0"), std::string::npos) << e.what();
}

TEST(Parameters, PoseChangeToleranceRefusesANumberAMissingKeyAndAStrayKey) {
  for (const char* value :
       {"0.001", "{value: {position: 0.001}}", "{value: {position: 0.001, angle: 1, speed: 2}}"}) {
    const InputError e = error_of(std::string("  pose-change-tolerance: ") + value + "\n");
    EXPECT_NE(
        std::string(e.what()).find("'pose-change-tolerance' must be {position: metres, angle: degrees}"),
        std::string::npos)
        << e.what();
  }
}

TEST(Parameters, PoseChangeToleranceMissingKeepsItsDefault) {
  const Parameters p = read("  safe-height: 0.4\n");
  EXPECT_DOUBLE_EQ(p.pose_change.position, 1e-3);
  EXPECT_NEAR(p.pose_change.angle, kDegree, 1e-15);
}

TEST(Parameters, EveryMotionParameterMustBeAPositiveNumber) {
  for (const char* slot : kMotionSlots) {
    EXPECT_NO_THROW(read(std::string("  ") + slot + ": 0.5\n")) << slot;
    EXPECT_NE(
        std::string(error_of(std::string("  ") + slot + ": 0\n").what()).find(std::string("'") + slot + "'"),
        std::string::npos)
        << slot;
    EXPECT_NE(std::string(error_of(std::string("  ") + slot + ": fast\n").what()).find("got \"fast\""),
              std::string::npos)
        << slot;
  }
}

}  // namespace
}  // namespace apo::recognition
