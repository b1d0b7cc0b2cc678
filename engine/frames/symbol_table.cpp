#include "engine/frames/symbol_table.hpp"

namespace apo::frames {

SlotId SymbolTable::intern(std::string_view name) {
  const SlotId found = find(name);
  if (found != kNoSlot) return found;
  const auto id = static_cast<SlotId>(names_.size());
  names_.emplace_back(name);
  if (2 * names_.size() > table_.size()) {
    grow();
    return id;  // grow() placed every name, the new one too.
  }
  const std::uint64_t h = hash(name);
  std::size_t i = h & (table_.size() - 1);
  while (table_[i].id != kNoSlot) i = (i + 1) & (table_.size() - 1);
  table_[i] = {id, static_cast<std::uint32_t>(h >> 32)};
  return id;
}

void SymbolTable::grow() {
  std::size_t capacity = 16;
  while (capacity < 2 * names_.size()) capacity *= 2;
  table_.assign(capacity, Entry{});
  for (SlotId id = 0; id < names_.size(); ++id) {
    const std::uint64_t h = hash(names_[id]);
    std::size_t i = h & (capacity - 1);
    while (table_[i].id != kNoSlot) i = (i + 1) & (capacity - 1);
    table_[i] = {id, static_cast<std::uint32_t>(h >> 32)};
  }
}

}  // namespace apo::frames
