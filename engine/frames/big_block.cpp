#include "engine/frames/big_block.hpp"

#include <new>
#if defined(__linux__)
#include <sys/mman.h>
#endif

namespace apo::frames {

void* allocate_big_block() {
  void* block = ::operator new (kBigBlockBytes, std::align_val_t{kBigBlockBytes});
#if defined(__linux__) && defined(MADV_HUGEPAGE)
  // Only advice: where huge pages are off or none is free, the block is made of small pages as before.
  (void)::madvise(block, kBigBlockBytes, MADV_HUGEPAGE);
#endif
  return block;
}

void free_big_block(void* block) noexcept { ::operator delete (block, std::align_val_t{kBigBlockBytes}); }

}  // namespace apo::frames
