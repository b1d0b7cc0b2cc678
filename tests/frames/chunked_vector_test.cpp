#include "engine/frames/chunked_vector.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cstdint>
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

TEST(ChunkedVectorTest, PastTwoMebibytesChunksComeFromBigBlocksAndStillMatchAStdVector) {
  // 8 KiB chunks: the first 512 KiB (64 chunks) are allocated one by one, the next ones cut from 2 MiB
  // blocks, 256 a block. Seeded random appends and pops (mostly appends) to 5.5 MiB against a model.
  constexpr std::size_t kChunk = 1024;
  constexpr std::size_t kSmall = (std::size_t{512} << 10) / (kChunk * sizeof(std::uint64_t));
  constexpr std::size_t kPerBlock = (std::size_t{2} << 20) / (kChunk * sizeof(std::uint64_t));
  auto blocks_for = [&](std::size_t elements) {
    // The chunks beyond the first kSmall ones, kPerBlock to a block.
    const std::size_t chunks = (elements + kChunk - 1) / kChunk;
    return chunks <= kSmall ? std::size_t{0} : (chunks - kSmall + kPerBlock - 1) / kPerBlock;
  };
  std::mt19937 random(2);
  ChunkedVector<std::uint64_t, kChunk> chunked;
  std::vector<std::uint64_t> model;
  std::vector<const std::uint64_t*> where;
  std::size_t most = 0;
  while (model.size() < 720 * 1024) {
    if (random() % 16 != 0 || model.empty()) {
      const std::uint64_t v = (static_cast<std::uint64_t>(random()) << 32) | random();
      const std::uint64_t* at = &chunked.emplace_back(v);
      if (model.size() < where.size()) {
        EXPECT_EQ(at, where[model.size()]) << "a place popped is reused";
      } else {
        where.push_back(at);
      }
      model.push_back(v);
    } else {
      chunked.pop_back();
      model.pop_back();
    }
    most = std::max(most, model.size());
    if (model.size() % 4096 == 0) {
      ASSERT_EQ(chunked.size(), model.size());
      // Memory stays proportional to what is held: blocks only past 512 KiB, one block at a time.
      ASSERT_EQ(chunked.big_block_count(), blocks_for(most)) << model.size();
    }
  }
  EXPECT_EQ(chunked.big_block_count(), 3u);
  ASSERT_EQ(chunked.size(), model.size());
  for (std::size_t i = 0; i < model.size(); ++i) {
    ASSERT_EQ(chunked[i], model[i]) << i;
    ASSERT_EQ(&chunked[i], where[i]) << "element " << i << " moved";
  }
  // Chunks end to end within a block; the first cut chunk starts a block.
  EXPECT_EQ(reinterpret_cast<std::uintptr_t>(&chunked[kSmall * kChunk]) % (std::size_t{2} << 20), 0u);
  EXPECT_EQ(&chunked[(kSmall + 1) * kChunk], &chunked[kSmall * kChunk] + kChunk);
  chunked.clear();
  EXPECT_EQ(chunked.big_block_count(), 3u) << "clear keeps the chunks";
  for (std::size_t i = 0; i < model.size(); ++i) chunked.emplace_back(i);
  EXPECT_EQ(chunked.big_block_count(), 3u);
  for (std::size_t i = 0; i < model.size(); ++i) ASSERT_EQ(chunked[i], i);
}

TEST(ChunkedVectorTest, AVectorMadeAfterAnotherEndedReusesItsBigBlock) {
  // The block given back when the first vector ends is the one the next vector's first cut chunk is in.
  constexpr std::size_t kPast = (std::size_t{512} << 10) / sizeof(std::uint64_t);
  const std::uint64_t* first = nullptr;
  {
    ChunkedVector<std::uint64_t, 1024> a;
    for (std::size_t i = 0; i <= kPast; ++i) a.emplace_back(i);
    ASSERT_EQ(a.big_block_count(), 1u);
    first = &a[kPast];
  }
  ChunkedVector<std::uint64_t, 1024> b;
  for (std::size_t i = 0; i <= kPast; ++i) b.emplace_back(7 * i);
  EXPECT_EQ(&b[kPast], first);
  for (std::size_t i = 0; i <= kPast; ++i) ASSERT_EQ(b[i], 7 * i);
}

TEST(ChunkedVectorTest, ASmallSequenceTakesNoBigBlock) {
  ChunkedVector<int, 1024> chunked;
  for (int i = 0; i < 100000; ++i) chunked.emplace_back(i);  // 400 KB.
  EXPECT_EQ(chunked.big_block_count(), 0u);
  // Chunks bigger than a block are allocated one by one however many there are.
  ChunkedVector<std::uint64_t, (std::size_t{1} << 19)> huge_chunks;  // 4 MiB chunks.
  for (std::size_t i = 0; i < (std::size_t{1} << 20); ++i) huge_chunks.emplace_back(i);
  EXPECT_EQ(huge_chunks.big_block_count(), 0u);
  EXPECT_EQ(huge_chunks[(std::size_t{1} << 20) - 1], (std::size_t{1} << 20) - 1);
}

}  // namespace
}  // namespace apo::frames
