// A sequence stored in fixed chunks of kChunk elements: appending never moves an element already stored
// (references and pointers to elements stay valid) and allocates once per kChunk elements, never copies
// the elements held. The cost of an append does not depend on how many are held; the trace's records and
// the working state's instances are kept this way.
//
// The first chunks are allocated one by one; once the chunks hold 512 KiB (kBigBlocksAfterBytes) or more,
// the next ones are cut from 2 MiB blocks on huge pages (big_block.hpp), one block at a time: filling
// fresh memory then costs a page fault per 2 MiB rather than per 4 KiB (most of what an instance cost at
// a million held), and memory stays within a block of what is held.
//
//   ChunkedVector<Record, 1024> records;
//   Record& r = records.emplace_back();   // stays where it is while more are appended
//   records[0], records.back(), records.size(); records.pop_back() undoes the last append.
#pragma once

#include <cstddef>
#include <memory>
#include <new>
#include <utility>
#include <vector>

#include "engine/frames/big_block.hpp"

namespace apo::frames {

template <typename T, std::size_t kChunk>
class ChunkedVector {
  static_assert(kChunk > 0 && (kChunk & (kChunk - 1)) == 0, "kChunk is a power of two");

 public:
  ChunkedVector() = default;
  ChunkedVector(const ChunkedVector&) = delete;
  ChunkedVector& operator=(const ChunkedVector&) = delete;
  ~ChunkedVector() {
    clear();
    for (std::size_t c = 0; c < small_chunks_; ++c) std::allocator<T>().deallocate(chunks_[c], kChunk);
    for (void* block : blocks_) free_big_block(block);
  }

  std::size_t size() const { return size_; }
  bool empty() const { return size_ == 0; }
  T& operator[](std::size_t i) { return chunks_[i / kChunk][i % kChunk]; }
  const T& operator[](std::size_t i) const { return chunks_[i / kChunk][i % kChunk]; }
  T& back() { return (*this)[size_ - 1]; }
  const T& back() const { return (*this)[size_ - 1]; }
  /// How many 2 MiB blocks the chunks were cut from (none while the chunks hold under 512 KiB).
  std::size_t big_block_count() const { return blocks_.size(); }

  /// Appends a T built from `args` (default-initialised when there are none), in place; returns it.
  template <typename... Args>
  T& emplace_back(Args&&... args) {
    if (size_ == chunks_.size() * kChunk) add_chunk();
    T* at = &chunks_[size_ / kChunk][size_ % kChunk];
    if constexpr (sizeof...(Args) == 0) {
      ::new (static_cast<void*>(at)) T;  // No "()": the members' own initialisers, no zeroing first.
    } else {
      ::new (static_cast<void*>(at)) T(std::forward<Args>(args)...);
    }
    ++size_;
    return *at;
  }
  T& push_back(T&& value) { return emplace_back(std::move(value)); }
  /// Destroys the last element; its chunk is kept for the next append.
  void pop_back() {
    --size_;
    (*this)[size_].~T();
  }
  /// Destroys every element; the chunks are kept.
  void clear() {
    while (size_ > 0) pop_back();
  }

 private:
  static constexpr std::size_t kChunkBytes = kChunk * sizeof(T);
  // Chunks larger than a block are never cut from blocks.
  static constexpr bool kBlocks = kChunkBytes <= kBigBlockBytes;

  void add_chunk() {
    chunks_.reserve(chunks_.size() + 1);  // So that push_back below cannot throw and leak the chunk.
    if (!kBlocks || chunks_.size() * kChunkBytes < kBigBlocksAfterBytes) {
      chunks_.push_back(std::allocator<T>().allocate(kChunk));
      ++small_chunks_;
      return;
    }
    if (block_left_ < kChunkBytes) {
      blocks_.reserve(blocks_.size() + 1);
      blocks_.push_back(allocate_big_block());
      block_left_ = kBigBlockBytes;
    }
    // Chunks are whole multiples of sizeof(T), so each one is aligned for T as the block is.
    char* at = static_cast<char*>(blocks_.back()) + (kBigBlockBytes - block_left_);
    block_left_ -= kChunkBytes;
    chunks_.push_back(reinterpret_cast<T*>(at));
  }

  std::vector<T*> chunks_;  // Raw storage: an element is constructed only when it is appended.
  std::size_t size_ = 0;
  std::size_t small_chunks_ = 0;  // chunks_[0, small_chunks_) were allocated one by one, the rest cut.
  std::vector<void*> blocks_;     // From allocate_big_block().
  std::size_t block_left_ = 0;    // Bytes of blocks_.back() not yet cut.
};

}  // namespace apo::frames
