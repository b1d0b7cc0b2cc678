#include "engine/frames/chunked_vector.hpp"

#include <gtest/gtest.h>

#include <random>
#include <string>
#include <vector>

namespace apo::frames {
namespace {

// Counts the elements alive, to see that each one is destroyed once.
struct Counted {
  static inline int alive = 0;
  explicit Counted(std::string t) : text(std::move(t)) { ++alive; }
  Counted(Counted&& o) noexcept : text(std::move(o.text)) { ++alive; }
  Counted(const Counted&) = delete;
  ~Counted() { --alive; }
  std::string text;
};

TEST(ChunkedVectorTest, SeededRandomAppendsAndPopsMatchAStdVector) {
  // Chunks of 8: the sequences cross chunk ends many times, both ways.
  std::mt19937 random(15);
  {
    ChunkedVector<Counted, 8> chunked;
    std::vector<std::string> model;
    for (int step = 0; step < 5000; ++step) {
      const int op = static_cast<int>(random() % 10);
      if (op < 6 || model.empty()) {
        // Long enough that the strings live on the heap (a move that dropped them would show).
        std::string text = "element number " + std::to_string(step) + " of the seeded sequence";
        const Counted& added = chunked.emplace_back(text);
        EXPECT_EQ(&added, &chunked.back());
        model.push_back(text);
      } else if (op < 9) {
        chunked.pop_back();
        model.pop_back();
      } else {
        const std::size_t i = random() % model.size();
        chunked[i].text += "!";
        model[i] += "!";
      }
      ASSERT_EQ(chunked.size(), model.size());
      ASSERT_EQ(Counted::alive, static_cast<int>(model.size()));
    }
    for (std::size_t i = 0; i < model.size(); ++i) EXPECT_EQ(chunked[i].text, model[i]) << i;
    chunked.clear();
    EXPECT_TRUE(chunked.empty());
    EXPECT_EQ(Counted::alive, 0);
    chunked.emplace_back("after clear");
    EXPECT_EQ(chunked[0].text, "after clear");
  }
  EXPECT_EQ(Counted::alive, 0) << "the destructor destroys what is left";
}

TEST(ChunkedVectorTest, AppendingNeverMovesAnElementAlreadyStored) {
  ChunkedVector<int, 4> chunked;
  std::vector<const int*> where;
  for (int i = 0; i < 100; ++i) where.push_back(&chunked.emplace_back(i));
  for (int i = 0; i < 100; ++i) {
    EXPECT_EQ(&chunked[static_cast<std::size_t>(i)], where[static_cast<std::size_t>(i)]);
    EXPECT_EQ(*where[static_cast<std::size_t>(i)], i);
  }
  // Popping back over a chunk end and appending again reuses the same places.
  for (int i = 0; i < 10; ++i) chunked.pop_back();
  for (int i = 90; i < 100; ++i) EXPECT_EQ(&chunked.emplace_back(-i), where[static_cast<std::size_t>(i)]);
}

}  // namespace
}  // namespace apo::frames
