// Per-pixel comparison and the picture of where two images differ.
#include "image/diff.h"

#include <algorithm>
#include <cstdio>
#include <cstdlib>

namespace unfurl {

namespace {

// largest channel difference of one pixel, in 0..255
int PixelError(const std::uint8_t* a, const std::uint8_t* b) {
  int worst = 0;
  for (int c = 0; c < 4; ++c) worst = std::max(worst, std::abs(int{a[c]} - int{b[c]}));
  return worst;
}

}  // namespace

std::string DiffResult::Summary(double fail) const {
  if (!same_size) return "images differ in size";
  char buffer[256];
  std::snprintf(buffer, sizeof(buffer),
                "%lld of %lld pixels (%.4f%%) differ by more than %.4f; max %.4f at (%d, %d), "
                "mean %.6f",
                failing_pixels, pixels, failing_percent, fail, max_error, worst_x, worst_y,
                mean_error);
  return buffer;
}

DiffResult CompareImages(const Image& a, const Image& b, const DiffOptions& options) {
  DiffResult result;
  if (a.width != b.width || a.height != b.height) {
    result.same_size = false;
    return result;
  }
  const int threshold = static_cast<int>(options.fail * 255.0 + 1e-9);
  int worst = -1;
  double sum = 0;
  for (int y = 0; y < a.height; ++y) {
    for (int x = 0; x < a.width; ++x) {
      const int error = PixelError(a.Pixel(x, y), b.Pixel(x, y));
      sum += error;
      if (error > threshold) ++result.failing_pixels;
      if (error > worst) {
        worst = error;
        result.worst_x = x;
        result.worst_y = y;
      }
    }
  }
  result.pixels = static_cast<long long>(a.width) * a.height;
  result.max_error = std::max(worst, 0) / 255.0;
  result.mean_error = result.pixels > 0 ? sum / 255.0 / static_cast<double>(result.pixels) : 0.0;
  result.failing_percent =
      result.pixels > 0 ? 100.0 * static_cast<double>(result.failing_pixels) / result.pixels : 0.0;
  result.passed = result.failing_percent <= options.fail_percent;
  return result;
}

Image MakeDiffImage(const Image& a, const Image& b, const DiffOptions& options) {
  Image out(a.width, a.height);
  const int threshold = static_cast<int>(options.fail * 255.0 + 1e-9);
  for (int y = 0; y < a.height; ++y) {
    for (int x = 0; x < a.width; ++x) {
      const std::uint8_t* pa = a.Pixel(x, y);
      std::uint8_t* po = out.Pixel(x, y);
      if (PixelError(pa, b.Pixel(x, y)) > threshold) {
        po[0] = 255, po[1] = 0, po[2] = 0;
      } else {
        // a faded luminance copy of a, so the red stands out and the shape stays readable
        const int luma = (pa[0] * 54 + pa[1] * 183 + pa[2] * 19) >> 8;
        const std::uint8_t faded = static_cast<std::uint8_t>(160 + luma * 95 / 255);
        po[0] = po[1] = po[2] = faded;
      }
      po[3] = 255;
    }
  }
  return out;
}

}  // namespace unfurl
