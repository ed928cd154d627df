// [[view]] show, hide, ribs, frame_on and figures_only end to end: what `still` and `render` draw
// of a small scene (plate, slider and rib from assets/) seen by one placed camera.
#include <gtest/gtest.h>

#include <unistd.h>

#include <cstdlib>
#include <string>

#include "app/run_unfurl.h"
#include "image/png.h"

namespace unfurl {
namespace {

namespace fs = std::filesystem;
using testing::RunResult;
using testing::RunUnfurl;
using testing::ScratchDir;
using testing::WriteText;

// a white background, so a pixel is the background exactly when it is white
const std::string kScene = R"(
[render]
background_top = [1.0, 1.0, 1.0]
background_bottom = [1.0, 1.0, 1.0]
[reflector]
[[part]]
name = "base plate"
file = ")" UNFURL_SOURCE_DIR R"(/assets/base_plate.glb"
body = "hub"
[[part]]
name = "slider"
file = ")" UNFURL_SOURCE_DIR R"(/assets/slider.glb"
body = "slider"
[[part]]
name = "parabolic rib"
file = ")" UNFURL_SOURCE_DIR R"(/assets/rib.glb"
body = "rocker"
)";

// one camera for every view, placed by hand, so that pixels compare from view to view
std::string View(const std::string& name, const std::string& keys) {
  return "[[view]]\nname = \"" + name + "\"\nposition_mm = [600.0, -2600.0, 1400.0]\ntarget_mm = [0.0, 0.0, 300.0]\n" +
         keys + "\n";
}

bool Background(const Image& image, int x, int y) {
  const std::uint8_t* p = image.Pixel(x, y);
  return p[0] > 250 && p[1] > 250 && p[2] > 250;
}

double CoveredFraction(const Image& image) {
  long long covered = 0;
  for (int y = 0; y < image.height; ++y) {
    for (int x = 0; x < image.width; ++x) covered += Background(image, x, y) ? 0 : 1;
  }
  return static_cast<double>(covered) / (static_cast<double>(image.width) * image.height);
}

class ViewPartsTest : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    dir_ = new fs::path(ScratchDir("view_parts_" + std::to_string(::getpid())));
    scene_ = new std::string(WriteText(
        *dir_ / "scene.toml",
        kScene + View("all", "") + View("no_rib", "hide = [\"parabolic rib\", \"reflector\"]") +
            View("slider", "show = [\"slider\"]") + View("slider_0", "show = [\"slider\"]\nribs = [0]")));
  }
  static void TearDownTestSuite() {
    delete dir_;
    delete scene_;
  }
  static Image Still(const std::string& view, double at = 1.0) {
    const std::string out = (*dir_ / (view + ".png")).string();
    const RunResult r = RunUnfurl("still " + *scene_ + " --view " + view + " --at " + std::to_string(at) +
                                  " --size 160x90 --msaa 1 -o " + out);
    EXPECT_EQ(r.exit_code, 0) << r.err;
    return ReadPng(out);
  }
  static fs::path* dir_;
  static std::string* scene_;
};
fs::path* ViewPartsTest::dir_ = nullptr;
std::string* ViewPartsTest::scene_ = nullptr;

TEST_F(ViewPartsTest, HiddenPartsAreNotDrawn) {
  const Image all = Still("all");
  const Image no_rib = Still("no_rib");
  ASSERT_EQ(all.rgba.size(), no_rib.rgba.size());
  // the ribs and the knit cover much of the picture; without them the plate and sliders are left
  EXPECT_GT(CoveredFraction(all), CoveredFraction(no_rib) + 0.1);
  EXPECT_GT(CoveredFraction(no_rib), 0.02);
  // nothing is drawn that the whole scene does not draw
  for (int y = 0; y < all.height; ++y) {
    for (int x = 0; x < all.width; ++x) {
      if (Background(all, x, y)) {
        EXPECT_TRUE(Background(no_rib, x, y)) << x << ", " << y;
      }
    }
  }
}

TEST_F(ViewPartsTest, ShowDrawsOnlyItsPartsAndRibsOnlyThoseRibs) {
  const Image all = Still("all", 0.0);
  const Image slider = Still("slider", 0.0);
  const Image slider_0 = Still("slider_0", 0.0);
  // the eight sliders are a small share of the picture, and where the plate and ribs were is background
  const double sliders = CoveredFraction(slider);
  EXPECT_GT(sliders, 0.001);
  EXPECT_LT(sliders, 0.2 * CoveredFraction(all));
  long long uncovered = 0;
  for (int y = 0; y < all.height; ++y) {
    for (int x = 0; x < all.width; ++x) {
      if (!Background(all, x, y) && Background(slider, x, y)) ++uncovered;
      if (Background(slider, x, y)) {
        EXPECT_TRUE(Background(slider_0, x, y)) << x << ", " << y;
      }
    }
  }
  EXPECT_GT(uncovered, all.width * all.height / 10);
  // one rib's slider of eight
  EXPECT_GT(CoveredFraction(slider_0), 0.0);
  EXPECT_LT(CoveredFraction(slider_0), 0.5 * sliders);
}

// an automatic camera framed on one rib's slider at deployed fills the picture with it; render
// draws a figures_only view's figure and nothing else of it
TEST(ViewPartsRenderTest, FrameOnAndFiguresOnly) {
  const fs::path dir = ScratchDir("view_parts_render");
  const std::string scene = WriteText(
      dir / "scene.toml", kScene + View("all", "") +
                              "[[view]]\nname = \"close\"\nfigures_only = true\nshow = [\"slider\", \"base plate\"]\n"
                              "ribs = [0]\nframe_on = [\"slider\"]\nframe_at = [1.0]\n"
                              "[[figure]]\nname = \"slider_close\"\nview = \"close\"\nat = 1.0\n");
  const RunResult r = RunUnfurl("render " + scene + " --size 160x90 --msaa 1 --frames 2 --video none --out " +
                                (dir / "out").string());
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_EQ(r.out, (dir / "out").string() + ": 2 frames and 3 figures per view (1 view, 160x90), 1 named figure and "
                                            "manifest.json\n");
  EXPECT_TRUE(fs::exists(dir / "out/frames/all_00001.png"));
  EXPECT_FALSE(fs::exists(dir / "out/frames/close_00000.png"));
  EXPECT_FALSE(fs::exists(dir / "out/figures/deployed_close.png"));
  ASSERT_TRUE(fs::exists(dir / "out/figures/slider_close.png"));
  // the slider fills the picture's height or width; the plate behind runs out of the picture
  const Image close = ReadPng((dir / "out/figures/slider_close.png").string());
  EXPECT_GT(CoveredFraction(close), 0.5);
  // --view of a figures_only view: its figure alone, no frames and no video folder
  const RunResult one = RunUnfurl("render " + scene + " --view close --size 160x90 --msaa 1 --frames 2 --out " +
                                  (dir / "one").string());
  ASSERT_EQ(one.exit_code, 0) << one.err;
  EXPECT_EQ(one.out, (dir / "one").string() + ": 1 named figure (1 figures_only view, 160x90) and manifest.json\n");
  EXPECT_TRUE(fs::exists(dir / "one/figures/slider_close.png"));
  EXPECT_FALSE(fs::exists(dir / "one/frames"));
  EXPECT_FALSE(fs::exists(dir / "one/video"));
}

}  // namespace
}  // namespace unfurl
