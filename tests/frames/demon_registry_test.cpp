#include "engine/frames/demon_registry.hpp"

#include <gtest/gtest.h>

#include <stdexcept>

namespace apo::frames {
namespace {

Demon constant_demon(const std::string& name) {
  return {name, {{"a"}, {"b", false, "optional"}}, "doc", [](DemonContext&) { return Value(1); }};
}

TEST(DemonRegistry, FindsRegisteredDemonsWithTheirArguments) {
  DemonRegistry r;
  r.add(constant_demon("zeta"));
  r.add(constant_demon("alpha"));
  ASSERT_NE(r.find("alpha"), nullptr);
  EXPECT_EQ(r.find("missing"), nullptr);
  const Demon& d = *r.find("zeta");
  ASSERT_NE(d.argument("b"), nullptr);
  EXPECT_FALSE(d.argument("b")->required);
  EXPECT_TRUE(d.argument("a")->required);
  EXPECT_EQ(d.argument("c"), nullptr);
  ASSERT_EQ(r.all().size(), 2u);
  EXPECT_EQ(r.all()[0]->name, "alpha");  // Sorted by name.
}

TEST(DemonRegistry, ArgumentTypesAndResultAreDeclaredOrAny) {
  DemonRegistry r;
  r.add({"offset",
         {{"from", true, "the pose to move", "pose"}, {"label"}},
         "doc",
         [](DemonContext&) { return Value(); },
         {"pose", "the moved pose"}});
  r.add(constant_demon("plain"));
  const Demon& d = *r.find("offset");
  EXPECT_EQ(d.argument("from")->type, "pose");
  EXPECT_EQ(d.argument("label")->type, "any");
  EXPECT_EQ(d.returns.type, "pose");
  EXPECT_EQ(d.returns.doc, "the moved pose");
  EXPECT_EQ(r.find("plain")->returns.type, "any");
  EXPECT_EQ(r.find("plain")->returns.doc, "");
}

TEST(DemonRegistry, RejectsDuplicateNamesAndEmptyFunctions) {
  DemonRegistry r;
  r.add(constant_demon("x"));
  EXPECT_THROW(r.add(constant_demon("x")), std::logic_error);
  EXPECT_THROW(r.add(Demon{"y", {}, "", nullptr}), std::logic_error);
  EXPECT_THROW(r.add(constant_demon("")), std::logic_error);
  EXPECT_EQ(r.size(), 1u);
}

}  // namespace
}  // namespace apo::frames
