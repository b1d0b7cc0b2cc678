#include "engine/frames/detail/yaml_tree.hpp"

#include <gtest/gtest.h>
#include <yaml-cpp/yaml.h>

#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

#include "engine/frames/limits.hpp"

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

// The place and message of the YamlLimitError that parsing `text` throws ("" when none).
std::string limit_error(const std::string& text) {
  try {
    YamlTree::parse(text);
  } catch (const YamlLimitError& e) {
    return std::to_string(e.mark.line + 1) + ":" + std::to_string(e.mark.column + 1) + ": " + e.msg;
  }
  return "";
}

TEST(YamlTree, AliasInsideTheListItsAnchorNamesIsRefusedAtTheAlias) {
  EXPECT_EQ(limit_error("x: &a [1, *a]\n"),
            "1:11: an alias inside the node its anchor names (a recursive alias)");
}

TEST(YamlTree, AliasInsideTheMapItsAnchorNamesIsRefusedAtTheAlias) {
  EXPECT_EQ(limit_error("frame: f\nslots: &s {x: *s}\n"),
            "2:15: an alias inside the node its anchor names (a recursive alias)");
}

// "Billion laughs": ten aliases a level, nine levels, 10^9 nodes once expanded from 300 bytes.
TEST(YamlTree, AliasesExpandingPastTheLimitAreRefused) {
  std::string text = "a0: &a0 [lol]\n";
  for (int level = 1; level <= 9; ++level) {
    const std::string prev = "*a" + std::to_string(level - 1);
    text += "a" + std::to_string(level) + ": &a" + std::to_string(level) + " [";
    for (int i = 0; i < 10; ++i) text += (i ? ", " : "") + prev;
    text += "]\n";
  }
  EXPECT_NE(
      limit_error(text).find("aliases expand to more than " + std::to_string(kMaxAliasExpansion) + " nodes"),
      std::string::npos);
  // Below the limit, aliases still read as their nodes.
  EXPECT_EQ(limit_error("a: &x [1, 2]\nb: [*x, *x, *x]\n"), "");
}

TEST(YamlTree, NestingPastTheLimitIsRefusedBeforeYamlCppRecurses) {
  const std::string too_deep(100000, '[');
  const std::string message = limit_error(too_deep);
  EXPECT_EQ(message.substr(0, 2), "1:");
  EXPECT_NE(message.find(": maps and lists nested more than " + std::to_string(kMaxYamlNesting) +
                         " deep (the limit of a frame file)"),
            std::string::npos)
      << message;
  const std::string at_limit = std::string(kMaxYamlNesting, '[') + std::string(kMaxYamlNesting, ']');
  EXPECT_EQ(limit_error(at_limit), "");
  const std::string block_maps = [] {
    std::string t;
    for (std::size_t i = 0; i < 3 * kMaxYamlNesting; ++i) t += std::string(i, ' ') + "k:\n";
    return t;
  }();
  EXPECT_NE(limit_error(block_maps).find("nested more than"), std::string::npos);
}

TEST(YamlTree, AliasesCountTowardsTheNestingDepth) {
  // Each level aliases the one before inside a new list: 3 levels of text, far deeper once expanded.
  std::string text = "l0: &l0 " + std::string(100, '[') + std::string(100, ']') + "\n";
  text +=
      "l1: &l1 "
      "[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[*l0]]]]]]]]]]]]]]]]]]]]]]]]]]]]]]]]]]]]]]]]]]]]]]]]]"
      "]\n";
  EXPECT_NE(limit_error(text).find("nested more than"), std::string::npos);
}

TEST(YamlTree, KeysThatAreNotStringsAreRefusedAtTheKey) {
  EXPECT_EQ(limit_error("a: {[1, 2]: 3}\n"), "1:5: a map key must be a string, got a list");
  EXPECT_EQ(limit_error("? {b: 1}\n: 2\n"), "1:3: a map key must be a string, got a map");
  EXPECT_EQ(limit_error("a: &k [x]\nb: {*k : 1}\n").substr(0, 4), "2:5:");
  EXPECT_EQ(limit_error("a: {b: 1, '': 2, 3: 4}\n"), "") << "a scalar key is a string, empty or not";
}

}  // namespace
}  // namespace apo::frames::detail
