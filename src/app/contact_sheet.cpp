#include "app/contact_sheet.h"

#include <cairo.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <memory>

#include "core/error.h"
#include "plot/cairo_check.h"
#include "plot/cairo_text.h"

namespace unfurl {

std::vector<int> ContactFrames(int frames) {
  std::vector<int> chosen;
  const int n = std::min(frames, kContactColumns);
  for (int j = 0; j < n; ++j) {
    chosen.push_back(n == 1 ? frames - 1 : static_cast<int>(std::lround(static_cast<double>(j) * (frames - 1) / (n - 1))));
  }
  return chosen;
}

Image BoxScale(const Image& image, int width, int height) {
  Image out(width, height);
  const double sx = static_cast<double>(image.width) / width, sy = static_cast<double>(image.height) / height;
  for (int y = 0; y < height; ++y) {
    const double y0 = y * sy, y1 = (y + 1) * sy;
    for (int x = 0; x < width; ++x) {
      const double x0 = x * sx, x1 = (x + 1) * sx;
      double sum[4] = {0, 0, 0, 0}, area = 0;
      for (int j = static_cast<int>(y0); j < std::min(image.height, static_cast<int>(std::ceil(y1))); ++j) {
        const double wy = std::min<double>(j + 1, y1) - std::max<double>(j, y0);
        for (int i = static_cast<int>(x0); i < std::min(image.width, static_cast<int>(std::ceil(x1))); ++i) {
          const double w = wy * (std::min<double>(i + 1, x1) - std::max<double>(i, x0));
          const std::uint8_t* p = image.Pixel(i, j);
          for (int c = 0; c < 4; ++c) sum[c] += w * p[c];
          area += w;
        }
      }
      std::uint8_t* q = out.Pixel(x, y);
      for (int c = 0; c < 4; ++c) q[c] = static_cast<std::uint8_t>(std::lround(sum[c] / area));
    }
  }
  return out;
}

namespace {

constexpr int kMarginPx = 16, kGapPx = 10;
constexpr double kTitleFontPx = 14, kCaptionFontPx = 11;
constexpr int kTitleHeightPx = 24, kCaptionHeightPx = 18;

struct SurfaceDeleter {
  void operator()(cairo_surface_t* s) const { cairo_surface_destroy(s); }
};
struct ContextDeleter {
  void operator()(cairo_t* c) const { cairo_destroy(c); }
};

// a frame's thumbnail size: kContactThumbWidthPx wide, or kContactThumbMaxHeightPx high when
// that is narrower
struct ThumbSize {
  int width, height;
};
ThumbSize ThumbOf(const Image& frame) {
  UNFURL_CHECK(frame.width > 0 && frame.height > 0);
  const double aspect = static_cast<double>(frame.height) / frame.width;
  const int height = std::max(1, static_cast<int>(std::lround(kContactThumbWidthPx * aspect)));
  if (height <= kContactThumbMaxHeightPx) return {kContactThumbWidthPx, height};
  return {std::max(1, static_cast<int>(std::lround(kContactThumbMaxHeightPx / aspect))), kContactThumbMaxHeightPx};
}

int RowHeight(const ContactRow& row) {
  int tallest = 0;
  for (const ContactCell& cell : row.cells) tallest = std::max(tallest, ThumbOf(cell.frame).height);
  return kTitleHeightPx + tallest + kCaptionHeightPx + kGapPx;
}

}  // namespace

Image ContactThumbnail(const Image& frame) {
  const ThumbSize size = ThumbOf(frame);
  return BoxScale(frame, size.width, size.height);
}

int ContactSheetHeight(const std::vector<ContactRow>& rows) {
  int height = kMarginPx;
  for (const ContactRow& row : rows) height += RowHeight(row);
  return height + kMarginPx - kGapPx;
}

std::vector<std::vector<ContactRow>> ContactPages(std::vector<ContactRow> rows) {
  std::vector<std::vector<ContactRow>> pages(1);
  int height = 2 * kMarginPx - kGapPx;
  for (ContactRow& row : rows) {
    const int h = RowHeight(row);
    if (!pages.back().empty() && height + h > kContactSheetMaxHeightPx) {
      pages.emplace_back();
      height = 2 * kMarginPx - kGapPx;
    }
    height += h;
    pages.back().push_back(std::move(row));
  }
  return pages;
}

std::string ContactSheetName(int page) {
  return page == 0 ? "contact_sheet.png" : "contact_sheet_" + std::to_string(page + 1) + ".png";
}

Image MakeContactSheet(const std::vector<ContactRow>& rows) {
  std::size_t columns = 1;
  for (const ContactRow& row : rows) {
    UNFURL_CHECK(row.cells.size() <= static_cast<std::size_t>(kContactColumns));
    columns = std::max(columns, row.cells.size());
  }
  const int height = ContactSheetHeight(rows);
  const int width = 2 * kMarginPx + static_cast<int>(columns) * kContactThumbWidthPx + static_cast<int>(columns - 1) * kGapPx;
  std::unique_ptr<cairo_surface_t, SurfaceDeleter> surface(cairo_image_surface_create(CAIRO_FORMAT_RGB24, width, height));
  // a surface Cairo could not make (too large, no memory) has no pixels to write into
  CheckCairoSurface(surface.get(), "contact sheet", width, height);
  std::unique_ptr<cairo_t, ContextDeleter> context(cairo_create(surface.get()));
  cairo_t* cr = context.get();
  CheckCairoContext(cr, "contact sheet");
  cairo_set_source_rgb(cr, 1, 1, 1);
  cairo_paint(cr);
  int y = kMarginPx;
  for (const ContactRow& row : rows) {
    SetFont(cr, kTitleFontPx, true);
    cairo_set_source_rgb(cr, 0.1, 0.1, 0.1);
    cairo_move_to(cr, kMarginPx, y + kTitleHeightPx - 8);
    cairo_show_text(cr, row.title.c_str());
    const int top = y + kTitleHeightPx;
    int tallest = 0;
    for (std::size_t c = 0; c < row.cells.size(); ++c) {
      const ContactCell& cell = row.cells[c];
      const int x = kMarginPx + static_cast<int>(c) * (kContactThumbWidthPx + kGapPx);
      const ThumbSize size = ThumbOf(cell.frame);
      const int w = size.width, h = size.height;
      tallest = std::max(tallest, h);
      const Image thumb = BoxScale(cell.frame, w, h);
      // the thumbnail, opaque over white (a frame's alpha is 255)
      cairo_surface_flush(surface.get());
      unsigned char* data = cairo_image_surface_get_data(surface.get());
      const int stride = cairo_image_surface_get_stride(surface.get());
      for (int j = 0; j < h; ++j) {
        auto* out_row = reinterpret_cast<std::uint32_t*>(data + static_cast<std::ptrdiff_t>(top + j) * stride);
        for (int i = 0; i < w; ++i) {
          const std::uint8_t* p = thumb.Pixel(i, j);
          const auto blend = [&](int k) { return static_cast<std::uint32_t>((p[k] * p[3] + 255 * (255 - p[3]) + 127) / 255); };
          out_row[x + i] = 0xff000000u | (blend(0) << 16) | (blend(1) << 8) | blend(2);
        }
      }
      cairo_surface_mark_dirty(surface.get());
      cairo_set_source_rgb(cr, 0.75, 0.75, 0.75);
      cairo_set_line_width(cr, 1);
      cairo_rectangle(cr, x - 0.5, top - 0.5, w + 1, h + 1);
      cairo_stroke(cr);
      SetFont(cr, kCaptionFontPx, false);
      cairo_set_source_rgb(cr, 0.25, 0.25, 0.25);
      cairo_move_to(cr, x, top + h + kCaptionHeightPx - 5);
      cairo_show_text(cr, cell.caption.c_str());
    }
    y = top + tallest + kCaptionHeightPx + kGapPx;
  }
  cairo_surface_flush(surface.get());
  if (cairo_status(cr) != CAIRO_STATUS_SUCCESS) {
    throw SystemError("contact sheet", std::string("cairo: ") + cairo_status_to_string(cairo_status(cr)));
  }
  Image sheet(width, height);
  const unsigned char* data = cairo_image_surface_get_data(surface.get());
  const int stride = cairo_image_surface_get_stride(surface.get());
  for (int j = 0; j < height; ++j) {
    const auto* in_row = reinterpret_cast<const std::uint32_t*>(data + static_cast<std::ptrdiff_t>(j) * stride);
    for (int i = 0; i < width; ++i) {
      std::uint8_t* q = sheet.Pixel(i, j);
      q[0] = static_cast<std::uint8_t>(in_row[i] >> 16);
      q[1] = static_cast<std::uint8_t>(in_row[i] >> 8);
      q[2] = static_cast<std::uint8_t>(in_row[i]);
      q[3] = 255;
    }
  }
  return sheet;
}

}  // namespace unfurl
