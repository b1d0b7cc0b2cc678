// End-to-end tests of `apo classify`: the output contract of DESIGN.md (text and --json), the no-contact
// line, the angle tolerance (flag and knowledge base), all-or-nothing output on bad input with
// `<stdin>:LINE:COLUMN: message` and exit 2, and a large input.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <random>
#include <sstream>
#include <string>
#include <vector>

#include "tests/cli/run_apo.hpp"
#include "tests/support/scratch_folder.hpp"

namespace {

using apo::testing::run_apo;

std::vector<std::string> lines_of(const std::string& text) {
  std::vector<std::string> lines;
  std::istringstream in(text);
  for (std::string line; std::getline(in, line);) lines.push_back(line);
  return lines;
}

TEST(ClassifyCommand, PrintsLetterAndDofTripleForEachLine) {
  const auto r = run_apo({"classify"},
                         "0 0 1\n"                            // a box on the table
                         "\n"                                 // no contact
                         "1 0 0; -1 0 0; 0 1 0; 0 -1 0\n"     // a stick in a square hole
                         "1 0 0;0 1 0;0 0 1\n"                // the corner of a room
                         "1 0 0; 0 1 0; 0 0 1; -1 -1 -1\n");  // enclosed
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_EQ(r.out, "A 2 1 0\nS 3 0 0\nE 1 0 2\nF 0 3 0\nI 0 0 3\n");
  EXPECT_TRUE(r.err.empty());
}

TEST(ClassifyCommand, JsonLinesHaveTheContractShape) {
  const auto r = run_apo({"classify", "--json"}, "1 0 0; -1 0 0; 0 0 1\n\n");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const auto lines = lines_of(r.out);
  ASSERT_EQ(lines.size(), 2u);
  EXPECT_EQ(lines[0], R"({"relation": "D", "dof": {"maintaining": 1, "detaching": 1, "constraining": 1}})");
  const auto j = nlohmann::json::parse(lines[1]);
  EXPECT_EQ(j["relation"], "S");
  EXPECT_EQ(j["dof"]["maintaining"], 3);
  EXPECT_EQ(j["dof"]["detaching"], 0);
  EXPECT_EQ(j["dof"]["constraining"], 0);
}

TEST(ClassifyCommand, EveryRelationOfFigure8IsReachable) {
  const auto r = run_apo({"classify"},
                         "\n0 0 1\n1 0 0;-1 0 0\n1 0 0;0 0 1\n1 0 0;-1 0 0;0 0 1\n"
                         "1 0 0;-1 0 0;0 1 0;0 -1 0\n1 0 0;0 1 0;0 0 1\n1 0 0;0 1 0;0 0 1;-1 0 0\n"
                         "1 0 0;-1 0 0;0 1 0;0 -1 0;0 0 1\n1 0 0;0 1 0;0 0 1;-1 -1 -1\n");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_EQ(r.out,
            "S 3 0 0\nA 2 1 0\nB 2 0 1\nC 1 2 0\nD 1 1 1\nE 1 0 2\nF 0 3 0\nG 0 2 1\nH 0 1 2\nI 0 0 3\n");
}

TEST(ClassifyCommand, AcceptsScientificNotationSignsBlanksAndNoFinalNewline) {
  const auto r = run_apo({"classify"}, "  +1e0\t0 -0.0 ;  -1E+0 0 0  \r\n   \n0 0 2.5");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_EQ(r.out, "B 2 0 1\nS 3 0 0\nA 2 1 0\n");
}

TEST(ClassifyCommand, AngleToleranceFlagDecidesGrouping) {
  // Two normals 2.86 degrees apart: two directions (C) at the default 2 degrees, one (A) at 5.
  EXPECT_EQ(run_apo({"classify"}, "1 0 0; 1 0.05 0\n").out, "C 1 2 0\n");
  EXPECT_EQ(run_apo({"classify", "--angle-tolerance", "5"}, "1 0 0; 1 0.05 0\n").out, "A 2 1 0\n");
}

TEST(ClassifyCommand, DefaultToleranceComesFromTheKnowledgeBase) {
  namespace fs = std::filesystem;
  const apo::testing::ScratchFolder scratch("classify-kb");
  const fs::path kb = scratch.path();
  std::ofstream(kb / "parameters.yaml")
      << "frame: parameters\nslots:\n  contact-angle-tolerance: {value: 5}\n";
  const auto r = run_apo({"classify", "--kb", kb.string()}, "1 0 0; 1 0.05 0\n");
  EXPECT_EQ(r.exit_code, 0) << r.err;
  EXPECT_EQ(r.out, "A 2 1 0\n");
  // The flag wins over the knowledge base.
  EXPECT_EQ(run_apo({"classify", "--kb", kb.string(), "--angle-tolerance", "2"}, "1 0 0; 1 0.05 0\n").out,
            "C 1 2 0\n");
  // A value that is no number is the knowledge base's fault, named by file and line.
  std::ofstream(kb / "parameters.yaml")
      << "frame: parameters\nslots:\n  contact-angle-tolerance: {value: two}\n";
  const auto bad = run_apo({"classify", "--kb", kb.string()}, "1 0 0\n");
  EXPECT_EQ(bad.exit_code, 2);
  EXPECT_NE(bad.err.find("parameters.yaml:"), std::string::npos) << bad.err;
  EXPECT_TRUE(bad.out.empty());
}

struct BadLine {
  std::string input;
  std::string where;    // "<stdin>:LINE:COLUMN:"
  std::string message;  // a part of the message
};

class ClassifyCommandBadInput : public ::testing::TestWithParam<BadLine> {};

TEST_P(ClassifyCommandBadInput, NamesLineAndColumnExitsTwoAndPrintsNothing) {
  const auto& p = GetParam();
  const auto r = run_apo({"classify"}, p.input);
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_TRUE(r.out.empty()) << "output must be all-or-nothing, got: " << r.out;
  EXPECT_EQ(r.err.rfind(p.where + " ", 0), 0u) << r.err;
  EXPECT_NE(r.err.find(p.message), std::string::npos) << r.err;
}

INSTANTIATE_TEST_SUITE_P(
    Lines, ClassifyCommandBadInput,
    ::testing::Values(BadLine{"0 0 1\n1 0 x\n", "<stdin>:2:5:", "expected a number, found 'x'"},
                      BadLine{"0 0 0\n", "<stdin>:1:1:", "zero normal"},
                      BadLine{"1 0 0; 0 0 0\n", "<stdin>:1:8:", "zero normal"},
                      BadLine{"1 0 nan\n", "<stdin>:1:5:", "not finite"},
                      BadLine{"inf 0 0\n", "<stdin>:1:1:", "not finite"},
                      BadLine{"1 0 1e999\n", "<stdin>:1:5:", "out of range"},
                      BadLine{"1 0 0;\n", "<stdin>:1:7:", "empty normal"},
                      BadLine{"1 0 0;;0 1 0\n", "<stdin>:1:7:", "empty normal"},
                      BadLine{"1 0\n", "<stdin>:1:1:", "three coordinates"},
                      BadLine{"1 0 0 4\n", "<stdin>:1:7:", "more than three"},
                      BadLine{"1,0,0\n", "<stdin>:1:1:", "expected a number"},
                      BadLine{"\n\n\n0 0 1\n 1 -- 0\n", "<stdin>:5:4:", "expected a number"}));

TEST(ClassifyCommand, ToleranceOutOfRangeIsUsageError) {
  for (const char* bad : {"-1", "45", "90"}) {
    const auto r = run_apo({"classify", "--angle-tolerance", bad}, "1 0 0\n");
    EXPECT_EQ(r.exit_code, 2) << bad;
    EXPECT_NE(r.err.find("--angle-tolerance"), std::string::npos) << r.err;
    EXPECT_TRUE(r.out.empty());
  }
  EXPECT_EQ(run_apo({"classify", "--angle-tolerance", "abc"}, "1 0 0\n").exit_code, 2);
}

TEST(ClassifyCommand, HundredThousandLinesGiveHundredThousandAnswers) {
  std::mt19937 rng(100000);
  std::normal_distribution<double> g;
  std::uniform_int_distribution<int> count(0, 5);
  std::string input;
  for (int i = 0; i < 100000; ++i) {
    const int k = count(rng);
    for (int j = 0; j < k; ++j) {
      if (j > 0) input += ';';
      input += std::to_string(g(rng)) + " " + std::to_string(g(rng)) + " " + std::to_string(g(rng));
    }
    input += '\n';
  }
  const auto r = run_apo({"classify"}, input);
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const auto lines = lines_of(r.out);
  ASSERT_EQ(lines.size(), 100000u);
  for (const auto& line : lines) {
    ASSERT_EQ(line.size(), 7u) << line;
    EXPECT_EQ((line[2] - '0') + (line[4] - '0') + (line[6] - '0'), 3) << line;
  }
}

}  // namespace
