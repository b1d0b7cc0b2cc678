// PNG images of the capture format: 8-bit grey brightness frames and 16-bit grey range (depth) images,
// read and written through libpng; and 8-bit RGB pictures, written only (observe's debug images). Every
// failure to read (missing file, not a PNG, wrong bit depth or colour type, truncated data) is an
// apo::InputError naming the file.
#pragma once

#include <cstdint>
#include <filesystem>
#include <string>
#include <vector>

namespace apo::observation {

/// A single-channel image, row-major: pixel (u, v) (column u, row v, 0-based) is pixels[v * width + u].
template <class Pixel>
struct Image {
  int width = 0;
  int height = 0;
  std::vector<Pixel> pixels;

  Image() = default;
  /// An image of the given size filled with `fill`.
  Image(int w, int h, Pixel fill = Pixel{})
      : width(w), height(h), pixels(static_cast<std::size_t>(w) * static_cast<std::size_t>(h), fill) {}

  Pixel& at(int u, int v) { return pixels[static_cast<std::size_t>(v) * width + u]; }
  const Pixel& at(int u, int v) const { return pixels[static_cast<std::size_t>(v) * width + u]; }
  bool operator==(const Image&) const = default;
};

/// An 8-bit grey brightness frame.
using GreyImage = Image<std::uint8_t>;
/// A 16-bit grey range image; a pixel is the depth in units of the capture's depth_scale, 0 = no return.
using DepthImage = Image<std::uint16_t>;

/// An 8-bit RGB colour (three bytes, as a PNG row stores it).
struct Rgb {
  std::uint8_t r = 0, g = 0, b = 0;
  bool operator==(const Rgb&) const = default;
};
static_assert(sizeof(Rgb) == 3);
/// An 8-bit RGB picture.
using RgbImage = Image<Rgb>;

/// The most pixels an image read may have (a 8192 x 8192 image; a capture frame has 640 x 480): a header
/// that claims more is refused before the pixels are allocated.
inline constexpr std::uint64_t kMaxImagePixels = std::uint64_t{1} << 26;

/// The largest image file read, bytes.
inline constexpr std::uintmax_t kMaxImageFileBytes = std::uintmax_t{256} << 20;

/// Reads an 8-bit grey PNG (colour type grey, bit depth 8). Throws InputError naming the file when it
/// is missing or not a regular file (a directory, a device), unreadable, not a PNG, of another bit depth
/// or colour type, or larger than kMaxImagePixels.
GreyImage read_grey_png(const std::filesystem::path& path);

/// Reads a 16-bit grey PNG (colour type grey, bit depth 16). Throws InputError as read_grey_png.
DepthImage read_depth_png(const std::filesystem::path& path);

/// Encodes an image as PNG file content (8-bit grey), e.g. for cli::write_files_atomically.
std::string encode_png(const GreyImage& image);

/// Encodes an image as PNG file content (16-bit grey).
std::string encode_png(const DepthImage& image);

/// Encodes an image as PNG file content (8-bit RGB).
std::string encode_png(const RgbImage& image);

}  // namespace apo::observation
