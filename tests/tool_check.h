// Tests that need a program (ffmpeg, ffprobe, idiff, parallel) or a facility (libEGL, /dev/full) the
// machine may lack: skipped where it is missing, but a FAILURE when the environment variable CI is
// set, so that a CI machine without it cannot pass by skipping (tools/setup-debian.sh installs all).
#pragma once

#include <gtest/gtest.h>

#include <cstdlib>
#include <cstring>
#include <string>

namespace unfurl::testing {

// whether `program` is on PATH and answers `version_flag` with exit 0 (stdin closed, so that a
// program that reads stdin cannot wait)
inline bool Have(const std::string& program, const std::string& version_flag = "-version") {
  return std::system((program + " " + version_flag + " </dev/null >/dev/null 2>&1").c_str()) == 0;
}

// whether this is a CI run: CI set to anything but "", "0" or "false" (GitHub and GitLab set
// CI=true, and so does .ci/run's caller)
inline bool InCi() {
  const char* ci = std::getenv("CI");
  return ci != nullptr && *ci != '\0' && std::strcmp(ci, "0") != 0 && std::strcmp(ci, "false") != 0;
}

// the message for a test that cannot run: `what` is missing ("idiff is not installed"), `remedy`
// says how to get it (UNFURL_DEBIAN("openimageio-tools"))
inline std::string MissingMessage(const std::string& what, const std::string& remedy, bool ci) {
  return ci ? what + ", and CI is set, so this test fails instead of skipping (" + remedy + ")"
            : what + " (" + remedy + "; skipped here, a failure where CI is set)";
}

}  // namespace unfurl::testing

// The remedy for a missing Debian package (names: a string literal, "ffmpeg" or "a b c").
#define UNFURL_DEBIAN(names) "Debian: apt-get install " names ", as tools/setup-debian.sh does"

// Ends the test: a skip saying `what` is missing and `remedy`, or a failure when CI is set.
#define UNFURL_MISSING(what, remedy)                                          \
  do {                                                                        \
    if (::unfurl::testing::InCi()) {                                          \
      GTEST_FAIL() << ::unfurl::testing::MissingMessage(what, remedy, true);  \
    } else {                                                                  \
      GTEST_SKIP() << ::unfurl::testing::MissingMessage(what, remedy, false); \
    }                                                                         \
  } while (false)

// Ends the test as UNFURL_MISSING unless `present` holds.
#define UNFURL_REQUIRE(present, what, remedy)     \
  do {                                            \
    if (!(present)) UNFURL_MISSING(what, remedy); \
  } while (false)

// Ends the test as UNFURL_MISSING unless `program` (a string literal) answers -version; `package`
// is the Debian package that holds it.
#define UNFURL_REQUIRE_TOOL(program, package) \
  UNFURL_REQUIRE(::unfurl::testing::Have(program), program " is not installed", UNFURL_DEBIAN(package))
