// Progress of a long render on stderr: a bar redrawn in place on a terminal, one plain line every
// few seconds otherwise (CI logs), nothing when quiet. Rates and time left are from frames done
// so far in this run; the clock can be injected for tests.
#pragma once

#include <cstdio>
#include <exception>
#include <functional>
#include <string>

namespace unfurl {

enum class ProgressMode { kAuto, kTerminal, kLines, kQuiet };

class Progress {
 public:
  using Clock = std::function<double()>;  // seconds, monotonic

  // `what` leads each line ("out/six_bar"), `total` frames are expected. kAuto is kTerminal when
  // `stream` is a terminal, else kLines. The default clock is std::chrono::steady_clock.
  Progress(std::string what, int total, ProgressMode mode, std::FILE* stream = stderr, Clock clock = {});
  ~Progress();
  Progress(const Progress&) = delete;
  Progress& operator=(const Progress&) = delete;

  // one more frame done (skipped ones, as --resume finds them, count too but not in the rate)
  void FrameDone(bool skipped = false);
  // the closing line: frames, time and rate; called once, also by the destructor unless it runs
  // while an exception unwinds (a failed run ends with its error, not a summary)
  void Finish();

  // "1:05" style for seconds left
  static std::string Duration(double seconds);

  // seconds between two plain lines
  static constexpr double kLineEvery_s = 5.0;
  // seconds between two redraws of the bar
  static constexpr double kRedrawEvery_s = 0.1;

 private:
  void Report(bool final);

  std::string what_;
  int total_;
  ProgressMode mode_;
  std::FILE* stream_;
  Clock clock_;
  double start_s_ = 0;
  double last_report_s_ = -1e300;
  int done_ = 0;
  int skipped_ = 0;
  bool finished_ = false;
  int uncaught_ = std::uncaught_exceptions();  // the destructor tells unwinding from a normal end
};

}  // namespace unfurl
