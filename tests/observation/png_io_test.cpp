// Tests of png_io: round trips through libpng with seeded random content, and every kind of bad file.
#include "engine/observation/png_io.hpp"

#include <gtest/gtest.h>
#include <png.h>

#include <filesystem>
#include <fstream>
#include <random>

#include "engine/core/input_error.hpp"
#include "tests/support/scratch_folder.hpp"

namespace apo::observation {
namespace {

namespace fs = std::filesystem;

class PngIo : public ::testing::Test {
 protected:
  fs::path write(const std::string& name, const std::string& bytes) {
    const fs::path path = dir_ / name;
    std::ofstream(path, std::ios::binary) << bytes;
    return path;
  }
  // Expects reading `path` to throw an InputError naming the file and containing `fragment`.
  template <class Read>
  void expect_input_error(Read read, const fs::path& path, const std::string& fragment) {
    try {
      read(path);
      FAIL() << "no error reading " << path;
    } catch (const InputError& e) {
      EXPECT_EQ(e.where().file, path.string());
      EXPECT_NE(std::string(e.what()).find(fragment), std::string::npos) << e.what();
    }
  }
  apo::testing::ScratchFolder dir_{"png-io"};
};

TEST_F(PngIo, GreyRoundTripKeepsEveryPixel) {
  std::mt19937 rng(7);
  for (int trial = 0; trial < 5; ++trial) {
    GreyImage image(1 + static_cast<int>(rng() % 97), 1 + static_cast<int>(rng() % 53));
    for (auto& p : image.pixels) p = static_cast<std::uint8_t>(rng());
    const fs::path path = write("grey.png", encode_png(image));
    EXPECT_EQ(read_grey_png(path), image);
  }
}

TEST_F(PngIo, DepthRoundTripKeepsFullSixteenBits) {
  std::mt19937 rng(11);
  DepthImage image(64, 48);
  for (auto& p : image.pixels) p = static_cast<std::uint16_t>(rng());
  // Values whose two bytes differ catch a missing byte swap.
  image.at(0, 0) = 0x0102;
  image.at(63, 47) = 0xFFFF;
  const fs::path path = write("depth.png", encode_png(image));
  const DepthImage back = read_depth_png(path);
  EXPECT_EQ(back, image);
  EXPECT_EQ(back.at(0, 0), 0x0102);
}

TEST_F(PngIo, DepthFileIsSixteenBitGreyToAnotherReader) {
  // Open our 16-bit file with libpng's simplified API, independently of our reader.
  DepthImage image(2, 1);
  image.at(0, 0) = 0x1234;
  image.at(1, 0) = 0xABCD;
  const std::string bytes = encode_png(image);
  png_image decoded{};
  decoded.version = PNG_IMAGE_VERSION;
  ASSERT_TRUE(png_image_begin_read_from_memory(&decoded, bytes.data(), bytes.size()));
  EXPECT_EQ(decoded.width, 2u);
  EXPECT_EQ(decoded.height, 1u);
  EXPECT_TRUE(decoded.format & PNG_FORMAT_FLAG_LINEAR);  // 16-bit samples.
  png_image_free(&decoded);
}

TEST_F(PngIo, MissingFileIsInputError) {
  expect_input_error(read_grey_png, dir_ / "absent.png", "does not exist");
}

TEST_F(PngIo, NonPngFileIsInputError) {
  expect_input_error(read_grey_png, write("text.png", "this is not an image"), "not a PNG");
}

TEST_F(PngIo, TruncatedPngIsInputError) {
  GreyImage image(40, 30, 9);
  std::string bytes = encode_png(image);
  bytes.resize(bytes.size() / 2);
  expect_input_error(read_grey_png, write("cut.png", bytes), "unreadable PNG");
}

TEST_F(PngIo, WrongBitDepthIsInputErrorBothWays) {
  const fs::path grey = write("grey.png", encode_png(GreyImage(4, 4, 1)));
  const fs::path depth = write("depth.png", encode_png(DepthImage(4, 4, 1)));
  expect_input_error(read_depth_png, grey, "expected a 16-bit grey PNG, found a 8-bit grey");
  expect_input_error(read_grey_png, depth, "expected a 8-bit grey PNG, found a 16-bit grey");
}

TEST_F(PngIo, ColourPngIsInputError) {
  // An RGB image written with libpng's simplified API.
  png_image rgb{};
  rgb.version = PNG_IMAGE_VERSION;
  rgb.width = 3;
  rgb.height = 2;
  rgb.format = PNG_FORMAT_RGB;
  std::vector<unsigned char> pixels(3 * 2 * 3, 100);
  const fs::path path = dir_ / "rgb.png";
  ASSERT_TRUE(png_image_write_to_file(&rgb, path.c_str(), 0, pixels.data(), 0, nullptr));
  expect_input_error(read_grey_png, path, "found a 8-bit RGB PNG");
}

TEST_F(PngIo, FolderIsInputError) {
  expect_input_error(read_grey_png, dir_.path(), "image file is a directory");
}

TEST_F(PngIo, DeviceIsRefusedUnread) {
  // A depth image linked to the random device said "does not exist".
  fs::create_symlink("/dev/urandom", dir_ / "depth.png");
  expect_input_error(read_depth_png, dir_ / "depth.png", "is not a regular file (a character device)");
}

// The CRC of a PNG chunk (ISO 3309, as in the PNG specification's sample code).
std::uint32_t chunk_crc(const std::string& bytes) {
  std::uint32_t crc = 0xffffffffu;
  for (unsigned char byte : bytes) {
    crc ^= byte;
    for (int k = 0; k < 8; ++k) crc = (crc >> 1) ^ (0xedb88320u & (0u - (crc & 1u)));
  }
  return crc ^ 0xffffffffu;
}

// A valid PNG whose header is changed to claim `width` x `height` pixels (its data stays 4 x 4).
std::string png_claiming(std::uint32_t width, std::uint32_t height) {
  std::string bytes = encode_png(GreyImage(4, 4, 7));
  // Signature (8), IHDR length (4), "IHDR" (4), width (4), height (4), 5 more fields, CRC (4).
  auto put = [&](std::size_t at, std::uint32_t value) {
    for (int k = 0; k < 4; ++k) bytes[at + k] = static_cast<char>((value >> (24 - 8 * k)) & 0xff);
  };
  put(16, width);
  put(20, height);
  put(29, chunk_crc(bytes.substr(12, 17)));
  return bytes;
}

TEST_F(PngIo, HugeHeaderIsRefusedBeforeAllocating) {
  // The header rewrite itself is sound: the same size claimed reads back.
  EXPECT_EQ(read_grey_png(write("same.png", png_claiming(4, 4))).width, 4);
  expect_input_error(read_grey_png, write("20000.png", png_claiming(20000, 20000)),
                     "claims 20000 x 20000 pixels, more than the limit");
  expect_input_error(read_grey_png, write("million.png", png_claiming(1000000, 1000000)),
                     "claims 1000000 x 1000000 pixels");
  expect_input_error(read_grey_png, write("tall.png", png_claiming(1, 1u << 30)), "unreadable PNG");
}

}  // namespace
}  // namespace apo::observation
