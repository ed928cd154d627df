// Comparing two pictures with tolerances that mean what OpenImageIO's idiff's mean (a pixel fails
// when a channel differs by more than `fail`; the comparison fails when too many pixels fail), or
// perceptually as pixelmatch does (YIQ distance, anti-aliased pixels ignored). docs/diff.md.
#pragma once

#include <limits>
#include <string>

#include "core/image.h"

namespace unfurl {

// How alpha takes part (docs/diff.md): with the colours premultiplied by it first and alpha as a
// fourth channel (the default: what a viewer shows, so a transparent pixel's colour does not count,
// and what idiff compares, since OpenImageIO premultiplies a PNG as it reads it), or every channel
// as stored.
enum class DiffAlpha { kPremultiplied, kChannel };

struct DiffOptions {
  double fail = 1.0 / 255.0;  // a pixel fails when any channel differs by more than this (0..1)
  double fail_percent = 0.0;  // the comparison fails when more than this % of pixels fail
  // any counted pixel with a channel difference above this fails the comparison, whatever the
  // share of failing pixels (idiff's -hardfail)
  double hard_fail = std::numeric_limits<double>::infinity();
  long long allow_failures = 0;  // up to this many failing pixels pass, whatever their share
  double warn = 1e-6;            // a pixel warns when a channel differs by more than this (0..1)
  double warn_percent = 0.0;     // the comparison warns when more than this % of pixels warn
  double hard_warn = std::numeric_limits<double>::infinity();
  // pixelmatch's test instead of `fail`: a pixel fails when its YIQ distance exceeds `threshold`
  // (0..1, of the largest possible, 35215), unless it is anti-aliased (and !include_aa)
  bool perceptual = false;
  double threshold = 0.1;
  bool include_aa = false;
  DiffAlpha alpha = DiffAlpha::kPremultiplied;
};

enum class DiffVerdict { kPass, kWarn, kFail };

struct DiffResult {
  bool same_size = true;
  long long pixels = 0;
  long long failing_pixels = 0;
  double failing_percent = 0.0;
  long long warning_pixels = 0;
  double warning_percent = 0.0;
  long long aa_pixels = 0;  // perceptual mode: pixels that differ but were taken for anti-aliasing
  double max_error = 0.0;   // largest channel difference, 0..1
  double mean_error = 0.0;  // mean over pixels of the largest channel difference, 0..1
  int worst_x = 0, worst_y = 0;
  DiffVerdict verdict = DiffVerdict::kFail;
  bool passed = false;  // verdict != kFail: warnings pass

  // "12 of 230400 pixels (0.0052%) differ by more than 0.0039; max 0.2510 at (311, 140), mean 0.0000"
  std::string Summary(double fail) const;
  // the same for the options' mode, with the warnings and anti-aliased pixels when there are any
  std::string Summary(const DiffOptions& options) const;
};

// Compares a and b (both 8-bit RGBA, non-premultiplied). Different sizes never pass. A pixel fails
// when its error is strictly greater than the threshold; the comparison fails when
// (failing > allow_failures and failing > fail_percent % of pixels) or max_error > hard_fail, and
// warns (passing) by the same rule with the warn options.
DiffResult CompareImages(const Image& a, const Image& b, const DiffOptions& options);

// The failing pixels in full red (perceptual mode: anti-aliased ones in yellow, warnings in
// orange) over a faded grey copy of a (a and b of the same size).
Image MakeDiffImage(const Image& a, const Image& b, const DiffOptions& options);

const char* VerdictName(DiffVerdict verdict);  // "pass", "warn", "fail"

}  // namespace unfurl
