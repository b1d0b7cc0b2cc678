#include <gtest/gtest.h>

#include "tests/cli/run_apo.hpp"

using apo::testing::run_apo;

TEST(VersionCommand, PrintsVersionAndExitsZero) {
  const auto r = run_apo({"version"});
  EXPECT_EQ(r.exit_code, 0);
  EXPECT_EQ(r.out.rfind("apo ", 0), 0u) << r.out;
}

TEST(VersionCommand, UnknownSubcommandIsUsageErrorExitTwo) {
  const auto r = run_apo({"no-such-command"});
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_FALSE(r.err.empty());
}
