// Comparing two pictures with tolerances, in the spirit of OpenImageIO's idiff: a pixel fails when
// a channel differs by more than `fail`; the comparison fails when too many pixels fail.
#pragma once

#include <string>

#include "core/image.h"

namespace unfurl {

struct DiffOptions {
  double fail = 1.0 / 255.0;   // a pixel fails when any channel differs by more than this (0..1)
  double fail_percent = 0.0;   // the comparison fails when more than this % of pixels fail
};

struct DiffResult {
  bool same_size = true;
  long long pixels = 0;
  long long failing_pixels = 0;
  double failing_percent = 0.0;
  double max_error = 0.0;   // largest channel difference, 0..1
  double mean_error = 0.0;  // mean over pixels of the largest channel difference, 0..1
  int worst_x = 0, worst_y = 0;
  bool passed = false;

  // "12 of 230400 pixels (0.0052%) differ by more than 0.0039; max 0.2510 at (311, 140), mean 0.0000"
  std::string Summary(double fail) const;
};

// Compares a and b channel by channel (RGBA, alpha included). Different sizes never pass.
DiffResult CompareImages(const Image& a, const Image& b, const DiffOptions& options);

// The failing pixels in full red over a faded grey copy of a (a and b of the same size).
Image MakeDiffImage(const Image& a, const Image& b, const DiffOptions& options);

}  // namespace unfurl
