// UNFURL_CHECK: a failed internal check is an InternalError, "internal error: FILE:LINE: CONDITION".
#include <gtest/gtest.h>

#include <string>

#include "core/error.h"

namespace unfurl {
namespace {

constexpr int kCheckLine = __LINE__ + 3;  // the UNFURL_CHECK in CheckedHalf

int CheckedHalf(int even) {
  UNFURL_CHECK(even % 2 == 0);
  return even / 2;
}

TEST(CheckTest, HoldingConditionPassesThrough) { EXPECT_EQ(CheckedHalf(8), 4); }

TEST(CheckTest, FailedConditionNamesFileLineAndCondition) {
  try {
    CheckedHalf(3);
    FAIL() << "no InternalError";
  } catch (const InternalError& e) {
    const std::string what = e.what();
    EXPECT_EQ(what.rfind("internal error: ", 0), 0u) << what;
    EXPECT_NE(what.find("check_test.cpp:" + std::to_string(kCheckLine) + ": even % 2 == 0"), std::string::npos) << what;
  }
}

TEST(CheckTest, PathIsCutToSrc) {
  EXPECT_STREQ(InternalError("/work/unfurl/src/render/renderer.cpp", 12, "a < b").what(),
               "internal error: render/renderer.cpp:12: a < b");
  EXPECT_STREQ(InternalError("../../src/core/mesh.h", 3, "ok").what(), "internal error: core/mesh.h:3: ok");
  EXPECT_STREQ(InternalError("elsewhere.cpp", 3, "ok").what(), "internal error: elsewhere.cpp:3: ok");
}

// not an InputError or SystemError: main() gives it exit 4, not 2 or 3
TEST(CheckTest, IsNeitherInputNorSystemError) {
  try {
    UNFURL_CHECK(1 + 1 == 3);
    FAIL() << "nothing thrown";
  } catch (const InputError&) {
    FAIL() << "an InputError";
  } catch (const SystemError&) {
    FAIL() << "a SystemError";
  } catch (const InternalError&) {
    SUCCEED();
  }
}

}  // namespace
}  // namespace unfurl
