#include "engine/planning/demonstration.hpp"

#include <gtest/gtest.h>

#include <fstream>

#include "tests/support/scratch_folder.hpp"

namespace apo::planning {
namespace {

namespace fs = std::filesystem;

class DemonstrationTest : public ::testing::Test {
 protected:
  void SetUp() override {
    write(
        "w.yaml",
        "world: w\nobjects:\n  - {name: table, model: table, pose: {position: [0, 0, 0], rpy: [0, 0, 0]}}\n");
  }
  fs::path write(const std::string& name, const std::string& text) {
    std::ofstream(dir_ / name) << text;
    return dir_ / name;
  }
  InputError error_of(const std::string& text) {
    try {
      load_demonstration(write("d.yaml", text), kb_, cache_);
    } catch (const InputError& e) {
      return e;
    }
    ADD_FAILURE() << "no error for " << text;
    return InputError({}, "");
  }
  const apo::testing::ScratchFolder scratch_{"demonstration"};
  const fs::path& dir_ = scratch_.path();
  frames::KnowledgeBase kb_ = frames::KnowledgeBase::load(std::string(APO_SOURCE_DIR) + "/kb");
  world::ModelCache cache_;
};

TEST_F(DemonstrationTest, PaperDemonstrationLoadsEveryWorld) {
  const Demonstration d =
      load_demonstration(std::string(APO_SOURCE_DIR) + "/examples/paper/demonstration.yaml", kb_, cache_);
  EXPECT_EQ(d.name, "castle-block-stick");
  EXPECT_EQ(d.observations.size(), 4u);
  EXPECT_NE(d.warehouse.find("stick1"), nullptr);
}

TEST_F(DemonstrationTest, BadFilesAreInputErrorsWithPlaces) {
  const InputError missing =
      error_of("demonstration: d\nwarehouse: w.yaml\nobservations: [w.yaml, nothere.yaml]\n");
  EXPECT_EQ(missing.where().line, 3);
  EXPECT_NE(std::string(missing.what()).find("nothere.yaml"), std::string::npos);
  const InputError key = error_of("demonstration: d\nwarehouse: w.yaml\nobservation: [w.yaml, w.yaml]\n");
  EXPECT_NE(std::string(key.what()).find("unknown key 'observation'"), std::string::npos);
  const InputError one = error_of("demonstration: d\nwarehouse: w.yaml\nobservations: [w.yaml]\n");
  EXPECT_NE(std::string(one.what()).find("at least two"), std::string::npos);
  const InputError syntax = error_of("demonstration: [d\n");
  EXPECT_EQ(syntax.where().file, (dir_ / "d.yaml").string());
  EXPECT_THROW(load_demonstration(dir_ / "absent.yaml", kb_, cache_), InputError);
}

TEST_F(DemonstrationTest, UnknownModelInAWorldIsReportedAtTheWorldFile) {
  write("bad.yaml",
        "world: b\nobjects:\n  - {name: x, model: no-such-model, pose: {position: [0, 0, 0], rpy: [0, 0, "
        "0]}}\n");
  const InputError e = error_of("demonstration: d\nwarehouse: w.yaml\nobservations: [w.yaml, bad.yaml]\n");
  EXPECT_NE(e.where().file.find("bad.yaml"), std::string::npos) << e.what();
}

TEST_F(DemonstrationTest, KeysAndTheNameMustBeScalars) {
  // A list as a key was an exception of yaml-cpp (exit 3).
  const InputError key =
      error_of("demonstration: d\n[a]: 1\nwarehouse: w.yaml\nobservations: [w.yaml, w.yaml]\n");
  EXPECT_EQ(key.where().line, 2);
  EXPECT_NE(std::string(key.what()).find("must be a plain name"), std::string::npos) << key.what();
  // A list as the name said "missing key 'demonstration'".
  const InputError name = error_of("demonstration: [x]\nwarehouse: w.yaml\nobservations: [w.yaml, w.yaml]\n");
  EXPECT_EQ(name.where().line, 1);
  EXPECT_NE(std::string(name.what()).find("'demonstration' must be the demonstration's name"),
            std::string::npos)
      << name.what();
}

TEST_F(DemonstrationTest, OnlyRegularFilesAreRead) {
  fs::create_directories(dir_ / "folder");
  try {
    load_demonstration(dir_ / "folder", kb_, cache_);
    ADD_FAILURE() << "no error";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("demonstration file is a directory"), std::string::npos) << e.what();
  }
  // An observation that is a directory is named as one (it said "not found").
  const InputError observation =
      error_of("demonstration: d\nwarehouse: w.yaml\nobservations: [w.yaml, folder]\n");
  EXPECT_NE(std::string(observation.what()).find("world-model file is a directory"), std::string::npos)
      << observation.what();
  if (fs::exists("/dev/zero")) {
    EXPECT_THROW(load_demonstration("/dev/zero", kb_, cache_), InputError);
  }
}

}  // namespace
}  // namespace apo::planning
