// libpng in memory: encode without metadata for byte-stable output, decode everything to RGBA8.
#include "image/png.h"

#include <png.h>

#include <cerrno>
#include <cstring>
#include <fstream>
#include <iterator>

#include "core/error.h"

namespace unfurl {

namespace {

struct WriteState {
  std::vector<std::uint8_t>* out;
};

void WriteToVector(png_structp png, png_bytep data, png_size_t length) {
  WriteState* state = static_cast<WriteState*>(png_get_io_ptr(png));
  state->out->insert(state->out->end(), data, data + length);
}

void FlushNothing(png_structp) {}

struct ReadState {
  const std::vector<std::uint8_t>* in;
  std::size_t offset;
};

void ReadFromVector(png_structp png, png_bytep data, png_size_t length) {
  ReadState* state = static_cast<ReadState*>(png_get_io_ptr(png));
  if (state->offset + length > state->in->size()) png_error(png, "file is truncated");
  std::memcpy(data, state->in->data() + state->offset, length);
  state->offset += length;
}

// libpng reports errors by longjmp; we keep its text and unwind with setjmp in the callers
struct ErrorState {
  char message[256] = {0};
};

void OnError(png_structp png, png_const_charp text) {
  ErrorState* state = static_cast<ErrorState*>(png_get_error_ptr(png));
  std::snprintf(state->message, sizeof(state->message), "%s", text);
  png_longjmp(png, 1);
}

void OnWarning(png_structp, png_const_charp) {}

}  // namespace

std::vector<std::uint8_t> EncodePng(const Image& image, const PngOptions& options) {
  std::vector<std::uint8_t> out;
  EncodePng(image, options, &out);
  return out;
}

void EncodePng(const Image& image, const PngOptions& options, std::vector<std::uint8_t>* out) {
  out->clear();
  ErrorState error;
  png_structp png = png_create_write_struct(PNG_LIBPNG_VER_STRING, &error, OnError, OnWarning);
  if (png == nullptr) throw SystemError("libpng", "cannot create a PNG writer");
  png_infop info = png_create_info_struct(png);
  if (info == nullptr) {
    png_destroy_write_struct(&png, nullptr);
    throw SystemError("libpng", "cannot create a PNG writer");
  }
  std::vector<png_bytep> rows(static_cast<std::size_t>(image.height));
  if (setjmp(png_jmpbuf(png))) {
    png_destroy_write_struct(&png, &info);
    throw SystemError("libpng", std::string("PNG encoding failed: ") + error.message);
  }
  WriteState state{out};
  png_set_write_fn(png, &state, WriteToVector, FlushNothing);
  png_set_IHDR(png, info, static_cast<png_uint_32>(image.width),
               static_cast<png_uint_32>(image.height), 8, PNG_COLOR_TYPE_RGB_ALPHA,
               PNG_INTERLACE_NONE, PNG_COMPRESSION_TYPE_DEFAULT, PNG_FILTER_TYPE_DEFAULT);
  png_set_compression_level(png, options.compression_level);
  if (options.filter_none) png_set_filter(png, PNG_FILTER_TYPE_BASE, PNG_FILTER_NONE);
  // the pixels are sRGB; say so, so viewers do not guess
  png_set_sRGB_gAMA_and_cHRM(png, info, PNG_sRGB_INTENT_PERCEPTUAL);
  for (int y = 0; y < image.height; ++y) {
    rows[static_cast<std::size_t>(y)] = const_cast<png_bytep>(image.Pixel(0, y));
  }
  png_set_rows(png, info, rows.data());
  png_write_png(png, info, PNG_TRANSFORM_IDENTITY, nullptr);
  png_destroy_write_struct(&png, &info);
}

Image DecodePng(const std::vector<std::uint8_t>& bytes, const std::string& name) {
  if (bytes.size() < 8 || png_sig_cmp(bytes.data(), 0, 8) != 0) {
    throw InputError(SourceLoc{name, 0, 0}, "not a PNG file");
  }
  ErrorState error;
  png_structp png = png_create_read_struct(PNG_LIBPNG_VER_STRING, &error, OnError, OnWarning);
  if (png == nullptr) throw SystemError("libpng", "cannot create a PNG reader");
  png_infop info = png_create_info_struct(png);
  if (info == nullptr) {
    png_destroy_read_struct(&png, nullptr, nullptr);
    throw SystemError("libpng", "cannot create a PNG reader");
  }
  Image image;
  std::vector<png_bytep> rows;
  if (setjmp(png_jmpbuf(png))) {
    png_destroy_read_struct(&png, &info, nullptr);
    throw InputError(SourceLoc{name, 0, 0}, std::string("corrupt PNG: ") + error.message);
  }
  ReadState state{&bytes, 0};
  png_set_read_fn(png, &state, ReadFromVector);
  png_read_info(png, info);
  // every colour type to 8-bit RGBA: palettes to RGB, grey of 1, 2 or 4 bits to 8, a tRNS chunk
  // (a transparent colour or palette entries) to an alpha channel, grey to RGB, 16 bits to 8 by
  // rounding (v * 255 / 65535, as a reader that converts to float and back gets; strip_16 would
  // truncate 0x80ff to 0x80), and an opaque alpha where the file has none
  const png_byte color_type = png_get_color_type(png, info);
  if (color_type == PNG_COLOR_TYPE_PALETTE) png_set_palette_to_rgb(png);
  if (color_type == PNG_COLOR_TYPE_GRAY && png_get_bit_depth(png, info) < 8) {
    png_set_expand_gray_1_2_4_to_8(png);
  }
  if (png_get_valid(png, info, PNG_INFO_tRNS)) png_set_tRNS_to_alpha(png);
  png_set_scale_16(png);
  if (color_type == PNG_COLOR_TYPE_GRAY || color_type == PNG_COLOR_TYPE_GRAY_ALPHA) png_set_gray_to_rgb(png);
  png_set_add_alpha(png, 0xff, PNG_FILLER_AFTER);
  png_set_interlace_handling(png);
  png_read_update_info(png, info);
  const png_uint_32 width = png_get_image_width(png, info);
  const png_uint_32 height = png_get_image_height(png, info);
  if (width > 16384 || height > 16384) png_error(png, "image larger than 16384 pixels a side");
  if (png_get_rowbytes(png, info) != static_cast<png_size_t>(width) * 4) png_error(png, "unsupported pixel layout");
  image = Image(static_cast<int>(width), static_cast<int>(height));
  rows.resize(height);
  for (png_uint_32 y = 0; y < height; ++y) rows[y] = image.Pixel(0, static_cast<int>(y));
  png_read_image(png, rows.data());
  png_read_end(png, nullptr);
  png_destroy_read_struct(&png, &info, nullptr);
  return image;
}

Image ReadPng(const std::string& path) {
  std::ifstream file(path, std::ios::binary);
  if (!file) {
    throw InputError(SourceLoc{path, 0, 0}, std::string("cannot open image: ") + std::strerror(errno));
  }
  std::vector<std::uint8_t> bytes((std::istreambuf_iterator<char>(file)),
                                  std::istreambuf_iterator<char>());
  return DecodePng(bytes, path);
}

}  // namespace unfurl
