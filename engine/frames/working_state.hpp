// The per-run working state: instances of knowledge-base frames (`S-to-A#1`) with their filled slots
// (which are also the cache of `if-needed` demons), the causal trace, and the caller's run environment.
// The knowledge base it reads stays untouched, so several runs can share one.
//
// Reading a slot of an instance: the value filled in the instance, else the frame's `value` (own or
// inherited), else its `if-needed` demon (own or inherited), else its `default`. A demon's or default's
// value is stored through the one write path, like a value set from outside: validate against `type`,
// store, run `if-added`. A failing operation (a demon throwing, a cycle, a wrong type) leaves every
// instance as it was before the outermost get() or set() began; its InputError names the chain
// ("while filling grasp of S-to-A#1 <- approach-configuration <- ..."). Only a demon's InputError is
// bad input; anything else it throws is a bug of the demon and reaches the caller as apo::InternalError
// (with the same chain), never as the user's fault.
//
//   WorkingState run(kb, registry);
//   InstanceId task = run.make_instance("S-to-A");           // "S-to-A#1"
//   run.set(task, "approach-distance", 0.05);
//   const Value& grasp = run.get(task, "grasp");              // fires select-grasp and what it needs
#pragma once

#include <any>
#include <cstdint>
#include <deque>
#include <memory>
#include <optional>
#include <string>
#include <string_view>
#include <unordered_map>
#include <vector>

#include "engine/frames/demon_context.hpp"
#include "engine/frames/demon_registry.hpp"
#include "engine/frames/knowledge_base.hpp"
#include "engine/frames/trace.hpp"

namespace apo::frames {

/// How a value set from outside came about.
struct SetOptions {
  ValueSource source = ValueSource::kUser;  ///< kUser or kFile.
  SourceLocation where;                     ///< Where the value was written (file, or "--set").
};

/// Where an instance's slot value came from.
struct SlotOrigin {
  ValueSource source = ValueSource::kUser;
  std::uint64_t seq = 0;                       ///< The kSet event (0 for a frame's value, or untraced).
  const SlotDefinition* definition = nullptr;  ///< For kFrame and kDefault: the definition used.
};

class WorkingState {
 public:
  /// A working state over `kb` and `demons`, which must outlive it. `trace` turns event recording on;
  /// demons are timed only when asked (trace().set_times_demons(true), see trace.hpp).
  WorkingState(const KnowledgeBase& kb, const DemonRegistry& demons, bool trace = true);
  ~WorkingState();
  WorkingState(const WorkingState&) = delete;
  WorkingState& operator=(const WorkingState&) = delete;

  const KnowledgeBase& kb() const { return *kb_; }
  const DemonRegistry& demons() const { return *demons_; }
  Trace& trace() { return trace_; }
  const Trace& trace() const { return trace_; }

  /// The caller's run environment, handed to demons (DemonContext::environment()).
  void set_environment(std::any environment) { environment_ = std::move(environment); }
  const std::any& environment() const { return environment_; }

  /// Makes an instance of frame `frame`, named "FRAME#N" (N = 1, 2, ... per frame). Throws
  /// apo::InputError for an unknown frame.
  InstanceId make_instance(std::string_view frame);
  InstanceId make_instance(const Frame& frame);
  /// The instance named `name` ("S-to-A#1"), or nullopt.
  std::optional<InstanceId> find_instance(std::string_view name) const;
  /// The instance named `name`; throws apo::InputError when there is none.
  InstanceId instance(std::string_view name) const;
  const std::string& name(InstanceId instance) const;
  const Frame& frame(InstanceId instance) const;
  std::size_t instance_count() const { return instances_.size(); }

  /// The value of `slot` of `instance`, firing demons as needed. The reference stays valid until the
  /// slot is set again or the working state is destroyed. Throws apo::InputError for an unknown slot,
  /// a slot with no value, a demon cycle or a failing demon.
  const Value& get(InstanceId instance, std::string_view slot);
  /// The same for the slot whose name has id `slot` (KnowledgeBase::slot_id): no string hashing.
  const Value& get(InstanceId instance, SlotId slot);
  /// The value of `slot` now, without firing demons or defaults: filled or frame value, else nullptr.
  /// Throws apo::InputError for an unknown slot.
  const Value* peek(InstanceId instance, std::string_view slot) const;
  /// Sets `slot` of `instance` through the one write path (validate, store, if-added). Throws
  /// apo::InputError for an unknown slot, a value of the wrong type or a failing if-added demon; then
  /// nothing is changed.
  void set(InstanceId instance, std::string_view slot, Value value, const SetOptions& options = {});
  void set(InstanceId instance, SlotId slot, Value value, const SetOptions& options = {});
  /// Where the current value of the slot came from, or nullopt when it has none yet.
  std::optional<SlotOrigin> origin(InstanceId instance, std::string_view slot) const;
  /// Records outside input read by the caller (top level); returns the event's number.
  std::uint64_t record_input(std::string description);

 private:
  friend class DemonContext;
  struct Filled {
    std::shared_ptr<const Value> value;
    ValueSource source = ValueSource::kUser;
    std::uint64_t seq = 0;
    const SlotDefinition* definition = nullptr;
  };
  struct Instance {  // 24 bytes: the name is made when asked for (name_of), the slots on the first write.
    const Frame* frame = nullptr;
    std::uint32_t ordinal = 0;        // N of "FRAME#N".
    std::unique_ptr<Filled[]> slots;  // Indexed like frame->slots(); null until the first write.
  };
  struct Activation {  // A slot being filled, or an if-added demon running.
    InstanceId instance;
    const EffectiveSlot* slot;
    bool if_added;
    std::uint64_t enter_seq;  // 0 until (unless) a demon is entered.
  };
  struct Undo {
    InstanceId instance;
    std::uint32_t slot;
    Filled previous;
  };

  Instance& at(InstanceId id) { return instances_[id]; }
  const Instance& at(InstanceId id) const { return instances_[id]; }
  const std::string& name_of(const Instance& instance) const;
  const Instance& checked(InstanceId id) const;
  // A new trace record of `kind` inside event `cause`, at the current demon depth, about `instance` (and
  // its slot `slot`, when given); the caller fills in the rest and commits it.
  TraceRecord& begin_record(EventKind kind, std::uint64_t cause, InstanceId instance, SlotId slot = kNoSlot);
  // The same as a whole event, for the rare events with a note (a failure, a value from a file).
  TraceEvent whole_event(EventKind kind, std::uint64_t cause, InstanceId instance,
                         const EffectiveSlot& slot) const;
  // Keeps `value`, which leaves its slot (or never reached one), for as long as records may show it.
  void retire(std::shared_ptr<const Value>&& value);
  std::uint32_t slot_index(InstanceId instance, std::string_view slot) const;
  std::uint32_t slot_index(InstanceId instance, SlotId slot) const;
  [[noreturn]] void unknown_slot(const Instance& instance, std::string_view slot) const;
  const Demon* demon(const DemonCall& call);
  void set_at(InstanceId instance, std::uint32_t index, Value value, const SetOptions& options);
  const Value& read(InstanceId instance, std::uint32_t index, const Filled** filled);
  const Value& fill(InstanceId instance, std::uint32_t index);
  void store(InstanceId instance, std::uint32_t index, std::shared_ptr<const Value> value, ValueSource source,
             const SlotDefinition* definition, std::uint64_t cause, const SourceLocation& where,
             std::string note);
  void run_if_added(InstanceId instance, std::uint32_t index);
  std::shared_ptr<const Value> run_demon(InstanceId instance, const EffectiveSlot& slot,
                                         const SlotDefinition& definition, const DemonCall& call,
                                         const Value* new_value, std::uint64_t cause_seq);
  std::string chain_text() const;
  // Inside a catch block: rethrows the error being handled with the chain of slots being filled.
  [[noreturn]] void rethrow_with_chain() const;
  std::uint64_t cause() const;
  template <typename F>
  decltype(auto) transaction(F&& body);

  struct Names final : TraceNames {
    std::string_view instance_name(std::uint32_t instance) const override;
    std::string_view frame_name(std::uint32_t instance) const override;
    std::string_view slot_name(SlotId slot) const override;
    const WorkingState* state = nullptr;
  };

  const KnowledgeBase* kb_;
  const DemonRegistry* demons_;
  Names names_;
  // Values that left their slots while records may point at them (only once something is recorded).
  std::vector<std::shared_ptr<const Value>> retired_;
  Trace trace_;
  std::any environment_;
  // Instances in chunks: making one never moves the others, and the cost of making one does not grow
  // with the number held (one allocation per chunk, no copying).
  ChunkedVector<Instance, 4096> instances_;
  std::vector<ChunkedVector<InstanceId, 1024>> by_frame_;  // Per FrameId, instance N at index N-1.
  // The names asked for ("FRAME#N"), made once each; a node map, so the strings never move.
  mutable std::unordered_map<const Instance*, std::string> names_of_;
  std::vector<const Demon*> demon_of_call_;  // Per DemonCall::id, looked up on first use.
  std::vector<Activation> active_;
  std::vector<Undo> undo_;
  int api_depth_ = 0;
  int demon_depth_ = 0;
};

}  // namespace apo::frames
