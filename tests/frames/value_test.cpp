#include "engine/frames/value.hpp"

#include <gtest/gtest.h>

namespace apo::frames {
namespace {

TEST(Value, ShortTextPrintsOneWordStringsBare) {
  EXPECT_EQ(short_text(Value("move-to-contact")), "move-to-contact");
  EXPECT_EQ(short_text(Value("two words")), "\"two words\"");
  EXPECT_EQ(short_text(Value(3)), "3");
  EXPECT_EQ(short_text(Value::array({1, 2})), "[1,2]");
}

TEST(Value, ShortTextCutsLongValuesWithEllipsis) {
  Value list = Value::array();
  for (int i = 0; i < 100; ++i) list.push_back(i);
  const std::string s = short_text(list, 20);
  EXPECT_EQ(s.size(), 20u);
  EXPECT_EQ(s.substr(17), "...");
  EXPECT_EQ(s.substr(0, 5), "[0,1,");
}

TEST(Value, SameValueComparesNumbersByValue) {
  EXPECT_TRUE(same_value(Value(3), Value(3.0)));
  EXPECT_TRUE(same_value(Value::array({1, 2.0}), Value::array({1.0, 2})));
  EXPECT_FALSE(same_value(Value(3), Value("3")));
  EXPECT_FALSE(same_value(Value(3), Value(3.5)));
}

}  // namespace
}  // namespace apo::frames
