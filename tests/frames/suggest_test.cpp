#include "engine/frames/suggest.hpp"

#include <gtest/gtest.h>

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

}  // namespace
}  // namespace apo::frames
