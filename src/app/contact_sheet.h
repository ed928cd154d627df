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
// kContactThumbWidthPx wide (its frame's aspect; a frame taller than kContactThumbMaxHeightPx
// at that width is narrower instead), its caption under it. Thumbnails are box-filtered from the
// frames (each output pixel the mean of the source pixels it covers, area-weighted), so the bytes
// depend on the frames alone. Rows may have different counts and aspects, up to kContactColumns
// cells each. Throws SystemError if Cairo cannot make the picture (memory, or more rows than
// Cairo's 32767 px allow: ContactPages splits them first).
inline constexpr int kContactThumbWidthPx = 200;
inline constexpr int kContactThumbMaxHeightPx = 400;
Image MakeContactSheet(const std::vector<ContactRow>& rows);

// A frame as its sheet's thumbnail (the size MakeContactSheet gives it, box-filtered): a cell may
// hold this instead of the whole frame, for the same sheet bytes in a fraction of the memory.
Image ContactThumbnail(const Image& frame);

// The sheet's height for `rows`, px
int ContactSheetHeight(const std::vector<ContactRow>& rows);

// `rows` in order, split into pages of at most kContactSheetMaxHeightPx each (one page for up to
// about 95 rows of 16:9 frames): a sheet as tall as a render of ~200 views would be is past what
// Cairo can draw (32767 px) and what an image viewer shows usefully. Page k is written as
// ContactSheetName(k).
inline constexpr int kContactSheetMaxHeightPx = 16384;
std::vector<std::vector<ContactRow>> ContactPages(std::vector<ContactRow> rows);
// "contact_sheet.png" for page 0, then "contact_sheet_2.png", "contact_sheet_3.png", ...
std::string ContactSheetName(int page);

// `image` scaled to width x height by area-weighted box filtering (width, height >= 1)
Image BoxScale(const Image& image, int width, int height);

}  // namespace unfurl
