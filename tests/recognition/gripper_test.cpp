// The one reader of the gripper frames: the shipped grippers, every slot's rule with the error's place,
// an object's gripper list, and the diagnostics `apo kb check` reports.
#include "engine/recognition/gripper.hpp"

#include <gtest/gtest.h>

#include <string>

#include "engine/recognition/parameters.hpp"

namespace apo::recognition {
namespace {

// The abstract gripper frames of kb/grippers.yaml, for small knowledge bases of one gripper each.
const std::string kGripperFrames =
    "frame: gripper\nabstract: true\nslots:\n  gripper-kind: {type: string}\n---\n"
    "frame: parallel-jaw-gripper\nis-a: gripper\nabstract: true\nslots:\n  gripper-kind: parallel-jaw\n---\n"
    "frame: suction-gripper\nis-a: gripper\nabstract: true\nslots:\n  gripper-kind: suction\n---\n";

// A parallel jaw `jaw` whose slots are the shipped ones with `slot` set to `value` (lines 21 to 26).
std::string jaw_with(const std::string& slot, const std::string& value) {
  std::string text = kGripperFrames + "frame: jaw\nis-a: parallel-jaw-gripper\nslots:\n";
  for (const auto& [name, good] : {std::pair{"finger-width", "0.02"},
                                   {"finger-depth", "0.01"},
                                   {"finger-length", "0.04"},
                                   {"max-opening", "0.12"},
                                   {"min-opening", "0.005"},
                                   {"closing-force", "40"}}) {
    text += std::string("  ") + name + ": " + (name == slot ? value : good) + "\n";
  }
  return text;
}

std::string suction_with(const std::string& slot, const std::string& value) {
  std::string text = kGripperFrames + "frame: cup\nis-a: suction-gripper\nslots:\n";
  for (const auto& [name, good] : {std::pair{"cup-radius", "0.015"},
                                   {"min-flat-area", "0.0009"},
                                   {"payload", "1"},
                                   {"stem-length", "0.06"}}) {
    text += std::string("  ") + name + ": " + (name == slot ? value : good) + "\n";
  }
  return text;
}

InputError error_of(const std::string& text) {
  try {
    read_grippers(frames::KnowledgeBase::from_text(text, "g.yaml"));
  } catch (const InputError& e) {
    return e;
  }
  ADD_FAILURE() << "no error for\n" << text;
  return InputError({"none"}, "none");
}

TEST(Gripper, ShippedKnowledgeBaseHasTheJawOfTheOldParametersAndASuctionCup) {
  const Parameters p = Parameters::from_knowledge_base(frames::KnowledgeBase::load(APO_SOURCE_DIR "/kb"));
  const Gripper* jaw = p.gripper("standard-jaw");
  ASSERT_NE(jaw, nullptr);
  EXPECT_EQ(jaw->kind, GripperKind::kParallelJaw);
  // The numbers kb/parameters.yaml held as finger-*, max-opening, min-opening.
  EXPECT_DOUBLE_EQ(jaw->fingers.width, 0.02);
  EXPECT_DOUBLE_EQ(jaw->fingers.depth, 0.01);
  EXPECT_DOUBLE_EQ(jaw->fingers.length, 0.04);
  EXPECT_DOUBLE_EQ(jaw->fingers.max_opening, 0.12);
  EXPECT_DOUBLE_EQ(jaw->fingers.min_opening, 0.005);
  EXPECT_DOUBLE_EQ(p.fingers.max_opening, 0.12);
  const Gripper* cup = p.gripper("standard-suction");
  ASSERT_NE(cup, nullptr);
  EXPECT_EQ(cup->kind, GripperKind::kSuction);
  EXPECT_DOUBLE_EQ(cup->cup.radius, 0.015);
  EXPECT_DOUBLE_EQ(cup->cup.stem_length, 0.06);
}

TEST(Gripper, AKnowledgeBaseWithoutGrippersHasTheBuiltInJaw) {
  const std::vector<Gripper> g = read_grippers(frames::KnowledgeBase::from_text("frame: other\n", "o.yaml"));
  ASSERT_EQ(g.size(), 1u);
  EXPECT_EQ(g[0].name, kDefaultGripper);
  EXPECT_EQ(g[0].kind, GripperKind::kParallelJaw);
}

TEST(Gripper, ReadsEveryJawAndSuctionSlot) {
  const std::vector<Gripper> jaw =
      read_grippers(frames::KnowledgeBase::from_text(jaw_with("finger-length", "0.05")));
  ASSERT_EQ(jaw.size(), 1u);
  EXPECT_DOUBLE_EQ(jaw[0].fingers.length, 0.05);
  EXPECT_DOUBLE_EQ(jaw[0].closing_force, 40);
  const std::vector<Gripper> cup =
      read_grippers(frames::KnowledgeBase::from_text(suction_with("cup-radius", "0.01")));
  ASSERT_EQ(cup.size(), 1u);
  EXPECT_DOUBLE_EQ(cup[0].cup.radius, 0.01);
  EXPECT_DOUBLE_EQ(cup[0].cup.min_area, 0.0009);
}

TEST(Gripper, EverySizeMustBePositiveAndIsRefusedAtItsValue) {
  int line = 21;
  for (const char* slot : {"finger-width", "finger-depth", "finger-length", "max-opening"}) {
    for (const char* bad : {"0", "-0.01", "wide"}) {
      const InputError e = error_of(jaw_with(slot, bad));
      EXPECT_EQ(e.where().file, "g.yaml");
      EXPECT_EQ(e.where().line, line) << slot;
      EXPECT_EQ(e.where().column, static_cast<int>(std::string(slot).size()) + 5) << slot;
      EXPECT_NE(
          e.message().find("gripper jaw: slot '" + std::string(slot) + "' must be a finite number above 0"),
          std::string::npos)
          << e.message();
      EXPECT_NE(e.message().find(std::string("got ") + (std::string(bad) == "wide" ? "\"wide\"" : bad)),
                std::string::npos)
          << e.message();
    }
    ++line;
  }
  line = 21;
  for (const char* slot : {"cup-radius", "min-flat-area", "payload", "stem-length"}) {
    const InputError e = error_of(suction_with(slot, "-1"));
    EXPECT_EQ(e.where().line, line++) << slot;
    EXPECT_NE(e.message().find("gripper cup: slot '" + std::string(slot) + "'"), std::string::npos)
        << e.message();
  }
  EXPECT_NE(error_of(jaw_with("closing-force", "0")).message().find("'closing-force'"), std::string::npos);
}

TEST(Gripper, MinOpeningMayBeZeroButNotAboveMaxOpening) {
  EXPECT_DOUBLE_EQ(
      read_grippers(frames::KnowledgeBase::from_text(jaw_with("min-opening", "0")))[0].fingers.min_opening,
      0.0);
  const InputError e = error_of(jaw_with("min-opening", "0.2"));
  EXPECT_EQ(e.where().line, 25);
  EXPECT_NE(e.message().find("'min-opening' must not exceed max-opening (0.12 m), got 0.2"),
            std::string::npos)
      << e.message();
}

TEST(Gripper, AMissingSlotIsRefusedAtTheFrame) {
  const InputError e =
      error_of(kGripperFrames + "frame: cup\nis-a: suction-gripper\nslots:\n  cup-radius: 0.01\n");
  EXPECT_EQ(e.where().line, 18);
  EXPECT_NE(e.message().find("gripper cup has no slot 'min-flat-area'"), std::string::npos) << e.message();
}

TEST(Gripper, AnUnknownKindIsRefused) {
  const InputError e =
      error_of(kGripperFrames + "frame: magnet\nis-a: gripper\nslots:\n  gripper-kind: magnetic\n");
  EXPECT_EQ(e.where().line, 21);
  EXPECT_NE(e.message().find("must be parallel-jaw or suction, got \"magnetic\""), std::string::npos)
      << e.message();
}

TEST(Gripper, AnObjectListsItsGrippersInOrderAFrameDefaultsToTheJawAMeshToAll) {
  const auto kb = frames::KnowledgeBase::from_text(
      jaw_with("", "") + "---\n" + "frame: standard-jaw\nis-a: jaw\n---\n" +
          "frame: cup\nis-a: suction-gripper\nslots:\n  cup-radius: 0.01\n  min-flat-area: 0.001\n  payload: "
          "1\n"
          "  stem-length: 0.05\n---\n"
          "frame: part\nslots:\n  grippers: [cup, standard-jaw]\n---\nframe: plain\nslots:\n  mesh: x.obj\n",
      "g.yaml");
  const std::vector<Gripper> grippers = read_grippers(kb);
  EXPECT_EQ(object_grippers(kb, "part", grippers), (std::vector<std::string>{"cup", "standard-jaw"}));
  EXPECT_EQ(object_grippers(kb, "plain", grippers), (std::vector<std::string>{"standard-jaw"}));
  EXPECT_EQ(object_grippers(kb, "", grippers), (std::vector<std::string>{"standard-jaw", "cup", "jaw"}));
}

TEST(Gripper, AnObjectNamingNoGripperIsRefusedAtItsList) {
  const auto kb = frames::KnowledgeBase::from_text(
      jaw_with("", "") + "---\nframe: part\nslots:\n  grippers: [jaw, vacuum]\n", "g.yaml");
  try {
    object_grippers(kb, "part", read_grippers(kb));
    ADD_FAILURE() << "no error";
  } catch (const InputError& e) {
    EXPECT_EQ(e.where().line, 30);
    EXPECT_NE(
        e.message().find("object part: slot 'grippers' names \"vacuum\", which is no gripper (the grippers "
                         "are jaw)"),
        std::string::npos)
        << e.message();
  }
}

TEST(Gripper, DiagnosticsReportEveryBadGripperAndObjectList) {
  const auto kb =
      frames::KnowledgeBase::from_text(jaw_with("finger-depth", "-0.01") +
                                           "---\nframe: cup\nis-a: suction-gripper\nslots:\n  cup-radius: 0\n"
                                           "  min-flat-area: 0.001\n  payload: 1\n  stem-length: "
                                           "0.05\n---\nframe: part\nslots:\n  grippers: [vacuum]\n",
                                       "g.yaml");
  const std::vector<frames::Diagnostic> d = gripper_diagnostics(kb);
  ASSERT_EQ(d.size(), 3u);
  EXPECT_NE(d[0].message.find("'cup-radius'"), std::string::npos) << d[0].message;
  EXPECT_NE(d[1].message.find("'finger-depth'"), std::string::npos) << d[1].message;
  EXPECT_NE(d[2].message.find("\"vacuum\""), std::string::npos) << d[2].message;
  EXPECT_TRUE(gripper_diagnostics(frames::KnowledgeBase::load(APO_SOURCE_DIR "/kb")).empty());
}

// The cube's faces are 0.04 m squares: a 25 mm cup can never hold it, a 15 mm one can.
TEST(Gripper, DiagnosticsRefuseASuctionGripperNoFaceOfTheObjectHolds) {
  const std::string object = "---\nframe: part\nslots:\n  mesh: " + std::string(APO_SOURCE_DIR) +
                             "/models/cube.obj\n  grippers: [cup]\n";
  const auto wide = frames::KnowledgeBase::from_text(suction_with("cup-radius", "0.025") + object, "g.yaml");
  const std::vector<frames::Diagnostic> d = gripper_diagnostics(wide);
  ASSERT_EQ(d.size(), 1u);
  EXPECT_EQ(d[0].where.line, 29);  // The grippers list of frame part.
  EXPECT_NE(
      d[0].message.find("object part: slot 'grippers' lists suction gripper cup, which can never hold it: "
                        "no face of its mesh holds the cup (radius 25.0 mm"),
      std::string::npos)
      << d[0].message;
  EXPECT_NE(d[0].message.find("a radius of 20.0 mm"), std::string::npos) << d[0].message;
  EXPECT_TRUE(gripper_diagnostics(
                  frames::KnowledgeBase::from_text(suction_with("cup-radius", "0.015") + object, "g.yaml"))
                  .empty());
}

}  // namespace
}  // namespace apo::recognition
