// `unfurl render` and `unfurl still` end to end: what lands in the output folder, that the manifest
// tells the truth, that reruns are byte-identical, and the deployed figure against its golden image.
#include <gtest/gtest.h>

#include <algorithm>
#include <regex>

#include "app/run_unfurl.h"
#include "image/diff.h"
#include "image/png.h"
#include "output/sha256.h"
#include "output/tiny_disk.h"

namespace unfurl {
namespace {

namespace fs = std::filesystem;
using testing::ReadText;
using testing::RunResult;
using testing::RunUnfurl;
using testing::ScratchDir;
using testing::WriteText;

std::vector<std::uint8_t> Bytes(const fs::path& path) {
  const std::string text = ReadText(path);
  return std::vector<std::uint8_t>(text.begin(), text.end());
}

// fraction of pixels that differ from the top-left (background) pixel's row colour
double CoveredFraction(const Image& image) {
  long long covered = 0;
  for (int y = 0; y < image.height; ++y) {
    const std::uint8_t* bg = image.Pixel(0, y);
    for (int x = 0; x < image.width; ++x) {
      const std::uint8_t* p = image.Pixel(x, y);
      if (std::abs(p[0] - bg[0]) + std::abs(p[1] - bg[1]) + std::abs(p[2] - bg[2]) > 12) ++covered;
    }
  }
  return static_cast<double>(covered) / (static_cast<double>(image.width) * image.height);
}

// the bounding box of non-background pixels, as a fraction of the picture's width and height
std::pair<double, double> CoveredExtent(const Image& image) {
  int x0 = image.width, x1 = -1, y0 = image.height, y1 = -1;
  for (int y = 0; y < image.height; ++y) {
    const std::uint8_t* bg = image.Pixel(0, y);
    for (int x = 0; x < image.width; ++x) {
      const std::uint8_t* p = image.Pixel(x, y);
      if (std::abs(p[0] - bg[0]) + std::abs(p[1] - bg[1]) + std::abs(p[2] - bg[2]) > 12) {
        x0 = std::min(x0, x), x1 = std::max(x1, x), y0 = std::min(y0, y), y1 = std::max(y1, y);
      }
    }
  }
  if (x1 < 0) return {0.0, 0.0};
  return {(x1 - x0 + 1.0) / image.width, (y1 - y0 + 1.0) / image.height};
}

class RenderTest : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    // ctest runs each test in its own process, two at a time: each process renders its own copy
    dir_ = new fs::path(ScratchDir("render_small_" + std::to_string(::getpid())));
    result_ = new RunResult(RunUnfurl("render scenes/six_bar.toml --out " + dir_->string() +
                                      " --size 320x180 --frames 4"));
  }
  static void TearDownTestSuite() {
    delete dir_;
    delete result_;
  }
  static fs::path* dir_;
  static RunResult* result_;
};
fs::path* RenderTest::dir_ = nullptr;
RunResult* RenderTest::result_ = nullptr;

TEST_F(RenderTest, WritesFramesFiguresAndManifest) {
  ASSERT_EQ(result_->exit_code, 0) << result_->err;
  for (int i = 0; i < 4; ++i) {
    char name[32];
    std::snprintf(name, sizeof(name), "frames/iso_%05d.png", i);
    EXPECT_TRUE(fs::exists(*dir_ / name)) << name;
  }
  EXPECT_FALSE(fs::exists(*dir_ / "frames/iso_00004.png"));
  for (const char* state : {"stowed", "half", "deployed"}) {
    const Image image = ReadPng((*dir_ / "figures" / (std::string(state) + "_iso.png")).string());
    EXPECT_EQ(image.width, 320);
    EXPECT_EQ(image.height, 180);
  }
  // no temporary is left behind
  for (const fs::directory_entry& e : fs::recursive_directory_iterator(*dir_)) {
    EXPECT_EQ(e.path().string().find(".tmp-"), std::string::npos) << e.path();
  }
}

TEST_F(RenderTest, ManifestHashesMatchTheFiles) {
  ASSERT_EQ(result_->exit_code, 0) << result_->err;
  const std::string manifest = ReadText(*dir_ / "manifest.json");
  const std::regex entry("\\{\"path\": \"([^\"]+)\", \"bytes\": ([0-9]+), \"sha256\": \"([0-9a-f]{64})\"[,}]");
  int count = 0;
  for (std::sregex_iterator it(manifest.begin(), manifest.end(), entry), end; it != end; ++it) {
    const fs::path file = *dir_ / (*it)[1].str();
    const std::vector<std::uint8_t> bytes = Bytes(file);
    EXPECT_EQ(std::to_string(bytes.size()), (*it)[2].str()) << file;
    EXPECT_EQ(Sha256Hex(bytes), (*it)[3].str()) << file;
    ++count;
  }
  // 4 frames, 3 figures and a video of each of the two views (iso, review), and the PNG, SVG and CSV
  // of the six-bar's 8 plots and 4 diagrams, as `unfurl plot` writes them
  // and the scene's seven [[figure]]s (Figs 3.4-3.6 of the review view, 3.7 and 3.9-3.11 of its
  // figures_only close-ups, which draw no frames), and the contact sheet
  EXPECT_EQ(count, 2 * (4 + 3 + 1) + 3 * (8 + 4) + 7 + 1);
  EXPECT_NE(manifest.find("{\"path\": \"contact_sheet.png\", "), std::string::npos);
  EXPECT_NE(manifest.find("\"kind\": \"contact_sheet\", \"rows\": 2, \"frames\": 4}"), std::string::npos);
  // thumbnails 200 px wide at the frames' 16:9 (113 px tall), a row each for iso and review
  const Image sheet = ReadPng((*dir_ / "contact_sheet.png").string());
  EXPECT_EQ(sheet.width, 16 + 4 * 200 + 3 * 10 + 16);
  EXPECT_EQ(sheet.height, 16 + 2 * (24 + 113 + 18) + 10 + 16);
  EXPECT_NE(manifest.find("{\"path\": \"figures/fig3_7_latch.png\", "), std::string::npos);
  EXPECT_EQ(manifest.find("frames/latch_"), std::string::npos);
  EXPECT_NE(manifest.find("{\"path\": \"plots/fig3_1_configuration.svg\", "), std::string::npos);
  EXPECT_NE(manifest.find("\"kind\": \"data\", \"name\": \"fig3_3_displacement\"}"), std::string::npos);
  EXPECT_NE(manifest.find("\"renderer\": \""), std::string::npos);
}

TEST_F(RenderTest, StatesDifferAndTheAntennaFillsTheFrame) {
  ASSERT_EQ(result_->exit_code, 0) << result_->err;
  const Image stowed = ReadPng((*dir_ / "figures/stowed_iso.png").string());
  const Image half = ReadPng((*dir_ / "figures/half_iso.png").string());
  const Image deployed = ReadPng((*dir_ / "figures/deployed_iso.png").string());
  DiffOptions options;
  options.fail = 0.1;
  // a visible difference: at least 3% of the pixels change by more than 10% between states
  EXPECT_GT(CompareImages(stowed, half, options).failing_percent, 3.0);
  EXPECT_GT(CompareImages(half, deployed, options).failing_percent, 3.0);
  // one steady camera holds every state: the deployed antenna spans half the width, the stowed
  // one most of the height (the feed at the focus, 1.87 m above the plate, makes the frame tall:
  // the 2.4 m aperture spans 54 % of it, the slim stowed antenna and mast cover 5 %)
  const std::pair<double, double> wide = CoveredExtent(deployed);
  const std::pair<double, double> tall = CoveredExtent(stowed);
  EXPECT_GT(wide.first, 0.50);
  EXPECT_GT(tall.second, 0.80);
  EXPECT_GT(CoveredFraction(deployed), 0.045);
  EXPECT_GT(CoveredFraction(stowed), 0.045);
  // the first frame is the stowed figure, the last the deployed one
  EXPECT_EQ(Bytes(*dir_ / "frames/iso_00000.png"), Bytes(*dir_ / "figures/stowed_iso.png"));
  EXPECT_EQ(Bytes(*dir_ / "frames/iso_00003.png"), Bytes(*dir_ / "figures/deployed_iso.png"));
}

TEST_F(RenderTest, PlotAfterRenderKeepsTheFramesInTheManifest) {
  ASSERT_EQ(result_->exit_code, 0) << result_->err;
  const fs::path dir = ScratchDir("render_then_plot_" + std::to_string(::getpid()));
  fs::copy(*dir_, dir, fs::copy_options::recursive);
  const RunResult r = RunUnfurl("plot scenes/six_bar.toml --out " + dir.string());
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const std::string manifest = ReadText(dir / "manifest.json");
  EXPECT_NE(manifest.find("\"path\": \"frames/iso_00003.png\", \"bytes\": " +
                          std::to_string(Bytes(dir / "frames/iso_00003.png").size()) + ", \"sha256\": \"" +
                          Sha256Hex(Bytes(dir / "frames/iso_00003.png")) + "\""),
            std::string::npos)
      << manifest;
  EXPECT_NE(manifest.find("\"path\": \"plots/fig3_3_displacement.png\""), std::string::npos);
}

TEST_F(RenderTest, RerunIsByteIdenticalWhateverTheThreadCount) {
  ASSERT_EQ(result_->exit_code, 0) << result_->err;
  const fs::path again = ScratchDir("render_small_again_" + std::to_string(::getpid()));
  // the first run used llvmpipe's default threads and the writer thread; these one and two
  // rasteriser threads, and the serial reference (encode and write on the GL thread), and a
  // deeper queue
  const std::pair<std::string, std::string> runs[] = {{"", "LP_NUM_THREADS=1"},
                                                      {"", "LP_NUM_THREADS=2"},
                                                      {" --pipeline-depth 0", "LP_NUM_THREADS=1"},
                                                      {" --pipeline-depth 3", "LP_NUM_THREADS=2"}};
  for (std::size_t k = 0; k < std::size(runs); ++k) {
    const std::string& flags = runs[k].first;
    const std::string& env = runs[k].second;
    const fs::path dir = ScratchDir("render_small_again_" + std::to_string(::getpid()) + "_" + std::to_string(k));
    const RunResult r = RunUnfurl("render scenes/six_bar.toml --out " + dir.string() +
                                  " --size 320x180 --frames 4" + flags, env);
    ASSERT_EQ(r.exit_code, 0) << env << flags << ": " << r.err;
    // same files, same sizes, same hashes: the manifests are equal byte for byte, and so is every file
    EXPECT_EQ(ReadText(*dir_ / "manifest.json"), ReadText(dir / "manifest.json")) << env << flags;
    for (const fs::directory_entry& e : fs::recursive_directory_iterator(dir)) {
      if (!e.is_regular_file()) continue;
      EXPECT_EQ(Bytes(e.path()), Bytes(*dir_ / fs::relative(e.path(), dir))) << env << flags << ": " << e.path();
    }
  }
  // and `still` draws the same half figure as `render`
  const RunResult one = RunUnfurl("still scenes/six_bar.toml --at 0.5 --size 320x180 -o " +
                                  (again / "half_still.png").string());
  ASSERT_EQ(one.exit_code, 0) << one.err;
  EXPECT_EQ(Bytes(*dir_ / "figures/half_iso.png"), Bytes(again / "half_still.png"));
}

// --png-level trades speed for size and never changes a pixel: level 0 stores, level 9 is smaller
// than the default level 1; [render] png_level is the scene's default for it
TEST(PngLevelTest, LevelsChangeTheSizeNotThePixels) {
  const fs::path dir = ScratchDir("png_level");
  const std::string common = "still scenes/six_bar.toml --at 0.5 --size 320x180 -o ";
  RunResult r = RunUnfurl(common + (dir / "default.png").string());
  ASSERT_EQ(r.exit_code, 0) << r.err;
  r = RunUnfurl(common + (dir / "zero.png").string() + " --png-level 0");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  r = RunUnfurl(common + (dir / "nine.png").string() + " --png-level 9");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const auto size = [&](const char* name) { return fs::file_size(dir / name); };
  EXPECT_GT(size("zero.png"), 320u * 180u * 4u);  // stored: every byte and some
  EXPECT_LT(size("nine.png"), size("default.png"));
  const Image reference = ReadPng((dir / "default.png").string());
  EXPECT_EQ(ReadPng((dir / "zero.png").string()).rgba, reference.rgba);
  EXPECT_EQ(ReadPng((dir / "nine.png").string()).rgba, reference.rgba);

  // the scene's key gives the same bytes as the flag, and `render` takes both
  std::string text = ReadText(fs::path(UNFURL_SOURCE_DIR) / "scenes/six_bar.toml");
  for (std::size_t at = text.find("\"../"); at != std::string::npos; at = text.find("\"../", at)) {
    text.replace(at + 1, 2, UNFURL_SOURCE_DIR "/scenes/..");
  }
  const std::size_t msaa = text.find("msaa = 4\n");
  ASSERT_NE(msaa, std::string::npos);
  text.insert(msaa, "png_level = 9\n");
  const std::string scene = WriteText(dir / "nine.toml", text);
  r = RunUnfurl("still " + scene + " --at 0.5 --size 320x180 -o " + (dir / "scene_nine.png").string());
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_EQ(Bytes(dir / "scene_nine.png"), Bytes(dir / "nine.png"));
  r = RunUnfurl("render " + scene + " --size 320x180 --frames 3 --png-level 1 --out " + (dir / "r").string());
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_EQ(Bytes(dir / "r/figures/half_iso.png"), Bytes(dir / "default.png"));
}

// --stats: after the run, on stderr, every stage with its time and share, frames per second and
// the peak memory; standard output as without it
TEST(StatsTest, RenderPrintsTheStagesAfterTheRun) {
  const fs::path dir = ScratchDir("stats");
  const RunResult r = RunUnfurl("render scenes/six_bar.toml --view iso --size 320x180 --frames 3 --stats --out " + dir.string());
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_EQ(r.out.rfind(dir.string() + ": 3 frames and 3 figures per view", 0), 0u) << r.out;
  EXPECT_NE(r.err.find("stats: 3 frames and 3 drawn in all"), std::string::npos) << r.err;
  for (const char* stage : {"solve \\+ draw list", "GL draw", "read-back", "overlays", "PNG encode", "write"}) {
    EXPECT_TRUE(std::regex_search(r.err, std::regex(std::string("\n  ") + stage +
                                                    " +[0-9]+\\.[0-9]{3} +[0-9]+\\.[0-9]{2} +[0-9]+\\.[0-9] %\n")))
        << stage << " in\n" << r.err;
  }
  EXPECT_TRUE(std::regex_search(r.err, std::regex("end to end: [0-9.]+ s, [0-9.]+ frames/s"))) << r.err;
  EXPECT_TRUE(std::regex_search(r.err, std::regex("peak memory: [0-9.]+ MiB \\(ru_maxrss\\)"))) << r.err;
  // the GL draw's passes in the order drawn, each with the GL thread's and the GL timeline's ms a
  // frame: the six-bar scene has a key light, feature lines, the knit (translucent), occlusion
  // and 4 samples, so it draws every pass there is
  const std::size_t table = r.err.find("\n  GL pass               CPU ms     GL ms\n");
  ASSERT_NE(table, std::string::npos) << r.err;
  std::size_t at = table;
  for (const char* pass : {"uploads", "shadow map", "clear \\+ background", "opaque surfaces", "occlusion \\+ blur",
                           "opaque shading", "feature lines", "translucent \\(OIT\\)", "composite", "MSAA resolve"}) {
    std::smatch m;
    const std::string rest = r.err.substr(at);
    ASSERT_TRUE(std::regex_search(rest, m, std::regex(std::string("\n  ") + pass + " +([0-9]+\\.[0-9]{2}) +([0-9]+\\.[0-9]{2})\n")))
        << pass << " after the previous pass in\n" << r.err;
    at += static_cast<std::size_t>(m.position(0)) + 1;
    // the timer queries answered: drawing the opaque surfaces takes time on the GL timeline
    if (std::string(pass) == "opaque surfaces") {
      EXPECT_GT(std::stod(m[2].str()), 0.0) << r.err;
    }
  }
}

// A disk that fills while the writer thread writes frame 2 (frames/ is a tmpfs with room for two
// files): exit 3 with the same message as the serial run, no partial file, no temporary, nothing
// written after it, and no hang
TEST(PipelineErrorTest, DiskFullInTheWriterThreadExitsThreeAsSerial) {
  for (const char* depth : {"0", "1", "3"}) {
    const fs::path dir = ScratchDir(std::string("disk_full_") + depth);
    testing::TinyDisk disk(dir / "frames", "size=4m,nr_inodes=3");
    if (!disk.mounted()) GTEST_SKIP() << disk.why;
    const std::string frame = (dir / "frames/iso_00002.png").string();
    // --quiet: no progress line on stderr, however slow the machine
    const RunResult r = RunUnfurl("render scenes/six_bar.toml --size 160x90 --frames 6 --quiet --pipeline-depth " +
                                  std::string(depth) + " --out " + dir.string());
    EXPECT_EQ(r.exit_code, 3) << depth << ": " << r.err;
    EXPECT_EQ(r.err, frame + ": error: No space left on device\n") << depth;
    EXPECT_TRUE(fs::exists(dir / "frames/iso_00001.png")) << depth;
    EXPECT_FALSE(fs::exists(frame)) << depth;
    for (int i = 3; i < 6; ++i) {
      EXPECT_FALSE(fs::exists(dir / ("frames/iso_0000" + std::to_string(i) + ".png"))) << depth << " " << i;
    }
    // the manifest of what was complete (issue 14 item 3): frames 0 and 1, as on disk
    const std::string manifest = ReadText(dir / "manifest.json");
    EXPECT_NE(manifest.find("\"status\": \"failed\""), std::string::npos) << depth << manifest;
    EXPECT_NE(manifest.find("\"path\": \"frames/iso_00001.png\", \"bytes\": " +
                            std::to_string(fs::file_size(dir / "frames/iso_00001.png"))),
              std::string::npos)
        << depth << manifest;
    EXPECT_EQ(manifest.find("frames/iso_00002.png"), std::string::npos) << depth;
    for (const fs::directory_entry& e : fs::recursive_directory_iterator(dir)) {
      EXPECT_EQ(e.path().string().find(".tmp-"), std::string::npos) << e.path();
    }
  }
}

// An output folder the writer thread cannot make (a file where frames/ should be) is bad input:
// exit 2 and the message of the serial run, naming the folder
TEST(PipelineErrorTest, FramesFolderBlockedExitsTwoAsSerial) {
  std::string serial_err;
  for (const char* depth : {"0", "1"}) {
    const fs::path dir = ScratchDir(std::string("frames_blocked_") + depth);
    WriteText(dir / "frames", "in the way");
    const RunResult r = RunUnfurl("render scenes/six_bar.toml --size 160x90 --frames 3 --pipeline-depth " +
                                  std::string(depth) + " --out " + dir.string());
    EXPECT_EQ(r.exit_code, 2) << depth << ": " << r.err;
    EXPECT_EQ(r.err.rfind((dir / "frames").string() + ": error: cannot create output folder: ", 0), 0u) << r.err;
    // the manifest of what was complete: nothing (issue 14 item 3)
    EXPECT_NE(ReadText(dir / "manifest.json").find("\"status\": \"failed\",\n  \"files\": [\n  ]"), std::string::npos);
    if (serial_err.empty()) {
      serial_err = r.err.substr(r.err.find(": error: "));
    } else {
      EXPECT_EQ(r.err.substr(r.err.find(": error: ")), serial_err);
    }
  }
}

TEST(StillTest, OneThreadAndTwoThreadsGiveTheSameBytes) {
  const fs::path dir = ScratchDir("still_threads");
  const std::string common = "still scenes/six_bar.toml --at 0.25 --size 200x120 -o ";
  const RunResult a = RunUnfurl(common + (dir / "a.png").string(), "LP_NUM_THREADS=1");
  const RunResult b = RunUnfurl(common + (dir / "b.png").string(), "LP_NUM_THREADS=2");
  ASSERT_EQ(a.exit_code, 0) << a.err;
  ASSERT_EQ(b.exit_code, 0) << b.err;
  EXPECT_EQ(Bytes(dir / "a.png"), Bytes(dir / "b.png"));
}

// The two-rib fixture renders its release: ribs up when stowed, out when deployed.
TEST(ReleaseRenderTest, FixtureRibsSwingOpen) {
  const fs::path dir = ScratchDir("fixture_render");
  const RunResult r = RunUnfurl("render scenes/two_rib_fixture.toml --out " + dir.string() +
                                " --size 320x180 --frames 2");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const Image stowed = ReadPng((dir / "figures/stowed_iso.png").string());
  const Image deployed = ReadPng((dir / "figures/deployed_iso.png").string());
  DiffOptions options;
  options.fail = 0.1;
  EXPECT_GT(CompareImages(stowed, deployed, options).failing_percent, 2.0);
  EXPECT_GT(CoveredExtent(stowed).second, 0.6);   // the ribs stand tall
  EXPECT_GT(CoveredExtent(deployed).first, 0.6);  // and lie wide
}

// The knit mesh is drawn: gold-coloured pixels over the dish when deployed; with --deviation the
// gores take the viridis colours (dark purple on the ribs) and the colour bar stands at the right.
TEST(ReflectorRenderTest, GoresAreDrawnAndColouredByDeviation) {
  const fs::path dir = ScratchDir("reflector_render");
  RunResult r = RunUnfurl("still scenes/six_bar.toml --at 1 --size 320x180 -o " + (dir / "gold.png").string());
  ASSERT_EQ(r.exit_code, 0) << r.err;
  r = RunUnfurl("still scenes/six_bar.toml --at 1 --size 320x180 --deviation -o " + (dir / "dev.png").string());
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const Image gold = ReadPng((dir / "gold.png").string());
  const Image dev = ReadPng((dir / "dev.png").string());
  int golden = 0, purple = 0, bar_yellow = 0;
  for (int y = 0; y < gold.height; ++y) {
    for (int x = 0; x < gold.width; ++x) {
      const std::uint8_t* g = gold.Pixel(x, y);
      if (g[0] > g[2] + 40 && g[1] > g[2] + 20) ++golden;  // warm: red and green well over blue
      const std::uint8_t* d = dev.Pixel(x, y);
      if (x < dev.width / 2 && d[2] > d[1] + 40 && d[0] > d[1] + 20) ++purple;  // viridis's low end
    }
  }
  // the bar's top is viridis yellow, in a column of the light panel behind it (the rim's peak is
  // yellow too, but on the dish, not on the panel)
  for (int x = dev.width / 2; x < dev.width; ++x) {
    int panel = 0, yellow = 0;
    for (int y = 0; y < dev.height; ++y) {
      const std::uint8_t* d = dev.Pixel(x, y);
      if (d[0] > 225 && d[1] > 225 && d[2] > 225) ++panel;
      if (d[0] > 200 && d[1] > 180 && d[2] < 90) ++yellow;
    }
    if (panel > 20 && yellow > 0) ++bar_yellow;
  }
  EXPECT_GT(golden, gold.width * gold.height / 8);  // the dish, under the feed standing above it
  EXPECT_GT(purple, 200);
  EXPECT_GT(bar_yellow, 4);  // columns across the bar
}

// A view with caption = true draws its caption: dark text on a light panel at the bottom-left,
// where the plain still has none, and the rest of the picture unchanged. The scene is a copy of
// six_bar.toml with its part files found from the source tree.
TEST(OverlayRenderTest, CaptionIsDrawnWhereTheViewAsksForIt) {
  const fs::path dir = ScratchDir("caption_render");
  std::string text = ReadText(fs::path(UNFURL_SOURCE_DIR) / "scenes/six_bar.toml");
  for (std::size_t at = text.find("\"../"); at != std::string::npos; at = text.find("\"../", at)) {
    text.replace(at + 1, 2, UNFURL_SOURCE_DIR "/scenes/..");
  }
  // without feature lines, whose dark strokes the caption's panel would cover
  const std::size_t lines = text.find("feature_lines = true");
  ASSERT_NE(lines, std::string::npos);
  text.replace(lines, 20, "feature_lines = false");
  const std::string plain_scene = WriteText(dir / "plain.toml", text);
  const std::size_t fov = text.find("fov_deg = 30.0\n", text.find("[[view]]"));
  ASSERT_NE(fov, std::string::npos);
  text.insert(fov, "caption = true\n");
  const std::string scene = WriteText(dir / "captioned.toml", text);
  RunResult r = RunUnfurl("still " + plain_scene + " --at 0.5 --size 360x200 -o " + (dir / "plain.png").string());
  ASSERT_EQ(r.exit_code, 0) << r.err;
  r = RunUnfurl("still " + scene + " --at 0.5 --size 360x200 -o " + (dir / "captioned.png").string());
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const Image plain = ReadPng((dir / "plain.png").string());
  const Image captioned = ReadPng((dir / "captioned.png").string());
  auto dark_bottom_left = [](const Image& image) {
    int dark = 0;
    for (int y = image.height * 3 / 4; y < image.height; ++y) {
      for (int x = 0; x < image.width * 6 / 10; ++x) {
        const std::uint8_t* p = image.Pixel(x, y);
        dark += p[0] < 80 && p[1] < 80 && p[2] < 80;
      }
    }
    return dark;
  };
  EXPECT_GT(dark_bottom_left(captioned), dark_bottom_left(plain) + 50);
  // above the caption's panel the two pictures are the same bytes
  const std::size_t top = static_cast<std::size_t>(plain.width) * (plain.height * 3 / 4) * 4;
  ASSERT_EQ(plain.rgba.size(), captioned.rgba.size());
  EXPECT_TRUE(std::equal(plain.rgba.begin(), plain.rgba.begin() + top, captioned.rgba.begin()));
  // a thumbnail, under 200 px tall, is the picture alone: no caption
  r = RunUnfurl("still " + scene + " --at 0.5 --size 320x180 -o " + (dir / "thumb.png").string());
  ASSERT_EQ(r.exit_code, 0) << r.err;
  r = RunUnfurl("still " + plain_scene + " --at 0.5 --size 320x180 -o " + (dir / "thumb_plain.png").string());
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_EQ(ReadPng((dir / "thumb.png").string()).rgba, ReadPng((dir / "thumb_plain.png").string()).rgba);
}

// A machine that cannot give an OpenGL 4.5 core context is a failure of the machine: exit 3, the
// reason on one line, and no output file. Mesa's version override makes llvmpipe refuse 4.5.
TEST(MachineFailureTest, NoGlContextExitsThree) {
  const fs::path dir = ScratchDir("no_context");
  const RunResult r = RunUnfurl("still scenes/six_bar.toml --at 0 --size 64x64 -o " + (dir / "a.png").string(),
                                "MESA_GL_VERSION_OVERRIDE=3.3");
  EXPECT_EQ(r.exit_code, 3);
  EXPECT_EQ(r.err, "OSMesa: error: cannot create an OpenGL 4.5 core context\n");
  EXPECT_FALSE(fs::exists(dir / "a.png"));
  const RunResult bad = RunUnfurl("still scenes/six_bar.toml --at 0 --size 64x64 -o " + (dir / "b.png").string(),
                                  "GALLIUM_DRIVER=nonexistent");
  EXPECT_EQ(bad.exit_code, 3);
  EXPECT_EQ(bad.err, "OSMesa: error: GALLIUM_DRIVER=nonexistent is not a driver OSMesa can run "
                     "(llvmpipe or softpipe)\n");
}

// The deployed figure at 160x90 against tests/golden/six_bar_deployed_iso.png, compared with
// unfurl's own diff. Tolerance: a channel may differ by 0.1 on up to 1.5% of pixels, so a Mesa or
// LLVM update that moves anti-aliased edges by a pixel passes, while a rib moved by a few
// millimetres (hundreds of pixels at this size) fails. Accept a new reference only after looking:
// tests/golden/README.md.
TEST(GoldenTest, DeployedFigureMatchesTheReference) {
  const fs::path dir = ScratchDir("golden");
  const fs::path rendered = fs::path(UNFURL_BINARY_DIR) / "six_bar_deployed_iso.out.png";
  const fs::path diff_image = fs::path(UNFURL_BINARY_DIR) / "six_bar_deployed_iso.diff.png";
  const RunResult r = RunUnfurl("still scenes/six_bar.toml --at 1 --size 160x90 -o " + rendered.string());
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const fs::path golden = fs::path(UNFURL_SOURCE_DIR) / "tests/golden/six_bar_deployed_iso.png";
  const RunResult d = RunUnfurl("diff " + golden.string() + " " + rendered.string() +
                                " --fail 0.1 --fail-percent 1.5 --diff-image " + diff_image.string());
  EXPECT_EQ(d.exit_code, 0) << d.out << d.err << "rendered: " << rendered << ", diff: " << diff_image;
}

}  // namespace
}  // namespace unfurl

namespace unfurl {
namespace {

// A camera placed by hand inside a part is refused, naming the view's position_mm line and the
// part; one among the parts (inside the antenna's bounds, outside every part) draws.
TEST(PlacedCameraTest, InsideAPartIsRefusedAmongThePartsIsFine) {
  const fs::path dir = ScratchDir("placed_inside");
  std::string text = ReadText(fs::path(UNFURL_SOURCE_DIR) / "scenes/six_bar.toml");
  for (std::size_t at = text.find("\"../"); at != std::string::npos; at = text.find("\"../", at)) {
    text.replace(at + 1, 2, UNFURL_SOURCE_DIR "/scenes/..");
  }
  auto with_eye = [&](const std::string& eye) {
    std::string t = text;
    const std::size_t at = t.find("name = \"iso\"");
    t.insert(at, "name = \"close\"\nposition_mm = " + eye + "\ntarget_mm = [1000.0, 0.0, 100.0]\n[[view]]\n");
    return WriteText(dir / "s.toml", t);
  };
  const std::string inside = with_eye("[0.0, 0.0, 100.0]");
  RunResult r = RunUnfurl("still " + inside + " --view close --at 0 --size 64x64 -o " + (dir / "in.png").string());
  EXPECT_EQ(r.exit_code, 2);
  const int line = 1 + static_cast<int>(std::count(text.begin(), text.begin() + static_cast<long>(text.find("name = \"iso\"")), '\n')) + 1;
  EXPECT_EQ(r.err, inside + ":" + std::to_string(line) +
                       ":15: error: view 'close': the camera is inside part 'central hub' at t = 0.000 s; move "
                       "position_mm out of it\n");
  EXPECT_FALSE(fs::exists(dir / "in.png"));
  const std::string among = with_eye("[-600.0, 0.0, 100.0]");
  r = RunUnfurl("still " + among + " --view close --at 0 --size 64x64 -o " + (dir / "among.png").string());
  EXPECT_EQ(r.exit_code, 0) << r.err;
}

}  // namespace
}  // namespace unfurl

namespace unfurl {
namespace {

// A scene's [[figure]]: render writes it under its name, the same picture as the view's figure at
// that instant, and `still --figure` draws it alone; a name the scene does not define is named.
TEST(NamedFigureTest, RenderWritesItAndStillDrawsIt) {
  const fs::path dir = ScratchDir("named_figure");
  RunResult r = RunUnfurl("render scenes/six_bar.toml --view review --size 320x200 --frames 3 --quiet --video none --out " +
                          dir.string());
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_EQ(Bytes(dir / "figures/fig3_4_stowed.png"), Bytes(dir / "figures/stowed_review.png"));
  EXPECT_EQ(Bytes(dir / "figures/fig3_6_deployed.png"), Bytes(dir / "figures/deployed_review.png"));
  EXPECT_NE(ReadText(dir / "manifest.json").find("\"kind\": \"figure\", \"name\": \"fig3_5_half\", \"view\": \"review\", "
                                                 "\"title\": \"Assembly of the antenna structure, half deployed (Fig. 3.5)\""),
            std::string::npos);
  r = RunUnfurl("still scenes/six_bar.toml --figure fig3_5_half --size 320x200 -o " + (dir / "still.png").string());
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_EQ(Bytes(dir / "still.png"), Bytes(dir / "figures/fig3_5_half.png"));
  r = RunUnfurl("still scenes/six_bar.toml --figure fig3_10 -o " + (dir / "none.png").string());
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_EQ(r.err, "error: --figure: scene scenes/six_bar.toml defines no figure 'fig3_10' (it has: fig3_4_stowed, "
                   "fig3_5_half, fig3_6_deployed, fig3_7_latch, fig3_9_six_bar_rope_pulley, fig3_10_stowed_mechanism, "
                   "fig3_11_deployed_mechanism)\n");
  EXPECT_FALSE(fs::exists(dir / "none.png"));
}

}  // namespace
}  // namespace unfurl
