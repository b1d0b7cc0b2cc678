// What a running demon sees: its arguments (constants, or other slots of the same instance, read through
// the working state so that their demons fire in turn), the knowledge base, the caller's run environment
// (world models and the like, type-erased so that the frame engine stays free of geometry), and a way to
// record which outside input it used (for `--why`).
#pragma once

#include <any>
#include <cstdint>
#include <stdexcept>
#include <string>
#include <string_view>

#include "engine/frames/demon_registry.hpp"
#include "engine/frames/frame.hpp"
#include "engine/frames/value.hpp"

namespace apo::frames {

class KnowledgeBase;
class WorkingState;
using InstanceId = std::uint32_t;

/// The context of one demon activation. Valid only while the demon runs.
class DemonContext {
 public:
  /// The instance whose slot is being filled (if-needed) or was set (if-added).
  InstanceId instance() const { return instance_; }
  const std::string& instance_name() const;
  const Frame& frame() const;
  /// The slot being filled or set.
  const std::string& slot() const { return slot_->name; }
  const Demon& demon() const { return *demon_; }
  /// Where the demon is named in the frame files (for error messages).
  const SourceLocation& where() const;

  /// True when argument `name` is bound (`args`, or a slot of the same name).
  bool has_arg(std::string_view name) const;
  /// The value of argument `name`: its constant, or the slot it names (firing that slot's demon).
  /// Throws apo::InputError when it is not bound or the slot has no value.
  const Value& arg(std::string_view name);
  /// Argument `name` as written in `args`, without reading any slot: the slot's name (a string) for a
  /// binding to a slot, the constant otherwise, null when unbound. For demons whose argument is a name
  /// (kb-parameter's `name: approach-distance` names a slot of another frame).
  Value arg_as_written(std::string_view name) const;
  /// Another slot of the same instance (firing its demon).
  const Value& slot_value(std::string_view slot);
  /// A slot of another instance (firing its demon).
  const Value& slot_value(InstanceId other, std::string_view slot);
  /// if-added: the value just set; if-needed: null.
  const Value& new_value() const { return *new_value_; }
  /// Sets another slot of the instance through the one write path (for if-added demons).
  void set(std::string_view slot, Value value);

  const KnowledgeBase& kb() const;
  WorkingState& state() { return *state_; }
  /// The run environment the caller gave the working state (std::any; empty when none).
  const std::any& environment() const;
  /// The run environment as a T; throws std::logic_error when it holds something else.
  template <typename T>
  const T& environment_as() const {
    const T* p = std::any_cast<T>(&environment());
    if (p == nullptr) throw std::logic_error("demon " + demon_->name + ": run environment of another type");
    return *p;
  }
  /// Records that the demon read outside input (`description`: "world model post.yaml, object block1").
  void record_input(std::string description);
  /// Throws apo::InputError at where() with `message`.
  [[noreturn]] void fail(const std::string& message) const;

 private:
  friend class WorkingState;
  DemonContext() = default;
  const Value& slot_value_at(InstanceId other, std::uint32_t index);
  WorkingState* state_ = nullptr;
  InstanceId instance_ = 0;
  const EffectiveSlot* slot_ = nullptr;
  const SlotDefinition* definition_ = nullptr;  // The definition that names the demon (and its args).
  const Demon* demon_ = nullptr;
  const Value* new_value_ = nullptr;
  bool if_added_ = false;
  std::uint64_t enter_seq_ = 0;
};

}  // namespace apo::frames
