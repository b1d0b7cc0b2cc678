// The tests' XML reading: elements by class token, numbers of attributes, text, and a malformed document
// refused.
#include "tests/support/svg_reader.hpp"

#include <gtest/gtest.h>

namespace {

using apo::testing::parse_xml;

TEST(SvgReader, FindsElementsByClassTokenInDocumentOrder) {
  const auto root = parse_xml(
      "<?xml version=\"1.0\"?><svg><g class=\"a b\"><circle class=\"b\" cx=\"1.5\" data-v=\"1 -2, 3\"/></g>"
      "<text class=\"bb\">x &amp; y</text></svg>");
  EXPECT_EQ(root.name, "svg");
  const auto b = root.with_class("b");
  ASSERT_EQ(b.size(), 2u);
  EXPECT_EQ(b[0]->name, "g");
  EXPECT_EQ(b[1]->name, "circle");
  EXPECT_DOUBLE_EQ(b[1]->number("cx"), 1.5);
  EXPECT_EQ(b[1]->vector3("data-v"), Eigen::Vector3d(1, -2, 3));
  EXPECT_TRUE(root.with_class("c").empty());
  EXPECT_EQ(root.with_class("bb").front()->text, "x & y");
  EXPECT_EQ(b[1]->attribute("missing"), "");
}

TEST(SvgReader, RefusesAMalformedDocument) {
  EXPECT_THROW(parse_xml("<svg><g></svg>"), std::runtime_error);
  EXPECT_THROW(parse_xml(""), std::runtime_error);
}

}  // namespace
