#include "engine/frames/trace.hpp"

#include <algorithm>
#include <cstdio>
#include <memory>
#include <new>
#include <ostream>

namespace apo::frames {

static_assert(sizeof(void*) != 8 || sizeof(TraceRecord) == 64, "a trace record is 64 bytes (trace.hpp)");

const char* to_string(ValueSource source) {
  switch (source) {
    case ValueSource::kUser:
      return "user";
    case ValueSource::kFile:
      return "file";
    case ValueSource::kDefault:
      return "default";
    case ValueSource::kDemon:
      return "demon";
    case ValueSource::kFrame:
      return "frame";
  }
  return "?";
}

const char* to_string(EventKind kind) {
  switch (kind) {
    case EventKind::kInstance:
      return "instance";
    case EventKind::kSet:
      return "set";
    case EventKind::kRead:
      return "read";
    case EventKind::kDemonEnter:
      return "enter";
    case EventKind::kDemonLeave:
      return "leave";
    case EventKind::kDemonFail:
      return "fail";
    case EventKind::kInput:
      return "input";
  }
  return "?";
}

std::uint64_t Trace::add(TraceEvent event) {
  const std::uint64_t seq = next_seq_++;
  event.seq = seq;
  if (current_reason_ != 0 && event.depth == 0 && event.cause == 0)
    event.reason = reasons_[current_reason_ - 1];
  if (!enabled_) {
    if (listener_) listener_(event);
    return seq;
  }
  TraceRecord& r = records_.emplace_back();
  r.seq = seq;
  r.whole = true;
  r.instance = static_cast<std::uint32_t>(whole_.size());
  whole_.push_back(std::move(event));
  if (listener_) listener_(events().back());
  return seq;
}

std::uint64_t Trace::commit(TraceEvent& event) {
  // `event` is whole_.back(), from append().
  const std::uint64_t seq = next_seq_++;
  event.seq = seq;
  if (current_reason_ != 0 && event.depth == 0 && event.cause == 0)
    event.reason = reasons_[current_reason_ - 1];
  TraceRecord& r = records_.emplace_back();
  r.seq = seq;
  r.whole = true;
  r.instance = static_cast<std::uint32_t>(whole_.size() - 1);
  if (listener_) listener_(events().back());
  return seq;
}

std::uint64_t Trace::record_instance(std::uint32_t instance, std::uint64_t cause, std::uint32_t depth) {
  const auto reason = static_cast<std::uint32_t>(depth == 0 && cause == 0 ? current_reason_ : std::size_t{0});
  // The last record, if not built yet and for the instance before this one made just before, counts it.
  if (!listener_ && built_ < records_.size()) {
    TraceRecord& last = records_.back();
    if (last.kind == EventKind::kInstance && !last.whole && last.cause == cause && last.depth == depth &&
        last.reason == reason && last.seq + last.extra.count == next_seq_ &&
        last.instance + last.extra.count == instance) {
      ++last.extra.count;
      return next_seq_++;
    }
  }
  TraceRecord& r = records_.emplace_back();
  r.kind = EventKind::kInstance;
  r.instance = instance;
  r.cause = cause;
  r.depth = depth;
  r.extra.count = 1;
  return commit(r);
}

std::uint64_t Trace::record_set_after_leave(std::uint64_t cause, std::uint32_t depth, std::uint32_t instance,
                                            SlotId slot, const Value* value) {
  if (listener_ || built_ == records_.size()) return 0;
  TraceRecord& last = records_.back();
  if (last.kind != EventKind::kDemonLeave || last.whole || last.and_set || last.cause != cause ||
      last.depth != depth || last.instance != instance || last.slot != slot || last.value != value ||
      last.seq + 1 != next_seq_)
    return 0;
  last.and_set = true;
  return next_seq_++;
}

void Trace::build() const {
  for (; built_ < records_.size(); ++built_) {
    const TraceRecord& r = records_[built_];
    if (r.whole) {
      events_.push_back(std::move(whole_[r.instance]));
      continue;
    }
    if (r.kind == EventKind::kInstance) {
      for (std::uint64_t k = 0; k < r.extra.count; ++k) {
        TraceEvent& e = events_.emplace_back();
        e.seq = r.seq + k;
        e.cause = r.cause;
        e.depth = static_cast<int>(r.depth);
        e.kind = r.kind;
        e.instance = names_->instance_name(r.instance + static_cast<std::uint32_t>(k));
        e.frame = names_->frame_name(r.instance + static_cast<std::uint32_t>(k));
        if (r.reason != 0) e.reason = reasons_[r.reason - 1];
      }
      continue;
    }
    TraceEvent& e = events_.emplace_back();
    e.seq = r.seq;
    e.cause = r.cause;
    e.depth = static_cast<int>(r.depth);
    e.kind = r.kind;
    e.instance = names_->instance_name(r.instance);
    e.frame = names_->frame_name(r.instance);
    if (r.slot != kNoSlot) e.slot = names_->slot_name(r.slot);
    if (r.demon != nullptr) e.demon = *r.demon;
    // The value lives as long as the trace (its recorder keeps it): point at it, no ownership.
    if (r.value != nullptr) e.value = std::shared_ptr<const Value>(std::shared_ptr<const Value>(), r.value);
    e.source = r.source;
    switch (r.kind) {
      case EventKind::kRead:
        if (r.source == ValueSource::kFrame) {
          e.definition = r.extra.definition;
        } else {
          e.origin = r.extra.origin;
        }
        break;
      case EventKind::kSet:
        e.definition = r.extra.definition;
        break;
      case EventKind::kDemonEnter:
        e.args = r.extra.args;
        break;
      case EventKind::kDemonLeave:
      case EventKind::kDemonFail:
        if (r.timed) e.duration = r.extra.duration;
        break;
      case EventKind::kInstance:
      case EventKind::kInput:
        break;
    }
    if (r.reason != 0) e.reason = reasons_[r.reason - 1];
    if (r.and_set) {
      // The set that followed the leave: same cause (the demon's enter), place and value.
      TraceEvent& set = events_.emplace_back();
      set.seq = r.seq + 1;
      set.cause = r.cause;
      set.depth = e.depth;
      set.kind = EventKind::kSet;
      set.instance = e.instance;
      set.frame = e.frame;
      set.slot = e.slot;
      set.value = e.value;
      set.source = ValueSource::kDemon;
    }
  }
}

void Trace::set_reason(std::string reason) {
  if (reason.empty()) {
    current_reason_ = 0;
    return;
  }
  reasons_.push_back(std::move(reason));
  current_reason_ = reasons_.size();
}

TraceReason::TraceReason(Trace& trace, std::string reason) : trace_(trace), previous_(trace.current_reason_) {
  trace_.set_reason(std::move(reason));
}

TraceReason::~TraceReason() { trace_.current_reason_ = previous_; }

const TraceEvent* Trace::event(std::uint64_t seq) const {
  // Sequence numbers increase along the events (with gaps where recording was off).
  const TraceEvents& all = events();
  auto it = std::lower_bound(all.begin(), all.end(), seq,
                             [](const TraceEvent& e, std::uint64_t s) { return e.seq < s; });
  return (it != all.end() && it->seq == seq) ? &*it : nullptr;
}

namespace {

Value args_json(const SlotDefinition& def) {
  Value args = Value::object();
  for (const auto& a : def.args) args[a.name] = a.is_slot ? Value(a.slot) : a.constant;
  return args;
}

// A value as the tree prints it: whole when width is 0.
std::string text_of(const Value& value, std::size_t width) {
  return short_text(value, width == 0 ? std::string::npos : width);
}

std::string args_text(const SlotDefinition& def, std::size_t width) {
  std::string out;
  for (const auto& a : def.args) {
    out += (out.empty() ? "" : ", ") + a.name + "=" + (a.is_slot ? a.slot : text_of(a.constant, width));
  }
  return out;
}

std::string place_of(const TraceEvent& e) {
  std::string out(e.instance);
  if (!e.slot.empty()) out += "." + std::string(e.slot);
  return out;
}

// " (0.012 ms)" for a timed event, "" for an untimed one.
std::string milliseconds(const std::optional<double>& seconds) {
  if (!seconds) return "";
  char buffer[40];
  std::snprintf(buffer, sizeof buffer, " (%.3f ms)", *seconds * 1e3);
  return buffer;
}

}  // namespace

Value to_json(const TraceEvent& e) {
  Value j = Value::object();
  j["seq"] = e.seq;
  j["cause"] = e.cause;
  j["depth"] = e.depth;
  j["event"] = to_string(e.kind);
  if (!e.instance.empty()) j["instance"] = std::string(e.instance);
  if (!e.frame.empty()) j["frame"] = std::string(e.frame);
  if (!e.slot.empty()) j["slot"] = std::string(e.slot);
  if (!e.demon.empty()) j["demon"] = std::string(e.demon);
  if (e.args != nullptr) j["args"] = args_json(*e.args);
  if (e.value) j["value"] = *e.value;
  if (e.kind == EventKind::kSet || e.kind == EventKind::kRead) j["source"] = to_string(e.source);
  if (e.kind == EventKind::kRead) j["origin"] = e.origin;
  if (e.duration) j["duration_us"] = *e.duration * 1e6;
  if (!e.note.empty()) j["note"] = e.note;
  if (!e.reason.empty()) j["reason"] = std::string(e.reason);
  return j;
}

void print_trace_tree(const TraceEvent& e, std::ostream& out, std::size_t width) {
  out << std::string(static_cast<std::size_t>(2 * e.depth), ' ') << '#' << e.seq << ' ' << to_string(e.kind)
      << ' ';
  switch (e.kind) {
    case EventKind::kInstance:
      out << e.instance << " of " << e.frame;
      break;
    case EventKind::kSet:
      out << place_of(e) << " = " << (e.value ? text_of(*e.value, width) : "?") << " ["
          << to_string(e.source);
      if (e.definition != nullptr && e.definition->frame != nullptr)
        out << " of " << e.definition->frame->name();
      if (!e.note.empty()) out << ", " << e.note;
      out << ']';
      break;
    case EventKind::kRead:
      out << place_of(e) << " = " << (e.value ? text_of(*e.value, width) : "?");
      if (e.origin != 0) {
        out << " (from #" << e.origin << ')';
      } else if (e.definition != nullptr && e.definition->frame != nullptr) {
        out << " (value of frame " << e.definition->frame->name() << ')';
      }
      break;
    case EventKind::kDemonEnter:
      out << e.demon << " for " << place_of(e);
      if (e.args != nullptr && !e.args->args.empty()) out << " (" << args_text(*e.args, width) << ')';
      break;
    case EventKind::kDemonLeave:
      out << e.demon << " = " << (e.value ? text_of(*e.value, width) : "?") << milliseconds(e.duration);
      break;
    case EventKind::kDemonFail:
      out << e.demon << ": " << e.note.substr(0, e.note.find('\n')) << milliseconds(e.duration);
      break;
    case EventKind::kInput:
      out << e.note;
      if (!e.demon.empty()) out << " (by " << e.demon << ')';
      break;
  }
  if (!e.reason.empty()) out << "  [for: " << e.reason << ']';
  out << '\n';
}

void print_trace_tree(const Trace& trace, std::ostream& out, std::size_t width) {
  for (const auto& e : trace.events()) print_trace_tree(e, out, width);
}

void print_trace_json(const TraceEvent& event, std::ostream& out) { out << to_json(event).dump() << '\n'; }

void print_trace_json(const Trace& trace, std::ostream& out) {
  for (const auto& e : trace.events()) print_trace_json(e, out);
}

}  // namespace apo::frames
