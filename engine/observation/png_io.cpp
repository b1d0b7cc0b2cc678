#include "engine/observation/png_io.hpp"

#include <png.h>

#include <csetjmp>
#include <cstdio>
#include <cstring>
#include <stdexcept>

#include "engine/core/demand.hpp"
#include "engine/core/input_error.hpp"
#include "engine/core/input_file.hpp"

namespace apo::observation {

namespace fs = std::filesystem;

namespace {

// libpng reports errors by longjmp; the message is kept here. Functions that call setjmp below hold
// no object with a destructor, so the jump never skips one.
struct PngErrorState {
  char message[256] = {};
};

void on_png_error(png_structp png, png_const_charp message) {
  auto* state = static_cast<PngErrorState*>(png_get_error_ptr(png));
  std::snprintf(state->message, sizeof(state->message), "%s", message);
  png_longjmp(png, 1);
}

void on_png_warning(png_structp, png_const_charp) {}

struct MemoryReader {
  const unsigned char* data;
  std::size_t size;
  std::size_t offset;
};

void read_from_memory(png_structp png, png_bytep out, png_size_t length) {
  auto* reader = static_cast<MemoryReader*>(png_get_io_ptr(png));
  if (reader->offset + length > reader->size) png_error(png, "the file is truncated");
  std::memcpy(out, reader->data + reader->offset, length);
  reader->offset += length;
}

struct Header {
  png_uint_32 width = 0;
  png_uint_32 height = 0;
  int bit_depth = 0;
  int colour_type = 0;
};

const char* colour_type_name(int colour_type) {
  switch (colour_type) {
    case PNG_COLOR_TYPE_GRAY:
      return "grey";
    case PNG_COLOR_TYPE_GRAY_ALPHA:
      return "grey with alpha";
    case PNG_COLOR_TYPE_PALETTE:
      return "palette";
    case PNG_COLOR_TYPE_RGB:
      return "RGB";
    case PNG_COLOR_TYPE_RGB_ALPHA:
      return "RGBA";
    default:
      return "unknown";
  }
}

// Decodes a grey PNG of `want_bit_depth` from memory into `pixels` (row-major, native byte order).
// Returns false with `error` filled on failure. No object with a destructor lives in this frame.
bool decode_grey(const unsigned char* data, std::size_t size, int want_bit_depth, Header* header,
                 std::vector<unsigned char>* pixels, std::vector<png_bytep>* rows, PngErrorState* error) {
  if (size < 8 || png_sig_cmp(data, 0, 8) != 0) {
    std::snprintf(error->message, sizeof(error->message), "not a PNG file");
    return false;
  }
  png_structp png = png_create_read_struct(PNG_LIBPNG_VER_STRING, error, on_png_error, on_png_warning);
  if (png == nullptr) {
    std::snprintf(error->message, sizeof(error->message), "cannot start the PNG reader");
    return false;
  }
  png_infop info = png_create_info_struct(png);
  MemoryReader reader{data, size, 0};
  if (info == nullptr || setjmp(png_jmpbuf(png))) {
    png_destroy_read_struct(&png, info != nullptr ? &info : nullptr, nullptr);
    return false;
  }
  png_set_read_fn(png, &reader, read_from_memory);
  png_read_info(png, info);
  header->width = png_get_image_width(png, info);
  header->height = png_get_image_height(png, info);
  header->bit_depth = png_get_bit_depth(png, info);
  header->colour_type = png_get_color_type(png, info);
  // The size the header claims is checked before the pixels are allocated.
  if (static_cast<std::uint64_t>(header->width) * header->height > kMaxImagePixels) {
    std::snprintf(error->message, sizeof(error->message),
                  "the header claims %u x %u pixels, more than the limit of %llu pixels",
                  static_cast<unsigned>(header->width), static_cast<unsigned>(header->height),
                  static_cast<unsigned long long>(kMaxImagePixels));
    png_destroy_read_struct(&png, &info, nullptr);
    return false;
  }
  if (header->colour_type != PNG_COLOR_TYPE_GRAY || header->bit_depth != want_bit_depth) {
    std::snprintf(error->message, sizeof(error->message), "expected a %d-bit grey PNG, found a %d-bit %s PNG",
                  want_bit_depth, header->bit_depth, colour_type_name(header->colour_type));
    png_destroy_read_struct(&png, &info, nullptr);
    return false;
  }
  if (png_get_interlace_type(png, info) != PNG_INTERLACE_NONE) png_set_interlace_handling(png);
  if (want_bit_depth == 16) png_set_swap(png);  // PNG stores 16-bit samples big-endian.
  png_read_update_info(png, info);
  const std::size_t row_bytes = png_get_rowbytes(png, info);
  pixels->resize(row_bytes * header->height);
  rows->resize(header->height);
  for (png_uint_32 v = 0; v < header->height; ++v) (*rows)[v] = pixels->data() + v * row_bytes;
  png_read_image(png, rows->data());
  png_read_end(png, nullptr);
  png_destroy_read_struct(&png, &info, nullptr);
  return true;
}

struct MemoryWriter {
  std::string* out;
};

void write_to_memory(png_structp png, png_bytep data, png_size_t length) {
  auto* writer = static_cast<MemoryWriter*>(png_get_io_ptr(png));
  writer->out->append(reinterpret_cast<const char*>(data), length);
}

void flush_memory(png_structp) {}

// Encodes rows of `bit_depth` and `colour_type` into `out`. No object with a destructor lives in this
// frame.
bool encode_rows(int width, int height, int bit_depth, int colour_type, std::vector<png_bytep>* rows,
                 std::string* out, PngErrorState* error) {
  png_structp png = png_create_write_struct(PNG_LIBPNG_VER_STRING, error, on_png_error, on_png_warning);
  if (png == nullptr) return false;
  png_infop info = png_create_info_struct(png);
  MemoryWriter writer{out};
  if (info == nullptr || setjmp(png_jmpbuf(png))) {
    png_destroy_write_struct(&png, info != nullptr ? &info : nullptr);
    return false;
  }
  png_set_write_fn(png, &writer, write_to_memory, flush_memory);
  png_set_IHDR(png, info, static_cast<png_uint_32>(width), static_cast<png_uint_32>(height), bit_depth,
               colour_type, PNG_INTERLACE_NONE, PNG_COMPRESSION_TYPE_DEFAULT, PNG_FILTER_TYPE_DEFAULT);
  // Fast compression: captures hold hundreds of frames.
  png_set_compression_level(png, 1);
  png_write_info(png, info);
  if (bit_depth == 16) png_set_swap(png);
  png_write_image(png, rows->data());
  png_write_end(png, nullptr);
  png_destroy_write_struct(&png, &info);
  return true;
}

template <class Pixel>
Image<Pixel> read_grey(const fs::path& path, int bit_depth) {
  const std::string bytes = core::read_input_file(path, "image file", kMaxImageFileBytes);
  Header header;
  std::vector<unsigned char> raw;
  std::vector<png_bytep> rows;
  PngErrorState error;
  if (!decode_grey(reinterpret_cast<const unsigned char*>(bytes.data()), bytes.size(), bit_depth, &header,
                   &raw, &rows, &error)) {
    throw InputError({path.string()}, std::string("unreadable PNG image: ") + error.message);
  }
  Image<Pixel> image(static_cast<int>(header.width), static_cast<int>(header.height));
  std::memcpy(image.pixels.data(), raw.data(), image.pixels.size() * sizeof(Pixel));
  return image;
}

template <class Pixel>
std::string encode(const Image<Pixel>& image, int bit_depth, int colour_type = PNG_COLOR_TYPE_GRAY) {
  APO_DEMAND(image.width > 0 && image.height > 0);
  APO_DEMAND(image.pixels.size() == static_cast<std::size_t>(image.width) * image.height);
  std::vector<png_bytep> rows(static_cast<std::size_t>(image.height));
  // libpng takes non-const row pointers but does not write through them when encoding.
  auto* base = const_cast<Pixel*>(image.pixels.data());
  for (int v = 0; v < image.height; ++v) {
    rows[v] = reinterpret_cast<png_bytep>(base + static_cast<std::size_t>(v) * image.width);
  }
  std::string out;
  PngErrorState error;
  if (!encode_rows(image.width, image.height, bit_depth, colour_type, &rows, &out, &error)) {
    throw std::runtime_error(std::string("cannot encode PNG: ") + error.message);
  }
  return out;
}

}  // namespace

GreyImage read_grey_png(const fs::path& path) { return read_grey<std::uint8_t>(path, 8); }

DepthImage read_depth_png(const fs::path& path) { return read_grey<std::uint16_t>(path, 16); }

std::string encode_png(const GreyImage& image) { return encode(image, 8); }

std::string encode_png(const DepthImage& image) { return encode(image, 16); }

std::string encode_png(const RgbImage& image) { return encode(image, 8, PNG_COLOR_TYPE_RGB); }

}  // namespace apo::observation
