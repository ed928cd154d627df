// The two kinds of failure unfurl reports, and where in an input file a value came from.
// Only main() catches them: InputError exits 2, SystemError exits 3 (docs/architecture.md).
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

}  // namespace unfurl
