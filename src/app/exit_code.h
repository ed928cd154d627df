// How main() turns an error into its one-line message and exit code (DESIGN.md's exit codes):
// 2 bad input, 3 a failure of the machine, 4 a bug in unfurl.
#pragma once

#include <exception>
#include <string>

namespace unfurl {

struct ExitReport {
  int code = 0;
  std::string message;  // the whole line for stderr, without its newline
};

// The exit code and message for `error`: InputError 2, SystemError and std::bad_alloc 3,
// InternalError (a failed UNFURL_CHECK) 4, any other exception 4 as "internal error: <what()>"
// (an exception no code of unfurl meant to throw is a bug). `error` must not be null.
ExitReport ReportFor(std::exception_ptr error);

}  // namespace unfurl
