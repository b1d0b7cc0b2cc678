// The causal trace of a run: every event (instance made, slot set, slot read by a demon, demon entered,
// left or failed, outside input read by a demon) with its sequence number, the number of the event that
// caused it, its depth, instance, slot, demon, arguments, value and, when timed, duration. An event at the
// top level (depth 0, no cause) also carries the reason the caller gave for its reads (TraceReason: "kb
// instantiate --get grasp", "instantiating S-to-E#1"). Printers: an indented tree (`--trace`; values whole
// unless a width is given) and one JSON object a line (`--trace=json`; values whole), for a whole trace or
// one event at a time as it happens (a listener).
//
// Durations are opt-in (Trace::set_times_demons, `--trace-times`): two clock reads a demon were most of
// what tracing cost (issue 15). Untimed, the default, the same events are recorded but a demon's leave or
// fail has no `duration`: its JSON line has no "duration_us" and its tree line no "(x ms)". Timed, every
// leave and fail has one: seconds since the demon's enter on one clock, positive, and a demon's at least
// the sum of those of the demons it called. Nothing else differs between a timed and an untimed trace.
#pragma once

#include <cstdint>
#include <deque>
#include <functional>
#include <iosfwd>
#include <iterator>
#include <memory>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "engine/frames/chunked_vector.hpp"
#include "engine/frames/frame.hpp"
#include "engine/frames/value.hpp"

namespace apo::frames {

/// Where a slot's value came from.
enum class ValueSource : std::uint8_t {
  kUser,     ///< Set from outside (a command-line --set, a caller of WorkingState::set).
  kFile,     ///< Set from a loaded file (a world model, say); the event's note names the place.
  kDefault,  ///< The slot's `default` facet.
  kDemon,    ///< Computed by the slot's `if-needed` demon, or set by an `if-added` demon.
  kFrame,    ///< The `value` facet of a frame (not stored in the instance).
};

/// "user", "file", "default", "demon", "frame".
const char* to_string(ValueSource source);

/// What happened.
enum class EventKind : std::uint8_t {
  kInstance,    ///< An instance was made.
  kSet,         ///< A slot got a value (through the one write path).
  kRead,        ///< A demon read a slot (`origin` is the event that set it, 0 for a frame's value).
  kDemonEnter,  ///< A demon began.
  kDemonLeave,  ///< A demon ended; `duration` is set, `value` is what it returned.
  kDemonFail,   ///< A demon failed; `note` holds the error, its writes were undone.
  kInput,       ///< A demon (or the caller) read outside input: `note` describes it (a world model...).
};

/// "instance", "set", "read", "enter", "leave", "fail", "input".
const char* to_string(EventKind kind);

/// One event. The string views point into the knowledge base and the working state, which outlive it.
struct TraceEvent {
  std::uint64_t seq = 0;    ///< 1, 2, 3 ... in order.
  std::uint64_t cause = 0;  ///< The event this one happened inside (a demon's enter), 0 at top level.
  int depth = 0;            ///< Number of demons running when it happened.
  EventKind kind = EventKind::kSet;
  std::string_view instance;
  std::string_view frame;
  std::string_view slot;
  std::string_view demon;
  const SlotDefinition* args = nullptr;     ///< kDemonEnter: the definition whose `args` the demon got.
  std::shared_ptr<const Value> value;       ///< kSet, kRead, kDemonLeave: the value.
  ValueSource source = ValueSource::kUser;  ///< kSet, kRead: where the value came from.
  std::uint64_t origin = 0;                 ///< kRead: the kSet event of the value read (0: a frame's value).
  const SlotDefinition* definition = nullptr;  ///< kRead/kSet of a frame value or default: its definition.
  /// kDemonLeave, kDemonFail of a timed trace (Trace::times_demons): seconds spent in the demon; absent
  /// otherwise.
  std::optional<double> duration;
  std::string note;         ///< kInput: what was read; kDemonFail: the error; kSet from a file: the place.
  std::string_view reason;  ///< At the top level: what the caller said it was doing (may be empty).
};

/// Events in order, stored in chunks of kChunk: appending never moves an event already recorded (views
/// and pointers to events stay valid) and allocates once per kChunk events, not once per two as a
/// std::deque of events this size would.
class TraceEvents {
 public:
  static constexpr std::size_t kChunk = 1024;
  class const_iterator {
   public:
    using iterator_category = std::random_access_iterator_tag;
    using value_type = TraceEvent;
    using difference_type = std::ptrdiff_t;
    using pointer = const TraceEvent*;
    using reference = const TraceEvent&;
    const_iterator() = default;
    const_iterator(const TraceEvents* events, std::size_t i) : events_(events), i_(i) {}
    reference operator*() const { return (*events_)[i_]; }
    pointer operator->() const { return &(*events_)[i_]; }
    reference operator[](difference_type n) const { return (*events_)[i_ + static_cast<std::size_t>(n)]; }
    const_iterator& operator++() {
      ++i_;
      return *this;
    }
    const_iterator operator++(int) {
      auto t = *this;
      ++i_;
      return t;
    }
    const_iterator& operator--() {
      --i_;
      return *this;
    }
    const_iterator operator--(int) {
      auto t = *this;
      --i_;
      return t;
    }
    const_iterator& operator+=(difference_type n) {
      i_ += static_cast<std::size_t>(n);
      return *this;
    }
    const_iterator& operator-=(difference_type n) {
      i_ -= static_cast<std::size_t>(n);
      return *this;
    }
    friend const_iterator operator+(const_iterator a, difference_type n) { return a += n; }
    friend const_iterator operator+(difference_type n, const_iterator a) { return a += n; }
    friend const_iterator operator-(const_iterator a, difference_type n) { return a -= n; }
    friend difference_type operator-(const const_iterator& a, const const_iterator& b) {
      return static_cast<difference_type>(a.i_) - static_cast<difference_type>(b.i_);
    }
    friend bool operator==(const const_iterator& a, const const_iterator& b) { return a.i_ == b.i_; }
    friend bool operator!=(const const_iterator& a, const const_iterator& b) { return a.i_ != b.i_; }
    friend bool operator<(const const_iterator& a, const const_iterator& b) { return a.i_ < b.i_; }
    friend bool operator>(const const_iterator& a, const const_iterator& b) { return a.i_ > b.i_; }
    friend bool operator<=(const const_iterator& a, const const_iterator& b) { return a.i_ <= b.i_; }
    friend bool operator>=(const const_iterator& a, const const_iterator& b) { return a.i_ >= b.i_; }

   private:
    const TraceEvents* events_ = nullptr;
    std::size_t i_ = 0;
  };
  using iterator = const_iterator;
  using value_type = TraceEvent;
  using size_type = std::size_t;

  TraceEvents() = default;
  TraceEvents(const TraceEvents&) = delete;
  TraceEvents& operator=(const TraceEvents&) = delete;

  std::size_t size() const { return items_.size(); }
  bool empty() const { return items_.empty(); }
  const TraceEvent& operator[](std::size_t i) const { return items_[i]; }
  const TraceEvent& front() const { return items_[0]; }
  const TraceEvent& back() const { return items_.back(); }
  const_iterator begin() const { return {this, 0}; }
  const_iterator end() const { return {this, size()}; }
  /// Appends `event`; returns it in place.
  TraceEvent& push_back(TraceEvent&& event) { return items_.push_back(std::move(event)); }
  /// Appends an empty event, built where it stays (no copy); returns it.
  TraceEvent& emplace_back() { return items_.emplace_back(); }

 private:
  ChunkedVector<TraceEvent, kChunk> items_;
};

/// What a working state records, compactly (64 bytes, no allocation, no reference count): the instance
/// and slot by number, names resolved only when the events are read (TraceNames). Trace::events() builds
/// the TraceEvent of each record on first reading. `value` points at a value that the recorder keeps
/// alive as long as the trace (a slot's, a retired one, or the knowledge base's).
struct TraceRecord {
  std::uint64_t seq = 0;
  std::uint64_t cause = 0;
  std::uint32_t instance = 0;  ///< The InstanceId; for a whole event (`whole`), its index in Trace.
  SlotId slot = kNoSlot;       ///< kNoSlot: no slot.
  std::uint32_t depth = 0;
  std::uint32_t reason = 0;  ///< 1 + index of the reason in Trace, 0 for none.
  EventKind kind = EventKind::kSet;
  ValueSource source = ValueSource::kUser;
  bool whole = false;                  ///< The event was given whole (Trace::add): `instance` indexes it.
  bool and_set = false;                ///< kDemonLeave: the next event is the kSet of its value to its slot.
  bool timed = false;                  ///< kDemonLeave: `extra.duration` holds its duration.
  const std::string* demon = nullptr;  ///< Its name (the registry's), or nullptr.
  const Value* value = nullptr;        ///< kSet, kRead, kDemonLeave.
  union {
    std::uint64_t origin;              ///< kRead of a filled slot.
    std::uint64_t count;               ///< kInstance: instances `instance`, +1, ... made in a row.
    const SlotDefinition* definition;  ///< kRead of a frame value, kSet of a default.
    const SlotDefinition* args;        ///< kDemonEnter.
    double duration;                   ///< kDemonLeave when `timed`.
  } extra{0};
};

/// How a recorder names what its records number (the working state: instances, and slots by id).
class TraceNames {
 public:
  virtual std::string_view instance_name(std::uint32_t instance) const = 0;
  virtual std::string_view frame_name(std::uint32_t instance) const = 0;
  virtual std::string_view slot_name(SlotId slot) const = 0;

 protected:
  ~TraceNames() = default;
};

/// The events of one working state, in order.
class Trace {
 public:
  Trace() = default;
  Trace(const Trace&) = delete;
  Trace& operator=(const Trace&) = delete;

  /// Recording is on by default; off, add() only counts.
  bool enabled() const { return enabled_; }
  void set_enabled(bool on) { enabled_ = on; }
  /// Whether demons' durations are measured (off by default): the recorder reads the clock at a demon's
  /// enter and at its leave or fail only when this is on, and gives those events a `duration`.
  bool times_demons() const { return times_demons_; }
  void set_times_demons(bool on) { times_demons_ = on; }
  /// Appends `event` with the next sequence number, which it returns.
  std::uint64_t add(TraceEvent event);
  /// The same as add(), for recorders that build the event in place (no copy of the event): append()
  /// gives a new empty event at the end, commit() numbers it and hands it on like add(). Only while
  /// enabled, and nothing may be added in between.
  TraceEvent& append() { return whole_.emplace_back(); }
  std::uint64_t commit(TraceEvent& appended);
  /// The compact form of append() and commit(), for a recorder that names its instances and slots
  /// through `names` (set_names, before the first record): record() gives a new empty record at the end,
  /// commit() numbers it and hands it on. Only while enabled, and nothing may be added in between.
  TraceRecord& record() { return records_.emplace_back(); }
  std::uint64_t commit(TraceRecord& recorded) {
    const std::uint64_t seq = next_seq_++;
    recorded.seq = seq;
    if (current_reason_ != 0 && recorded.depth == 0 && recorded.cause == 0)
      recorded.reason = static_cast<std::uint32_t>(current_reason_);
    if (listener_) listener_(events().back());
    return seq;
  }
  /// Records that instance `instance` was made (a kInstance record); instances made one after the other
  /// at the same place share one record. Only while enabled.
  std::uint64_t record_instance(std::uint32_t instance, std::uint64_t cause, std::uint32_t depth);
  /// The kSet of a demon's result to the slot it filled, when the last record is that demon's leave
  /// (caused by `cause`, about `instance` and `slot`, of `value`) not read yet: kept in the same record,
  /// numbered next. Returns its number, or 0 when it has to be recorded by itself.
  std::uint64_t record_set_after_leave(std::uint64_t cause, std::uint32_t depth, std::uint32_t instance,
                                       SlotId slot, const Value* value);
  void set_names(const TraceNames* names) { names_ = names; }
  /// True once anything was recorded (records may point at values their recorder must keep).
  bool recorded_any() const { return !records_.empty(); }
  /// Counts an event that is not recorded (recording off): the listener, if any, still sees it, empty.
  std::uint64_t add_unrecorded() { return listener_ ? add(TraceEvent{}) : next_seq_++; }
  /// Every event recorded, in order. The events of records are built here on first reading, so the
  /// first call after many records takes a while; events once built stay where they are.
  const TraceEvents& events() const {
    if (built_ < records_.size()) build();
    return events_;
  }
  /// The event numbered `seq`, or nullptr (unknown, or recorded while disabled).
  const TraceEvent* event(std::uint64_t seq) const;
  /// The next sequence number add() will hand out.
  std::uint64_t next_seq() const { return next_seq_; }
  /// A function called with every event as it is added, recorded or not (empty: none). It must not
  /// add events to this trace.
  using Listener = std::function<void(const TraceEvent&)>;
  void set_listener(Listener listener) { listener_ = std::move(listener); }
  /// The reason given to the top-level events added from now on (depth 0, cause 0); "" for none. Prefer
  /// TraceReason, which restores the previous reason when it goes out of scope.
  void set_reason(std::string reason);
  std::string_view reason() const { return reasons_.empty() ? std::string_view() : reasons_.back(); }

 private:
  friend class TraceReason;
  // Builds the events of the records not built yet.
  void build() const;
  Listener listener_;
  std::deque<std::string> reasons_;  // Every reason given, the current one last; kept for the views.
  std::size_t current_reason_ = 0;   // 1 + index in reasons_ of the current reason, 0 for none.
  bool enabled_ = true;
  bool times_demons_ = false;
  std::uint64_t next_seq_ = 1;
  const TraceNames* names_ = nullptr;
  // What is recorded, in order: compact records, and events given whole (add, append) that a record
  // points at. events_ holds the events built from them so far (built_ records); reading is const, as
  // building only makes explicit what is recorded.
  ChunkedVector<TraceRecord, 1024> records_;
  mutable ChunkedVector<TraceEvent, 64> whole_;  // Moved into events_ when built.
  mutable TraceEvents events_;
  mutable std::size_t built_ = 0;
};

/// States, for as long as it lives, why the caller reads slots from outside a demon: the top-level
/// events meanwhile carry `reason`. The previous reason is restored when it is destroyed.
///   TraceReason why(state.trace(), "kb instantiate --get grasp");
class TraceReason {
 public:
  TraceReason(Trace& trace, std::string reason);
  ~TraceReason();
  TraceReason(const TraceReason&) = delete;
  TraceReason& operator=(const TraceReason&) = delete;

 private:
  Trace& trace_;
  std::size_t previous_;
};

/// One event as a JSON object: {"seq", "cause", "depth", "event", "instance", "frame", "slot", "demon",
/// "args", "value", "source", "origin", "duration_us", "note", "reason"} (absent fields are left out:
/// "duration_us" is there only for a leave or fail of a timed trace).
/// Values are never cut.
Value to_json(const TraceEvent& event);

/// One event as a line of the tree, indented two spaces per depth, with its newline:
///   #3 enter offset-along for approach-configuration of S-to-A#1 (from=goal-configuration, ...)
/// A top-level event with a reason ends in "  [for: REASON]". Values (and arguments) are printed whole
/// when `width` is 0, else cut to `width` characters.
void print_trace_tree(const TraceEvent& event, std::ostream& out, std::size_t width = 0);

/// The trace as an indented tree, one line an event.
void print_trace_tree(const Trace& trace, std::ostream& out, std::size_t width = 0);

/// One event as a JSON line: its to_json() object and a newline.
void print_trace_json(const TraceEvent& event, std::ostream& out);

/// The trace as JSON lines: one to_json() object a line.
void print_trace_json(const Trace& trace, std::ostream& out);

}  // namespace apo::frames
