// The kinds of failure unfurl reports, and where in an input file a value came from.
// Only main() catches them: InputError exits 2, SystemError exits 3, InternalError (a failed
// UNFURL_CHECK, a bug in unfurl) exits 4 (DESIGN.md's exit codes).
#pragma once

#include <stdexcept>
#include <string>

namespace unfurl {

// A place in an input file, as pbrt-v4's FileLoc: 1-based line and column; 0 means "whole file".
struct SourceLoc {
  std::string file;
  int line = 0;
  int column = 0;

  // "file", "file:12" or "file:12:5".
  std::string ToString() const;
};

// Bad input: arguments, scene, mesh, a linkage that cannot close, an unwritable folder.
// what() is the whole one-line message: "scenes/six_bar.toml:12:5: error: <message>".
class InputError : public std::runtime_error {
 public:
  InputError(const SourceLoc& loc, const std::string& message);
  // for errors with no file at all (a command-line argument)
  explicit InputError(const std::string& message);

  const SourceLoc& loc() const { return loc_; }
  const std::string& message() const { return message_; }

 private:
  SourceLoc loc_;
  std::string message_;
};

// A failure of the machine: no GL context, a disk that fills, memory exhausted.
// what() is "<subject>: error: <message>" where subject names the file or resource.
class SystemError : public std::runtime_error {
 public:
  SystemError(const std::string& subject, const std::string& message);
};

// A bug in unfurl: a condition no input can break did not hold. what() is
// "internal error: FILE:LINE: CONDITION" (DESIGN.md); thrown by UNFURL_CHECK, never for input.
class InternalError : public std::logic_error {
 public:
  InternalError(const char* file, int line, const std::string& condition);
};

}  // namespace unfurl

// Throws unfurl::InternalError naming this file, line and `condition` unless it holds. For bugs
// only (STYLE.md's CHECK): a value a user can give is an InputError with its scene line.
#define UNFURL_CHECK(condition) \
  do {                          \
    if (!(condition)) throw ::unfurl::InternalError(__FILE__, __LINE__, #condition); \
  } while (false)
