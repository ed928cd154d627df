// Papercuts of `render` (issue 14, item 16): --quiet says nothing on success, on stdout or stderr,
// with --compare and --update-golden too, yet still names a failing figure; and one frame is "1
// frame".
#include <gtest/gtest.h>

#include <filesystem>

#include "app/run_unfurl.h"

namespace unfurl {
namespace {

namespace fs = std::filesystem;
using testing::RunResult;
using testing::RunUnfurl;
using testing::ScratchDir;

const std::string kRender = "render scenes/six_bar_linkage.toml --view side --size 160x90 --msaa 1 ";

TEST(PapercutsGlTest, QuietSaysNothingOnSuccess) {
  const fs::path dir = ScratchDir("papercuts_quiet");
  const std::string golden = (dir / "golden").string();
  // a render with a video, the references written: every file there, not a word said
  RunResult r = RunUnfurl(kRender + "--frames 2 --quiet --out " + (dir / "a").string() + " --compare " + golden +
                          " --update-golden");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_EQ(r.out, "");
  EXPECT_EQ(r.err, "");
  EXPECT_TRUE(fs::exists(dir / "a" / "manifest.json"));
  EXPECT_TRUE(fs::exists(dir / "golden" / "deployed_side.png"));
  if (testing::Have("ffmpeg")) {
    EXPECT_TRUE(fs::exists(dir / "a" / "video" / "side.mp4"));
  }
  // compared and passing: silent
  r = RunUnfurl(kRender + "--frames 2 --quiet --out " + (dir / "b").string() + " --compare " + golden);
  EXPECT_EQ(r.exit_code, 0) << r.err;
  EXPECT_EQ(r.out, "");
  EXPECT_EQ(r.err, "");
  // without --quiet the same run reports itself
  r = RunUnfurl(kRender + "--frames 2 --video none --out " + (dir / "c").string() + " --compare " + golden);
  EXPECT_EQ(r.exit_code, 0) << r.err;
  EXPECT_EQ(r.out, (dir / "c").string() + ": 2 frames and 3 figures per view (1 view, 160x90) and manifest.json\n"
                   "compare: 3 figures against " + golden + ": 0 failing; report " +
                   (dir / "c" / "compare" / "index.html").string() + "\n");
  // a failing figure is no success: --quiet still names it, and the summary
  r = RunUnfurl("render scenes/six_bar_linkage.toml --view side --size 160x90 --msaa 2 --frames 2 --quiet --out " +
                (dir / "d").string() + " --compare " + golden + " --fail 0 --fail-percent 0");
  EXPECT_EQ(r.exit_code, 1) << r.err;
  EXPECT_EQ(r.err, "");
  EXPECT_NE(r.out.find("compare: FAIL deployed_side.png: "), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("compare: 3 figures against " + golden + ": 3 failing; report "), std::string::npos) << r.out;
}

TEST(PapercutsGlTest, OneFrameIsSingular) {
  const fs::path dir = ScratchDir("papercuts_one_frame");
  const RunResult r = RunUnfurl(kRender + "--frames 1 --out " + dir.string());
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_EQ(r.out, dir.string() + ": 1 frame and 3 figures per view (1 view, 160x90) and manifest.json\n");
  // the progress line off a terminal
  EXPECT_NE(r.err.find(": 1/1 frame in "), std::string::npos) << r.err;
}

}  // namespace
}  // namespace unfurl
