#include "engine/frames/demon_registry.hpp"

#include <stdexcept>

namespace apo::frames {

const DemonArgument* Demon::argument(std::string_view arg_name) const {
  for (const auto& a : arguments) {
    if (a.name == arg_name) return &a;
  }
  return nullptr;
}

void DemonRegistry::add(Demon demon) {
  if (demon.name.empty()) throw std::logic_error("a demon needs a name");
  if (!demon.function) throw std::logic_error("demon '" + demon.name + "' has no function");
  const std::string name = demon.name;
  if (!demons_.emplace(name, std::move(demon)).second) {
    throw std::logic_error("demon '" + name + "' is registered twice");
  }
}

const Demon* DemonRegistry::find(std::string_view name) const {
  auto it = demons_.find(name);
  return it == demons_.end() ? nullptr : &it->second;
}

std::vector<const Demon*> DemonRegistry::all() const {
  std::vector<const Demon*> out;
  for (const auto& [name, demon] : demons_) out.push_back(&demon);
  return out;
}

}  // namespace apo::frames
