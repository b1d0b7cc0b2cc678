#include "engine/demons/parameters.hpp"

#include <gtest/gtest.h>

#include <numbers>

namespace apo::demons {
namespace {

TEST(Parameters, ShippedKnowledgeBaseGivesThePapersOffsets) {
  const auto kb = frames::KnowledgeBase::load(std::string(APO_SOURCE_DIR) + "/kb");
  const PlanningParameters p = parameters_from_kb(kb);
  EXPECT_DOUBLE_EQ(p.approach_distance, 0.03);
  EXPECT_DOUBLE_EQ(p.start_distance, 0.01);
  EXPECT_DOUBLE_EQ(p.safe_height, 0.30);
  EXPECT_NEAR(p.contact.angle, 2 * std::numbers::pi / 180, 1e-12);
  EXPECT_NEAR(p.pose_change.angle, std::numbers::pi / 180, 1e-12);
  EXPECT_DOUBLE_EQ(p.fingers.length, 0.04);
}

TEST(Parameters, NegativeLengthIsAnInputErrorAtTheSlot) {
  const auto kb =
      frames::KnowledgeBase::from_text("frame: parameters\nslots:\n  safe-height: -1\n", "p.yaml");
  try {
    parameters_from_kb(kb);
    FAIL() << "no error";
  } catch (const InputError& e) {
    EXPECT_EQ(e.where().file, "p.yaml");
    EXPECT_EQ(e.where().line, 3);
    EXPECT_NE(std::string(e.what()).find("safe-height"), std::string::npos);
  }
}

TEST(Parameters, MissingFrameKeepsDefaults) {
  const auto kb = frames::KnowledgeBase::from_text("frame: other\n", "o.yaml");
  EXPECT_DOUBLE_EQ(parameters_from_kb(kb).approach_distance, 0.03);
}

}  // namespace
}  // namespace apo::demons
