// What `unfurl diff` and `unfurl render --compare` share: the tolerance options, the comparison of
// a set of named image pairs, the self-contained HTML report and the JSON result (docs/diff.md).
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "app/cli.h"
#include "image/diff.h"

namespace unfurl {

// --fail, --fail-percent, --hard-fail, --allow-failures, --warn, --warn-percent, --hard-warn,
// --perceptual, --threshold, --include-aa, --alpha
std::vector<OptionSpec> DiffOptionSpecs();
// The options given, checked: thresholds in 0..1, percentages in 0..100, a whole number of
// failures; throws InputError naming the option and the text ("--fail: must be in 0..1, got -1").
DiffOptions ReadDiffOptions(const ParsedArgs& parsed);

// One entry of a comparison of two sets of images, named by its path relative to its set.
struct DiffEntry {
  enum class Kind {
    kCompared,      // both present and of one size
    kSizeMismatch,  // both present, sizes differ: a failure
    kMissing,       // in A (the reference) only: a failure
    kExtra,         // in B only: a failure
    kUnreadable,    // a file of the pair cannot be read as a PNG: bad input (note says why)
  };
  std::string name;
  Kind kind = Kind::kCompared;
  std::string path_a, path_b;  // the files, "" where absent (path_a: the reference matched)
  std::string note;            // "sizes 320x200 and 360x200", "alternates: x.png x_1.png"
  DiffResult result;
  // the PNGs for the report: both images and the diff picture, kept for failures and warnings
  std::vector<std::uint8_t> png_a, png_b, png_diff;

  bool failed() const { return kind != Kind::kCompared || result.verdict == DiffVerdict::kFail; }
  bool warned() const { return kind == Kind::kCompared && result.verdict == DiffVerdict::kWarn; }
  bool unreadable() const { return kind == Kind::kUnreadable; }
};

// Compares two decoded images into an entry (of the same size or not) and keeps the PNGs the
// report shows when the pair fails or warns.
DiffEntry CompareEntry(const std::string& name, const std::string& path_a, const Image& a,
                       const std::string& path_b, const Image& b, const DiffOptions& options);

// The one-line text of an entry: "FAIL figures/x.png: 12 of ... ", "MISSING x.png (in A only)",
// "ERROR x.png: b/x.png: not a PNG file".
std::string EntryLine(const DiffEntry& entry, const DiffOptions& options);

// Writes report_dir/index.html and the images it shows under report_dir/images/ (copies, so the
// folder is self-contained, the artefact a CI job uploads). images/ is emptied first, so it holds
// this run's pictures only. Every file is written atomically. `label_a` / `label_b` say what the
// sets are ("reference tests/golden/six_bar", "rendered out/six_bar/figures").
void WriteHtmlReport(const std::string& report_dir, const std::string& title, const std::string& label_a,
                     const std::string& label_b, const std::vector<DiffEntry>& entries, const DiffOptions& options);

// The machine-readable result: {"result": "pass"|"warn"|"fail"|"error", "options": {...}, "entries": [...]};
// "error" (and an entry's "status": "error") where an image could not be read.
std::string DiffJson(const std::vector<DiffEntry>& entries, const DiffOptions& options);

// The worst verdict of the entries (an unreadable one fails).
DiffVerdict OverallVerdict(const std::vector<DiffEntry>& entries);

// How many entries could not be read.
long long UnreadableCount(const std::vector<DiffEntry>& entries);

// &, <, >, " and ' as HTML entities.
std::string HtmlEscape(const std::string& text);

}  // namespace unfurl
