#include "engine/frames/generic_demons.hpp"

#include <gtest/gtest.h>

#include "engine/core/input_error.hpp"
#include "engine/frames/demon_context.hpp"
#include "engine/frames/knowledge_base.hpp"
#include "engine/frames/working_state.hpp"

namespace apo::frames {
namespace {

const char* const kKb = R"(frame: parameters
slots:
  approach-distance: {value: 0.03, type: number}
  fallback: {default: 4, type: number}
---
frame: limits
slots:
  reach: {value: 2.5, type: number}
---
frame: job
slots:
  a: {value: 1, type: number}
  b: {value: 2.5, type: number}
  total: {if-needed: sum, args: {of: [a, b, 0.5]}}
  not-a-list: {if-needed: sum, args: {of: a}}
  a-string: {value: text}
  bad-term: {if-needed: sum, args: {of: [a, a-string]}}
  copied: {if-needed: copy, args: {from: total}}
  approach: {if-needed: kb-parameter, args: {name: approach-distance}}
  defaulted: {if-needed: kb-parameter, args: {name: fallback}}
  reach: {if-needed: kb-parameter, args: {name: reach, frame: limits}}
  no-frame: {if-needed: kb-parameter, args: {name: reach, frame: nowhere}}
  no-slot: {if-needed: kb-parameter, args: {name: nothing-here}}
)";

class GenericDemonsTest : public ::testing::Test {
 protected:
  static DemonRegistry generic() {
    DemonRegistry r;
    add_generic_demons(r);
    return r;
  }
  KnowledgeBase kb = KnowledgeBase::from_text(kKb, "kb/job.yaml");
  DemonRegistry demons = generic();
  WorkingState state{kb, demons};
  InstanceId job = state.make_instance("job");
};

TEST_F(GenericDemonsTest, RegistersCopySumAndKbParameterWithTheirDocs) {
  ASSERT_EQ(demons.size(), 3u);
  for (const char* name : {"copy", "sum", "kb-parameter"}) {
    const Demon* d = demons.find(name);
    ASSERT_NE(d, nullptr) << name;
    EXPECT_FALSE(d->doc.empty()) << name;
    EXPECT_FALSE(d->arguments.empty()) << name;
  }
}

TEST_F(GenericDemonsTest, SumAddsNumbersAndNumericSlots) { EXPECT_EQ(state.get(job, "total"), Value(4.0)); }

TEST_F(GenericDemonsTest, CopyGivesTheValueOfTheSlotItNames) {
  EXPECT_EQ(state.get(job, "copied"), Value(4.0));
}

TEST_F(GenericDemonsTest, SumRefusesAnArgumentThatIsNoListAndATermThatIsNoNumber) {
  EXPECT_THROW(state.get(job, "not-a-list"), InputError);
  try {
    state.get(job, "bad-term");
    FAIL() << "a term that is no number was summed";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("is not a number"), std::string::npos) << e.what();
  }
}

TEST_F(GenericDemonsTest, KbParameterReadsTheStaticValueOfParametersOrTheFrameGiven) {
  EXPECT_EQ(state.get(job, "approach"), Value(0.03));
  EXPECT_EQ(state.get(job, "defaulted"), Value(4));
  EXPECT_EQ(state.get(job, "reach"), Value(2.5));
}

TEST_F(GenericDemonsTest, KbParameterNamesAMissingFrameOrSlot) {
  for (const char* slot : {"no-frame", "no-slot"}) {
    try {
      state.get(job, slot);
      FAIL() << slot << " had a value";
    } catch (const InputError& e) {
      const std::string what = e.what();
      EXPECT_TRUE(what.find("nowhere") != std::string::npos || what.find("nothing-here") != std::string::npos)
          << what;
    }
  }
}

TEST(GenericDemons, ADemonAlreadyRegisteredKeepsItsOwnFunction) {
  DemonRegistry r;
  r.add({"copy", {{"from"}}, "the caller's own copy", [](DemonContext&) { return Value(42); }});
  add_generic_demons(r);
  EXPECT_EQ(r.size(), 3u);
  EXPECT_EQ(r.find("copy")->doc, "the caller's own copy");
}

}  // namespace
}  // namespace apo::frames
