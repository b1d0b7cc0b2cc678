// A knowledge base and demon registry shared by the working-state, trace and why tests.
#pragma once

#include <stdexcept>

#include "engine/frames/demon_context.hpp"
#include "engine/frames/demon_registry.hpp"
#include "engine/frames/knowledge_base.hpp"

namespace apo::frames::testing {

//  task ── special-task;  cyc (a demon cycle);  buggy (a demon with a bug)
//  relation ── S, A
inline const char* const kTaskYaml = R"(frame: relation
---
{frame: S, is-a: relation}
---
{frame: A, is-a: relation}
---
frame: task
slots:
  distance: {default: 0.03, type: number}
  direction: {if-needed: normal}
  goal: {if-needed: goal-pose}
  approach:
    if-needed: offset
    args: {from: goal, along: direction, distance: distance}
  fixed: {value: 7, if-needed: never}
  fallback: {if-needed: nothing, default: 5}
  empty:
  doubled: {type: number}
  watched: {if-added: double-into}
  letter: {type: relation}
  scaled: {if-needed: scale, args: {x: distance, factor: 10}}
  env: {if-needed: environment}
  bad: {if-needed: fail-after, args: {first: direction}}
  outer: {if-needed: copy, args: {from: bad}}
  wrong-type: {if-needed: nothing, type: number}
  chained-wrong: {if-needed: text, type: number}
  bad-added: {if-added: fail-after, args: {first: goal}}
---
frame: special-task
is-a: task
slots:
  distance: {default: 0.05}
  goal: {value: [1, 2, 3]}
  fixed: {if-needed: never}
---
frame: cyc
slots:
  a: {if-needed: copy, args: {from: b}}
  b: {if-needed: copy, args: {from: c}}
  c: {if-needed: copy, args: {from: a}}
  self: {if-needed: copy, args: {from: self}}
---
frame: buggy
slots:
  direction: {if-needed: normal}
  broken: {if-needed: logic-bug, args: {first: direction}}
  outer: {if-needed: copy, args: {from: broken}}
)";

/// Calls of each demon, to see that demons fire once.
struct DemonCalls {
  int normal = 0, goal = 0, offset = 0;
};

inline DemonRegistry test_demons(DemonCalls* calls) {
  DemonRegistry r;
  r.add({"normal", {}, "", [calls](DemonContext& c) {
           ++calls->normal;
           c.record_input("world model post.yaml");
           return Value::array({0, 0, 1});
         }});
  r.add({"goal-pose", {}, "", [calls](DemonContext&) {
           ++calls->goal;
           return Value::array({0.2, 0.1, 0});
         }});
  r.add({"offset", {{"from"}, {"along"}, {"distance"}}, "", [calls](DemonContext& c) {
           ++calls->offset;
           const Value& from = c.arg("from");
           const Value& along = c.arg("along");
           const double d = c.arg("distance").get<double>();
           Value out = Value::array();
           for (int i = 0; i < 3; ++i) out.push_back(from[i].get<double>() + d * along[i].get<double>());
           return out;
         }});
  r.add({"never", {}, "", [](DemonContext&) -> Value { throw std::logic_error("never fires"); }});
  r.add({"nothing", {}, "", [](DemonContext&) { return Value(); }});
  r.add({"text", {}, "", [](DemonContext&) { return Value("not a number"); }});
  r.add({"double-into", {}, "", [](DemonContext& c) {
           c.set("doubled", c.new_value().get<double>() * 2);
           return Value();
         }});
  r.add({"scale", {{"x"}, {"factor"}}, "", [](DemonContext& c) {
           return Value(c.arg("x").get<double>() * c.arg("factor").get<double>());
         }});
  r.add({"environment", {}, "", [](DemonContext& c) { return Value(c.environment_as<int>()); }});
  r.add({"fail-after", {{"first"}}, "", [](DemonContext& c) -> Value {
           c.arg("first");
           c.fail("boom");  // Bad data: an InputError at the demon's facet.
         }});
  r.add({"logic-bug", {{"first"}}, "", [](DemonContext& c) -> Value {
           c.arg("first");
           throw std::logic_error("a bug");  // Not bad data: a bug of the demon.
         }});
  r.add({"copy", {{"from"}}, "", [](DemonContext& c) { return c.arg("from"); }});
  return r;
}

}  // namespace apo::frames::testing
