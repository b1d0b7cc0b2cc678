#include "engine/frames/why.hpp"

#include <gtest/gtest.h>

#include <sstream>

#include "tests/frames/test_kb.hpp"

namespace apo::frames {
namespace {

class WhyTest : public ::testing::Test {
 protected:
  KnowledgeBase kb = KnowledgeBase::from_text(testing::kTaskYaml, "kb/task.yaml");
  testing::DemonCalls calls;
  DemonRegistry demons = testing::test_demons(&calls);
  WorkingState state{kb, demons};
};

TEST_F(WhyTest, ChainGoesBackToUserInputDefaultsAndOutsideInput) {
  const InstanceId t = state.make_instance("task");
  state.set(t, "goal", Value::array({1, 0, 0}));
  const WhyNode n = why(state, "task#1.approach");
  EXPECT_EQ(n.how, "computed by demon offset (#3)");
  EXPECT_EQ(n.value, Value::array({1, 0, 0.03}));
  ASSERT_EQ(n.uses.size(), 3u);
  EXPECT_EQ(n.uses[0].slot, "goal");
  EXPECT_EQ(n.uses[0].how, "set by the user");
  EXPECT_EQ(n.uses[1].slot, "direction");
  EXPECT_EQ(n.uses[1].how, "computed by demon normal (#5)");
  EXPECT_EQ(n.uses[1].inputs, (std::vector<std::string>{"world model post.yaml"}));
  EXPECT_EQ(n.uses[2].slot, "distance");
  EXPECT_EQ(n.uses[2].how, "default of frame task (kb/task.yaml:9:3)");
  std::stringstream out;
  print_why(n, out);
  EXPECT_EQ(out.str(),
            "task#1.approach = [1.0,0.0,0.03]: computed by demon offset (#3)\n"
            "  task#1.goal = [1,0,0]: set by the user\n"
            "  task#1.direction = [0,0,1]: computed by demon normal (#5)\n"
            "    input: world model post.yaml\n"
            "  task#1.distance = 0.03: default of frame task (kb/task.yaml:9:3)\n");
  const Value j = to_json(n);
  EXPECT_EQ(j["uses"].size(), 3u);
  EXPECT_EQ(j["uses"][1]["inputs"][0], "world model post.yaml");
}

TEST_F(WhyTest, FrameValuesAndIfAddedAreExplained) {
  const InstanceId s = state.make_instance("special-task");
  EXPECT_EQ(why(state, "special-task#1.goal").how, "value of frame special-task (kb/task.yaml:33:3)");
  state.set(s, "watched", 2);
  EXPECT_EQ(why(state, "special-task#1.doubled").how,
            "set by if-added demon double-into of special-task#1.watched (#3)");
}

TEST_F(WhyTest, BadNamesAreInputErrors) {
  state.make_instance("task");
  EXPECT_THROW(why(state, "task#1"), InputError);
  EXPECT_THROW(why(state, "task#1."), InputError);
  EXPECT_THROW(why(state, "task#2.goal"), InputError);
  EXPECT_THROW(why(state, "task#1.nope"), InputError);
}

}  // namespace
}  // namespace apo::frames
