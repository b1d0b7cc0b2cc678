#include "engine/frames/trace.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <map>
#include <optional>
#include <random>
#include <sstream>
#include <tuple>

#include "engine/core/demand.hpp"
#include "engine/frames/working_state.hpp"
#include "tests/frames/test_kb.hpp"

namespace apo::frames {
namespace {

using Row = std::tuple<std::uint64_t, std::string, std::uint64_t, int,
                       std::string>;  // seq, event, cause, depth, slot

class TraceTest : public ::testing::Test {
 protected:
  KnowledgeBase kb = KnowledgeBase::from_text(testing::kTaskYaml, "kb/task.yaml");
  testing::DemonCalls calls;
  DemonRegistry demons = testing::test_demons(&calls);
  WorkingState state{kb, demons};

  std::vector<Row> rows() const {
    std::vector<Row> out;
    for (const auto& e : state.trace().events()) {
      out.emplace_back(e.seq, to_string(e.kind), e.cause, e.depth, std::string(e.slot));
    }
    return out;
  }
};

// approach <- offset(from: goal <- goal-pose, along: direction <- normal, distance: default)
TEST_F(TraceTest, RecordsEveryEventWithItsCauseAndDepth) {
  const InstanceId t = state.make_instance("task");
  state.get(t, "approach");
  EXPECT_EQ(rows(), (std::vector<Row>{
                        {1, "instance", 0, 0, ""},
                        {2, "enter", 0, 0, "approach"},
                        {3, "enter", 2, 1, "goal"},
                        {4, "leave", 3, 1, "goal"},
                        {5, "set", 3, 1, "goal"},
                        {6, "read", 2, 1, "goal"},
                        {7, "enter", 2, 1, "direction"},
                        {8, "input", 7, 2, "direction"},
                        {9, "leave", 7, 1, "direction"},
                        {10, "set", 7, 1, "direction"},
                        {11, "read", 2, 1, "direction"},
                        {12, "set", 2, 1, "distance"},
                        {13, "read", 2, 1, "distance"},
                        {14, "leave", 2, 0, "approach"},
                        {15, "set", 2, 0, "approach"},
                    }));
  const Trace& trace = state.trace();
  // Reads point at the event that set what they read; sets carry source and value.
  EXPECT_EQ(trace.event(6)->origin, 5u);
  EXPECT_EQ(trace.event(11)->origin, 10u);
  EXPECT_EQ(trace.event(12)->source, ValueSource::kDefault);
  EXPECT_EQ(trace.event(12)->definition->frame->name(), "task");
  EXPECT_EQ(*trace.event(15)->value, Value::array({0.2, 0.1, 0.03}));
  EXPECT_EQ(trace.event(15)->source, ValueSource::kDemon);
  EXPECT_EQ(trace.event(2)->demon, "offset");
  ASSERT_NE(trace.event(2)->args, nullptr);
  EXPECT_EQ(trace.event(2)->args->args.size(), 3u);
  EXPECT_EQ(trace.event(8)->note, "world model post.yaml");
  EXPECT_EQ(trace.event(1)->instance, "task#1");
  EXPECT_EQ(trace.event(99), nullptr);
}

TEST_F(TraceTest, IfAddedDemonIsCausedByTheSetThatTriggeredIt) {
  const InstanceId t = state.make_instance("task");
  state.set(t, "watched", 3);
  // #2 set watched, #3 enter double-into (cause 2), #4 set doubled (cause 3), #5 leave.
  EXPECT_EQ(rows(), (std::vector<Row>{{1, "instance", 0, 0, ""},
                                      {2, "set", 0, 0, "watched"},
                                      {3, "enter", 2, 0, "watched"},
                                      {4, "set", 3, 1, "doubled"},
                                      {5, "leave", 3, 0, "watched"}}));
}

TEST_F(TraceTest, FailedDemonIsRecordedWithItsError) {
  const InstanceId t = state.make_instance("task");
  EXPECT_THROW(state.get(t, "bad"), InputError);
  const auto& events = state.trace().events();
  ASSERT_FALSE(events.empty());
  EXPECT_EQ(events.back().kind, EventKind::kDemonFail);
  EXPECT_EQ(events.back().demon, "fail-after");
  EXPECT_EQ(events.back().note, "demon 'fail-after': boom");
}

TEST_F(TraceTest, JsonLinesHoldOneParsableObjectPerEvent) {
  const InstanceId t = state.make_instance("task");
  state.get(t, "approach");
  std::stringstream out;
  print_trace_json(state.trace(), out);
  std::string line;
  int n = 0;
  while (std::getline(out, line)) {
    const Value j = Value::parse(line);
    ++n;
    EXPECT_EQ(j["seq"], n);
    for (const char* key : {"cause", "depth", "event"}) EXPECT_TRUE(j.contains(key)) << key << " in " << line;
    if (j["event"] == "enter") {
      EXPECT_EQ(j["args"].size(), j["demon"] == "offset" ? 3u : 0u);
    }
    if (j["event"] == "leave") {
      EXPECT_FALSE(j.contains("duration_us")) << "untimed, the default: " << line;
    }
    if (j["event"] == "read") {
      EXPECT_TRUE(j.contains("origin"));
    }
  }
  EXPECT_EQ(n, 15);
}

TEST_F(TraceTest, TreeIndentsByDepth) {
  const InstanceId t = state.make_instance("task");
  state.get(t, "approach");
  std::stringstream out;
  print_trace_tree(state.trace(), out);
  std::vector<std::string> lines;
  for (std::string line; std::getline(out, line);) lines.push_back(line);
  ASSERT_EQ(lines.size(), 15u);
  EXPECT_EQ(lines[0], "#1 instance task#1 of task");
  EXPECT_EQ(lines[1], "#2 enter offset for task#1.approach (from=goal, along=direction, distance=distance)");
  EXPECT_EQ(lines[2], "  #3 enter goal-pose for task#1.goal");
  EXPECT_EQ(lines[4], "  #5 set task#1.goal = [0.2,0.1,0] [demon]");
  EXPECT_EQ(lines[5], "  #6 read task#1.goal = [0.2,0.1,0] (from #5)");
  EXPECT_EQ(lines[7], "    #8 input world model post.yaml (by normal)");
  EXPECT_EQ(lines[11], "  #12 set task#1.distance = 0.03 [default of task]");
  EXPECT_EQ(lines[14], "#15 set task#1.approach = [0.2,0.1,0.03] [demon]");
  EXPECT_EQ(lines[13], "#14 leave offset = [0.2,0.1,0.03]");  // Untimed, the default: no "(x ms)".
}

// The end (leave or fail) of each demon of `trace` that has one.
std::vector<const TraceEvent*> demon_ends(const Trace& trace) {
  std::vector<const TraceEvent*> out;
  for (const TraceEvent& e : trace.events()) {
    if (e.kind == EventKind::kDemonLeave || e.kind == EventKind::kDemonFail) out.push_back(&e);
  }
  return out;
}

// Six demons: approach of one task (offset calling goal-pose and normal), outer of another (copy calling
// fail-after calling normal; fail-after and copy fail).
void fire_nested_demons(WorkingState& state) {
  state.get(state.make_instance("task"), "approach");
  EXPECT_THROW(state.get(state.make_instance("task"), "outer"), InputError);
}

TEST_F(TraceTest, UntimedTraceHasNoDurations) {
  fire_nested_demons(state);
  EXPECT_FALSE(state.trace().times_demons()) << "untimed is the default";
  const auto ends = demon_ends(state.trace());
  ASSERT_EQ(ends.size(), 6u);
  for (const TraceEvent* e : ends) EXPECT_FALSE(e->duration.has_value()) << "#" << e->seq;
  std::ostringstream tree, json;
  print_trace_tree(state.trace(), tree);
  print_trace_json(state.trace(), json);
  EXPECT_EQ(tree.str().find(" ms)"), std::string::npos) << tree.str();
  EXPECT_EQ(json.str().find("duration_us"), std::string::npos) << json.str();
}

TEST_F(TraceTest, TimedTraceGivesPositiveDurationsThatNest) {
  state.trace().set_times_demons(true);
  fire_nested_demons(state);
  const Trace& trace = state.trace();
  const auto ends = demon_ends(trace);
  ASSERT_EQ(ends.size(), 6u);
  int nested = 0;
  for (const TraceEvent* end : ends) {
    ASSERT_TRUE(end->duration.has_value()) << "#" << end->seq;
    EXPECT_GT(*end->duration, 0.0) << "#" << end->seq;
    // The demons it called: ends whose enter lies between its enter and its end, one level deeper.
    const TraceEvent* enter = trace.event(end->cause);
    ASSERT_NE(enter, nullptr);
    ASSERT_EQ(enter->kind, EventKind::kDemonEnter);
    double children = 0;
    int called = 0;
    for (const TraceEvent* inner : ends) {
      const TraceEvent* inner_enter = trace.event(inner->cause);
      if (inner_enter->seq > enter->seq && inner->seq < end->seq && inner_enter->depth == enter->depth + 1) {
        children += *inner->duration;
        ++called;
      }
    }
    EXPECT_GE(*end->duration, children) << "#" << end->seq << " called " << called;
    if (called > 0) ++nested;
  }
  EXPECT_EQ(nested, 3) << "offset, copy and fail-after call demons";
  // Printed: the tree in milliseconds, the JSON in microseconds, on every leave and fail.
  std::stringstream tree, json;
  print_trace_tree(trace, tree);
  print_trace_json(trace, json);
  std::size_t tree_times = 0, json_times = 0;
  for (std::string line; std::getline(tree, line);) {
    const bool end = line.find(" leave ") != std::string::npos || line.find(" fail ") != std::string::npos;
    const bool timed = line.size() > 4 && line.compare(line.size() - 4, 4, " ms)") == 0;
    EXPECT_EQ(end, timed) << line;
    tree_times += timed ? 1 : 0;
  }
  for (std::string line; std::getline(json, line);) {
    const Value j = Value::parse(line);
    const bool end = j["event"] == "leave" || j["event"] == "fail";
    EXPECT_EQ(end, j.contains("duration_us")) << line;
    if (j.contains("duration_us")) {
      EXPECT_DOUBLE_EQ(j["duration_us"].get<double>(),
                       *trace.event(j["seq"].get<std::uint64_t>())->duration * 1e6);
      ++json_times;
    }
  }
  EXPECT_EQ(tree_times, ends.size());
  EXPECT_EQ(json_times, ends.size());
}

TEST_F(TraceTest, TimingChangesNothingButTheDurations) {
  WorkingState timed(kb, demons);
  timed.trace().set_times_demons(true);
  fire_nested_demons(state);
  fire_nested_demons(timed);
  const auto& untimed_events = state.trace().events();
  const auto& timed_events = timed.trace().events();
  ASSERT_EQ(untimed_events.size(), timed_events.size());
  for (std::size_t i = 0; i < untimed_events.size(); ++i) {
    Value with = to_json(timed_events[i]);
    EXPECT_EQ(with.contains("duration_us"), timed_events[i].duration.has_value());
    with.erase("duration_us");
    EXPECT_EQ(to_json(untimed_events[i]), with) << i;
  }
}

TEST_F(TraceTest, RecordingCanBeSwitchedOff) {
  WorkingState quiet(kb, demons, false);
  const InstanceId t = quiet.make_instance("task");
  EXPECT_EQ(quiet.get(t, "approach"), Value::array({0.2, 0.1, 0.03}));
  EXPECT_TRUE(quiet.trace().events().empty());
  EXPECT_GT(quiet.trace().next_seq(), 1u) << "numbers are still handed out";
  EXPECT_EQ(quiet.origin(t, "approach")->source, ValueSource::kDemon);
}

TEST_F(TraceTest, ListenerSeesEachEventWhenItHappensAndPrintsAsTheWholeTraceDoes) {
  // At each call the event just added is the last one recorded: nothing is held back.
  std::ostringstream streamed;
  std::vector<std::uint64_t> seen;
  state.trace().set_listener([&](const TraceEvent& e) {
    seen.push_back(e.seq);
    EXPECT_EQ(state.trace().events().back().seq, e.seq);
    print_trace_tree(e, streamed);
  });
  const InstanceId t = state.make_instance("task");
  state.get(t, "approach");
  ASSERT_EQ(seen.size(), 15u);
  for (std::size_t i = 0; i < seen.size(); ++i) EXPECT_EQ(seen[i], i + 1);
  std::ostringstream whole;
  print_trace_tree(state.trace(), whole);
  EXPECT_EQ(streamed.str(), whole.str());
}

TEST_F(TraceTest, ListenerIsCalledWhileRecordingIsOff) {
  WorkingState quiet(kb, demons, false);
  std::ostringstream streamed;
  quiet.trace().set_listener([&](const TraceEvent& e) { print_trace_json(e, streamed); });
  quiet.get(quiet.make_instance("task"), "approach");
  EXPECT_TRUE(quiet.trace().events().empty());
  std::istringstream in(streamed.str());
  std::string line;
  int n = 0;
  while (std::getline(in, line)) EXPECT_EQ(Value::parse(line)["seq"], ++n) << line;
  // Every number handed out reached the listener (a quiet state skips the read events).
  EXPECT_EQ(static_cast<std::uint64_t>(n), quiet.trace().next_seq() - 1);
  EXPECT_GE(n, 10);
}

// A value of 120 characters: the tree prints it whole unless a width is given; JSON always whole.
TEST_F(TraceTest, TreeValuesAreWholeUnlessAWidthIsGivenAndJsonValuesAlways) {
  const InstanceId t = state.make_instance("task");
  const std::string long_text(120, 'x');
  state.set(t, "empty", Value(long_text));
  std::ostringstream whole, cut, json;
  print_trace_tree(state.trace(), whole);
  print_trace_tree(state.trace(), cut, 20);
  print_trace_json(state.trace(), json);
  EXPECT_NE(whole.str().find("#2 set task#1.empty = " + long_text + " [user]\n"), std::string::npos)
      << whole.str();
  EXPECT_NE(cut.str().find("#2 set task#1.empty = " + std::string(17, 'x') + "... [user]\n"),
            std::string::npos)
      << cut.str();
  EXPECT_NE(json.str().find("\"value\":\"" + long_text + "\""), std::string::npos) << json.str();
}

// Only top-level events carry the reason; it ends with its scope and nested reasons restore the outer.
TEST_F(TraceTest, TopLevelEventsCarryTheReasonTheCallerGave) {
  const InstanceId t = state.make_instance("task");
  {
    const TraceReason outer(state.trace(), "kb instantiate --get approach");
    state.get(t, "approach");
    {
      const TraceReason inner(state.trace(), "expanding task#1's macro");
      state.get(t, "scaled");
    }
    state.set(t, "empty", Value(1));
  }
  state.set(t, "empty", Value(2));
  std::vector<std::pair<std::string, std::string>> roots;  // (event, reason) at depth 0, cause 0
  for (const auto& e : state.trace().events()) {
    if (e.depth == 0 && e.cause == 0) roots.emplace_back(to_string(e.kind), std::string(e.reason));
    if (e.depth > 0) {
      EXPECT_TRUE(e.reason.empty()) << "event #" << e.seq;
    }
  }
  EXPECT_EQ(roots,
            (std::vector<std::pair<std::string, std::string>>{{"instance", ""},
                                                              {"enter", "kb instantiate --get approach"},
                                                              {"enter", "expanding task#1's macro"},
                                                              {"set", "kb instantiate --get approach"},
                                                              {"set", ""}}));
  std::ostringstream tree, json;
  print_trace_tree(state.trace(), tree);
  print_trace_json(state.trace(), json);
  EXPECT_NE(tree.str().find(" for task#1.approach (from=goal, along=direction, distance=distance)  [for: kb "
                            "instantiate --get approach]\n"),
            std::string::npos)
      << tree.str();
  EXPECT_NE(json.str().find("\"reason\":\"expanding task#1's macro\""), std::string::npos) << json.str();
}

TEST_F(TraceTest, LongTracesKeepEveryEventInOrderAndInPlace) {
  // Several chunks of events: sequence numbers run on, lookups work across chunk ends, and events
  // already recorded do not move (views and pointers to them stay valid).
  const InstanceId first = state.make_instance("task");
  const TraceEvent* first_event = &state.trace().events().front();
  for (int i = 0; i < 3000; ++i)
    state.get(state.make_instance("task"), "goal");  // instance, enter, leave, set
  const auto& events = state.trace().events();
  ASSERT_EQ(events.size(), 1u + 3000u * 4u);
  EXPECT_EQ(&events.front(), first_event);
  EXPECT_EQ(first_event->instance, state.name(first));
  std::uint64_t seq = 0;
  for (const TraceEvent& e : events) EXPECT_EQ(e.seq, ++seq);
  for (std::uint64_t s : {1ull, 1024ull, 1025ull, 2048ull, 2049ull, 12001ull}) {
    ASSERT_NE(state.trace().event(s), nullptr) << s;
    EXPECT_EQ(state.trace().event(s)->seq, s);
  }
  EXPECT_EQ(state.trace().event(12002), nullptr);
  EXPECT_EQ(events.back().kind, EventKind::kSet);
  EXPECT_EQ(events.back().instance, "task#3001");
  EXPECT_EQ(events[1024].seq, 1025u);
}

TEST_F(TraceTest, ReadOfAFrameValueCarriesThatValue) {
  const InstanceId t = state.make_instance("special-task");
  state.get(t, "approach");  // offset reads goal, the value of frame special-task.
  const TraceEvent* read = nullptr;
  for (const TraceEvent& e : state.trace().events()) {
    if (e.kind == EventKind::kRead && e.slot == "goal") read = &e;
  }
  ASSERT_NE(read, nullptr);
  ASSERT_TRUE(read->value);
  EXPECT_EQ(*read->value, Value::array({1, 2, 3}));
  EXPECT_EQ(read->source, ValueSource::kFrame);
  EXPECT_EQ(read->origin, 0u);
}

}  // namespace
}  // namespace apo::frames

namespace apo::frames {
namespace {

// An event as JSON without its duration, the one field that differs between a timed and an untimed run
// of the same work (and between two timed runs).
std::string without_duration(const TraceEvent& e) {
  Value j = to_json(e);
  j.erase("duration_us");
  return j.dump();
}

// Every slot value of instances first..end-1, as peek() sees it (absent: no value yet).
std::map<std::pair<InstanceId, std::string>, std::string> snapshot(const WorkingState& s, InstanceId first,
                                                                   InstanceId end) {
  std::map<std::pair<InstanceId, std::string>, std::string> out;
  for (InstanceId i = first; i < end; ++i) {
    for (const EffectiveSlot& slot : s.frame(i).slots()) {
      const Value* v = s.peek(i, slot.name);
      if (v != nullptr) out[{i, slot.name}] = v->dump();
    }
  }
  return out;
}

TEST(TraceRecordsTest, SeededRandomRunsTraceAsTheEventByEventTraceDoes) {
  // The same seeded work in two working states: one traced compactly and read only now and then (its
  // events built from records on reading, instances made in a row and a demon's leave and set sharing a
  // record), one whose listener takes every event as it happens (one record an event, built at once),
  // timed. Both must give the same events but for the durations (only the timed one's leaves and fails
  // have one); failed operations must leave every slot as it was. Thousands of events: records cross
  // many chunk ends.
  const KnowledgeBase kb = KnowledgeBase::from_text(testing::kTaskYaml, "kb/task.yaml");
  testing::DemonCalls calls_a, calls_b;
  const DemonRegistry demons_a = testing::test_demons(&calls_a);
  const DemonRegistry demons_b = testing::test_demons(&calls_b);
  WorkingState a(kb, demons_a), b(kb, demons_b);
  a.set_environment(4);
  b.set_environment(4);
  std::vector<std::string> streamed;
  b.trace().set_times_demons(true);
  std::size_t timed_ends = 0;
  b.trace().set_listener([&](const TraceEvent& e) {
    const bool end = e.kind == EventKind::kDemonLeave || e.kind == EventKind::kDemonFail;
    EXPECT_EQ(e.duration.has_value(), end) << "#" << e.seq;
    timed_ends += end ? 1 : 0;
    streamed.push_back(without_duration(e));
  });
  const std::vector<std::string> slots = {"distance", "direction",  "goal",          "approach", "fixed",
                                          "fallback", "empty",      "scaled",        "env",      "bad",
                                          "outer",    "wrong-type", "chained-wrong", "doubled"};
  std::mt19937 random(1994);
  int failures = 0;
  for (int step = 0; step < 3000; ++step) {
    const int op = static_cast<int>(random() % 10);
    const auto count = static_cast<InstanceId>(a.instance_count());
    const InstanceId t = count == 0 ? 0 : static_cast<InstanceId>(random() % count);
    const std::string& slot = slots[random() % slots.size()];
    const double number = static_cast<double>(random() % 100);
    const bool reason = random() % 4 == 0;
    // Every tenth step all instances, else the one worked on (the demons of this knowledge base read
    // their own instance only).
    const InstanceId first = step % 10 == 0 ? 0 : t;
    const InstanceId end = step % 10 == 0 ? count : std::min(count, t + 1);
    const auto before = snapshot(a, first, end);
    bool failed_a = false, failed_b = false;
    auto run = [&](WorkingState& s, bool& failed) {
      std::optional<TraceReason> why;
      if (reason) why.emplace(s.trace(), "step " + std::to_string(step));
      try {
        if (count == 0 || (op < 3 && count < 60)) {
          for (int k = 0; k < 1 + op; ++k) s.make_instance(k % 2 == 0 ? "task" : "special-task");
        } else if (op < 5) {
          s.get(t, slot);
        } else if (op == 5) {
          s.get(s.make_instance(slot.size() % 2 == 0 ? "task" : "special-task"), slot);  // Demons fire.
        } else if (op == 6) {
          if (number < 80) {
            s.set(t, "doubled", number);
          } else {
            s.set(t, "doubled", "not a number");
          }
        } else if (op == 7) {
          s.set(t, "watched", number);
        } else if (op == 8) {
          s.set(t, "bad-added", number);
        } else {
          s.set(t, "letter", number < 50 ? "S" : "Q", {ValueSource::kFile, SourceLocation{"w.yaml", 3, 4}});
        }
      } catch (const InputError&) {
        failed = true;
      } catch (const InternalError&) {
        failed = true;
      }
    };
    run(a, failed_a);
    run(b, failed_b);
    ASSERT_EQ(failed_a, failed_b) << "step " << step;
    if (failed_a) {
      ++failures;
      ASSERT_EQ(snapshot(a, first, end), before) << "a failed operation changed a slot, step " << step;
    }
    if (step % 97 == 0) {
      EXPECT_FALSE(a.trace().events().empty());  // Reading builds part of the trace.
    }
  }
  EXPECT_GT(failures, 100) << "the sequence exercises failures and their rollback";
  const auto& events = a.trace().events();
  ASSERT_EQ(events.size(), streamed.size());
  EXPECT_GT(events.size(), 5000u);
  for (std::size_t i = 0; i < events.size(); ++i) {
    ASSERT_FALSE(events[i].duration.has_value()) << i;
    ASSERT_EQ(to_json(events[i]).dump(), streamed[i]) << i;
  }
  EXPECT_GT(timed_ends, 500u);
  // The values recorded stay readable though later writes replaced or undid them.
  EXPECT_EQ(a.trace().events()[0].kind, EventKind::kInstance);
  const auto all = static_cast<InstanceId>(a.instance_count());
  EXPECT_EQ(snapshot(a, 0, all), snapshot(b, 0, all));
}

TEST(TraceRecordsTest, EventsReadBetweenWritesStayInPlaceAndComplete) {
  // Reading the trace while instances are made one after the other: each reading shows every event so
  // far, and the events already read do not move.
  const KnowledgeBase kb = KnowledgeBase::from_text(testing::kTaskYaml, "kb/task.yaml");
  testing::DemonCalls calls;
  const DemonRegistry demons = testing::test_demons(&calls);
  WorkingState state(kb, demons);
  std::vector<const TraceEvent*> seen;
  for (int i = 0; i < 2500; ++i) {
    state.make_instance("task");
    if (i % 7 == 0) {
      const auto& events = state.trace().events();
      ASSERT_EQ(events.size(), static_cast<std::size_t>(i) + 1);
      seen.push_back(&events.back());
    }
  }
  const auto& events = state.trace().events();
  ASSERT_EQ(events.size(), 2500u);
  for (std::size_t i = 0; i < events.size(); ++i) {
    EXPECT_EQ(events[i].seq, i + 1);
    EXPECT_EQ(events[i].instance, "task#" + std::to_string(i + 1));
  }
  for (std::size_t k = 0; k < seen.size(); ++k) EXPECT_EQ(seen[k], &events[7 * k]);
}

}  // namespace
}  // namespace apo::frames
