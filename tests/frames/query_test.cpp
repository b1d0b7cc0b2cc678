#include "engine/frames/query.hpp"

#include <gtest/gtest.h>

namespace apo::frames {
namespace {

//  task-model ── assembly ── S-to-A, A-to-B ── A-to-B-slow
//             └─ transport (end-relation by default S)
const char* const kYaml = R"(frame: task-model
slots:
  start-relation: {type: string}
  end-relation: {type: string}
  action: {type: string}
  speed: {default: 1, type: number, units: m/s}
  approach-direction: {type: direction}
---
{frame: assembly, is-a: task-model}
---
{frame: transport, is-a: task-model, slots: {end-relation: {default: S}, action: move}}
---
frame: S-to-A
is-a: assembly
slots: {start-relation: S, end-relation: A, action: move-to-contact,
        approach-direction: {if-needed: contact-normal}}
---
frame: A-to-B
is-a: assembly
slots: {start-relation: A, end-relation: B, action: move, approach-direction: {if-needed: insertion-axis}}
---
{frame: A-to-B-slow, is-a: A-to-B, slots: {speed: 0.5}}
---
{frame: unrelated, slots: {end-relation: {type: string, value: A}}}
)";

std::vector<std::string> frames_of(const std::vector<QueryRow>& rows) {
  std::vector<std::string> out;
  for (const auto& r : rows) out.push_back(r.frame->name());
  return out;
}

TEST(Query, IsAIsTransitiveAndExcludesTheFrameItself) {
  const auto kb = KnowledgeBase::from_text(kYaml);
  EXPECT_EQ(frames_of(run_query(kb, {"task-model", {}, {}})),
            (std::vector<std::string>{"A-to-B", "A-to-B-slow", "S-to-A", "assembly", "transport"}));
  EXPECT_EQ(frames_of(run_query(kb, {"", {{"end-relation", "A"}}, {}})),
            (std::vector<std::string>{"S-to-A", "unrelated"}));
  EXPECT_THROW(run_query(kb, {"task-modle", {}, {}}), InputError);
}

TEST(Query, InheritedValuesAndDefaultsCount) {
  const auto kb = KnowledgeBase::from_text(kYaml);
  EXPECT_EQ(frames_of(run_query(kb, {"task-model", {{"end-relation", "B"}}, {}})),
            (std::vector<std::string>{"A-to-B", "A-to-B-slow"}));
  EXPECT_EQ(frames_of(run_query(kb, {"task-model", {{"end-relation", "S"}}, {}})),
            (std::vector<std::string>{"transport"}));
  EXPECT_EQ(frames_of(run_query(kb, {"task-model", {{"speed", 1}, {"action", "move"}}, {}})),
            (std::vector<std::string>{"A-to-B", "transport"}));
  EXPECT_EQ(frames_of(run_query(kb, {"task-model", {{"speed", 0.5}}, {}})),
            (std::vector<std::string>{"A-to-B-slow"}));
}

TEST(Query, SelectGivesStaticValuesOrTheFacetThatFillsTheSlot) {
  const auto kb = KnowledgeBase::from_text(kYaml);
  const auto rows =
      run_query(kb, {"assembly", {{"start-relation", "A"}}, {"action", "speed", "approach-direction"}});
  ASSERT_EQ(rows.size(), 2u);
  EXPECT_EQ(rows[1].frame->name(), "A-to-B-slow");
  EXPECT_EQ(rows[1].selected, (std::vector<Value>{"move", 0.5, nullptr}));
  EXPECT_EQ(rows[1].selected_facet, (std::vector<std::string>{"", "", "if-needed insertion-axis"}));
  // A slot with neither: null and no facet.
  const auto t = run_query(kb, {"", {{"end-relation", "S"}}, {"approach-direction"}});
  ASSERT_EQ(t.size(), 1u);
  EXPECT_EQ(t[0].selected_facet, (std::vector<std::string>{""}));
}

TEST(Query, UsesDemonAndHasFacetMatchOwnAndInheritedSlots) {
  const auto kb = KnowledgeBase::from_text(kYaml);
  FrameQuery q;
  q.uses_demon = "insertion-axis";
  const auto rows = run_query(kb, q);
  EXPECT_EQ(frames_of(rows), (std::vector<std::string>{"A-to-B", "A-to-B-slow"}));
  EXPECT_EQ(rows[1].matched_slots, (std::vector<std::string>{"approach-direction"}));
  FrameQuery f;
  f.is_a = "task-model";
  f.has_facet = "units";
  const auto units = run_query(kb, f);
  EXPECT_EQ(frames_of(units),
            (std::vector<std::string>{"A-to-B", "A-to-B-slow", "S-to-A", "assembly", "transport"}));
  EXPECT_EQ(units[0].matched_slots, (std::vector<std::string>{"speed"}));
  f.has_facet = "if-needed";
  f.uses_demon = "contact-normal";
  EXPECT_EQ(frames_of(run_query(kb, f)), (std::vector<std::string>{"S-to-A"}));
}

TEST(Query, UndeclaredSlotOrUnknownFacetIsBadInputWithTheNearestName) {
  const auto kb = KnowledgeBase::from_text(kYaml);
  auto message = [&](const FrameQuery& q) {
    try {
      run_query(kb, q);
    } catch (const InputError& e) {
      return std::string(e.what());
    }
    return std::string("no error");
  };
  EXPECT_EQ(message({"", {{"end-relaton", "E"}}, {}}),
            "--where: no frame declares slot 'end-relaton'; did you mean end-relation?");
  EXPECT_EQ(message({"", {}, {"nope"}}), "--select: no frame declares slot 'nope'");
  FrameQuery f;
  f.has_facet = "if-neded";
  EXPECT_EQ(message(f), "--has-facet: unknown facet 'if-neded'; did you mean if-needed?");
  EXPECT_EQ(message({"task-modle", {}, {}}), "--is-a: unknown frame 'task-modle'; did you mean task-model?");
}

TEST(Query, ConditionsAreReadAsYamlValues) {
  EXPECT_EQ(parse_condition("end-relation=A").value, Value("A"));
  EXPECT_EQ(parse_condition("speed=1").value, Value(1));
  EXPECT_EQ(parse_condition("flag=true").value, Value(true));
  EXPECT_EQ(parse_condition("p=[1, 2.5]").value, Value::parse("[1, 2.5]"));
  EXPECT_EQ(parse_condition("s='3'").value, Value("3"));
  EXPECT_EQ(parse_condition("s=a=b").value, Value("a=b"));
  EXPECT_EQ(parse_condition("s=a=b").slot, "s");
  EXPECT_THROW(parse_condition("no-equals"), InputError);
  EXPECT_THROW(parse_condition("=3"), InputError);
  EXPECT_THROW(parse_condition("x=[1,"), InputError);
}

}  // namespace
}  // namespace apo::frames
