// Composite frames from `unfurl render`: the view inside a composite is the view a still draws at
// that size, byte for byte; the plots' cursor moves; the frames make a video; a plot of a column
// the scene's data does not have is exit 2 with its line, and nothing is written.
#include <gtest/gtest.h>

#include <cstdio>
#include <cstring>
#include <filesystem>
#include <string>

#include <unistd.h>

#include "app/composite.h"
#include "app/run_unfurl.h"
#include "image/png.h"
#include "scene/scene_parser.h"

namespace unfurl {
namespace {

namespace fs = std::filesystem;
using testing::ReadText;
using testing::RunResult;
using testing::RunUnfurl;
using testing::ScratchDir;
using testing::WriteText;

TEST(CompositeRenderTest, TheViewIsTheStillsAndThePlotsMove) {
  const fs::path dir = ScratchDir("composite_render_" + std::to_string(::getpid()));
  const RunResult r = RunUnfurl("render scenes/six_bar_linkage.toml --view matlab_animation --size 640x360 --frames 3 "
                                "--msaa 1 --out " + dir.string());
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_EQ(r.out.rfind(dir.string() + ": 3 frames (1 composite, 640x360) and manifest.json\n", 0), 0u) << r.out;
  // the layout the program used, from the scene's own [[composite]]
  const SceneDesc scene = LoadScene(UNFURL_SOURCE_DIR "/scenes/six_bar_linkage.toml");
  ASSERT_EQ(scene.composites.size(), 1u);
  DataTable columns;
  columns.columns = {"t_s", "x_mm", "theta0_deg", "x_dot_mm_s", "theta0_dot_deg_s", "x_ddot_mm_s2"};
  columns.rows = {{0, 1, 2, 3, 4, 5}, {1, 2, 3, 4, 5, 6}};
  const CompositeFrame layout(scene.composites[0], columns, "", 640, 360);
  const int w = layout.ViewWidth(), h = layout.ViewHeight();
  const Image first = ReadPng((dir / "frames" / "matlab_animation_00000.png").string());
  const Image middle = ReadPng((dir / "frames" / "matlab_animation_00001.png").string());
  ASSERT_EQ(middle.width, 640);
  ASSERT_EQ(middle.height, 360);
  // the still of the same view at the view's size, halfway
  const fs::path still = dir / "still.png";
  const RunResult s = RunUnfurl("still scenes/six_bar_linkage.toml --view side --at 0.5 --msaa 1 --size " +
                                std::to_string(w) + "x" + std::to_string(h) + " -o " + still.string());
  ASSERT_EQ(s.exit_code, 0) << s.err;
  const Image view = ReadPng(still.string());
  int strip_h = -1;
  // the view sits under the title strip, whose height the layout leaves: find it by the first row
  for (int y0 = 0; y0 + h <= 360 && strip_h < 0; ++y0) {
    if (std::memcmp(middle.Pixel(0, y0), view.Pixel(0, 0), static_cast<std::size_t>(w) * 4) == 0) strip_h = y0;
  }
  ASSERT_GT(strip_h, 0) << "the still's first row is nowhere in the composite";
  for (int y = 0; y < h; ++y) {
    ASSERT_EQ(std::memcmp(middle.Pixel(0, strip_h + y), view.Pixel(0, y), static_cast<std::size_t>(w) * 4), 0)
        << "row " << y << " of the view differs from the still's";
  }
  // below the view, the plots differ between the first and the middle frame (the lines grow)
  long long differing = 0;
  for (int y = strip_h + h; y < 360; ++y) {
    for (int x = 0; x < 640; ++x) differing += std::memcmp(first.Pixel(x, y), middle.Pixel(x, y), 4) != 0;
  }
  EXPECT_GT(differing, 50);
  // `still --view COMPOSITE` draws the same frame
  const fs::path composite_still = dir / "composite_still.png";
  const RunResult cs = RunUnfurl("still scenes/six_bar_linkage.toml --view matlab_animation --at 0.5 --msaa 1 "
                                 "--size 640x360 -o " + composite_still.string());
  ASSERT_EQ(cs.exit_code, 0) << cs.err;
  EXPECT_EQ(ReadText(composite_still), ReadText(dir / "frames" / "matlab_animation_00001.png"));
  const std::string manifest = ReadText(dir / "manifest.json");
  EXPECT_NE(manifest.find("\"path\": \"frames/matlab_animation_00001.png\""), std::string::npos);
  EXPECT_NE(manifest.find("\"composite\": true"), std::string::npos);
  UNFURL_REQUIRE_TOOL("ffprobe", "ffmpeg");
  ASSERT_TRUE(fs::exists(dir / "video" / "matlab_animation.mp4")) << r.out << r.err;
  EXPECT_EQ(testing::ProbeVideo(dir / "video" / "matlab_animation.mp4"), "h264,640,360,yuv420p,3\n");
}

TEST(CompositeRenderTest, ShardsAssembleToTheWholeRender) {
  const fs::path dir = ScratchDir("composite_shards_" + std::to_string(::getpid()));
  const std::string render = "render scenes/six_bar_linkage.toml --view matlab_animation --size 640x360 --frames 4 "
                             "--msaa 1 --quiet --video none";
  ASSERT_EQ(RunUnfurl(render + " --out " + (dir / "whole").string()).exit_code, 0);
  for (int k = 0; k < 2; ++k) {
    const RunResult r = RunUnfurl(render + " --shard " + std::to_string(k) + "/2 --out " +
                                  (dir / ("part" + std::to_string(k))).string());
    ASSERT_EQ(r.exit_code, 0) << r.err;
  }
  const RunResult a = RunUnfurl("assemble " + (dir / "part0").string() + " " + (dir / "part1").string() +
                                " --video none --out " + (dir / "all").string());
  ASSERT_EQ(a.exit_code, 0) << a.err;
  int compared = 0;
  for (const auto& entry : fs::recursive_directory_iterator(dir / "whole")) {
    if (!entry.is_regular_file()) continue;
    const fs::path relative = fs::relative(entry.path(), dir / "whole");
    EXPECT_EQ(ReadText(entry.path()), ReadText(dir / "all" / relative)) << relative;
    ++compared;
  }
  EXPECT_GT(compared, 4);  // 4 frames, the plots, the manifest
  EXPECT_TRUE(fs::exists(dir / "all" / "frames" / "matlab_animation_00003.png"));
}

TEST(CompositeRenderTest, APlotOfAColumnThatDoesNotExistIsRefusedBeforeAnyFile) {
  const fs::path dir = ScratchDir("composite_bad_column");
  const std::string scene = WriteText(dir / "s.toml",
                                      "[[view]]\nname = \"iso\"\n"
                                      "[[composite]]\nname = \"c\"\n"
                                      "[[composite.plot]]\n"
                                      "y = [\"theta9_deg\"]\n");
  const fs::path out = dir / "out";
  const RunResult r = RunUnfurl("render " + scene + " --frames 2 --size 640x360 --out " + out.string());
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_EQ(r.err.rfind(scene + ":6:5: error: composite 'c': plot 1: y: no column 'theta9_deg' in this scene's data; "
                            "did you mean 'theta", 0),
            0u)
      << r.err;
  EXPECT_NE(r.err.find("; `unfurl solve` prints the columns in its first line\n"), std::string::npos) << r.err;
  EXPECT_FALSE(fs::exists(out));
  // check says the same
  const RunResult c = RunUnfurl("check " + scene);
  EXPECT_EQ(c.exit_code, 2);
  EXPECT_EQ(c.err, r.err);
  // too small a picture draws the views and warns about the composite
  const RunResult small = RunUnfurl("render scenes/six_bar_linkage.toml --view matlab_animation --size 160x90 "
                                    "--frames 2 --quiet --out " + out.string());
  EXPECT_EQ(small.exit_code, 0) << small.err;
  EXPECT_NE(small.err.find("warning: composite 'matlab_animation': not drawn at 160x90: plot 1's"),
            std::string::npos)
      << small.err;
  EXPECT_FALSE(fs::exists(out / "frames" / "matlab_animation_00000.png"));
  // a still of it, asked for by name, is an error: there is no picture to give
  const RunResult still = RunUnfurl("still scenes/six_bar_linkage.toml --view matlab_animation --at 0.5 --size 160x90 "
                                    "-o " + (dir / "small.png").string());
  EXPECT_EQ(still.exit_code, 2);
  EXPECT_EQ(still.err.rfind("scenes/six_bar_linkage.toml:", 0), 0u) << still.err;
  EXPECT_NE(still.err.find(": error: composite 'matlab_animation': not drawn at 160x90: plot 1's"), std::string::npos)
      << still.err;
  EXPECT_FALSE(fs::exists(dir / "small.png"));
}

}  // namespace
}  // namespace unfurl
