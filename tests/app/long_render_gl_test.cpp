// Long renders: progress on stderr, a render split into shards and assembled, --frames A:B,
// an interrupted render resumed, and the video made from the frames.
#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <map>
#include <regex>
#include <string>

#include <unistd.h>

#include "app/run_unfurl.h"
#include "output/sha256.h"

namespace unfurl {
namespace {

namespace fs = std::filesystem;
using testing::ReadText;
using testing::RunResult;
using testing::RunUnfurl;
using testing::ScratchDir;

// small and quick: one view, 6 frames at 160x90
const char kRender[] = "render scenes/six_bar.toml --view iso --size 160x90 --frames 6 --msaa 1";

std::string HashOf(const std::string& text) { return Sha256Hex(std::vector<std::uint8_t>(text.begin(), text.end())); }

// every file under `dir`, relative path to its bytes' hash
std::map<std::string, std::string> Files(const fs::path& dir) {
  std::map<std::string, std::string> files;
  for (const auto& entry : fs::recursive_directory_iterator(dir)) {
    if (!entry.is_regular_file()) continue;
    files[fs::relative(entry.path(), dir).string()] = HashOf(ReadText(entry.path()));
  }
  return files;
}

using testing::Have;

// The whole render, made once for the tests below to compare against.
class LongRenderTest : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    // ctest runs each test in a process of its own, side by side: a folder per process
    dir_ = new fs::path(ScratchDir("long_render_whole_" + std::to_string(::getpid())));
    whole_ = new RunResult(RunUnfurl(std::string(kRender) + " --out " + dir_->string()));
  }
  static void TearDownTestSuite() {
    delete whole_;
    delete dir_;
  }
  static fs::path* dir_;
  static RunResult* whole_;
};
fs::path* LongRenderTest::dir_ = nullptr;
RunResult* LongRenderTest::whole_ = nullptr;

TEST_F(LongRenderTest, ProgressIsPlainLinesOffATerminalAndNothingWhenQuiet) {
  ASSERT_EQ(whole_->exit_code, 0) << whole_->err;
  // stderr is a file here: a run this short (under 5 s) says only its closing line
  EXPECT_TRUE(std::regex_search(whole_->err, std::regex(": 6/6 frames in [0-9]+:[0-9]{2} \\([0-9.]+ frames/s\\)\n")))
      << whole_->err;
  EXPECT_EQ(whole_->err.find('\r'), std::string::npos);
  const RunResult quiet = RunUnfurl(std::string(kRender) + " --quiet --video none --out " + ScratchDir("long_quiet").string());
  EXPECT_EQ(quiet.exit_code, 0) << quiet.err;
  EXPECT_EQ(quiet.err, "");
}

TEST_F(LongRenderTest, ManifestDescribesEveryFile) {
  ASSERT_EQ(whole_->exit_code, 0) << whole_->err;
  const std::string manifest = ReadText(*dir_ / "manifest.json");
  EXPECT_NE(manifest.find("\"scene_sha256\": \"" + HashOf(ReadText(fs::path(UNFURL_SOURCE_DIR) / "scenes/six_bar.toml")) +
                          "\""),
            std::string::npos)
      << manifest;
  // frame 3 of 6 is 3/5 of the 8 s timeline in
  EXPECT_NE(manifest.find("\"path\": \"frames/iso_00003.png\", \"bytes\": "), std::string::npos);
  EXPECT_TRUE(std::regex_search(manifest, std::regex("\"frames/iso_00003.png\", \"bytes\": [0-9]+, \"sha256\": \"[0-9a-f]{64}\", "
                                                     "\"kind\": \"frame\", \"view\": \"iso\", \"frame\": 3, \"t_s\": 4.8, "
                                                     "\"deployed\": 0\\.[0-9]+\\}")))
      << manifest;
  EXPECT_NE(manifest.find("\"kind\": \"figure\", \"view\": \"iso\", \"state\": \"half\", \"t_s\": 4, "), std::string::npos)
      << manifest;
  EXPECT_NE(manifest.find("\"renderer\": \"llvmpipe"), std::string::npos);
}

TEST_F(LongRenderTest, VideoIsH264Yuv420pWithEveryFrame) {
  ASSERT_EQ(whole_->exit_code, 0) << whole_->err;
  if (!Have("ffmpeg")) {
    // no ffmpeg: a warning, the frames, no video
    EXPECT_NE(whole_->err.find("warning: ffmpeg is not installed (Debian: ffmpeg): no video made; the frames are in "),
              std::string::npos)
        << whole_->err;
    EXPECT_FALSE(fs::exists(*dir_ / "video"));
    UNFURL_MISSING("ffmpeg is not installed", UNFURL_DEBIAN("ffmpeg"));
  }
  const fs::path video = *dir_ / "video" / "iso.mp4";
  ASSERT_TRUE(fs::exists(video)) << whole_->out << whole_->err;
  EXPECT_NE(whole_->out.find("video/iso.mp4: 6 frames at 0.625 frames/s"), std::string::npos) << whole_->out;
  EXPECT_NE(ReadText(*dir_ / "manifest.json").find("\"path\": \"video/iso.mp4\""), std::string::npos);
  UNFURL_REQUIRE_TOOL("ffprobe", "ffmpeg");
  EXPECT_EQ(testing::ProbeVideo(video), "h264,160,90,yuv420p,6\n");
}

TEST(LongRenderVideoTest, NoFfmpegWarnsAndFfmpegFailingKeepsTheFrames) {
  const fs::path none = ScratchDir("long_no_ffmpeg");
  RunResult r = RunUnfurl(std::string(kRender) + " --out " + none.string(), "UNFURL_FFMPEG=");
  EXPECT_EQ(r.exit_code, 0) << r.err;
  EXPECT_NE(r.err.find("warning: ffmpeg is not installed (Debian: ffmpeg): no video made; the frames are in " +
                       none.string() + "/frames"),
            std::string::npos)
      << r.err;
  EXPECT_FALSE(fs::exists(none / "video" / "iso.mp4"));

  const fs::path failing = ScratchDir("long_failing_ffmpeg");
  r = RunUnfurl(std::string(kRender) + " --out " + failing.string(), "UNFURL_FFMPEG=/bin/false");
  EXPECT_EQ(r.exit_code, 3) << r.err;
  EXPECT_NE(r.err.find("ffmpeg: error: failed (exit 1)"), std::string::npos) << r.err;
  EXPECT_TRUE(fs::exists(failing / "frames" / "iso_00005.png"));
  EXPECT_NE(ReadText(failing / "manifest.json").find("frames/iso_00005.png"), std::string::npos);
  for (const auto& entry : fs::recursive_directory_iterator(failing)) {
    EXPECT_EQ(entry.path().filename().string().find(".video-"), std::string::npos) << entry.path();
  }
  EXPECT_FALSE(fs::exists(failing / "video" / "iso.mp4"));
}

// Two shards (one job each, as GNU parallel or a Slurm array runs them) assembled are the whole
// render, file for file, manifest and video included.
TEST_F(LongRenderTest, ShardsAssembledEqualTheWholeRender) {
  ASSERT_EQ(whole_->exit_code, 0) << whole_->err;
  const fs::path dir = ScratchDir("long_shards");
  for (const char* k : {"0", "1"}) {
    const RunResult r = RunUnfurl(std::string(kRender) + " --quiet --shard " + k + "/2 --out " + (dir / k).string());
    ASSERT_EQ(r.exit_code, 0) << r.err;
  }
  EXPECT_TRUE(fs::exists(dir / "1" / "frames" / "iso_00003.png"));
  EXPECT_FALSE(fs::exists(dir / "1" / "frames" / "iso_00002.png"));
  EXPECT_FALSE(fs::exists(dir / "1" / "figures"));  // figures are the job's with frame 0
  const RunResult a = RunUnfurl("assemble " + (dir / "0").string() + " " + (dir / "1").string() + " --out " +
                                (dir / "merged").string());
  ASSERT_EQ(a.exit_code, 0) << a.err;
  EXPECT_EQ(Files(dir / "merged"), Files(*dir_));

  // a shard missing is named
  const RunResult half = RunUnfurl("assemble " + (dir / "0").string() + " --out " + (dir / "half").string());
  EXPECT_EQ(half.exit_code, 2);
  EXPECT_EQ(half.err, "error: frames/iso_00001.png is in none of the 1 folder: a shard or range is missing (each view has 6 frames)\n");
}

TEST_F(LongRenderTest, ShardsRunByGnuParallelAssembleToTheWholeRender) {
  ASSERT_EQ(whole_->exit_code, 0) << whole_->err;
  UNFURL_REQUIRE(Have("parallel", "--version"), "GNU parallel is not installed", UNFURL_DEBIAN("parallel"));
  const fs::path dir = ScratchDir("long_parallel");
  const std::string command = "cd '" UNFURL_SOURCE_DIR "' && parallel --halt now,fail=1 '" UNFURL_BINARY_DIR "/unfurl' " +
                              std::string(kRender) + " --quiet --shard {}/3 --out '" + dir.string() +
                              "/shard{}' ::: 0 1 2 >/dev/null 2>&1";
  ASSERT_EQ(std::system(command.c_str()), 0);
  const RunResult a = RunUnfurl("assemble " + (dir / "shard0").string() + " " + (dir / "shard1").string() + " " +
                                (dir / "shard2").string() + " --out " + (dir / "merged").string());
  ASSERT_EQ(a.exit_code, 0) << a.err;
  EXPECT_EQ(Files(dir / "merged"), Files(*dir_));
}

TEST_F(LongRenderTest, InterruptedThenResumedEqualsTheWholeRender) {
  ASSERT_EQ(whole_->exit_code, 0) << whole_->err;
  const fs::path dir = ScratchDir("long_resume");
  const std::string command = std::string(kRender) + " --out " + dir.string();
  // stopped as Ctrl-C stops it, after two frames
  RunResult r = RunUnfurl(command, "UNFURL_TEST_STOP_AFTER_FRAMES=2");
  EXPECT_EQ(r.exit_code, 130) << r.err;
  EXPECT_NE(r.err.find(dir.string() + ": stopped: 2 frames written this run, each complete and in manifest.json; "
                                      "add --resume to the same command to finish\n"),
            std::string::npos)
      << r.err;
  EXPECT_TRUE(fs::exists(dir / "frames" / "iso_00001.png"));
  EXPECT_FALSE(fs::exists(dir / "frames" / "iso_00002.png"));
  EXPECT_NE(ReadText(dir / "manifest.json").find("frames/iso_00001.png"), std::string::npos);
  // a damaged frame is not trusted: drawn again
  std::ofstream(dir / "frames" / "iso_00001.png", std::ios::binary | std::ios::app) << "x";
  r = RunUnfurl(command + " --resume");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_NE(r.err.find("1 already done"), std::string::npos) << r.err;
  EXPECT_EQ(Files(dir), Files(*dir_));
  // a resume of another render is refused
  r = RunUnfurl(std::string(kRender) + " --frames 7 --resume --out " + dir.string());
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_EQ(r.err, "error: --resume: " + dir.string() + ": frames was 6, now 7; start without --resume to redraw\n");
}

TEST(LongRenderSelectionTest, FramesRangeAndBadSelections) {
  const fs::path dir = ScratchDir("long_range");
  RunResult r = RunUnfurl("render scenes/six_bar.toml --view iso --size 160x90 --msaa 1 --frames 2:4 --out " +
                          dir.string());
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_EQ(r.out, dir.string() + ": 2 of 24 frames per view (--frames 2:4; 1 view, 160x90) and manifest.json\n");
  EXPECT_TRUE(fs::exists(dir / "frames" / "iso_00003.png"));
  EXPECT_FALSE(fs::exists(dir / "frames" / "iso_00004.png"));
  EXPECT_NE(ReadText(dir / "manifest.json").find("\"selection\": \"--frames 2:4\""), std::string::npos);

  const std::pair<const char*, const char*> bad[] = {
      {"--shard 3/2", "error: --shard 3/2: K must be within 0..1 (shards count from 0, as Kubernetes' JOB_COMPLETION_INDEX "
                      "and `seq 0 $((N - 1))`)\n"},
      {"--shard 0/0", "error: --shard 0/0: N must be at least 1\n"},
      {"--shard two", "error: --shard two: must be K/N, two whole numbers (shard K of N, K from 0)\n"},
      {"--frames 4:2", "error: --frames 4:2: the range A:B holds frames A to B - 1, so B must be greater than A\n"},
      {"--video avi", "error: --video: expected mp4, gif or none, got 'avi'\n"},
  };
  for (const auto& [args, message] : bad) {
    r = RunUnfurl("render scenes/six_bar.toml " + std::string(args) + " --out " + (dir / "bad").string());
    EXPECT_EQ(r.exit_code, 2) << args;
    EXPECT_EQ(r.err, message) << args;
  }
  EXPECT_FALSE(fs::exists(dir / "bad"));
}

}  // namespace
}  // namespace unfurl
