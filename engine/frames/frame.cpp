#include "engine/frames/frame.hpp"

namespace apo::frames {

const DemonArgumentBinding* SlotDefinition::arg(std::string_view arg_name) const {
  for (const auto& a : args) {
    if (a.name == arg_name) return &a;
  }
  return nullptr;
}

bool Frame::is_a(const Frame& ancestor) const {
  return ancestor.id_ < ancestors_.size() && ancestors_[ancestor.id_];
}

const Value* Frame::static_value(std::string_view slot_name) const {
  const EffectiveSlot* s = slot(slot_name);
  if (s == nullptr) return nullptr;
  if (s->value != nullptr) return &s->value->value->value;
  if (s->default_value != nullptr) return &s->default_value->default_value->value;
  return nullptr;
}

}  // namespace apo::frames
