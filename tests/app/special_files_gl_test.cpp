// A render never replaces a FIFO or a link at a frame's name; still -o - is the PNG on standard output.
#include <sys/stat.h>

#include <gtest/gtest.h>

#include <filesystem>
#include <string>

#include "app/run_unfurl.h"

namespace unfurl {
namespace {

namespace fs = std::filesystem;
using testing::ReadText;
using testing::RunUnfurl;
using testing::ScratchDir;

std::string Render(const fs::path& out) {
  return "render scenes/six_bar_linkage.toml --view iso --size 64x36 --frames 2 --video none --quiet --out '" +
         out.string() + "'";
}

TEST(SpecialFilesGlTest, ARenderRefusesAFifoAtAFramesName) {
  const fs::path dir = ScratchDir("special_render_fifo");
  fs::create_directories(dir / "frames");
  const fs::path frame = dir / "frames" / "iso_00000.png";
  ASSERT_EQ(::mkfifo(frame.c_str(), 0644), 0);
  const testing::RunResult r = RunUnfurl(Render(dir));
  EXPECT_EQ(r.exit_code, 2) << r.err;
  EXPECT_EQ(r.err, frame.string() + ": error: a FIFO is in the way: unfurl replaces only regular files\n");
  EXPECT_TRUE(fs::is_fifo(fs::symlink_status(frame)));
}

TEST(SpecialFilesGlTest, ARenderRefusesALinkAtAFramesNameAndKeepsItsTarget) {
  const fs::path dir = ScratchDir("special_render_link");
  fs::create_directories(dir / "frames");
  testing::WriteText(dir / "elsewhere.png", "keep me");
  const fs::path frame = dir / "frames" / "iso_00000.png";
  fs::create_symlink("../elsewhere.png", frame);
  const testing::RunResult r = RunUnfurl(Render(dir));
  EXPECT_EQ(r.exit_code, 2) << r.err;
  EXPECT_EQ(r.err, frame.string() + ": error: a symbolic link is in the way: unfurl replaces only regular files\n");
  EXPECT_TRUE(fs::is_symlink(frame));
  EXPECT_EQ(ReadText(dir / "elsewhere.png"), "keep me");
}

TEST(SpecialFilesGlTest, StillToDashIsThePngAloneOnStandardOutput) {
  const fs::path dir = ScratchDir("special_still");
  const std::string still = "still scenes/six_bar_linkage.toml --at 0.5 --view iso --size 64x36 -o ";
  const testing::RunResult file = RunUnfurl(still + "'" + (dir / "a.png").string() + "'");
  ASSERT_EQ(file.exit_code, 0) << file.err;
  const testing::RunResult dash = RunUnfurl(still + "-");
  fs::remove(fs::path(UNFURL_SOURCE_DIR) / "-");  // what a writer that took '-' for a name leaves
  EXPECT_EQ(dash.exit_code, 0) << dash.err;
  EXPECT_EQ(dash.out, ReadText(dir / "a.png"));
  EXPECT_EQ(dash.out.compare(0, 8, "\x89PNG\r\n\x1a\n"), 0);
}

}  // namespace
}  // namespace unfurl
