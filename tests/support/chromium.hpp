// Pictures opened in a real browser: headless Chromium (Debian's `chromium`) renders a file (an SVG, an
// HTML page) at a given window size into a PNG screenshot, which is read back as RGB pixels through
// libpng, so that a test checks what a person would see. The one place the tests run the browser.
// Header-only; a test that includes it links PNG::PNG. A test skips (GTEST_SKIP) when chromium_binary()
// is empty.
#pragma once

#include <png.h>
#include <sys/wait.h>

#include <algorithm>
#include <cstdint>
#include <cstdlib>
#include <filesystem>
#include <stdexcept>
#include <string>
#include <vector>

#include "tests/support/scratch_folder.hpp"

namespace apo::testing {

/// The browser, or "" when none is installed: $APO_CHROMIUM if set, else /usr/bin/chromium.
inline std::string chromium_binary() {
  const char* chosen = std::getenv("APO_CHROMIUM");
  const std::string path = chosen != nullptr ? chosen : "/usr/bin/chromium";
  return std::filesystem::exists(path) ? path : std::string();
}

/// An 8-bit RGB colour.
struct Rgb {
  int r = 0, g = 0, b = 0;
  /// Whether every channel is within `tolerance` of `other`'s.
  bool near(const Rgb& other, int tolerance = 12) const {
    return std::abs(r - other.r) <= tolerance && std::abs(g - other.g) <= tolerance &&
           std::abs(b - other.b) <= tolerance;
  }
};

/// An SVG colour "#rrggbb".
inline Rgb rgb_of(const std::string& hex) {
  if (hex.size() != 7 || hex[0] != '#') throw std::invalid_argument("not #rrggbb: " + hex);
  const unsigned long v = std::stoul(hex.substr(1), nullptr, 16);
  return {static_cast<int>((v >> 16) & 0xff), static_cast<int>((v >> 8) & 0xff), static_cast<int>(v & 0xff)};
}

/// A screenshot: RGB pixels, row-major.
struct Screenshot {
  int width = 0, height = 0;
  std::vector<std::uint8_t> rgb;
  /// The colour of pixel (u, v): column u, row v, 0-based.
  Rgb at(int u, int v) const {
    const std::size_t i = 3 * (static_cast<std::size_t>(v) * static_cast<std::size_t>(width) + u);
    return {rgb[i], rgb[i + 1], rgb[i + 2]};
  }
};

/// Reads a PNG file of any colour type as 8-bit RGB (alpha composed over black, as libpng does).
inline Screenshot read_rgb_png(const std::filesystem::path& path) {
  png_image image{};
  image.version = PNG_IMAGE_VERSION;
  if (png_image_begin_read_from_file(&image, path.c_str()) == 0)
    throw std::runtime_error("cannot read PNG " + path.string() + ": " + image.message);
  image.format = PNG_FORMAT_RGB;
  Screenshot out;
  out.width = static_cast<int>(image.width);
  out.height = static_cast<int>(image.height);
  out.rgb.resize(PNG_IMAGE_SIZE(image));
  if (png_image_finish_read(&image, nullptr, out.rgb.data(), 0, nullptr) == 0)
    throw std::runtime_error("cannot decode PNG " + path.string() + ": " + image.message);
  return out;
}

/// Opens `page` in headless Chromium at device scale 1 and returns the top left `width` x `height` CSS
/// pixels of the page as the browser shows it. Throws std::runtime_error when the browser fails or writes
/// no picture. The browser runs with a fresh profile, no network services and no sandbox (the tests may
/// run as root), WebGL on its software renderer (SwiftShader: there is no GPU; the pages are our own). Its
/// window is at least 400 x 400: Chromium 156's headless window paints only part of the page in a smaller one
/// (a 200 x 100 window showed 13 rows), so the screenshot is cropped instead.
inline Screenshot screenshot(const std::filesystem::path& page, int width, int height) {
  const int window_width = std::max(width, 400), window_height = std::max(height, 400);
  const ScratchFolder scratch("chromium");
  const std::filesystem::path png = scratch / "shot.png", log = scratch / "log";
  const std::string command =
      "'" + chromium_binary() +
      "' --headless --no-sandbox --disable-gpu --disable-quic --no-first-run "
      "--disable-background-networking --disable-component-update --disable-sync "
      "--hide-scrollbars --force-device-scale-factor=1 --enable-unsafe-swiftshader --user-data-dir='" +
      (scratch / "profile").string() + "' --window-size=" + std::to_string(window_width) + "," +
      std::to_string(window_height) + " --screenshot='" + png.string() + "' 'file://" +
      std::filesystem::absolute(page).string() + "' > '" + log.string() + "' 2>&1";
  const int status = std::system(command.c_str());
  if (!WIFEXITED(status) || WEXITSTATUS(status) != 0 || !std::filesystem::exists(png))
    throw std::runtime_error("chromium wrote no screenshot of " + page.string() + " (" + command + ")");
  const Screenshot whole = read_rgb_png(png);
  if (whole.width < width || whole.height < height)
    throw std::runtime_error("chromium's screenshot of " + page.string() + " is smaller than asked");
  Screenshot out;
  out.width = width;
  out.height = height;
  for (int v = 0; v < height; ++v) {
    const auto row = whole.rgb.begin() + 3 * static_cast<std::ptrdiff_t>(v) * whole.width;
    out.rgb.insert(out.rgb.end(), row, row + 3 * width);
  }
  return out;
}

/// What a screenshot of one of apo's 3-D pages shows left of its side panel (the 360 px at the right):
/// the pixels drawn over the white background, and those of the magenta a script error paints.
struct CanvasPixels {
  int drawn = 0;
  int script_error = 0;
};
inline CanvasPixels canvas_pixels(const Screenshot& shot) {
  const Rgb magenta = rgb_of("#ff00ff"), white = rgb_of("#ffffff");
  CanvasPixels out;
  for (int v = 0; v < shot.height; ++v) {
    for (int u = 0; u < shot.width - 360; ++u) {
      out.drawn += !shot.at(u, v).near(white, 3);
      out.script_error += shot.at(u, v).near(magenta, 10);
    }
  }
  return out;
}

}  // namespace apo::testing
