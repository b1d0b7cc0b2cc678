// A sequence stored in fixed chunks of kChunk elements: appending never moves an element already stored
// (references and pointers to elements stay valid) and allocates once per kChunk elements, never copies
// the elements held. The cost of an append does not depend on how many are held; the trace's records and
// the working state's instances are kept this way.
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
    for (T* chunk : chunks_) std::allocator<T>().deallocate(chunk, kChunk);
  }

  std::size_t size() const { return size_; }
  bool empty() const { return size_ == 0; }
  T& operator[](std::size_t i) { return chunks_[i / kChunk][i % kChunk]; }
  const T& operator[](std::size_t i) const { return chunks_[i / kChunk][i % kChunk]; }
  T& back() { return (*this)[size_ - 1]; }
  const T& back() const { return (*this)[size_ - 1]; }

  /// Appends a T built from `args` (default-initialised when there are none), in place; returns it.
  template <typename... Args>
  T& emplace_back(Args&&... args) {
    if (size_ == chunks_.size() * kChunk) chunks_.push_back(std::allocator<T>().allocate(kChunk));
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
  std::vector<T*> chunks_;  // Raw storage: an element is constructed only when it is appended.
  std::size_t size_ = 0;
};

}  // namespace apo::frames
