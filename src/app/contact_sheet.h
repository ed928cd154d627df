// The contact sheet (DESIGN.md's outputs): one picture of a render at a glance, a row per view or
// composite, a thumbnail per chosen instant, each with its frame number, time and deployed share.
// Drawn from the frames on disk, so that `render` and `assemble` make the same bytes.
#pragma once

#include <string>
#include <vector>

#include "core/image.h"

namespace unfurl {

struct ContactCell {
  Image frame;          // the frame at full size; the sheet scales it down
  std::string caption;  // "frame 12 · t = 4.00 s · 50 %"
};

struct ContactRow {
  std::string title;  // the view's or composite's name
  std::vector<ContactCell> cells;
};

// The frames of an animation of `frames` frames a row shows: all of them up to kContactColumns,
// else kContactColumns evenly spaced from the first to the last.
inline constexpr int kContactColumns = 8;
std::vector<int> ContactFrames(int frames);

// The sheet: white, a 16 px margin, each row's title above its thumbnails, each thumbnail
// kContactThumbWidthPx wide (its frame's aspect), its caption under it. Thumbnails are box-filtered
// from the frames (each output pixel the mean of the source pixels it covers, area-weighted), so the
// bytes depend on the frames alone. Rows may have different counts and aspects. Throws
// SystemError if Cairo fails (memory).
inline constexpr int kContactThumbWidthPx = 200;
Image MakeContactSheet(const std::vector<ContactRow>& rows);

// `image` scaled to width x height by area-weighted box filtering (width, height >= 1)
Image BoxScale(const Image& image, int width, int height);

}  // namespace unfurl
