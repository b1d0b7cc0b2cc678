#include "engine/frames/yaml_tree.hpp"

#include <gtest/gtest.h>
#include <yaml-cpp/yaml.h>

#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

namespace apo::frames::detail {
namespace {

namespace fs = std::filesystem;

// The tree must say what yaml-cpp's own node graph says: kind, text, quotedness, place and children.
void expect_same(const YamlNode& ours, const YAML::Node& theirs, const std::string& where) {
  SCOPED_TRACE(where + " at line " + std::to_string(theirs.Mark().line + 1));
  switch (theirs.Type()) {
    case YAML::NodeType::Null:
    case YAML::NodeType::Undefined:
      EXPECT_TRUE(ours.IsNull());
      return;
    case YAML::NodeType::Scalar:
      ASSERT_TRUE(ours.IsScalar());
      EXPECT_EQ(ours.Scalar(), theirs.Scalar());
      EXPECT_EQ(ours.Tag() == "!", theirs.Tag() == "!");
      break;
    case YAML::NodeType::Sequence: {
      ASSERT_TRUE(ours.IsSequence());
      ASSERT_EQ(ours.size(), theirs.size());
      std::size_t i = 0;
      for (const auto& item : theirs) expect_same(*ours.items()[i++], item, where);
      break;
    }
    case YAML::NodeType::Map: {
      ASSERT_TRUE(ours.IsMap());
      ASSERT_EQ(ours.size(), theirs.size());
      std::size_t i = 0;
      for (const auto& kv : theirs) {
        expect_same(*ours.pairs()[i].first, kv.first, where);
        expect_same(*ours.pairs()[i].second, kv.second, where);
        ++i;
      }
      break;
    }
  }
  EXPECT_EQ(ours.line(), theirs.Mark().line);
  EXPECT_EQ(ours.column(), theirs.Mark().column);
}

void expect_same_documents(const std::string& text, const std::string& where) {
  const YamlTree tree = YamlTree::parse(text);
  const std::vector<YAML::Node> theirs = YAML::LoadAll(text);
  ASSERT_EQ(tree.documents().size(), theirs.size()) << where;
  for (std::size_t d = 0; d < theirs.size(); ++d) expect_same(*tree.documents()[d], theirs[d], where);
}

TEST(YamlTree, EveryShippedAndTestFrameFileReadsAsYamlCppReadsIt) {
  int files = 0;
  for (const char* dir : {"kb", "tests/frames/data", "examples"}) {
    for (const auto& entry : fs::recursive_directory_iterator(fs::path(APO_SOURCE_DIR) / dir)) {
      if (entry.path().extension() != ".yaml") continue;
      std::ifstream in(entry.path());
      std::stringstream text;
      text << in.rdbuf();
      std::vector<YAML::Node> parsed;
      try {
        parsed = YAML::LoadAll(text.str());
      } catch (const YAML::Exception&) {
        EXPECT_THROW(YamlTree::parse(text.str()), YAML::Exception) << entry.path();
        continue;
      }
      expect_same_documents(text.str(), entry.path().string());
      ++files;
    }
  }
  EXPECT_GT(files, 30);
}

TEST(YamlTree, AnchorsAliasesQuotesNullsAndEmptyDocuments) {
  expect_same_documents("a: &x [1, 2]\nb: *x\nc: '3'\nd: ~\ne:\nf: {g: null}\n---\n---\n- x\n", "inline");
  const YamlTree tree = YamlTree::parse("a: &x [1, 2]\nb: *x\n");
  const YamlNode& root = *tree.documents().at(0);
  ASSERT_NE(root.find("b"), nullptr);
  EXPECT_EQ(root.find("b"), root.find("a")) << "an alias is the anchored node itself";
  EXPECT_EQ(root.find("zz"), nullptr);
  EXPECT_TRUE(YamlTree::parse("").documents().empty());
}

TEST(YamlTree, SyntaxErrorThrowsWithItsPlace) {
  try {
    YamlTree::parse("a: [1, 2\nb: 3\n");
    FAIL() << "no exception";
  } catch (const YAML::ParserException& e) {
    EXPECT_GE(e.mark.line, 0);
  }
}

}  // namespace
}  // namespace apo::frames::detail
