// The one-line formats of unfurl's error messages.
#include "core/error.h"

#include <gtest/gtest.h>

namespace unfurl {
namespace {

TEST(ErrorTest, InputErrorNamesFileLineAndColumn) {
  EXPECT_STREQ(InputError(SourceLoc{"scenes/a.toml", 12, 5}, "bad").what(),
               "scenes/a.toml:12:5: error: bad");
  EXPECT_STREQ(InputError(SourceLoc{"scenes/a.toml", 12, 0}, "bad").what(), "scenes/a.toml:12: error: bad");
  EXPECT_STREQ(InputError(SourceLoc{"scenes/a.toml", 0, 0}, "bad").what(), "scenes/a.toml: error: bad");
  EXPECT_STREQ(InputError("--size: bad").what(), "error: --size: bad");
}

TEST(ErrorTest, SystemErrorNamesItsSubject) {
  EXPECT_STREQ(SystemError("OSMesa", "no context").what(), "OSMesa: error: no context");
  EXPECT_STREQ(SystemError("", "out of memory").what(), "error: out of memory");
}

}  // namespace
}  // namespace unfurl
