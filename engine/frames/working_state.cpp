#include "engine/frames/working_state.hpp"

#include <charconv>
#include <chrono>
#include <stdexcept>
#if defined(__x86_64__) && (defined(__GNUC__) || defined(__clang__))
#include <x86intrin.h>
#define APO_FRAMES_TSC 1
#endif

#include "engine/core/demand.hpp"
#include "engine/frames/suggest.hpp"
#include "engine/frames/validation.hpp"

namespace apo::frames {

namespace detail {
// An InputError that already carries the chain of slots being filled; outer levels pass it on as is.
class ChainedError : public InputError {
 public:
  explicit ChainedError(const InputError& e) : InputError(e) {}
};

// A bug (anything a demon throws that is not an InputError) that already carries the chain of slots
// being filled: passed on as is, and never reported as the user's fault.
class ChainedInternalError : public InternalError {
 public:
  explicit ChainedInternalError(const std::string& what) : InternalError(what) {}
};
}  // namespace detail

namespace {

// Pushes an activation for the lifetime of a scope.
template <typename Stack, typename Item>
struct Push {
  Push(Stack& s, Item item) : stack(s) { stack.push_back(item); }
  ~Push() { stack.pop_back(); }
  Push(const Push&) = delete;
  Push& operator=(const Push&) = delete;
  Stack& stack;
};

// The clock of demon durations (the trace's only use of time): two reads a timed demon. On x86-64 the
// time-stamp counter, calibrated once against steady_clock, costs under half of steady_clock::now() (a
// vDSO call, about 25 ns on the 2-core machine of bench/frames), which was a sixth of a traced demon.
#ifdef APO_FRAMES_TSC
std::uint64_t ticks() { return __rdtsc(); }
double seconds_per_tick() {
  static const double seconds = [] {
    using Clock = std::chrono::steady_clock;
    const Clock::time_point t0 = Clock::now();
    const std::uint64_t c0 = __rdtsc();
    while (Clock::now() - t0 < std::chrono::milliseconds(2)) {
    }
    const std::uint64_t c1 = __rdtsc();
    const Clock::time_point t1 = Clock::now();
    return c1 > c0 ? std::chrono::duration<double>(t1 - t0).count() / static_cast<double>(c1 - c0) : 0.0;
  }();
  return seconds;
}
#else
std::uint64_t ticks() {
  return static_cast<std::uint64_t>(std::chrono::steady_clock::now().time_since_epoch().count());
}
double seconds_per_tick() {
  using Period = std::chrono::steady_clock::period;
  return static_cast<double>(Period::num) / static_cast<double>(Period::den);
}
#endif

// The tick a timed demon starts at. The clock is calibrated (once, 2 ms) before the first start, so that
// the calibration does not count in the first timed demon's duration.
std::uint64_t start_ticks() {
  seconds_per_tick();
  return ticks();
}

// Seconds from tick `start` to now (0 if the counter went back, as across cores it may by a little).
double seconds_since(std::uint64_t start) {
  const std::uint64_t now = ticks();
  return now > start ? static_cast<double>(now - start) * seconds_per_tick() : 0.0;
}

std::string type_of(const EffectiveSlot& s) {
  return s.type != nullptr ? s.type->type->value : std::string();
}

}  // namespace

std::string_view WorkingState::Names::instance_name(std::uint32_t instance) const {
  return state->name_of(state->at(instance));
}
std::string_view WorkingState::Names::frame_name(std::uint32_t instance) const {
  return state->at(instance).frame->name();
}
std::string_view WorkingState::Names::slot_name(SlotId slot) const { return state->kb_->slot_name(slot); }

WorkingState::WorkingState(const KnowledgeBase& kb, const DemonRegistry& demons, bool trace)
    : kb_(&kb), demons_(&demons), by_frame_(kb.size()), demon_of_call_(kb.demon_call_count(), nullptr) {
  names_.state = this;
  trace_.set_names(&names_);
  trace_.set_enabled(trace);
}

WorkingState::~WorkingState() = default;

template <typename F>
decltype(auto) WorkingState::transaction(F&& body) {
  // Undo every write made since the outermost call began when anything inside throws.
  const std::size_t mark = undo_.size();
  ++api_depth_;
  try {
    decltype(auto) result = body();
    if (--api_depth_ == 0) {
      for (Undo& u : undo_) retire(std::move(u.previous.value));
      undo_.clear();
    }
    return result;
  } catch (...) {
    while (undo_.size() > mark) {
      Undo& u = undo_.back();
      Filled& now = at(u.instance).slots[u.slot];
      retire(std::move(now.value));
      now = std::move(u.previous);
      undo_.pop_back();
    }
    --api_depth_;
    throw;
  }
}

TraceRecord& WorkingState::begin_record(EventKind kind, std::uint64_t cause, InstanceId instance,
                                        SlotId slot) {
  TraceRecord& r = trace_.record();
  r.kind = kind;
  r.cause = cause;
  r.depth = static_cast<std::uint32_t>(demon_depth_);
  r.instance = instance;
  r.slot = slot;
  return r;
}

TraceEvent WorkingState::whole_event(EventKind kind, std::uint64_t cause, InstanceId instance,
                                     const EffectiveSlot& slot) const {
  TraceEvent e;
  e.kind = kind;
  e.cause = cause;
  e.depth = demon_depth_;
  e.instance = name_of(at(instance));
  e.frame = at(instance).frame->name();
  e.slot = slot.name;
  return e;
}

void WorkingState::retire(std::shared_ptr<const Value>&& value) {
  // Records point at values without owning them: one that leaves its slot stays as long as the trace.
  if (value && trace_.recorded_any()) retired_.push_back(std::move(value));
}

InstanceId WorkingState::make_instance(std::string_view frame_name) {
  const Frame* f = kb_->find(frame_name);
  if (f == nullptr) throw InputError({}, "unknown frame '" + std::string(frame_name) + "'");
  return make_instance(*f);
}

InstanceId WorkingState::make_instance(const Frame& f) {
  const auto id = static_cast<InstanceId>(instances_.size());
  auto& of_frame = by_frame_[f.id()];
  Instance& instance = instances_.emplace_back();
  instance.frame = &f;
  instance.ordinal = static_cast<std::uint32_t>(of_frame.size() + 1);
  // The slot table is allocated on the first write (many instances are only ever read), the name
  // when it is first asked for.
  of_frame.emplace_back(id);
  if (trace_.enabled()) {
    trace_.record_instance(id, cause(), static_cast<std::uint32_t>(demon_depth_));
  } else {
    trace_.add_unrecorded();
  }
  return id;
}

std::optional<InstanceId> WorkingState::find_instance(std::string_view name) const {
  // "FRAME#N": the frame, then the N-th instance made of it.
  const auto hash = name.rfind('#');
  if (hash == std::string_view::npos) return std::nullopt;
  const Frame* f = kb_->find(name.substr(0, hash));
  if (f == nullptr) return std::nullopt;
  std::size_t n = 0;
  const auto digits = name.substr(hash + 1);
  const auto [end, ec] = std::from_chars(digits.data(), digits.data() + digits.size(), n);
  if (ec != std::errc() || end != digits.data() + digits.size() || n == 0) return std::nullopt;
  const auto& of_frame = by_frame_[f->id()];
  if (n > of_frame.size()) return std::nullopt;
  return of_frame[n - 1];
}

InstanceId WorkingState::instance(std::string_view name) const {
  auto id = find_instance(name);
  if (!id) throw InputError({}, "unknown instance '" + std::string(name) + "'");
  return *id;
}

const WorkingState::Instance& WorkingState::checked(InstanceId id) const {
  if (id >= instances_.size()) throw std::out_of_range("no instance " + std::to_string(id));
  return at(id);
}

const std::string& WorkingState::name(InstanceId instance) const { return name_of(checked(instance)); }

const std::string& WorkingState::name_of(const Instance& i) const {
  auto [it, added] = names_of_.try_emplace(&i);
  if (added) it->second = i.frame->name() + '#' + std::to_string(i.ordinal);
  return it->second;
}
const Frame& WorkingState::frame(InstanceId instance) const { return *checked(instance).frame; }

void WorkingState::unknown_slot(const Instance& i, std::string_view slot) const {
  std::vector<std::string> names;
  for (const EffectiveSlot& s : i.frame->slots()) names.push_back(s.name);
  throw InputError({}, "frame '" + i.frame->name() + "' has no slot '" + std::string(slot) + "' (instance " +
                           name_of(i) + ")" + did_you_mean(slot, names));
}

std::uint32_t WorkingState::slot_index(InstanceId instance, std::string_view slot) const {
  const Instance& i = checked(instance);
  const int index = i.frame->slot_index(slot);
  if (index < 0) unknown_slot(i, slot);
  return static_cast<std::uint32_t>(index);
}

std::uint32_t WorkingState::slot_index(InstanceId instance, SlotId slot) const {
  const Instance& i = checked(instance);
  const int index = i.frame->slot_index(slot);
  if (index < 0)
    unknown_slot(i, slot < kb_->slot_id_count() ? kb_->slot_name(slot) : "#" + std::to_string(slot));
  return static_cast<std::uint32_t>(index);
}

const Demon* WorkingState::demon(const DemonCall& call) {
  // The registry is fixed during runs, so the name is looked up once per facet.
  const Demon*& d = demon_of_call_[call.id];
  if (d == nullptr) d = demons_->find(call.demon);
  return d;
}

std::uint64_t WorkingState::cause() const {
  for (auto it = active_.rbegin(); it != active_.rend(); ++it) {
    if (it->enter_seq != 0) return it->enter_seq;
  }
  return 0;
}

std::string WorkingState::chain_text() const {
  // Innermost first: "grasp of S-to-A#1 <- approach-configuration <- goal-configuration".
  std::string out;
  InstanceId previous = 0;
  for (auto it = active_.rbegin(); it != active_.rend(); ++it) {
    if (!out.empty()) out += " <- ";
    out += it->slot->name;
    if (it == active_.rbegin() || it->instance != previous) out += " of " + name_of(at(it->instance));
    if (it->if_added) out += " (if-added)";
    previous = it->instance;
  }
  return out;
}

const Value& WorkingState::get(InstanceId instance, std::string_view slot) {
  const std::uint32_t index = slot_index(instance, slot);
  return transaction([&]() -> const Value& { return read(instance, index, nullptr); });
}

const Value& WorkingState::get(InstanceId instance, SlotId slot) {
  const std::uint32_t index = slot_index(instance, slot);
  return transaction([&]() -> const Value& { return read(instance, index, nullptr); });
}

const Value* WorkingState::peek(InstanceId instance, std::string_view slot) const {
  const std::uint32_t index = slot_index(instance, slot);
  const Instance& i = at(instance);
  if (i.slots && i.slots[index].value) return i.slots[index].value.get();
  const EffectiveSlot& s = i.frame->slots()[index];
  return s.value != nullptr ? &s.value->value->value : nullptr;
}

std::optional<SlotOrigin> WorkingState::origin(InstanceId instance, std::string_view slot) const {
  const std::uint32_t index = slot_index(instance, slot);
  const Instance& i = at(instance);
  if (i.slots && i.slots[index].value) {
    const Filled& f = i.slots[index];
    return SlotOrigin{f.source, f.seq, f.definition};
  }
  const EffectiveSlot& s = i.frame->slots()[index];
  if (s.value != nullptr) return SlotOrigin{ValueSource::kFrame, 0, s.value};
  return std::nullopt;
}

void WorkingState::set(InstanceId instance, std::string_view slot, Value value, const SetOptions& options) {
  set_at(instance, slot_index(instance, slot), std::move(value), options);
}

void WorkingState::set(InstanceId instance, SlotId slot, Value value, const SetOptions& options) {
  set_at(instance, slot_index(instance, slot), std::move(value), options);
}

void WorkingState::set_at(InstanceId instance, std::uint32_t index, Value value, const SetOptions& options) {
  transaction([&] {
    store(instance, index, std::make_shared<const Value>(std::move(value)), options.source, nullptr, cause(),
          options.where, options.source == ValueSource::kFile ? options.where.str() : std::string());
    return true;
  });
}

std::uint64_t WorkingState::record_input(std::string description) {
  TraceEvent e;
  e.kind = EventKind::kInput;
  e.cause = cause();
  e.depth = demon_depth_;
  e.note = std::move(description);
  return trace_.add(std::move(e));
}

const Value& WorkingState::read(InstanceId instance, std::uint32_t index, const Filled** filled) {
  // The instance's own value, then the frame's value, then the if-needed demon or default.
  const Instance& i = at(instance);
  if (i.slots && i.slots[index].value) {
    const Filled& f = i.slots[index];
    if (filled != nullptr) *filled = &f;
    return *f.value;
  }
  const EffectiveSlot& s = i.frame->slots()[index];
  if (s.value != nullptr) return s.value->value->value;
  const Value& v = fill(instance, index);
  if (filled != nullptr) *filled = &at(instance).slots[index];
  return v;
}

const Value& WorkingState::fill(InstanceId instance, std::uint32_t index) {
  const Instance& i = at(instance);
  const EffectiveSlot& s = i.frame->slots()[index];
  // A slot already being filled further up is a cycle: name the whole chain.
  for (const auto& a : active_) {
    if (a.instance == instance && a.slot == &s && !a.if_added) {
      Push<std::vector<Activation>, Activation> push(active_, {instance, &s, false, 0});
      const SourceLocation where = s.if_needed != nullptr ? s.if_needed->if_needed->where : SourceLocation{};
      throw detail::ChainedError(
          InputError(where, "demon cycle: slot '" + s.name + "' of " + name_of(i) + " needs its own value",
                     {"while filling " + chain_text()}));
    }
  }
  Push<std::vector<Activation>, Activation> push(active_, {instance, &s, false, 0});
  try {
    // The if-needed demon; when it gives null, or there is none, the default.
    if (s.if_needed != nullptr) {
      std::shared_ptr<const Value> v =
          run_demon(instance, s, *s.if_needed, *s.if_needed->if_needed, nullptr, cause());
      if (!v->is_null() || s.default_value == nullptr) {
        const std::uint64_t by = active_.back().enter_seq;
        active_.back().enter_seq = 0;  // The store is caused by the demon, not inside it.
        store(instance, index, std::move(v), ValueSource::kDemon, s.if_needed, by != 0 ? by : cause(),
              s.if_needed->if_needed->where, "");
        return *at(instance).slots[index].value;
      }
      retire(std::move(v));  // The leave event shows the null the demon gave.
    }
    if (s.default_value != nullptr) {
      // The default lives in the knowledge base, which outlives the working state: point at it.
      store(instance, index,
            std::shared_ptr<const Value>(std::shared_ptr<const Value>(),
                                         &s.default_value->default_value->value),
            ValueSource::kDefault, s.default_value, cause(), s.default_value->default_value->where, "");
      return *at(instance).slots[index].value;
    }
    throw InputError(s.first->where, "slot '" + s.name + "' of " + name_of(i) +
                                         " has no value (no value, if-needed demon or default in frame '" +
                                         i.frame->name() + "' or its parents)");
  } catch (...) {
    rethrow_with_chain();
  }
}

namespace {

// "; one of: S, A, ..." for an enumerated type, else "".
std::string allowed_values(const KnowledgeBase& kb, const std::string& type) {
  const Value* values = enumeration_values(kb, type);
  if (values == nullptr) return {};
  std::string out;
  for (const Value& v : *values) out += (out.empty() ? "; one of: " : ", ") + short_text(v);
  return out;
}

}  // namespace

void WorkingState::store(InstanceId instance, std::uint32_t index, std::shared_ptr<const Value> value,
                         ValueSource source, const SlotDefinition* definition, std::uint64_t by,
                         const SourceLocation& where, std::string note) {
  Instance& i = at(instance);
  const EffectiveSlot& s = i.frame->slots()[index];
  // Validate against the slot's type.
  if (s.type != nullptr && !fits_type(*kb_, s.type->type->value, *value)) {
    InputError error(where, "value " + short_text(*value) + " of slot '" + s.name + "' of " + name_of(i) +
                                " is not of type '" + type_of(s) + "' (type from frame '" +
                                s.type->frame->name() + "' at " + s.type->type->where.str() + ")" +
                                allowed_values(*kb_, s.type->type->value));
    retire(std::move(value));  // A demon's leave event may show it.
    throw error;
  }
  // Store, keeping the previous state for undo.
  if (!i.slots) i.slots = std::make_unique<Filled[]>(i.frame->slots().size());
  undo_.push_back({instance, index, std::move(i.slots[index])});
  Filled& f = i.slots[index];
  f.value = std::move(value);
  f.source = source;
  f.definition = definition;
  f.seq = 0;
  if (trace_.enabled() && !note.empty()) {
    TraceEvent e = whole_event(EventKind::kSet, by, instance, s);
    e.value = f.value;
    e.source = source;
    e.definition = source == ValueSource::kDefault ? definition : nullptr;
    e.note = std::move(note);
    f.seq = trace_.add(std::move(e));
  } else if (trace_.enabled() && source == ValueSource::kDemon &&
             (f.seq = trace_.record_set_after_leave(by, static_cast<std::uint32_t>(demon_depth_), instance,
                                                    s.id, f.value.get())) != 0) {
    // A demon's result, set right after the demon left: its leave record holds the set too.
  } else if (trace_.enabled()) {
    TraceRecord& r = begin_record(EventKind::kSet, by, instance, s.id);
    r.value = f.value.get();
    r.source = source;
    r.extra.definition = source == ValueSource::kDefault ? definition : nullptr;
    f.seq = trace_.commit(r);
  } else {
    trace_.add_unrecorded();
  }
  // Run the if-added demon.
  if (s.if_added != nullptr) run_if_added(instance, index);
}

void WorkingState::run_if_added(InstanceId instance, std::uint32_t index) {
  const Instance& i = at(instance);
  const EffectiveSlot& s = i.frame->slots()[index];
  for (const auto& a : active_) {
    if (a.instance == instance && a.slot == &s && a.if_added) {
      Push<std::vector<Activation>, Activation> push(active_, {instance, &s, true, 0});
      throw detail::ChainedError(InputError(s.if_added->if_added->where,
                                            "demon cycle: the if-added demon of slot '" + s.name + "' of " +
                                                name_of(i) + " sets that slot again",
                                            {"while filling " + chain_text()}));
    }
  }
  Push<std::vector<Activation>, Activation> push(active_, {instance, &s, true, 0});
  try {
    // The if-added demon is caused by the event that set the value.
    const std::shared_ptr<const Value> value = i.slots[index].value;
    const std::uint64_t by = i.slots[index].seq != 0 ? i.slots[index].seq : cause();
    retire(run_demon(instance, s, *s.if_added, *s.if_added->if_added, value.get(), by));
  } catch (...) {
    rethrow_with_chain();
  }
}

void WorkingState::rethrow_with_chain() const {
  // The innermost fill names the chain once; outer fills pass the chained error on as it is. Bad input
  // stays bad input; anything else is a bug of a demon, never the user's fault.
  try {
    throw;
  } catch (const detail::ChainedError&) {
    throw;
  } catch (const InputError& e) {
    throw detail::ChainedError(e.with_context("while filling " + chain_text()));
  } catch (const detail::ChainedInternalError&) {
    throw;
  } catch (const std::exception& e) {
    throw detail::ChainedInternalError(std::string(e.what()) + "\n  while filling " + chain_text());
  }
}

std::shared_ptr<const Value> WorkingState::run_demon(InstanceId instance, const EffectiveSlot& slot,
                                                     const SlotDefinition& definition, const DemonCall& call,
                                                     const Value* new_value, std::uint64_t cause_seq) {
  const Demon* demon = this->demon(call);
  if (demon == nullptr) {
    throw InputError(call.where, "unknown demon '" + call.demon + "' (slot '" + slot.name + "' of frame '" +
                                     definition.frame->name() + "')");
  }
  static const Value null_value;
  DemonContext context;
  context.state_ = this;
  context.instance_ = instance;
  context.slot_ = &slot;
  context.definition_ = &definition;
  context.demon_ = demon;
  context.new_value_ = new_value != nullptr ? new_value : &null_value;
  context.if_added_ = new_value != nullptr;
  // Enter: the event is caused by the enclosing demon.
  std::uint64_t enter_seq = 0;
  if (trace_.enabled()) {
    TraceRecord& enter = begin_record(EventKind::kDemonEnter, cause_seq, instance, slot.id);
    enter.demon = &demon->name;
    enter.extra.args = &definition;
    enter_seq = trace_.commit(enter);
  } else {
    enter_seq = trace_.add_unrecorded();
  }
  active_.back().enter_seq = enter_seq;
  context.enter_seq_ = enter_seq;
  ++demon_depth_;
  // The clock is read only for a timed trace, the one place durations go.
  const bool timed = trace_.enabled() && trace_.times_demons();
  const auto start = timed ? start_ticks() : std::uint64_t{0};
  auto leave = [&](const Value* value) {
    --demon_depth_;
    if (!trace_.enabled()) {
      trace_.add_unrecorded();
      return;
    }
    TraceRecord& r = begin_record(EventKind::kDemonLeave, enter_seq, instance, slot.id);
    r.demon = &demon->name;
    r.value = value;
    if (timed) {
      r.timed = true;
      r.extra.duration = seconds_since(start);
    }
    trace_.commit(r);
  };
  auto fail = [&](std::string note) {
    --demon_depth_;
    if (!trace_.enabled()) {
      trace_.add_unrecorded();
      return;
    }
    TraceEvent e = whole_event(EventKind::kDemonFail, enter_seq, instance, slot);
    e.demon = demon->name;
    if (timed) e.duration = seconds_since(start);
    e.note = std::move(note);
    trace_.add(std::move(e));
  };
  // Run it; a failure is recorded and passed on.
  try {
    // One shared copy of the result: the leave event and the slot hold the same value.
    auto v = std::make_shared<const Value>(demon->function(context));
    leave(v.get());
    return v;
  } catch (const detail::ChainedError& e) {
    fail(e.message());
    throw;
  } catch (const InputError& e) {
    fail(e.message());
    throw;
  } catch (const InternalError& e) {
    fail(e.what());
    throw;
  } catch (const std::exception& e) {
    // Not the user's fault: a demon that meets bad data throws InputError (DemonContext::fail).
    fail(e.what());
    throw InternalError("demon '" + demon->name + "' (called at " + call.where.str() +
                        ") failed: " + e.what());
  }
}

// ---- DemonContext ----

const std::string& DemonContext::instance_name() const { return state_->name(instance_); }
const Frame& DemonContext::frame() const { return state_->frame(instance_); }
const SourceLocation& DemonContext::where() const {
  return (if_added_ ? definition_->if_added : definition_->if_needed)->where;
}
const KnowledgeBase& DemonContext::kb() const { return state_->kb(); }
const std::any& DemonContext::environment() const { return state_->environment(); }

bool DemonContext::has_arg(std::string_view name) const {
  return definition_->arg(name) != nullptr || frame().slot(name) != nullptr;
}

const Value& DemonContext::arg(std::string_view name) {
  // A binding in args (a constant or a slot), else the slot of the same name.
  if (const DemonArgumentBinding* b = definition_->arg(name)) {
    if (!b->is_slot) return b->constant;
    // The slot's id was interned at load: no string lookup here.
    const int index = frame().slot_index(b->slot_id);
    if (index < 0) {
      throw InputError(b->where, "argument '" + std::string(name) + "' of demon '" + demon_->name +
                                     "' names slot '" + b->slot + "', which frame '" + frame().name() +
                                     "' does not have");
    }
    return slot_value_at(instance_, static_cast<std::uint32_t>(index));
  }
  if (frame().slot(name) != nullptr) return slot_value(name);
  throw InputError(where(), "demon '" + demon_->name + "' needs argument '" + std::string(name) +
                                "': no binding in args of slot '" + slot() +
                                "' and no slot of that name in frame '" + frame().name() + "'");
}

Value DemonContext::arg_as_written(std::string_view name) const {
  const DemonArgumentBinding* b = definition_->arg(name);
  if (b == nullptr) return nullptr;
  return b->is_slot ? Value(b->slot) : b->constant;
}

const Value& DemonContext::slot_value(std::string_view slot_name) { return slot_value(instance_, slot_name); }

const Value& DemonContext::slot_value(InstanceId other, std::string_view slot_name) {
  return slot_value_at(other, state_->slot_index(other, slot_name));
}

const Value& DemonContext::slot_value_at(InstanceId other, std::uint32_t index) {
  WorkingState& s = *state_;
  const WorkingState::Filled* filled = nullptr;
  const Value& v = s.transaction([&]() -> const Value& { return s.read(other, index, &filled); });
  // Record the read, with the event that set the value (or the frame that gives it).
  if (s.trace_.enabled()) {
    const EffectiveSlot& slot = s.at(other).frame->slots()[index];
    TraceRecord& r = s.begin_record(EventKind::kRead, enter_seq_, other, slot.id);
    r.demon = &demon_->name;
    r.value = &v;  // The slot's (kept when it leaves the slot) or the knowledge base's.
    if (filled != nullptr) {
      r.source = filled->source;
      r.extra.origin = filled->seq;
    } else {
      r.source = ValueSource::kFrame;
      r.extra.definition = slot.value;
    }
    s.trace_.commit(r);
  }
  return v;
}

void DemonContext::set(std::string_view slot_name, Value value) {
  WorkingState& s = *state_;
  const std::uint32_t index = s.slot_index(instance_, slot_name);
  s.transaction([&] {
    s.store(instance_, index, std::make_shared<const Value>(std::move(value)), ValueSource::kDemon, nullptr,
            enter_seq_, where(), "");
    return true;
  });
}

void DemonContext::record_input(std::string description) {
  WorkingState& s = *state_;
  if (!s.trace_.enabled()) return;
  TraceEvent e;
  e.kind = EventKind::kInput;
  e.cause = enter_seq_;
  e.depth = s.demon_depth_;
  e.instance = instance_name();
  e.slot = slot();
  e.demon = demon_->name;
  e.note = std::move(description);
  s.trace_.add(std::move(e));
}

void DemonContext::fail(const std::string& message) const {
  throw InputError(where(), "demon '" + demon_->name + "': " + message);
}

}  // namespace apo::frames
