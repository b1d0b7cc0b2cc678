// Memory in blocks of kBigBlockBytes (2 MiB), aligned to their size and, where the system has them,
// backed by transparent huge pages (Linux madvise(MADV_HUGEPAGE)): touching a new block costs one page
// fault instead of 512. Elsewhere they are plain aligned allocations. ChunkedVector takes its chunks from
// such blocks once it holds more than one block's worth, so a small sequence never reserves one.
#pragma once

#include <cstddef>

namespace apo::frames {

inline constexpr std::size_t kBigBlockBytes = std::size_t{2} << 20;

/// A new block of kBigBlockBytes, aligned to kBigBlockBytes; throws std::bad_alloc if there is none.
void* allocate_big_block();
/// Gives back a block from allocate_big_block().
void free_big_block(void* block) noexcept;

}  // namespace apo::frames
