// The manifest records the samples a pixel the frames were drawn with, not the number asked for:
// a context with fewer (llvmpipe has 4) draws `--msaa 8` as it draws 4, and says 4.
#include <gtest/gtest.h>

#include <filesystem>
#include <string>

#include "app/run_unfurl.h"
#include "output/file_writer.h"

namespace unfurl {
namespace {

namespace fs = std::filesystem;
using testing::ReadText;
using testing::RunResult;
using testing::RunUnfurl;
using testing::ScratchDir;

TEST(ManifestMsaaTest, RecordsTheSamplesThePixelsHave) {
  const fs::path dir = ScratchDir("manifest_msaa");
  for (const char* msaa : {"4", "8"}) {
    const RunResult r = RunUnfurl("render scenes/six_bar.toml --view iso --size 160x90 --frames 1 --video none --quiet --msaa " +
                                  std::string(msaa) + " --out " + (dir / msaa).string());
    ASSERT_EQ(r.exit_code, 0) << r.err;
  }
  const std::string four = ReadManifest((dir / "4/manifest.json").string()).Field("msaa");
  const std::string eight = ReadManifest((dir / "8/manifest.json").string()).Field("msaa");
  EXPECT_EQ(four, "4");
  const bool same_pixels = ReadText(dir / "4/frames/iso_00000.png") == ReadText(dir / "8/frames/iso_00000.png");
  // the same pixels are the same samples, and a context with 8 draws other pixels and says 8
  EXPECT_EQ(eight, same_pixels ? "4" : "8");
}

}  // namespace
}  // namespace unfurl
