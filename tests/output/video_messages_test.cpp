// EncodeVideo's refusals of a malformed job (InputError) and a program that writes no video
// (SystemError): the exact text.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <vector>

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

TEST(VideoMessagesTest, AProgramThatExitsZeroAndWritesNothingIsAMachineFailure) {
  // an "ffmpeg" that succeeds without writing the video (a wrapper, a broken build): SystemError,
  // with its last line of stderr when it said something, and no temporary file left behind
  const std::filesystem::path dir = std::filesystem::path(UNFURL_BINARY_DIR) / "test_scratch" / "video_messages";
  std::filesystem::remove_all(dir);
  std::filesystem::create_directories(dir);
  const std::filesystem::path fake = dir / "fake_ffmpeg";
  std::ofstream(fake) << "#!/bin/sh\necho 'Output file is empty, nothing was encoded' >&2\nexit 0\n";
  std::filesystem::permissions(fake, std::filesystem::perms::owner_all);
  VideoJob job;
  job.frame_pattern = (dir / "iso_%05d.png").string();
  job.frame_count = 3;
  auto error_of = [&](const std::string& program) {
    try {
      EncodeVideo(program, job, dir.string());
    } catch (const SystemError& e) {
      return std::string(e.what());
    }
    return std::string();
  };
  EXPECT_EQ(error_of("/bin/true"), "ffmpeg: error: wrote no video");
  EXPECT_EQ(error_of(fake.string()), "ffmpeg: error: wrote no video: Output file is empty, nothing was encoded");
  std::vector<std::string> left;
  for (const auto& entry : std::filesystem::directory_iterator(dir)) left.push_back(entry.path().filename().string());
  EXPECT_EQ(left, std::vector<std::string>{"fake_ffmpeg"});
}

}  // namespace
}  // namespace unfurl
