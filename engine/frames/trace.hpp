// The causal trace of a run: every event (instance made, slot set, slot read by a demon, demon entered,
// left or failed, outside input read by a demon) with its sequence number, the number of the event that
// caused it, its depth, instance, slot, demon, arguments, value and duration. Printers: an indented tree
// (`--trace`) and one JSON object a line (`--trace=json`), for a whole trace or one event at a time as
// it happens (a listener).
#pragma once

#include <cstdint>
#include <deque>
#include <functional>
#include <iosfwd>
#include <memory>
#include <string>
#include <string_view>
#include <vector>

#include "engine/frames/frame.hpp"
#include "engine/frames/value.hpp"

namespace apo::frames {

/// Where a slot's value came from.
enum class ValueSource {
  kUser,     ///< Set from outside (a command-line --set, a caller of WorkingState::set).
  kFile,     ///< Set from a loaded file (a world model, say); the event's note names the place.
  kDefault,  ///< The slot's `default` facet.
  kDemon,    ///< Computed by the slot's `if-needed` demon, or set by an `if-added` demon.
  kFrame,    ///< The `value` facet of a frame (not stored in the instance).
};

/// "user", "file", "default", "demon", "frame".
const char* to_string(ValueSource source);

/// What happened.
enum class EventKind {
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
  double duration = 0;                         ///< kDemonLeave, kDemonFail: seconds spent in the demon.
  std::string note;  ///< kInput: what was read; kDemonFail: the error; kSet from a file: the place.
};

/// The events of one working state, in order.
class Trace {
 public:
  /// Recording is on by default; off, add() only counts.
  bool enabled() const { return enabled_; }
  void set_enabled(bool on) { enabled_ = on; }
  /// Appends `event` with the next sequence number, which it returns.
  std::uint64_t add(TraceEvent event);
  const std::deque<TraceEvent>& events() const { return events_; }
  /// The event numbered `seq`, or nullptr (unknown, or recorded while disabled).
  const TraceEvent* event(std::uint64_t seq) const;
  /// The next sequence number add() will hand out.
  std::uint64_t next_seq() const { return next_seq_; }
  /// A function called with every event as it is added, recorded or not (empty: none). It must not
  /// add events to this trace.
  using Listener = std::function<void(const TraceEvent&)>;
  void set_listener(Listener listener) { listener_ = std::move(listener); }

 private:
  Listener listener_;
  bool enabled_ = true;
  std::uint64_t next_seq_ = 1;
  std::deque<TraceEvent> events_;  // A deque: appending never moves the events already recorded.
};

/// One event as a JSON object: {"seq", "cause", "depth", "event", "instance", "frame", "slot", "demon",
/// "args", "value", "source", "origin", "duration_us", "note"} (absent fields are left out).
Value to_json(const TraceEvent& event);

/// One event as a line of the tree, indented two spaces per depth, with its newline:
///   #3 enter offset-along for approach-configuration of S-to-A#1 (from=goal-configuration, ...)
void print_trace_tree(const TraceEvent& event, std::ostream& out);

/// The trace as an indented tree, one line an event.
void print_trace_tree(const Trace& trace, std::ostream& out);

/// One event as a JSON line: its to_json() object and a newline.
void print_trace_json(const TraceEvent& event, std::ostream& out);

/// The trace as JSON lines: one to_json() object a line.
void print_trace_json(const Trace& trace, std::ostream& out);

}  // namespace apo::frames
