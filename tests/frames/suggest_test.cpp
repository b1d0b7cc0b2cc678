#include "engine/frames/suggest.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <random>

namespace apo::frames {
namespace {

TEST(Suggest, EditDistanceCountsEachInsertionDeletionSubstitutionAndSwapAsOne) {
  EXPECT_EQ(edit_distance("", ""), 0u);
  EXPECT_EQ(edit_distance("abc", ""), 3u);
  EXPECT_EQ(edit_distance("aproach-distance", "approach-distance"), 1u);  // insertion
  EXPECT_EQ(edit_distance("end-relaton", "end-relation"), 1u);            // insertion
  EXPECT_EQ(edit_distance("defualt", "default"), 1u);                     // swap of neighbours
  EXPECT_EQ(edit_distance("kitten", "sitting"), 3u);
  EXPECT_EQ(edit_distance("task-modle", "task-model"), 1u);
}

TEST(Suggest, NearestNamesAreTheCloseOnesAtTheSmallestDistance) {
  const std::vector<std::string> slots{"start-distance", "approach-direction", "approach-distance", "grasp"};
  EXPECT_EQ(nearest_names("aproach-distance", slots), (std::vector<std::string>{"approach-distance"}));
  // Only the nearest: one edit away hides two away.
  EXPECT_EQ(nearest_names("if-neded", {"if-added", "if-needed"}), (std::vector<std::string>{"if-needed"}));
  EXPECT_EQ(nearest_names("if-aded", {"if-added", "if-needed"}), (std::vector<std::string>{"if-added"}));
  EXPECT_TRUE(nearest_names("colour", slots).empty());
  // The name itself is known, not a suggestion; a name of one letter suggests nothing.
  EXPECT_TRUE(nearest_names("grasp", {"grasp"}).empty());
  EXPECT_TRUE(nearest_names("Q", {"S", "A", "B"}).empty());
}

TEST(Suggest, DidYouMeanOrListsEveryCandidateWhenNothingIsNear) {
  const std::vector<std::string> demons{"copy", "insertion-axis", "sum"};
  EXPECT_EQ(did_you_mean("insertion-axes", demons), "; did you mean insertion-axis?");
  EXPECT_EQ(did_you_mean("my-new-demon", demons), "");
  EXPECT_EQ(did_you_mean_or_list("my-new-demon", demons, "registered demons"),
            " (registered demons: copy, insertion-axis, sum)");
  EXPECT_EQ(did_you_mean_or_list("cpy", demons, "registered demons"), "; did you mean copy?");
  EXPECT_EQ(did_you_mean("sun", {"sum", "run", "sin"}), "; did you mean sum, run or sin?");
}

// nearest_names() stops each distance early once it is past the limit; seeded random names over a small
// alphabet (so that many are near) must get what the full edit distance of every candidate gives.
TEST(Suggest, NearestNamesAgreeWithTheFullEditDistanceOfEveryCandidate) {
  std::mt19937 rng(7);
  auto word = [&] {
    std::string w(std::uniform_int_distribution<int>(0, 12)(rng), 'a');
    for (char& c : w) c = static_cast<char>('a' + std::uniform_int_distribution<int>(0, 3)(rng));
    return w;
  };
  for (int trial = 0; trial < 300; ++trial) {
    const std::string name = word();
    std::vector<std::string> candidates(40);
    for (auto& c : candidates) c = word();
    // The reference: every candidate's full distance, the least within the limit, the first three.
    const std::size_t limit = std::max<std::size_t>(2, name.size() / 3);
    std::size_t best = limit + 1;
    for (const auto& c : candidates) {
      const std::size_t d = edit_distance(name, c);
      if (c != name && d <= limit && d < name.size()) best = std::min(best, d);
    }
    std::vector<std::string> expected;
    for (const auto& c : candidates) {
      if (c == name || best > limit || expected.size() == 3 || edit_distance(name, c) != best) continue;
      if (std::find(expected.begin(), expected.end(), c) == expected.end()) expected.push_back(c);
    }
    EXPECT_EQ(nearest_names(name, candidates), expected) << trial << ": " << name;
  }
}

}  // namespace
}  // namespace apo::frames
