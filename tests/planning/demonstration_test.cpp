#include "engine/planning/demonstration.hpp"

#include <gtest/gtest.h>
#include <unistd.h>

#include <fstream>

namespace apo::planning {
namespace {

namespace fs = std::filesystem;

class DemonstrationTest : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() / ("apo-demonstration-test-" + std::to_string(::getpid()));
    fs::create_directories(dir_);
    write(
        "w.yaml",
        "world: w\nobjects:\n  - {name: table, model: table, pose: {position: [0, 0, 0], rpy: [0, 0, 0]}}\n");
  }
  void TearDown() override { fs::remove_all(dir_); }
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
  fs::path dir_;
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

}  // namespace
}  // namespace apo::planning
