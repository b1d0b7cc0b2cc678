// The frame model: a frame as written in a file (its own slots and their facets, each with the place it
// was written), and the effective view of a frame once the knowledge base has resolved inheritance
// (every slot the frame has, own or inherited, and which frame gives each facet).
#pragma once

#include <cstdint>
#include <map>
#include <optional>
#include <string>
#include <string_view>
#include <unordered_map>
#include <vector>

#include "engine/core/input_error.hpp"
#include "engine/frames/symbol_table.hpp"
#include "engine/frames/value.hpp"

namespace apo::frames {

class Frame;

/// Index of a frame in its knowledge base.
using FrameId = std::uint32_t;

/// A facet value with the place it was written.
template <typename T>
struct Located {
  T value{};
  SourceLocation where;
};

/// The demon named by an `if-needed` or `if-added` facet.
struct DemonCall {
  std::string demon;
  SourceLocation where;
  std::uint32_t id = 0;  ///< Its number in the knowledge base (0 <= id < demon_call_count()), set at load.
};

/// One argument of a slot's demons (`args: {from: goal-configuration, distance: 0.05}`): a string names
/// another slot of the same instance; any other value, or `{value: X}`, is the constant X.
struct DemonArgumentBinding {
  std::string name;
  bool is_slot = false;  ///< true: `slot` names a slot; false: `constant` is the value.
  std::string slot;
  SlotId slot_id = kNoSlot;  ///< `slot` in the knowledge base's symbol table, set at load.
  Value constant;
  SourceLocation where;  ///< Where the argument's value is written.
};

/// A slot as written in one frame: the facets given there (each optional).
struct SlotDefinition {
  std::string name;
  const Frame* frame = nullptr;  ///< The frame it is written in.
  SourceLocation where;          ///< Where the slot's name is written.
  std::optional<Located<Value>> value;
  std::optional<Located<Value>> default_value;
  std::optional<DemonCall> if_needed;
  std::optional<DemonCall> if_added;
  std::optional<Located<std::string>> type;
  std::optional<Located<std::string>> doc;
  std::optional<Located<bool>> required;      ///< `required: true`: a concrete frame must fill it.
  std::optional<Located<std::string>> units;  ///< `units: m`, say; documentation, not converted.
  std::vector<DemonArgumentBinding> args;     ///< In the order written; for this slot's demons.

  /// The binding of argument `name`, or nullptr.
  const DemonArgumentBinding* arg(std::string_view name) const;
};

/// A slot of a frame after inheritance: for each facet, the definition that gives it (the first in the
/// frame's linearisation that has the facet), or nullptr. Reading an instance's slot uses, in this order,
/// the value filled in the instance, `value`, the `if-needed` demon, then `default_value`.
struct EffectiveSlot {
  std::string name;
  const SlotDefinition* value = nullptr;
  const SlotDefinition* default_value = nullptr;
  const SlotDefinition* if_needed = nullptr;
  const SlotDefinition* if_added = nullptr;
  const SlotDefinition* type = nullptr;
  const SlotDefinition* doc = nullptr;
  const SlotDefinition* required = nullptr;
  const SlotDefinition* units = nullptr;
  const SlotDefinition* first = nullptr;  ///< The most specific definition of the slot.
  SlotId id = kNoSlot;                    ///< The name in the knowledge base's symbol table.
};

/// A frame of the knowledge base. Immutable once the knowledge base is loaded.
class Frame {
 public:
  FrameId id() const { return id_; }
  const std::string& name() const { return name_; }
  /// Where `frame: NAME` is written.
  const SourceLocation& where() const { return where_; }
  const std::string& doc() const { return doc_; }
  /// True when the frame says `abstract: true`: it is not instantiated itself, so `kb check` does not
  /// ask it for its required slots. Every other frame is concrete, whether or not frames are is-a it.
  bool is_abstract() const { return abstract_; }
  /// The direct parents, as written under `is-a` (unknown parents are left out).
  const std::vector<const Frame*>& parents() const { return parents_; }
  /// The C3 linearisation: this frame first, then its ancestors, most specific first.
  const std::vector<const Frame*>& linearisation() const { return linearisation_; }
  /// True when `ancestor` is this frame or one of its (transitive) parents.
  bool is_a(const Frame& ancestor) const;
  /// The slots written in this frame, in file order.
  const std::vector<SlotDefinition>& own_slots() const { return own_slots_; }
  /// Every slot of the frame, own and inherited: own slots in file order, then inherited ones in
  /// linearisation order.
  const std::vector<EffectiveSlot>& slots() const { return slots_; }
  /// The index of slot `name` in slots(), or -1.
  int slot_index(std::string_view name) const {
    return symbols_ == nullptr ? -1 : slot_index(symbols_->find(name));
  }
  /// The index in slots() of the slot whose name has id `id` (KnowledgeBase::slot_id), or -1.
  int slot_index(SlotId id) const {
    // Open addressing on the id, laid out once at load: one multiply and, mostly, one probe.
    const std::uint32_t mask = static_cast<std::uint32_t>(by_id_.size()) - 1;
    for (std::uint32_t i = (id * 2654435769u) >> by_id_shift_;; i = (i + 1) & mask) {
      const std::uint64_t e = by_id_[i];
      if (e == kEmpty) return -1;
      if (static_cast<SlotId>(e >> 32) == id) return static_cast<int>(e & 0xFFFFFFFFu);
    }
  }
  /// The effective slot `name`, or nullptr.
  const EffectiveSlot* slot(std::string_view name) const {
    const int i = slot_index(name);
    return i < 0 ? nullptr : &slots_[static_cast<std::size_t>(i)];
  }
  /// The slot's static value: `value` facet, else `default` facet, else nullptr (what queries use).
  const Value* static_value(std::string_view slot) const;

 private:
  friend class KnowledgeBase;
  friend struct FrameBuilder;
  void add_to_layout(SlotId id, std::uint32_t index);
  void put(std::uint64_t entry);
  FrameId id_ = 0;
  std::string name_;
  SourceLocation where_;
  std::string doc_;
  bool abstract_ = false;
  std::vector<std::string> parent_names_;
  std::vector<SourceLocation> parent_where_;
  std::vector<const Frame*> parents_;
  std::vector<const Frame*> linearisation_;
  // This frame and its ancestors, sorted by id: as long as the linearisation. (A flag per frame of the
  // knowledge base made a knowledge base of n frames hold n^2 bits: 1.3 GB for 10^5 frames.)
  std::vector<FrameId> ancestors_;
  std::vector<SlotDefinition> own_slots_;
  std::vector<EffectiveSlot> slots_;
  // The flattened layout: (slot id << 32 | index in slots_), a power of two at most half full.
  static constexpr std::uint64_t kEmpty = ~std::uint64_t{0};
  std::vector<std::uint64_t> by_id_{kEmpty, kEmpty};
  std::uint32_t by_id_shift_ = 31;
  const SymbolTable* symbols_ = nullptr;  // The knowledge base's.
};

}  // namespace apo::frames
