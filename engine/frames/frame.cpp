#include "engine/frames/frame.hpp"

#include <algorithm>

namespace apo::frames {

const DemonArgumentBinding* SlotDefinition::arg(std::string_view arg_name) const {
  for (const auto& a : args) {
    if (a.name == arg_name) return &a;
  }
  return nullptr;
}

void Frame::add_to_layout(SlotId id, std::uint32_t index) {
  // Keep the table at most half full: rebuild it twice as large when it would pass that.
  if (2 * slots_.size() > by_id_.size()) {  // slots_ holds the new slot already.
    std::vector<std::uint64_t> old = std::move(by_id_);
    by_id_.assign(old.size() * 2, kEmpty);
    --by_id_shift_;
    for (const std::uint64_t e : old) {
      if (e != kEmpty) put(e);
    }
  }
  put(std::uint64_t{id} << 32 | index);
}

void Frame::put(std::uint64_t entry) {
  const std::uint32_t mask = static_cast<std::uint32_t>(by_id_.size()) - 1;
  std::uint32_t i = (static_cast<std::uint32_t>(entry >> 32) * 2654435769u) >> by_id_shift_;
  while (by_id_[i] != kEmpty) i = (i + 1) & mask;
  by_id_[i] = entry;
}

bool Frame::is_a(const Frame& ancestor) const {
  return std::binary_search(ancestors_.begin(), ancestors_.end(), ancestor.id_);
}

const Value* Frame::static_value(std::string_view slot_name) const {
  const EffectiveSlot* s = slot(slot_name);
  if (s == nullptr) return nullptr;
  if (s->value != nullptr) return &s->value->value->value;
  if (s->default_value != nullptr) return &s->default_value->default_value->value;
  return nullptr;
}

}  // namespace apo::frames
