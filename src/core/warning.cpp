// The warning channel of core/warning.h.
#include "core/warning.h"

#include <cstdio>
#include <utility>

namespace unfurl {

namespace {
std::function<void(const std::string&)>& Sink() {
  static std::function<void(const std::string&)> sink;  // empty: stderr
  return sink;
}
}  // namespace

std::string FormatWarning(const SourceLoc& loc, const std::string& message) {
  if (loc.file.empty()) return "warning: " + message;
  return loc.ToString() + ": warning: " + message;
}

void Warn(const SourceLoc& loc, const std::string& message) {
  const std::string line = FormatWarning(loc, message);
  if (Sink()) {
    Sink()(line);
  } else {
    std::fprintf(stderr, "%s\n", line.c_str());
  }
}

ScopedWarningSink::ScopedWarningSink(std::function<void(const std::string&)> sink)
    : previous_(std::move(Sink())) {
  Sink() = std::move(sink);
}

ScopedWarningSink::~ScopedWarningSink() { Sink() = std::move(previous_); }

}  // namespace unfurl
