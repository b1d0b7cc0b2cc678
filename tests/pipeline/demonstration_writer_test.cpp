#include "engine/pipeline/demonstration_writer.hpp"

#include <gtest/gtest.h>
#include <yaml-cpp/yaml.h>

#include <string>
#include <vector>

namespace apo::pipeline {
namespace {

TEST(DemonstrationWriter, WorldFilesAreNumberedFromTheInitialWorld) {
  EXPECT_EQ(world_file_name(0), "world-0000.yaml");
  EXPECT_EQ(world_file_name(12), "world-0012.yaml");
}

TEST(DemonstrationWriter, TheDemonstrationFileNamesTheWarehouseAndTheWorldsInOrder) {
  const std::string text =
      demonstration_yaml("castle", "warehouse.yaml", {"world-0000.yaml", "world-0001.yaml"});
  EXPECT_EQ(
      text,
      "demonstration: castle\nwarehouse: warehouse.yaml\nobservations: [world-0000.yaml, world-0001.yaml]\n");
}

// A capture's name is the user's: written by a YAML emitter, a name that YAML would read otherwise
// (a colon, a comment sign, brackets, a leading quote) reads back as it was.
TEST(DemonstrationWriter, ANameThatYamlWouldMisreadReadsBackAsWritten) {
  for (const std::string name : {"a: b", "castle # 2", "[x]", "'quoted", "yes", "- item", "two\nlines"}) {
    const YAML::Node read = YAML::Load(demonstration_yaml(name, "warehouse.yaml", {"world-0000.yaml"}));
    ASSERT_TRUE(read.IsMap()) << name;
    EXPECT_EQ(read["demonstration"].as<std::string>(), name);
    EXPECT_EQ(read["observations"].size(), 1u) << name;
  }
}

}  // namespace
}  // namespace apo::pipeline
