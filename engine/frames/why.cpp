#include "engine/frames/why.hpp"

#include <algorithm>
#include <ostream>

namespace apo::frames {

namespace {

std::string frame_place(const SlotDefinition* d) {
  if (d == nullptr || d->frame == nullptr) return "a frame";
  return "frame " + d->frame->name() + " (" + d->where.str() + ")";
}

// The node for a value set by event `seq` (a kSet event).
WhyNode from_set_event(const Trace& trace, std::uint64_t seq, int depth_left) {
  WhyNode node;
  const TraceEvent* set = trace.event(seq);
  if (set == nullptr) {
    node.how = "not in the trace (recording was off)";
    return node;
  }
  node.instance = std::string(set->instance);
  node.slot = std::string(set->slot);
  node.value = set->value ? *set->value : Value();
  node.source = set->source;
  node.seq = seq;
  switch (set->source) {
    case ValueSource::kUser:
      node.how = "set by the user";
      break;
    case ValueSource::kFile:
      node.how = "loaded from " + (set->note.empty() ? std::string("a file") : set->note);
      break;
    case ValueSource::kDefault:
      node.how = "default of " + frame_place(set->definition);
      break;
    case ValueSource::kFrame:
      node.how = "value of " + frame_place(set->definition);
      break;
    case ValueSource::kDemon:
      break;
  }
  if (set->source != ValueSource::kDemon) return node;
  // Computed or set by a demon: its enter event is the cause; gather what the demon read.
  const TraceEvent* enter = trace.event(set->cause);
  if (enter == nullptr || enter->kind != EventKind::kDemonEnter) {
    node.how = "set by a demon";
    return node;
  }
  node.how = "computed by demon " + std::string(enter->demon) + " (#" + std::to_string(enter->seq) + ")";
  if (enter->slot != set->slot || enter->instance != set->instance) {
    node.how = "set by if-added demon " + std::string(enter->demon) + " of " + std::string(enter->instance) +
               "." + std::string(enter->slot) + " (#" + std::to_string(enter->seq) + ")";
  }
  if (depth_left == 0) return node;
  for (const auto& e : trace.events()) {
    if (e.seq <= enter->seq || e.cause != enter->seq) continue;
    if (e.kind == EventKind::kInput) node.inputs.push_back(e.note);
    if (e.kind != EventKind::kRead) continue;
    // A slot read twice is explained once.
    const bool seen = std::any_of(node.uses.begin(), node.uses.end(), [&](const WhyNode& u) {
      return u.instance == e.instance && u.slot == e.slot;
    });
    if (seen) continue;
    if (e.origin != 0) {
      node.uses.push_back(from_set_event(trace, e.origin, depth_left - 1));
    } else {
      WhyNode used;
      used.instance = std::string(e.instance);
      used.slot = std::string(e.slot);
      used.value = e.value ? *e.value : Value();
      used.source = ValueSource::kFrame;
      used.how = "value of " + frame_place(e.definition);
      node.uses.push_back(std::move(used));
    }
  }
  return node;
}

void print(const WhyNode& node, std::ostream& out, int depth) {
  const std::string indent(static_cast<std::size_t>(2 * depth), ' ');
  out << indent << node.instance << '.' << node.slot << " = " << short_text(node.value) << ": " << node.how
      << '\n';
  for (const auto& input : node.inputs) out << indent << "  input: " << input << '\n';
  for (const auto& used : node.uses) print(used, out, depth + 1);
}

}  // namespace

WhyNode why(WorkingState& state, std::string_view instance_slot) {
  // "INSTANCE.SLOT", where INSTANCE is "FRAME#N": the slot follows the first '.' after the '#'.
  const auto hash = instance_slot.rfind('#');
  const auto dot = hash == std::string_view::npos ? std::string_view::npos : instance_slot.find('.', hash);
  if (dot == std::string_view::npos || dot + 1 == instance_slot.size()) {
    throw InputError(
        {"--why"}, "expected INSTANCE.SLOT (like S-to-A#1.grasp), got '" + std::string(instance_slot) + "'");
  }
  const InstanceId id = state.instance(instance_slot.substr(0, dot));
  const std::string slot(instance_slot.substr(dot + 1));
  const Value& value = state.get(id, slot);
  const auto origin = state.origin(id, slot);
  if (origin && origin->seq != 0) return from_set_event(state.trace(), origin->seq, 64);
  // A frame's value, or a value set while recording was off.
  WhyNode node;
  node.instance = state.name(id);
  node.slot = slot;
  node.value = value;
  node.source = origin ? origin->source : ValueSource::kFrame;
  node.how = node.source == ValueSource::kFrame
                 ? "value of " + frame_place(origin ? origin->definition : nullptr)
                 : std::string("not in the trace (recording was off)");
  return node;
}

void print_why(const WhyNode& node, std::ostream& out) { print(node, out, 0); }

Value to_json(const WhyNode& node) {
  Value j = {{"instance", node.instance},        {"slot", node.slot}, {"value", node.value},
             {"source", to_string(node.source)}, {"seq", node.seq},   {"how", node.how}};
  j["inputs"] = node.inputs;
  j["uses"] = Value::array();
  for (const auto& u : node.uses) j["uses"].push_back(to_json(u));
  return j;
}

}  // namespace apo::frames
