// The progress bar and its plain-line twin.
#include "output/progress.h"

#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <exception>

#include "core/count_text.h"

namespace unfurl {

Progress::Progress(std::string what, int total, ProgressMode mode, std::FILE* stream, Clock clock)
    : what_(std::move(what)), total_(std::max(total, 0)), mode_(mode), stream_(stream), clock_(std::move(clock)) {
  if (!clock_) {
    clock_ = [] {
      return std::chrono::duration<double>(std::chrono::steady_clock::now().time_since_epoch()).count();
    };
  }
  if (mode_ == ProgressMode::kAuto) mode_ = ::isatty(::fileno(stream_)) ? ProgressMode::kTerminal : ProgressMode::kLines;
  start_s_ = clock_();
  // plain lines start once a run has lasted kLineEvery_s: a short run says only its closing line
  last_report_s_ = mode_ == ProgressMode::kLines ? start_s_ : -1e300;
}

Progress::~Progress() {
  if (std::uncaught_exceptions() > uncaught_) {
    // unwinding from an error: no closing line, only an end to a bar drawn in place, so that the
    // error's one line starts a line of its own
    if (mode_ == ProgressMode::kTerminal && done_ > 0 && !finished_) std::fputc('\n', stream_);
    return;
  }
  Finish();
}

std::string Progress::Duration(double seconds) {
  const long s = std::lround(std::max(seconds, 0.0));
  char text[32];
  if (s >= 3600) {
    std::snprintf(text, sizeof text, "%ld:%02ld:%02ld", s / 3600, s / 60 % 60, s % 60);
  } else {
    std::snprintf(text, sizeof text, "%ld:%02ld", s / 60, s % 60);
  }
  return text;
}

void Progress::FrameDone(bool skipped) {
  ++done_;
  if (skipped) ++skipped_;
  if (mode_ == ProgressMode::kQuiet || finished_) return;
  const double now = clock_();
  const double every = mode_ == ProgressMode::kTerminal ? kRedrawEvery_s : kLineEvery_s;
  if (now - last_report_s_ >= every || (mode_ == ProgressMode::kTerminal && done_ == total_)) {
    last_report_s_ = now;
    Report(false);
  }
}

void Progress::Finish() {
  if (finished_) return;
  finished_ = true;
  if (mode_ == ProgressMode::kQuiet) return;
  Report(true);
}

void Progress::Report(bool final) {
  const double elapsed = clock_() - start_s_;
  const int rendered = done_ - skipped_;
  const double rate = elapsed > 0 && rendered > 0 ? rendered / elapsed : 0.0;
  const int left = std::max(total_ - done_, 0);
  const int percent = total_ > 0 ? static_cast<int>(100.0 * done_ / total_) : 100;
  char rate_text[64];
  std::snprintf(rate_text, sizeof rate_text, "%.2f frames/s", rate);
  std::string skipped = skipped_ > 0 ? ", " + std::to_string(skipped_) + " already done" : "";
  std::string eta = rate > 0 && left > 0 ? ", " + Duration(left / rate) + " left" : "";
  if (mode_ == ProgressMode::kTerminal) {
    constexpr int kWidth = 28;
    const int filled = total_ > 0 ? done_ * kWidth / total_ : kWidth;
    std::string bar = std::string(static_cast<std::size_t>(filled), '#') + std::string(static_cast<std::size_t>(kWidth - filled), '.');
    // \r and erase-to-end: the line is rewritten in place; the final one ends it
    std::fprintf(stream_, "\r%s [%s] %d/%d %s, %s%s%s\033[K%s", what_.c_str(), bar.c_str(), done_, total_,
                 Noun(total_, "frame").c_str(), rate_text, skipped.c_str(), final ? "" : eta.c_str(), final ? "\n" : "");
  } else if (final) {
    std::fprintf(stream_, "%s: %d/%d %s in %s (%s%s)\n", what_.c_str(), done_, total_, Noun(total_, "frame").c_str(),
                 Duration(elapsed).c_str(), rate_text, skipped.c_str());
  } else {
    std::fprintf(stream_, "%s: %d/%d %s (%d %%), %s%s%s\n", what_.c_str(), done_, total_, Noun(total_, "frame").c_str(),
                 percent, rate_text, skipped.c_str(), eta.c_str());
  }
  std::fflush(stream_);
}

}  // namespace unfurl
