// Per-pixel comparison (idiff's thresholds, or pixelmatch's perceptual test) and the picture of
// where two images differ.
#include "image/diff.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>

namespace unfurl {

namespace {

enum class PixelClass { kSame, kWarn, kFail, kAntiAliased };

// largest channel difference of one pixel, 0..1. Each difference is one exact integer divided once,
// so a difference of k levels equals the threshold k / 255 exactly and is not "more than" it.
double PixelError(const std::uint8_t* a, const std::uint8_t* b, DiffAlpha alpha) {
  if (alpha == DiffAlpha::kChannel) {
    int worst = 0;
    for (int c = 0; c < 4; ++c) worst = std::max(worst, std::abs(int{a[c]} - int{b[c]}));
    return worst / 255.0;
  }
  // premultiplied: colour times alpha, in 1/65025 steps, and alpha itself
  int worst = 0;
  for (int c = 0; c < 3; ++c) worst = std::max(worst, std::abs(int{a[c]} * a[3] - int{b[c]} * b[3]));
  return std::max(worst / 65025.0, std::abs(int{a[3]} - int{b[3]}) / 255.0);
}

// pixelmatch's YIQ conversion (Kotsarenko & Ramos, "Measuring perceived color difference using YIQ
// NTSC transmission color space in mobile applications", 2010), colours blended over white first
// where alpha < 255, as pixelmatch does
double Blend(double c, double a) { return 255.0 + (c - 255.0) * a; }
double RgbToY(double r, double g, double b) { return r * 0.29889531 + g * 0.58662247 + b * 0.11448223; }
double RgbToI(double r, double g, double b) { return r * 0.59597799 - g * 0.27417610 - b * 0.32180189; }
double RgbToQ(double r, double g, double b) { return r * 0.21147017 - g * 0.52261711 + b * 0.31114694; }

void Blended(const std::uint8_t* p, double* r, double* g, double* b) {
  *r = p[0], *g = p[1], *b = p[2];
  if (p[3] < 255) {
    const double a = p[3] / 255.0;
    *r = Blend(*r, a), *g = Blend(*g, a), *b = Blend(*b, a);
  }
}

// pixelmatch's colorDelta: the squared YIQ distance (0..35215), negative where p is lighter than q;
// with y_only, the signed brightness difference alone
double ColorDelta(const std::uint8_t* p, const std::uint8_t* q, bool y_only) {
  if (p[0] == q[0] && p[1] == q[1] && p[2] == q[2] && p[3] == q[3]) return 0.0;
  double r1, g1, b1, r2, g2, b2;
  Blended(p, &r1, &g1, &b1);
  Blended(q, &r2, &g2, &b2);
  const double y1 = RgbToY(r1, g1, b1), y2 = RgbToY(r2, g2, b2);
  const double y = y1 - y2;
  if (y_only) return y;
  const double i = RgbToI(r1, g1, b1) - RgbToI(r2, g2, b2);
  const double q_ = RgbToQ(r1, g1, b1) - RgbToQ(r2, g2, b2);
  const double delta = 0.5053 * y * y + 0.299 * i * i + 0.1957 * q_ * q_;
  return y1 > y2 ? -delta : delta;
}

bool SamePixel(const std::uint8_t* p, const std::uint8_t* q) {
  return p[0] == q[0] && p[1] == q[1] && p[2] == q[2] && p[3] == q[3];
}

// pixelmatch's hasManySiblings: more than two of the (up to 8) neighbours equal to (x, y), the
// image border counting as one
bool HasManySiblings(const Image& image, int x1, int y1) {
  const int x0 = std::max(x1 - 1, 0), y0 = std::max(y1 - 1, 0);
  const int x2 = std::min(x1 + 1, image.width - 1), y2 = std::min(y1 + 1, image.height - 1);
  int zeroes = (x1 == x0 || x1 == x2 || y1 == y0 || y1 == y2) ? 1 : 0;
  for (int x = x0; x <= x2; ++x) {
    for (int y = y0; y <= y2; ++y) {
      if (x == x1 && y == y1) continue;
      if (SamePixel(image.Pixel(x1, y1), image.Pixel(x, y))) ++zeroes;
      if (zeroes > 2) return true;
    }
  }
  return false;
}

// pixelmatch's antialiased(): (x1, y1) of `image` lies on an anti-aliased edge when at most two of
// its neighbours equal it, it has both a darker and a lighter neighbour, and the darkest or the
// lightest of them sits in a flat region (many equal siblings) in both images
bool AntiAliased(const Image& image, int x1, int y1, const Image& other) {
  const int x0 = std::max(x1 - 1, 0), y0 = std::max(y1 - 1, 0);
  const int x2 = std::min(x1 + 1, image.width - 1), y2 = std::min(y1 + 1, image.height - 1);
  int zeroes = (x1 == x0 || x1 == x2 || y1 == y0 || y1 == y2) ? 1 : 0;
  double min = 0, max = 0;
  int min_x = 0, min_y = 0, max_x = 0, max_y = 0;
  for (int x = x0; x <= x2; ++x) {
    for (int y = y0; y <= y2; ++y) {
      if (x == x1 && y == y1) continue;
      const double delta = ColorDelta(image.Pixel(x1, y1), image.Pixel(x, y), true);
      if (delta == 0) {
        if (++zeroes > 2) return false;
      } else if (delta < min) {
        min = delta, min_x = x, min_y = y;
      } else if (delta > max) {
        max = delta, max_x = x, max_y = y;
      }
    }
  }
  if (min == 0 || max == 0) return false;
  return (HasManySiblings(image, min_x, min_y) && HasManySiblings(other, min_x, min_y)) ||
         (HasManySiblings(image, max_x, max_y) && HasManySiblings(other, max_x, max_y));
}

PixelClass Classify(const Image& a, const Image& b, int x, int y, const DiffOptions& options, double error) {
  if (options.perceptual) {
    const double max_delta = 35215.0 * options.threshold * options.threshold;
    if (std::abs(ColorDelta(a.Pixel(x, y), b.Pixel(x, y), false)) > max_delta) {
      if (!options.include_aa && (AntiAliased(a, x, y, b) || AntiAliased(b, x, y, a))) {
        return PixelClass::kAntiAliased;
      }
      return PixelClass::kFail;
    }
  } else if (error > options.fail) {
    return PixelClass::kFail;
  }
  return error > options.warn ? PixelClass::kWarn : PixelClass::kSame;
}

std::string Fixed(const char* format, double value) {
  char buffer[64];
  std::snprintf(buffer, sizeof(buffer), format, value);
  return buffer;
}

}  // namespace

const char* VerdictName(DiffVerdict verdict) {
  switch (verdict) {
    case DiffVerdict::kPass: return "pass";
    case DiffVerdict::kWarn: return "warn";
    case DiffVerdict::kFail: return "fail";
  }
  return "fail";
}

std::string DiffResult::Summary(double fail) const {
  if (!same_size) return "images differ in size";
  char buffer[256];
  std::snprintf(buffer, sizeof(buffer),
                "%lld of %lld pixel%s (%.4f%%) differ by more than %.4f; max %.4f at (%d, %d), "
                "mean %.6f",
                failing_pixels, pixels, pixels == 1 ? "" : "s", failing_percent, fail, max_error, worst_x, worst_y,
                mean_error);
  return buffer;
}

std::string DiffResult::Summary(const DiffOptions& options) const {
  if (!same_size) return "images differ in size";
  if (!options.perceptual) {
    std::string text = Summary(options.fail);
    if (verdict == DiffVerdict::kWarn) {
      text += "; " + std::to_string(warning_pixels) + " (" + Fixed("%.4f", warning_percent) +
              "%) by more than the warning threshold " + Fixed("%.4g", options.warn);
    }
    return text;
  }
  char buffer[320];
  std::snprintf(buffer, sizeof(buffer),
                "%lld of %lld pixel%s (%.4f%%) differ perceptually (YIQ threshold %.3f), %lld "
                "anti-aliased ignored; max %.4f at (%d, %d), mean %.6f",
                failing_pixels, pixels, pixels == 1 ? "" : "s", failing_percent, options.threshold, aa_pixels, max_error,
                worst_x, worst_y, mean_error);
  return buffer;
}

DiffResult CompareImages(const Image& a, const Image& b, const DiffOptions& options) {
  DiffResult result;
  if (a.width != b.width || a.height != b.height) {
    result.same_size = false;
    return result;
  }
  double worst = -1, worst_counted = 0, sum = 0;
  for (int y = 0; y < a.height; ++y) {
    for (int x = 0; x < a.width; ++x) {
      const double error = PixelError(a.Pixel(x, y), b.Pixel(x, y), options.alpha);
      sum += error;
      const PixelClass c = Classify(a, b, x, y, options, error);
      if (c == PixelClass::kFail) ++result.failing_pixels;
      if (c == PixelClass::kAntiAliased) ++result.aa_pixels;
      if (error > options.warn) ++result.warning_pixels;
      if (c != PixelClass::kAntiAliased) worst_counted = std::max(worst_counted, error);
      if (error > worst) {
        worst = error;
        result.worst_x = x;
        result.worst_y = y;
      }
    }
  }
  result.pixels = static_cast<long long>(a.width) * a.height;
  result.max_error = std::max(worst, 0.0);
  const double n = static_cast<double>(result.pixels);
  result.mean_error = result.pixels > 0 ? sum / n : 0.0;
  result.failing_percent = result.pixels > 0 ? 100.0 * static_cast<double>(result.failing_pixels) / n : 0.0;
  result.warning_percent = result.pixels > 0 ? 100.0 * static_cast<double>(result.warning_pixels) / n : 0.0;
  // idiff's rule: too many failing pixels (beyond both allowances), or one beyond the hard limit
  const bool fail = (result.failing_pixels > options.allow_failures &&
                     static_cast<double>(result.failing_pixels) > options.fail_percent / 100.0 * n) ||
                    worst_counted > options.hard_fail;
  const bool warn = static_cast<double>(result.warning_pixels) > options.warn_percent / 100.0 * n ||
                    result.max_error > options.hard_warn;
  result.verdict = fail ? DiffVerdict::kFail : warn ? DiffVerdict::kWarn : DiffVerdict::kPass;
  result.passed = !fail;
  return result;
}

Image MakeDiffImage(const Image& a, const Image& b, const DiffOptions& options) {
  Image out(a.width, a.height);
  for (int y = 0; y < a.height; ++y) {
    for (int x = 0; x < a.width; ++x) {
      const std::uint8_t* pa = a.Pixel(x, y);
      std::uint8_t* po = out.Pixel(x, y);
      const double error = PixelError(pa, b.Pixel(x, y), options.alpha);
      switch (Classify(a, b, x, y, options, error)) {
        case PixelClass::kFail:
          po[0] = 255, po[1] = 0, po[2] = 0;
          break;
        case PixelClass::kAntiAliased:
          po[0] = 255, po[1] = 230, po[2] = 0;
          break;
        case PixelClass::kWarn:
          po[0] = 255, po[1] = 140, po[2] = 0;
          break;
        case PixelClass::kSame: {
          // a faded luminance copy of a, so the colours stand out and the shape stays readable
          const int luma = (pa[0] * 54 + pa[1] * 183 + pa[2] * 19) >> 8;
          const std::uint8_t faded = static_cast<std::uint8_t>(160 + luma * 95 / 255);
          po[0] = po[1] = po[2] = faded;
          break;
        }
      }
      po[3] = 255;
    }
  }
  return out;
}

}  // namespace unfurl
