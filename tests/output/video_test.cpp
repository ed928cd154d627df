#include "output/video.h"

#include <gtest/gtest.h>
#include <unistd.h>

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <string>

#include "core/error.h"
#include "image/png.h"
#include "tool_check.h"

namespace unfurl {
namespace {

namespace fs = std::filesystem;

fs::path Scratch(const std::string& name) {
  const fs::path dir = fs::path(UNFURL_BINARY_DIR) / "test_scratch" / ("video_" + name);
  fs::remove_all(dir);
  fs::create_directories(dir);
  return dir;
}

// `count` frames of an odd size, a bar moving right, as f_00000.png ...
std::string WriteFrames(const fs::path& dir, int count, int w = 33, int h = 21) {
  for (int i = 0; i < count; ++i) {
    Image image(w, h);
    for (int y = 0; y < h; ++y) {
      for (int x = 0; x < w; ++x) {
        std::uint8_t* p = &image.rgba[(static_cast<std::size_t>(y) * w + x) * 4];
        const bool bar = x / 4 == i;
        p[0] = bar ? 230 : 20;
        p[1] = static_cast<std::uint8_t>(8 * y);
        p[2] = bar ? 40 : 200;
        p[3] = 255;
      }
    }
    char name[32];
    std::snprintf(name, sizeof name, "f_%05d.png", i);
    const std::vector<std::uint8_t> png = EncodePng(image);
    std::ofstream(dir / name, std::ios::binary).write(reinterpret_cast<const char*>(png.data()), png.size());
  }
  return (dir / "f_%05d.png").string();
}

std::string Capture(const std::string& command) {
  std::string out;
  FILE* pipe = ::popen(command.c_str(), "r");
  if (pipe == nullptr) return out;
  char buffer[256];
  while (std::fgets(buffer, sizeof buffer, pipe) != nullptr) out += buffer;
  ::pclose(pipe);
  return out;
}

// no temporary file of ours is left in `dir`
void ExpectNoTemporaries(const fs::path& dir) {
  for (const auto& entry : fs::directory_iterator(dir)) {
    EXPECT_EQ(entry.path().filename().string().rfind(".video-", 0), std::string::npos) << entry.path();
  }
}

TEST(VideoTest, ArgumentsAskForH264Yuv420pAtEvenSizes) {
  VideoJob job;
  job.frame_pattern = "frames/iso_%05d.png";
  job.frame_count = 24;
  job.fps = 12.5;
  const std::vector<std::string> args = FfmpegArguments(job, "out.mp4");
  const std::string joined = [&] {
    std::string s;
    for (const std::string& a : args) s += a + " ";
    return s;
  }();
  EXPECT_NE(joined.find("-framerate 12.5 "), std::string::npos) << joined;
  EXPECT_NE(joined.find("-i frames/iso_%05d.png -frames:v 24 "), std::string::npos) << joined;
  EXPECT_NE(joined.find("-c:v libx264 "), std::string::npos) << joined;
  EXPECT_NE(joined.find("-pix_fmt yuv420p "), std::string::npos) << joined;
  EXPECT_NE(joined.find("scale=trunc(iw/2)*2:trunc(ih/2)*2"), std::string::npos) << joined;
  EXPECT_EQ(args.back(), "out.mp4");
  job.format = VideoFormat::kGif;
  const std::vector<std::string> gif = FfmpegArguments(job, "out.gif");
  EXPECT_NE(std::find(gif.begin(), gif.end(), "gif"), gif.end());
}

TEST(VideoTest, BadFormatAndJobAreInputErrors) {
  EXPECT_EQ(ParseVideoFormat("--video", "gif"), VideoFormat::kGif);
  EXPECT_EQ(ParseVideoFormat("--video", "none"), std::nullopt);
  try {
    ParseVideoFormat("--video", "avi");
    FAIL();
  } catch (const InputError& e) {
    EXPECT_STREQ(e.what(), "error: --video: expected mp4, gif or none, got 'avi'");
  }
  VideoJob job;
  job.frame_pattern = "x_%05d.png";
  EXPECT_THROW(EncodeVideo("ffmpeg", job, "/tmp"), InputError);  // no frames
}

TEST(VideoTest, Mp4IsH264Yuv420pWithEveryFrameAndTheSameBytesTwice) {
  const std::string ffmpeg = FindFfmpeg();
  UNFURL_REQUIRE(!ffmpeg.empty(), "ffmpeg is not installed", UNFURL_DEBIAN("ffmpeg"));
  const fs::path dir = Scratch("mp4");
  VideoJob job;
  job.frame_pattern = WriteFrames(dir, 7);
  job.frame_count = 7;
  job.fps = 10;
  const std::vector<std::uint8_t> a = EncodeVideo(ffmpeg, job, dir.string());
  const std::vector<std::uint8_t> b = EncodeVideo(ffmpeg, job, dir.string());
  ASSERT_GT(a.size(), 100u);
  EXPECT_EQ(a, b);
  ExpectNoTemporaries(dir);
  UNFURL_REQUIRE_TOOL("ffprobe", "ffmpeg");
  const fs::path file = dir / "v.mp4";
  std::ofstream(file, std::ios::binary).write(reinterpret_cast<const char*>(a.data()), a.size());
  const std::string probe = Capture("ffprobe -v error -count_frames -select_streams v:0 -show_entries "
                                "stream=codec_name,pix_fmt,width,height,nb_read_frames -of csv=p=0 '" +
                                file.string() + "'");
  // 33x21 rounded down to even
  EXPECT_EQ(probe, "h264,32,20,yuv420p,7\n");
}

TEST(VideoTest, GifHasItsFrames) {
  const std::string ffmpeg = FindFfmpeg();
  UNFURL_REQUIRE(!ffmpeg.empty(), "ffmpeg is not installed", UNFURL_DEBIAN("ffmpeg"));
  const fs::path dir = Scratch("gif");
  VideoJob job;
  job.frame_pattern = WriteFrames(dir, 5);
  job.frame_count = 5;
  job.format = VideoFormat::kGif;
  const std::vector<std::uint8_t> gif = EncodeVideo(ffmpeg, job, dir.string());
  ASSERT_GT(gif.size(), 6u);
  EXPECT_EQ(std::string(gif.begin(), gif.begin() + 6), "GIF89a");
  UNFURL_REQUIRE_TOOL("ffprobe", "ffmpeg");
  const fs::path file = dir / "v.gif";
  std::ofstream(file, std::ios::binary).write(reinterpret_cast<const char*>(gif.data()), gif.size());
  EXPECT_EQ(Capture("ffprobe -v error -count_frames -show_entries stream=codec_name,nb_read_frames -of csv=p=0 '" +
                file.string() + "'"),
            "gif,5\n");
}

TEST(VideoTest, FfmpegFailingIsReportedWithItsMessageAndLeavesNothing) {
  const std::string ffmpeg = FindFfmpeg();
  UNFURL_REQUIRE(!ffmpeg.empty(), "ffmpeg is not installed", UNFURL_DEBIAN("ffmpeg"));
  const fs::path dir = Scratch("fail");
  VideoJob job;
  job.frame_pattern = WriteFrames(dir, 3);
  job.frame_count = 3;
  // a corrupt second frame: ffmpeg stops with its own error
  std::ofstream(dir / "f_00001.png", std::ios::binary) << "not a png at all";
  try {
    EncodeVideo(ffmpeg, job, dir.string());
    FAIL() << "a corrupt frame was encoded";
  } catch (const SystemError& e) {
    const std::string what = e.what();
    EXPECT_EQ(what.rfind("ffmpeg: error: ", 0), 0u) << what;
    EXPECT_NE(what.find("(exit "), std::string::npos) << what;
    EXPECT_EQ(what.find('\n'), std::string::npos) << what;
  }
  ExpectNoTemporaries(dir);
}

TEST(VideoTest, MissingOrFailingProgramIsASystemError) {
  const fs::path dir = Scratch("missing");
  VideoJob job;
  job.frame_pattern = WriteFrames(dir, 2);
  job.frame_count = 2;
  try {
    EncodeVideo((dir / "no-such-ffmpeg").string(), job, dir.string());
    FAIL();
  } catch (const SystemError& e) {
    EXPECT_NE(std::string(e.what()).find("ffmpeg: error: cannot run "), std::string::npos) << e.what();
  }
  try {
    EncodeVideo("/bin/false", job, dir.string());
    FAIL();
  } catch (const SystemError& e) {
    EXPECT_STREQ(e.what(), "ffmpeg: error: failed (exit 1)");
  }
  ExpectNoTemporaries(dir);
}

TEST(VideoTest, EnvironmentChoosesTheProgram) {
  ::setenv("UNFURL_FFMPEG", "/opt/x/ffmpeg", 1);
  EXPECT_EQ(FindFfmpeg(), "/opt/x/ffmpeg");
  ::unsetenv("UNFURL_FFMPEG");
  ::setenv("PATH", "/nonexistent", 1);
  EXPECT_EQ(FindFfmpeg(), "");
}

// a symbolic link planted at ffmpeg's temporary name is refused, and what it points to is left
// as it was (ffmpeg's -y would have written through it)
TEST(VideoTest, ALinkAtTheTemporaryNameIsRefusedAndItsTargetKept) {
  const std::string ffmpeg = FindFfmpeg();
  UNFURL_REQUIRE(!ffmpeg.empty(), "ffmpeg is not installed", UNFURL_DEBIAN("ffmpeg"));
  const fs::path dir = Scratch("planted_link");
  VideoJob job;
  job.frame_pattern = WriteFrames(dir, 3);
  job.frame_count = 3;
  job.fps = 10;
  const fs::path victim = dir / "victim.txt";
  std::ofstream(victim) << "keep me";
  const fs::path planted = dir / (".video-" + std::to_string(::getpid()) + ".mp4");
  fs::create_symlink(victim, planted);
  try {
    EncodeVideo(ffmpeg, job, dir.string());
    ADD_FAILURE() << "no error";
  } catch (const InputError& e) {
    EXPECT_EQ(std::string(e.what()), planted.string() + ": error: a symbolic link is in the way of the video's "
                                                        "temporary file: unfurl replaces only regular files");
  }
  std::ifstream in(victim);
  const std::string kept((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  EXPECT_EQ(kept, "keep me");
  EXPECT_TRUE(fs::is_symlink(planted));
}

}  // namespace
}  // namespace unfurl
