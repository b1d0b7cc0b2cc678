// APO_DEMAND stays on in every build (this test is compiled with -DNDEBUG like the rest) and reports a
// broken invariant as apo::InternalError, a kind distinct from apo::InputError.
#include "engine/core/demand.hpp"

#include <gtest/gtest.h>

#include <string>

#include "engine/core/input_error.hpp"

namespace apo {
namespace {

int checked_half(int even) {
  APO_DEMAND(even % 2 == 0, "got " + std::to_string(even));
  return even / 2;
}

TEST(Demand, AHoldingConditionLetsTheCodeGoOn) { EXPECT_EQ(checked_half(8), 4); }

TEST(Demand, ABrokenConditionThrowsInternalErrorNamingConditionPlaceAndMessage) {
  try {
    checked_half(7);
    FAIL() << "APO_DEMAND did not throw";
  } catch (const InternalError& e) {
    const std::string what = e.what();
    EXPECT_NE(what.find("demand_test.cpp:"), std::string::npos) << what;
    EXPECT_NE(what.find("APO_DEMAND(even % 2 == 0) failed: got 7"), std::string::npos) << what;
  }
}

TEST(Demand, WithoutAMessageTheConditionAloneIsNamed) {
  try {
    APO_DEMAND(1 + 1 == 3);
    FAIL() << "APO_DEMAND did not throw";
  } catch (const InternalError& e) {
    const std::string what = e.what();
    EXPECT_EQ(what.substr(what.size() - std::string("APO_DEMAND(1 + 1 == 3) failed").size()),
              "APO_DEMAND(1 + 1 == 3) failed");
  }
}

TEST(Demand, AnInternalErrorIsNeverAnInputError) {
  // The two kinds must stay apart: the command maps one to exit 3 and the other to exit 2.
  static_assert(!std::is_base_of_v<InputError, InternalError>);
  static_assert(!std::is_base_of_v<InternalError, InputError>);
  EXPECT_THROW(checked_half(1), std::logic_error);
}

TEST(Demand, TheConditionIsEvaluatedOnce) {
  int evaluations = 0;
  APO_DEMAND(++evaluations == 1);
  EXPECT_EQ(evaluations, 1);
}

}  // namespace
}  // namespace apo
