// Formatting of unfurl's error messages.
#include "core/error.h"

namespace unfurl {

std::string SourceLoc::ToString() const {
  std::string s = file;
  if (line > 0) {
    s += ":" + std::to_string(line);
    if (column > 0) s += ":" + std::to_string(column);
  }
  return s;
}

namespace {
std::string Format(const SourceLoc& loc, const std::string& message) {
  if (loc.file.empty()) return "error: " + message;
  return loc.ToString() + ": error: " + message;
}
}  // namespace

InputError::InputError(const SourceLoc& loc, const std::string& message)
    : std::runtime_error(Format(loc, message)), loc_(loc), message_(message) {}

InputError::InputError(const std::string& message)
    : std::runtime_error("error: " + message), message_(message) {}

SystemError::SystemError(const std::string& subject, const std::string& message)
    : std::runtime_error(subject.empty() ? "error: " + message
                                         : subject + ": error: " + message) {}

namespace {
// the path from src/ on ("render/renderer.cpp"), so the message does not depend on the build folder
std::string SourcePath(const char* file) {
  const std::string path = file;
  const std::size_t at = path.rfind("/src/");
  return at == std::string::npos ? path : path.substr(at + 5);
}
}  // namespace

InternalError::InternalError(const char* file, int line, const std::string& condition)
    : std::logic_error("internal error: " + SourcePath(file) + ":" + std::to_string(line) + ": " + condition) {}

}  // namespace unfurl
