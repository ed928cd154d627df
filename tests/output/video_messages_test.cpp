// EncodeVideo's refusals of a malformed job, before ffmpeg is looked for: InputError, the exact text.
#include <gtest/gtest.h>

#include <cmath>

#include "core/error.h"
#include "output/video.h"

namespace unfurl {
namespace {

std::string ErrorOf(const VideoJob& job) {
  try {
    // no ffmpeg is named: a malformed job is refused before the program is needed
    EncodeVideo("", job, UNFURL_BINARY_DIR);
  } catch (const InputError& e) {
    return e.what();
  } catch (const SystemError& e) {
    return std::string("SystemError: ") + e.what();
  }
  return "";
}

TEST(VideoMessagesTest, AJobWithNoFramesOrNoRateIsRefused) {
  VideoJob job;
  job.frame_pattern = "frames/iso_%05d.png";
  job.frame_count = 0;
  EXPECT_EQ(ErrorOf(job), "error: video: no frames to encode");
  job.frame_count = 24;
  for (const double fps : {0.0, -24.0, std::nan("")}) {
    job.fps = fps;
    EXPECT_EQ(ErrorOf(job), "error: video: fps must be positive") << fps;
  }
  // a well-formed job goes on to look for the program
  job.fps = 24.0;
  EXPECT_EQ(ErrorOf(job), "SystemError: ffmpeg: error: not installed (Debian: ffmpeg)");
}

}  // namespace
}  // namespace unfurl
