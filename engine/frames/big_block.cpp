#include "engine/frames/big_block.hpp"

#include <mutex>
#include <new>
#include <vector>
#if defined(__linux__)
#include <sys/mman.h>
#endif

namespace apo::frames {

namespace {
// Blocks given back, kept for the next ones asked for (a working state made after another one ended
// reuses its memory instead of faulting fresh pages in again).
struct Kept {
  Kept() { blocks.reserve(kBigBlocksKept); }  // So that keeping one never allocates (nor throws).
  std::mutex mutex;
  std::vector<void*> blocks;
};
Kept& kept() {
  // Never destroyed: a working state that is itself static may give its blocks back after main().
  static Kept* const k = new Kept;
  return *k;
}
}  // namespace

void* allocate_big_block() {
  {
    Kept& k = kept();
    std::lock_guard<std::mutex> lock(k.mutex);
    if (!k.blocks.empty()) {
      void* b = k.blocks.back();
      k.blocks.pop_back();
      return b;
    }
  }
  void* block = ::operator new (kBigBlockBytes, std::align_val_t{kBigBlockBytes});
#if defined(__linux__) && defined(MADV_HUGEPAGE)
  // Only advice: where huge pages are off or none is free, the block is made of small pages as before.
  (void)::madvise(block, kBigBlockBytes, MADV_HUGEPAGE);
#endif
  return block;
}

void free_big_block(void* block) noexcept {
  {
    Kept& k = kept();
    std::lock_guard<std::mutex> lock(k.mutex);
    if (k.blocks.size() < kBigBlocksKept) {
      k.blocks.push_back(block);
      return;
    }
  }
  ::operator delete (block, std::align_val_t{kBigBlockBytes});
}

}  // namespace apo::frames
