// The warning channel: format, sink, and restoring the previous sink.
#include "core/warning.h"

#include <gtest/gtest.h>

#include <string>
#include <vector>

namespace unfurl {
namespace {

TEST(WarningTest, FormatsLikeAnError) {
  EXPECT_EQ(FormatWarning(SourceLoc{"scenes/a.toml", 7, 0}, "open mesh"),
            "scenes/a.toml:7: warning: open mesh");
  EXPECT_EQ(FormatWarning(SourceLoc{}, "no file"), "warning: no file");
}

TEST(WarningTest, SinkCollectsAndIsRestored) {
  std::vector<std::string> outer, inner;
  {
    ScopedWarningSink a([&](const std::string& s) { outer.push_back(s); });
    Warn(SourceLoc{"f", 1, 0}, "one");
    {
      ScopedWarningSink b([&](const std::string& s) { inner.push_back(s); });
      Warn(SourceLoc{"f", 2, 0}, "two");
    }
    Warn(SourceLoc{"f", 3, 0}, "three");
  }
  ASSERT_EQ(outer.size(), 2u);
  EXPECT_EQ(outer[0], "f:1: warning: one");
  EXPECT_EQ(outer[1], "f:3: warning: three");
  ASSERT_EQ(inner.size(), 1u);
  EXPECT_EQ(inner[0], "f:2: warning: two");
}

}  // namespace
}  // namespace unfurl
