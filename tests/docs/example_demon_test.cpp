// The worked example of docs/authoring.md, "Adding a demon in C++": the page shows this file whole, and
// tests/docs/authoring_test.cpp checks that the two stay the same.
#include <gtest/gtest.h>

#include <algorithm>

#include "engine/frames/demon_context.hpp"
#include "engine/frames/demon_registry.hpp"
#include "engine/frames/knowledge_base.hpp"
#include "engine/frames/validation.hpp"
#include "engine/frames/working_state.hpp"

namespace {

using apo::frames::DemonContext;
using apo::frames::Value;

// 1. The demon: a C++ function of its context that returns the slot's value. It reads its arguments
//    with arg() (a constant, or another slot, whose own demon fires first) and refuses bad data with
//    fail(), which throws an InputError at the place the frame names the demon.
Value clamp(DemonContext& c) {
  const Value& x = c.arg("value");
  const Value& low = c.arg("low");
  const Value& high = c.arg("high");
  if (!x.is_number() || !low.is_number() || !high.is_number()) {
    c.fail("clamp takes numbers, got " + x.dump() + ", " + low.dump() + ", " + high.dump());
  }
  if (low.get<double>() > high.get<double>()) c.fail("low " + low.dump() + " is above high " + high.dump());
  return Value(std::clamp(x.get<double>(), low.get<double>(), high.get<double>()));
}

// 2. Its registration: name, arguments (name, required, doc, type), what it does, what it returns.
//    In apo the call goes into add_assembly_demons() (engine/demons/assembly_demons.cpp) for a demon
//    that needs the worlds, or add_generic_demons() (engine/frames/generic_demons.cpp) for one that
//    does not; then `apo kb demons --markdown > kb/DEMONS.md` documents it.
void add_clamp(apo::frames::DemonRegistry& registry) {
  registry.add({"clamp",
                {{"value", true, "the number to clamp (a slot, or a constant)", "number"},
                 {"low", true, "the smallest value returned", "number"},
                 {"high", true, "the largest value returned", "number"}},
                "`value` limited to the interval [low, high]",
                clamp,
                {"number", "low, value or high"}});
}

// 3. A frame that names it, as a user would write it in kb/.
constexpr const char* kFrames = R"(frame: careful-task
slots:
  wanted-distance: {type: length, units: m, doc: The approach distance asked for.}
  approach-distance:
    if-needed: clamp
    args: {value: wanted-distance, low: 0.005, high: 0.02}
    type: length
    units: m
    doc: The approach distance, kept between 5 mm and 2 cm.
)";

// 4. Its tests: the value, the refusal, and that kb check sees an argument the demon does not take.
TEST(ExampleDemon, ClampFillsTheSlotFromTheOtherSlotAndItsConstants) {
  apo::frames::DemonRegistry registry;
  add_clamp(registry);
  const auto kb = apo::frames::KnowledgeBase::from_text(kFrames, "kb/careful.yaml");
  apo::frames::WorkingState run(kb, registry);
  const auto task = run.make_instance("careful-task");
  run.set(task, "wanted-distance", 0.05);
  EXPECT_DOUBLE_EQ(run.get(task, "approach-distance").get<double>(), 0.02);
}

TEST(ExampleDemon, ClampRefusesAnEmptyIntervalAtThePlaceTheFrameNamesIt) {
  apo::frames::DemonRegistry registry;
  add_clamp(registry);
  const auto kb = apo::frames::KnowledgeBase::from_text(
      "frame: t\nslots:\n  d: {if-needed: clamp, args: {value: 1, low: 2, high: 0}, type: number}\n",
      "kb/t.yaml");
  apo::frames::WorkingState run(kb, registry);
  const auto t = run.make_instance("t");
  try {
    run.get(t, "d");
    FAIL() << "clamp accepted low above high";
  } catch (const apo::InputError& e) {
    EXPECT_NE(std::string(e.what()).find("kb/t.yaml:3:18: demon 'clamp': low 2 is above high 0\n"
                                         "  while filling d of t#1"),
              std::string::npos)
        << e.what();
  }
}

TEST(ExampleDemon, KbCheckRefusesAnArgumentClampDoesNotTake) {
  apo::frames::DemonRegistry registry;
  add_clamp(registry);
  const auto kb = apo::frames::KnowledgeBase::from_text(
      "frame: t\nslots:\n  d: {if-needed: clamp, args: {value: 1, low: 0, high: 2, hi: 3}, type: number}\n",
      "kb/t.yaml");
  const auto diagnostics = apo::frames::check(kb, registry);
  ASSERT_EQ(diagnostics.size(), 1u);
  EXPECT_NE(diagnostics[0].message.find("takes no argument 'hi'"), std::string::npos)
      << diagnostics[0].message;
}

}  // namespace
