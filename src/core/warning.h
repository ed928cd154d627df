// Warnings: input that unfurl can go on with but the user should hear about (a degenerate triangle
// dropped, an open mesh whose mass properties fall back to the scene's). One line each on stderr,
// "<file>:<line>: warning: <message>", the same shape as an error (core/error.h). Library code
// reports through Warn(); tests and tools may install a sink to collect them instead.
#pragma once

#include <functional>
#include <string>

#include "core/error.h"

namespace unfurl {

// "<loc>: warning: <message>" (or "warning: <message>" when loc names no file).
std::string FormatWarning(const SourceLoc& loc, const std::string& message);

// Reports one warning to the current sink (stderr unless one is installed).
void Warn(const SourceLoc& loc, const std::string& message);

// Replaces the sink for the lifetime of the object and restores the previous one after. The sink
// gets the whole formatted line, without a newline. Not thread-safe: install it before work starts.
class ScopedWarningSink {
 public:
  explicit ScopedWarningSink(std::function<void(const std::string&)> sink);
  ~ScopedWarningSink();
  ScopedWarningSink(const ScopedWarningSink&) = delete;
  ScopedWarningSink& operator=(const ScopedWarningSink&) = delete;

 private:
  std::function<void(const std::string&)> previous_;
};

}  // namespace unfurl
