#include "engine/frames/working_state.hpp"

#include <gtest/gtest.h>

#include <thread>

#include "engine/core/demand.hpp"
#include "tests/frames/test_kb.hpp"

namespace apo::frames {
namespace {

using testing::kTaskYaml;

class WorkingStateTest : public ::testing::Test {
 protected:
  KnowledgeBase kb = KnowledgeBase::from_text(kTaskYaml, "kb/task.yaml");
  testing::DemonCalls calls;
  DemonRegistry demons = testing::test_demons(&calls);
  WorkingState state{kb, demons};
};

TEST_F(WorkingStateTest, InstancesAreNamedPerFrameAndFoundByName) {
  const InstanceId a = state.make_instance("task");
  const InstanceId b = state.make_instance("special-task");
  const InstanceId c = state.make_instance("task");
  EXPECT_EQ(state.name(a), "task#1");
  EXPECT_EQ(state.name(b), "special-task#1");
  EXPECT_EQ(state.name(c), "task#2");
  EXPECT_EQ(state.find_instance("task#2"), c);
  EXPECT_EQ(state.instance("special-task#1"), b);
  for (const char* bad : {"task#3", "task#0", "task#", "task", "nope#1", "task#1x"}) {
    EXPECT_FALSE(state.find_instance(bad).has_value()) << bad;
  }
  EXPECT_THROW(state.instance("task#9"), InputError);
  EXPECT_THROW(state.make_instance("no-such-frame"), InputError);
  EXPECT_EQ(state.instance_count(), 3u);
}

TEST_F(WorkingStateTest, ReadOrderIsFilledThenValueThenDemonThenDefault) {
  const InstanceId t = state.make_instance("task");
  const InstanceId s = state.make_instance("special-task");
  // A frame value wins over the frame's own if-needed demon (which would throw).
  EXPECT_EQ(state.get(t, "fixed"), Value(7));
  // An inherited value wins over the child's own if-needed demon too (value, then if-needed).
  EXPECT_EQ(state.get(s, "fixed"), Value(7));
  // The child's value wins over the parent's demon; the child's default over the parent's.
  EXPECT_EQ(state.get(s, "goal"), Value::array({1, 2, 3}));
  EXPECT_EQ(calls.goal, 0);
  EXPECT_EQ(state.get(s, "distance"), Value(0.05));
  EXPECT_EQ(state.get(t, "distance"), Value(0.03));
  // A demon that gives null falls back to the default.
  EXPECT_EQ(state.get(t, "fallback"), Value(5));
  EXPECT_EQ(state.origin(t, "fallback")->source, ValueSource::kDefault);
  // A value set in the instance wins over everything.
  state.set(t, "fixed", 8);
  EXPECT_EQ(state.get(t, "fixed"), Value(8));
  EXPECT_EQ(*state.peek(t, "fixed"), Value(8));
  EXPECT_EQ(state.get(state.make_instance("task"), "fixed"), Value(7)) << "the knowledge base is unchanged";
}

TEST_F(WorkingStateTest, DemonChainsFireOnceAndCacheTheirValues) {
  const InstanceId t = state.make_instance("task");
  EXPECT_EQ(state.peek(t, "approach"), nullptr);
  const Value expected = Value::array({0.2, 0.1, 0.03});
  EXPECT_EQ(state.get(t, "approach"), expected);
  EXPECT_EQ(state.get(t, "approach"), expected);
  EXPECT_EQ(state.get(t, "direction"), Value::array({0, 0, 1}));
  EXPECT_EQ(calls.offset, 1);
  EXPECT_EQ(calls.normal, 1);
  EXPECT_EQ(calls.goal, 1);
  EXPECT_EQ(state.origin(t, "approach")->source, ValueSource::kDemon);
  EXPECT_EQ(state.origin(t, "distance")->source, ValueSource::kDefault);
  // Arguments can be constants.
  EXPECT_DOUBLE_EQ(state.get(t, "scaled").get<double>(), 0.3);
}

TEST_F(WorkingStateTest, UserValuesFeedDemons) {
  const InstanceId t = state.make_instance("task");
  state.set(t, "distance", 0.1);
  state.set(t, "goal", Value::array({1, 1, 1}));
  EXPECT_EQ(state.get(t, "approach"), Value::array({1, 1, 1.1}));
  EXPECT_EQ(calls.goal, 0);
}

TEST_F(WorkingStateTest, DemonCycleIsAnErrorNamingTheWholeChain) {
  const InstanceId c = state.make_instance("cyc");
  try {
    state.get(c, "a");
    ADD_FAILURE() << "no throw";
  } catch (const InputError& e) {
    EXPECT_EQ(std::string(e.what()),
              "kb/task.yaml:38:18: demon cycle: slot 'a' of cyc#1 needs its own value\n"
              "  while filling a of cyc#1 <- c <- b <- a");
  }
  EXPECT_EQ(state.peek(c, "a"), nullptr);
  EXPECT_EQ(state.peek(c, "b"), nullptr);
  EXPECT_EQ(state.peek(c, "c"), nullptr);
  EXPECT_THROW(state.get(c, "self"), InputError);
}

TEST_F(WorkingStateTest, FailingDemonLeavesTheInstanceAsItWas) {
  const InstanceId t = state.make_instance("task");
  try {
    state.get(t, "outer");
    ADD_FAILURE() << "no throw";
  } catch (const InputError& e) {
    // The demon read `direction` (filled it), then threw: the error names the chain, once.
    EXPECT_EQ(std::string(e.what()),
              "kb/task.yaml:23:20: demon 'fail-after': boom\n"
              "  while filling bad of task#1 <- outer");
  }
  EXPECT_EQ(calls.normal, 1);
  EXPECT_EQ(state.peek(t, "direction"), nullptr) << "the demon's partial work is undone";
  EXPECT_EQ(state.peek(t, "outer"), nullptr);
  EXPECT_FALSE(state.origin(t, "direction").has_value());
  // The state still works afterwards.
  EXPECT_EQ(state.get(t, "direction"), Value::array({0, 0, 1}));
}

TEST_F(WorkingStateTest, ADemonsBugIsAnInternalErrorWithTheChainNeverAnInputError) {
  const InstanceId b = state.make_instance("buggy");
  try {
    state.get(b, "outer");
    ADD_FAILURE() << "no throw";
  } catch (const InputError& e) {
    ADD_FAILURE() << "a demon's logic_error was reported as bad input: " << e.what();
  } catch (const InternalError& e) {
    EXPECT_EQ(std::string(e.what()),
              "demon 'logic-bug' (called at kb/task.yaml:46:23) failed: a bug\n"
              "  while filling broken of buggy#1 <- outer");
  }
  EXPECT_EQ(state.peek(b, "direction"), nullptr) << "the demon's partial work is undone";
  EXPECT_EQ(state.peek(b, "outer"), nullptr);
  EXPECT_EQ(state.get(b, "direction"), Value::array({0, 0, 1}));
}

TEST_F(WorkingStateTest, SetValidatesTypeAndLeavesSlotUnchangedOnError) {
  const InstanceId t = state.make_instance("task");
  state.set(t, "letter", "S");
  try {
    state.set(t, "letter", "Q", {ValueSource::kUser, {"--set letter=Q"}});
    ADD_FAILURE() << "no throw";
  } catch (const InputError& e) {
    EXPECT_EQ(e.where().str(), "--set letter=Q");
    EXPECT_EQ(e.message(),
              "value Q of slot 'letter' of task#1 is not of type 'relation' (type from frame 'task' at "
              "kb/task.yaml:20:18)");
  }
  EXPECT_EQ(state.get(t, "letter"), Value("S"));
  EXPECT_THROW(state.set(t, "distance", "far"), InputError);
  EXPECT_THROW(state.set(t, "no-such-slot", 1), InputError);
  EXPECT_THROW(state.get(t, "no-such-slot"), InputError);
  // A demon's value goes through the same check.
  EXPECT_NO_THROW(state.get(t, "wrong-type"));  // null fits every type.
  try {
    state.get(t, "chained-wrong");
    ADD_FAILURE() << "no throw";
  } catch (const InputError& e) {
    EXPECT_EQ(e.where().str(), "kb/task.yaml:26:30");
    EXPECT_NE(std::string(e.what()).find("while filling chained-wrong of task#1"), std::string::npos)
        << e.what();
  }
  EXPECT_EQ(state.peek(t, "chained-wrong"), nullptr);
}

TEST_F(WorkingStateTest, IfAddedRunsWhenAValueIsSetAndFailureUndoesTheSet) {
  const InstanceId t = state.make_instance("task");
  state.set(t, "watched", 4);
  EXPECT_EQ(state.get(t, "doubled"), Value(8.0));
  EXPECT_EQ(state.origin(t, "doubled")->source, ValueSource::kDemon);
  EXPECT_THROW(state.set(t, "bad-added", 1), InputError);
  EXPECT_EQ(state.peek(t, "bad-added"), nullptr);
  EXPECT_EQ(state.peek(t, "goal"), nullptr) << "what the failing if-added demon filled is undone";
}

TEST_F(WorkingStateTest, EmptySlotHasNoValue) {
  const InstanceId t = state.make_instance("task");
  try {
    state.get(t, "empty");
    ADD_FAILURE();
  } catch (const InputError& e) {
    EXPECT_EQ(e.where().str(), "kb/task.yaml:17:3");
    EXPECT_EQ(e.message(),
              "slot 'empty' of task#1 has no value (no value, if-needed demon or default in frame "
              "'task' or its parents)");
  }
}

TEST_F(WorkingStateTest, DemonsReadTheRunEnvironment) {
  const InstanceId t = state.make_instance("task");
  // No environment: the caller's bug, reported as one (not as bad input).
  EXPECT_THROW(state.get(t, "env"), InternalError);
  state.set_environment(42);
  EXPECT_EQ(state.get(t, "env"), Value(42));
}

TEST_F(WorkingStateTest, UnknownDemonIsAnInputErrorAtTheFacet) {
  const auto kb2 = KnowledgeBase::from_text("frame: f\nslots:\n  x: {if-needed: ghost}\n", "kb/f.yaml");
  WorkingState s2(kb2, demons);
  try {
    s2.get(s2.make_instance("f"), "x");
    ADD_FAILURE();
  } catch (const InputError& e) {
    EXPECT_EQ(e.where().str(), "kb/f.yaml:3:18");
    EXPECT_EQ(e.message(), "unknown demon 'ghost' (slot 'x' of frame 'f')");
  }
}

TEST_F(WorkingStateTest, UnknownSlotSuggestsTheNearestSlotOfTheFrame) {
  const InstanceId t = state.make_instance("task");
  try {
    state.get(t, "distanse");
    FAIL() << "no error";
  } catch (const InputError& e) {
    EXPECT_EQ(std::string(e.what()),
              "frame 'task' has no slot 'distanse' (instance task#1); did you mean distance?");
  }
}

TEST(WorkingState, ValueOutsideAnEnumerationIsRefusedNamingTheAllowedValues) {
  const auto kb = KnowledgeBase::from_text(R"(frame: enumeration
---
{frame: letter, is-a: enumeration, slots: {values: [S, A, E]}}
---
{frame: task, slots: {end-relation: {type: letter}}}
)",
                                           "kb/x.yaml");
  const DemonRegistry demons;
  WorkingState state(kb, demons);
  const InstanceId t = state.make_instance("task");
  state.set(t, "end-relation", Value("E"));
  try {
    state.set(t, "end-relation", Value("Q"), {ValueSource::kUser, {"--set end-relation=Q"}});
    FAIL() << "no error";
  } catch (const InputError& e) {
    EXPECT_EQ(
        std::string(e.what()),
        "--set end-relation=Q: value Q of slot 'end-relation' of task#1 is not of type 'letter' (type from "
        "frame 'task' at kb/x.yaml:5:44); one of: S, A, E");
  }
  EXPECT_EQ(*state.peek(t, "end-relation"), Value("E"));
}

TEST_F(WorkingStateTest, RunsOnOneKnowledgeBaseDoNotShareValues) {
  WorkingState other(kb, demons);
  const InstanceId a = state.make_instance("task");
  const InstanceId b = other.make_instance("task");
  state.set(a, "distance", 1.0);
  EXPECT_EQ(other.get(b, "distance"), Value(0.03));
  // Two threads, each with its own working state over the same knowledge base.
  std::vector<double> results(2);
  auto run = [&](int k) {
    testing::DemonCalls own_calls;  // The counting demons are not thread-safe: one registry a thread.
    const DemonRegistry own_demons = testing::test_demons(&own_calls);
    WorkingState s(kb, own_demons, false);
    double sum = 0;
    for (int i = 0; i < 200; ++i) {
      const InstanceId id = s.make_instance("task");
      s.set(id, "distance", 0.01 * (k + 1));
      sum += s.get(id, "scaled").get<double>();
    }
    results[static_cast<std::size_t>(k)] = sum;
  };
  std::thread t1(run, 0), t2(run, 1);
  t1.join();
  t2.join();
  EXPECT_NEAR(results[0], 200 * 0.1, 1e-9);
  EXPECT_NEAR(results[1], 200 * 0.2, 1e-9);
}

TEST_F(WorkingStateTest, SlotsReadAndSetByIdAsByName) {
  const InstanceId t = state.make_instance("special-task");
  const SlotId goal = kb.slot_id("goal");
  const SlotId doubled = kb.slot_id("doubled");
  EXPECT_EQ(&state.get(t, goal), &state.get(t, "goal"));
  EXPECT_EQ(state.get(t, kb.slot_id("approach")), state.get(t, "approach"));
  EXPECT_EQ(calls.offset, 1);  // The demon fired once, whichever way the slot was named.
  state.set(t, doubled, 4);
  EXPECT_EQ(state.get(t, "doubled"), 4);
  EXPECT_EQ(state.origin(t, "doubled")->source, ValueSource::kUser);
  // The same checks as by name: a wrong type changes nothing, a slot the frame lacks is named.
  EXPECT_THROW(state.set(t, doubled, "four"), InputError);
  EXPECT_EQ(state.get(t, doubled), 4);
  const InstanceId r = state.make_instance("relation");
  try {
    state.get(r, goal);
    FAIL() << "no error";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("frame 'relation' has no slot 'goal' (instance relation#1)"),
              std::string::npos)
        << e.what();
  }
  EXPECT_THROW(state.get(r, kNoSlot), InputError);
}

TEST_F(WorkingStateTest, ManyInstancesKeepTheirNamesFramesAndValues) {
  // More than one chunk of instances: references to earlier ones stay valid as more are made.
  const InstanceId first = state.make_instance("task");
  const std::string& first_name = state.name(first);
  state.set(first, "doubled", 1);
  const Value& first_value = state.get(first, "doubled");
  std::vector<InstanceId> ids;
  for (int i = 0; i < 10000; ++i) ids.push_back(state.make_instance(i % 2 == 0 ? "task" : "special-task"));
  EXPECT_EQ(&state.name(first), &first_name);
  EXPECT_EQ(&state.get(first, "doubled"), &first_value);
  EXPECT_EQ(state.instance_count(), 10001u);
  EXPECT_EQ(state.name(ids[9998]), "task#5001");  // task#1 came first.
  EXPECT_EQ(state.name(ids[9999]), "special-task#5000");
  EXPECT_EQ(state.frame(ids[4097]).name(), "special-task");
  EXPECT_EQ(state.instance("task#2050"), ids[4096]);
  state.set(ids[9999], "doubled", 2);
  EXPECT_EQ(state.get(ids[9999], "doubled"), 2);
  EXPECT_THROW(state.name(static_cast<InstanceId>(10001)), std::out_of_range);
}

}  // namespace
}  // namespace apo::frames
