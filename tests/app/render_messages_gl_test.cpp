// Render-folder mistakes that need a render first (tools/untested-throws.py): a damaged frame
// given to assemble, --compare on a range that draws no figures. Exit 2 and the exact message.
#include <gtest/gtest.h>

#include <fstream>

#include "app/run_unfurl.h"

namespace unfurl {
namespace {

namespace fs = std::filesystem;
using testing::RunResult;
using testing::RunUnfurl;
using testing::ScratchDir;

// the last line of stderr: the error, after the progress lines a render prints
std::string LastLine(const std::string& err) {
  const std::size_t end = err.size() > 0 && err.back() == '\n' ? err.size() - 1 : err.size();
  const std::size_t start = err.rfind('\n', end == 0 ? 0 : end - 1);
  return err.substr(start == std::string::npos ? 0 : start + 1);
}

const char* const kSmall = "render scenes/six_bar.toml --view iso --size 64x36 --video none ";

TEST(RenderMessagesTest, AssembleRefusesAFrameItsManifestDoesNotVouchFor) {
  const fs::path dir = ScratchDir("render_messages_assemble");
  const RunResult render = RunUnfurl(std::string(kSmall) + "--frames 3 --out " + (dir / "a").string());
  ASSERT_EQ(render.exit_code, 0) << render.err;
  const fs::path frame = dir / "a/frames/iso_00001.png";
  std::ofstream(frame, std::ios::binary | std::ios::app) << 'x';  // one byte more than the manifest says
  const RunResult r = RunUnfurl("assemble " + (dir / "a").string() + " --out " + (dir / "b").string());
  EXPECT_EQ(r.exit_code, 2) << r.err;
  EXPECT_EQ(r.err, frame.string() + ": error: does not match its manifest's size and SHA-256: damaged, or changed "
                                    "since\n");
  EXPECT_FALSE(fs::exists(dir / "b/manifest.json"));
}

TEST(RenderMessagesTest, CompareOnARangeWithoutFrameZeroSaysWhy) {
  const fs::path dir = ScratchDir("render_messages_compare");
  fs::create_directories(dir / "golden");
  const RunResult r = RunUnfurl(std::string(kSmall) + "--frames 1:3 --compare " + (dir / "golden").string() +
                                " --out " + (dir / "out").string());
  EXPECT_EQ(r.exit_code, 2) << r.err;
  EXPECT_EQ(LastLine(r.err), "error: --compare: this render drew no figures (only the part of a render that holds "
                             "frame 0 draws them: --frames 0:B or --shard 0/N)\n");
  EXPECT_TRUE(fs::is_empty(dir / "golden"));
}

}  // namespace
}  // namespace unfurl
