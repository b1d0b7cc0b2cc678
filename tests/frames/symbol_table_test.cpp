#include "engine/frames/symbol_table.hpp"

#include <gtest/gtest.h>

#include <string>

namespace apo::frames {
namespace {

TEST(SymbolTable, NamesGetDenseIdsInFirstSeenOrderAndKeepThem) {
  SymbolTable t;
  EXPECT_EQ(t.find("grasp"), kNoSlot);
  EXPECT_EQ(t.intern("grasp"), 0u);
  EXPECT_EQ(t.intern("approach"), 1u);
  EXPECT_EQ(t.intern("grasp"), 0u);
  EXPECT_EQ(t.size(), 2u);
  EXPECT_EQ(t.find("approach"), 1u);
  EXPECT_EQ(t.name(1), "approach");
  EXPECT_EQ(t.find("approac"), kNoSlot);
  EXPECT_EQ(t.find(""), kNoSlot);
}

TEST(SymbolTable, ThousandsOfNamesAreAllFoundAfterTheTableGrows) {
  SymbolTable t;
  const std::string& first = t.name(t.intern("s0"));
  for (int i = 1; i < 5000; ++i) EXPECT_EQ(t.intern("s" + std::to_string(i)), static_cast<SlotId>(i));
  for (int i = 0; i < 5000; ++i) EXPECT_EQ(t.find("s" + std::to_string(i)), static_cast<SlotId>(i)) << i;
  EXPECT_EQ(t.find("s5000"), kNoSlot);
  EXPECT_EQ(&first, &t.name(0));  // Names never move: frames keep views of them.
}

}  // namespace
}  // namespace apo::frames
