// Memory in blocks of kBigBlockBytes (2 MiB), aligned to their size and, where the system has them,
// backed by transparent huge pages (Linux madvise(MADV_HUGEPAGE)): touching a new block costs one page
// fault instead of 512. Elsewhere they are plain aligned allocations. ChunkedVector takes its chunks from
// such blocks once its chunks hold kBigBlocksAfterBytes (512 KiB), so a small sequence never reserves one
// and a larger one holds at most one block beyond what it uses. Blocks given back are kept for reuse, up
// to kBigBlocksKept of them (16 MiB) for the whole process: a working state made after another one ended
// (a run after a run) writes into memory already faulted in, as malloc would give it small memory back.
#pragma once

#include <cstddef>

namespace apo::frames {

inline constexpr std::size_t kBigBlockBytes = std::size_t{2} << 20;
inline constexpr std::size_t kBigBlocksAfterBytes = kBigBlockBytes / 4;
inline constexpr std::size_t kBigBlocksKept = 8;

/// A block of kBigBlockBytes, aligned to kBigBlockBytes (the one given back last, if one is kept); throws
/// std::bad_alloc if there is none. Thread-safe.
void* allocate_big_block();
/// Gives back a block from allocate_big_block(): kept if fewer than kBigBlocksKept are, else freed.
void free_big_block(void* block) noexcept;

}  // namespace apo::frames
