// The scratch folder of the tests: fresh, distinct per object, written into, and gone afterwards.
#include "tests/support/scratch_folder.hpp"

#include <gtest/gtest.h>

#include <fstream>
#include <iterator>

namespace apo::testing {
namespace {

namespace fs = std::filesystem;

TEST(ScratchFolder, TwoFoldersAreDistinctEmptyAndRemovedWithTheirContent) {
  fs::path first, second;
  {
    ScratchFolder a("scratch"), b("scratch");
    first = a.path();
    second = b.path();
    EXPECT_NE(first, second);
    EXPECT_TRUE(fs::is_directory(first));
    EXPECT_TRUE(fs::is_empty(first));
    const fs::path file = a.write("deep/inside/f.txt", "hello");
    std::ifstream in(file);
    EXPECT_EQ(std::string(std::istreambuf_iterator<char>(in), {}), "hello");
    EXPECT_EQ(a / "deep", first / "deep");
  }
  EXPECT_FALSE(fs::exists(first));
  EXPECT_FALSE(fs::exists(second));
}

}  // namespace
}  // namespace apo::testing
