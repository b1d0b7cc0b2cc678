// The browser helper: a page of known colours rendered by headless Chromium comes back with those
// colours at those pixels (CSS pixels at device scale 1, the page's origin at the top left).
#include "tests/support/chromium.hpp"

#include <gtest/gtest.h>

namespace {

TEST(Chromium, ScreenshotShowsAnSvgsColoursAtItsPixels) {
  if (apo::testing::chromium_binary().empty()) GTEST_SKIP() << "no chromium installed (scripts/setup.sh)";
  const apo::testing::ScratchFolder scratch("chromium-test");
  const auto page =
      scratch.write("page.svg",
                    "<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"200\" height=\"100\">"
                    "<rect width=\"200\" height=\"100\" fill=\"#ffffff\"/>"
                    "<rect x=\"20\" y=\"10\" width=\"30\" height=\"40\" fill=\"#d62728\"/></svg>");
  const auto shot = apo::testing::screenshot(page, 200, 100);
  ASSERT_EQ(shot.width, 200);
  ASSERT_EQ(shot.height, 100);
  const auto red = apo::testing::rgb_of("#d62728"), white = apo::testing::rgb_of("#ffffff");
  EXPECT_TRUE(shot.at(20, 10).near(red, 2));
  EXPECT_TRUE(shot.at(49, 49).near(red, 2));
  EXPECT_TRUE(shot.at(19, 10).near(white, 2));
  EXPECT_TRUE(shot.at(50, 30).near(white, 2));
  EXPECT_TRUE(shot.at(35, 50).near(white, 2));
}

TEST(Chromium, ReadingAFileThatIsNotAPngThrows) {
  const apo::testing::ScratchFolder scratch("chromium-test");
  EXPECT_THROW(apo::testing::read_rgb_png(scratch.write("x.png", "not a png")), std::runtime_error);
}

}  // namespace
