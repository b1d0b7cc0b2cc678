// The knowledge base's table of slot names: each name written in a frame (or named by a demon argument)
// gets a small integer id at load, so that a read by id is an array probe, not a string hash. Ids are
// 0, 1, 2 ... in the order the names are first seen; the table is fixed once the knowledge base is loaded.
//
//   SymbolTable t;
//   const SlotId grasp = t.intern("grasp");   // 0
//   t.find("grasp") == grasp;  t.find("nope") == kNoSlot;
#pragma once

#include <cstdint>
#include <deque>
#include <string>
#include <string_view>
#include <vector>

namespace apo::frames {

/// The id of a slot name in its knowledge base.
using SlotId = std::uint32_t;
/// No slot of that name.
inline constexpr SlotId kNoSlot = 0xFFFFFFFFu;

class SymbolTable {
 public:
  /// The id of `name`, adding it when it is new.
  SlotId intern(std::string_view name);
  /// The id of `name`, or kNoSlot.
  SlotId find(std::string_view name) const {
    if (table_.empty()) return kNoSlot;
    const std::uint64_t h = hash(name);
    const auto tag = static_cast<std::uint32_t>(h >> 32);
    for (std::size_t i = h & (table_.size() - 1);; i = (i + 1) & (table_.size() - 1)) {
      const Entry& e = table_[i];
      if (e.id == kNoSlot) return kNoSlot;
      if (e.tag == tag && names_[e.id] == name) return e.id;
    }
  }
  /// The name of id `id` (0 <= id < size()).
  const std::string& name(SlotId id) const { return names_[id]; }
  std::size_t size() const { return names_.size(); }

 private:
  struct Entry {
    SlotId id = kNoSlot;
    std::uint32_t tag = 0;  // The high half of the name's hash: most misses never compare strings.
  };
  // FNV-1a: slot names are short, so a byte loop beats the general-purpose hashes.
  static std::uint64_t hash(std::string_view s) {
    std::uint64_t h = 14695981039346656037ull;
    for (const char c : s) h = (h ^ static_cast<unsigned char>(c)) * 1099511628211ull;
    return h ^ (h >> 29);
  }
  void grow();
  std::deque<std::string> names_;  // A deque: the names never move, frames keep views of them.
  std::vector<Entry> table_;       // Open addressing, a power of two at most half full.
};

}  // namespace apo::frames
