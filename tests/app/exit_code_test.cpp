// main()'s mapping of errors to exit codes and lines (exit_code.h): 2 input, 3 machine, 4 a bug.
#include "app/exit_code.h"

#include <gtest/gtest.h>

#include <new>
#include <stdexcept>
#include <system_error>

#include "core/error.h"

namespace unfurl {
namespace {

template <typename E>
ExitReport Of(const E& e) {
  return ReportFor(std::make_exception_ptr(e));
}

TEST(ExitCodeTest, InputIsTwo) {
  const ExitReport r = Of(InputError(SourceLoc{"scenes/a.toml", 3, 1}, "bad"));
  EXPECT_EQ(r.code, 2);
  EXPECT_EQ(r.message, "scenes/a.toml:3:1: error: bad");
}

TEST(ExitCodeTest, MachineAndMemoryAreThree) {
  EXPECT_EQ(Of(SystemError("OpenGL", "no context")).code, 3);
  EXPECT_EQ(Of(SystemError("OpenGL", "no context")).message, "OpenGL: error: no context");
  const ExitReport r = Of(std::bad_alloc());
  EXPECT_EQ(r.code, 3);
  EXPECT_EQ(r.message, "error: out of memory");
}

// the system refusing (std::thread's EAGAIN, std::filesystem's EACCES) is the machine's failure
TEST(ExitCodeTest, SystemErrorFromTheLibraryIsThree) {
  const ExitReport r = Of(std::system_error(std::make_error_code(std::errc::resource_unavailable_try_again), "thread"));
  EXPECT_EQ(r.code, 3);
  EXPECT_EQ(r.message.rfind("error: thread: ", 0), 0u) << r.message;
}

TEST(ExitCodeTest, FailedCheckIsFour) {
  const ExitReport r = Of(InternalError("/x/src/app/commands.cpp", 7, "rows.size() > 0"));
  EXPECT_EQ(r.code, 4);
  EXPECT_EQ(r.message, "internal error: app/commands.cpp:7: rows.size() > 0");
}

// an exception no code of unfurl throws on purpose (a library's, std::out_of_range) is a bug
TEST(ExitCodeTest, OtherExceptionIsFour) {
  const ExitReport r = Of(std::out_of_range("vector::_M_range_check"));
  EXPECT_EQ(r.code, 4);
  EXPECT_EQ(r.message, "internal error: vector::_M_range_check");
  EXPECT_EQ(ReportFor(std::make_exception_ptr(42)).code, 4);
}

}  // namespace
}  // namespace unfurl
