#include "engine/frames/trace.hpp"

#include <algorithm>
#include <cstdio>
#include <ostream>

namespace apo::frames {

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
  if (!enabled_) {
    if (listener_) listener_(event);
    return seq;
  }
  events_.push_back(std::move(event));
  if (listener_) listener_(events_.back());
  return seq;
}

const TraceEvent* Trace::event(std::uint64_t seq) const {
  // Sequence numbers increase along events_ (with gaps where recording was off).
  auto it = std::lower_bound(events_.begin(), events_.end(), seq,
                             [](const TraceEvent& e, std::uint64_t s) { return e.seq < s; });
  return (it != events_.end() && it->seq == seq) ? &*it : nullptr;
}

namespace {

Value args_json(const SlotDefinition& def) {
  Value args = Value::object();
  for (const auto& a : def.args) args[a.name] = a.is_slot ? Value(a.slot) : a.constant;
  return args;
}

std::string args_text(const SlotDefinition& def) {
  std::string out;
  for (const auto& a : def.args) {
    out += (out.empty() ? "" : ", ") + a.name + "=" + (a.is_slot ? a.slot : short_text(a.constant));
  }
  return out;
}

std::string place_of(const TraceEvent& e) {
  std::string out(e.instance);
  if (!e.slot.empty()) out += "." + std::string(e.slot);
  return out;
}

std::string milliseconds(double seconds) {
  char buffer[32];
  std::snprintf(buffer, sizeof buffer, "%.3f ms", seconds * 1e3);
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
  if (e.kind == EventKind::kDemonLeave || e.kind == EventKind::kDemonFail)
    j["duration_us"] = e.duration * 1e6;
  if (!e.note.empty()) j["note"] = e.note;
  return j;
}

void print_trace_tree(const TraceEvent& e, std::ostream& out) {
  out << std::string(static_cast<std::size_t>(2 * e.depth), ' ') << '#' << e.seq << ' ' << to_string(e.kind)
      << ' ';
  switch (e.kind) {
    case EventKind::kInstance:
      out << e.instance << " of " << e.frame;
      break;
    case EventKind::kSet:
      out << place_of(e) << " = " << (e.value ? short_text(*e.value) : "?") << " [" << to_string(e.source);
      if (e.definition != nullptr && e.definition->frame != nullptr)
        out << " of " << e.definition->frame->name();
      if (!e.note.empty()) out << ", " << e.note;
      out << ']';
      break;
    case EventKind::kRead:
      out << place_of(e) << " = " << (e.value ? short_text(*e.value) : "?");
      if (e.origin != 0) {
        out << " (from #" << e.origin << ')';
      } else if (e.definition != nullptr && e.definition->frame != nullptr) {
        out << " (value of frame " << e.definition->frame->name() << ')';
      }
      break;
    case EventKind::kDemonEnter:
      out << e.demon << " for " << place_of(e);
      if (e.args != nullptr && !e.args->args.empty()) out << " (" << args_text(*e.args) << ')';
      break;
    case EventKind::kDemonLeave:
      out << e.demon << " = " << (e.value ? short_text(*e.value) : "?") << " (" << milliseconds(e.duration)
          << ')';
      break;
    case EventKind::kDemonFail:
      out << e.demon << ": " << e.note.substr(0, e.note.find('\n')) << " (" << milliseconds(e.duration)
          << ')';
      break;
    case EventKind::kInput:
      out << e.note;
      if (!e.demon.empty()) out << " (by " << e.demon << ')';
      break;
  }
  out << '\n';
}

void print_trace_tree(const Trace& trace, std::ostream& out) {
  for (const auto& e : trace.events()) print_trace_tree(e, out);
}

void print_trace_json(const TraceEvent& event, std::ostream& out) { out << to_json(event).dump() << '\n'; }

void print_trace_json(const Trace& trace, std::ostream& out) {
  for (const auto& e : trace.events()) print_trace_json(e, out);
}

}  // namespace apo::frames
