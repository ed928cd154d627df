// PNG encoding and decoding with libpng: 8-bit RGBA in, 8-bit RGBA out.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "core/image.h"

namespace unfurl {

struct PngOptions {
  // zlib level 0..9 (--png-level, [render] png_level) and libpng's "none" filter: level 1 with no
  // filter encodes 1080p about 4.5x faster than libpng's defaults for 1.5x the bytes
  // (../shared/perf-notes.md)
  int compression_level = 1;
  bool filter_none = true;
};

// Encodes to PNG bytes; no time stamp or text chunks, so the bytes depend on the pixels alone.
// Throws SystemError if libpng fails (memory).
std::vector<std::uint8_t> EncodePng(const Image& image, const PngOptions& options = {});
// The same into `out`, replacing what it held and reusing its capacity (a frame loop that keeps one
// vector allocates nothing once it has grown to a frame's size).
void EncodePng(const Image& image, const PngOptions& options, std::vector<std::uint8_t>* out);

// Decodes any PNG libpng reads (grey, palette, 16-bit, with or without alpha) to 8-bit RGBA.
// `name` is used in messages. Throws InputError "<name>: error: not a PNG file" or
// "<name>: error: corrupt PNG: <libpng's text>".
Image DecodePng(const std::vector<std::uint8_t>& bytes, const std::string& name);

// Reads a PNG file. Throws InputError "<path>: error: cannot open image: <reason>" and as DecodePng.
Image ReadPng(const std::string& path);

}  // namespace unfurl
