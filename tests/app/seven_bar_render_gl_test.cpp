// The seven-bar scene draws the six-bar antenna plus its ring, and nothing else changes: the ring's
// pixels against its own silhouette, the scene with the ring hidden against six_bar.toml byte for byte.
#include <gtest/gtest.h>

#include <algorithm>
#include <cstdlib>
#include <map>
#include <sstream>

#include "app/run_unfurl.h"
#include "image/png.h"

namespace unfurl {
namespace {

namespace fs = std::filesystem;
using testing::ReadText;
using testing::RunResult;
using testing::RunUnfurl;
using testing::ScratchDir;
using testing::WriteText;

// a camera placed by hand, so that every picture below has the same one whatever it draws (an
// automatic camera frames what is drawn, and the ring would move it)
constexpr const char* kFixedView = R"(
[[view]]
name = "fixed"
position_mm = [1250.0, -2165.0, 1520.0]
target_mm = [0.0, 0.0, 500.0]
fov_deg = 30.0
)";

// the names of seven_bar.toml's ring parts: its [[part]]s called "ring ..."
std::vector<std::string> RingPartNames(const std::string& scene_text) {
  std::vector<std::string> names;
  std::istringstream lines(scene_text);
  for (std::string line; std::getline(lines, line);) {
    const std::string prefix = "name = \"ring ";
    if (line.rfind(prefix, 0) == 0) names.push_back(line.substr(8, line.find('"', 8) - 8));
  }
  return names;
}

std::string TomlList(const std::vector<std::string>& names) {
  std::string list = "[";
  for (const std::string& name : names) list += (list.size() > 1 ? ", \"" : "\"") + name + "\"";
  return list + "]";
}

int MaxChannelDifference(const std::uint8_t* a, const std::uint8_t* b) {
  int most = 0;
  for (int c = 0; c < 3; ++c) most = std::max(most, std::abs(a[c] - b[c]));
  return most;
}

TEST(SevenBarRenderTest, TheRingIsAllThatDiffersFromTheSixBar) {
  // copies of the two scenes with the fixed view, beside a link to assets/ so that their
  // "../assets/..." part files resolve; ring_only shows the ring's parts alone, no_ring hides them
  const fs::path dir = ScratchDir("seven_bar_ring_only_there");
  fs::create_directories(dir / "scenes");
  fs::create_symlink(fs::path(UNFURL_SOURCE_DIR) / "assets", dir / "assets");
  const std::string six = ReadText(fs::path(UNFURL_SOURCE_DIR) / "scenes/six_bar.toml");
  const std::string seven = ReadText(fs::path(UNFURL_SOURCE_DIR) / "scenes/seven_bar.toml");
  const std::vector<std::string> ring = RingPartNames(seven);
  ASSERT_GE(ring.size(), 10u);
  WriteText(dir / "scenes/six.toml", six + kFixedView);
  WriteText(dir / "scenes/seven.toml", seven + kFixedView);
  WriteText(dir / "scenes/ring_only.toml", seven + kFixedView + "show = " + TomlList(ring) + "\n");
  WriteText(dir / "scenes/no_ring.toml", seven + kFixedView + "hide = " + TomlList(ring) + "\n");
  std::map<std::string, Image> images;
  for (const char* name : {"six", "seven", "ring_only", "no_ring"}) {
    const fs::path png = dir / (std::string(name) + ".png");
    const RunResult r = RunUnfurl("still " + (dir / "scenes" / (std::string(name) + ".toml")).string() +
                                  " --at 0.5 --view fixed --size 480x270 -o " + png.string());
    ASSERT_EQ(r.exit_code, 0) << name << ": " << r.err;
    images[name] = ReadPng(png.string());
  }

  // only there: with its parts hidden the ring scene draws what six_bar.toml draws, the same
  // bytes (the same draw list, so the same shadow map and pixels; a ring that moved a rib, or
  // drew anything but its parts, would show here)
  EXPECT_TRUE(ReadText(dir / "no_ring.png") == ReadText(dir / "six.png"))
      << "seven_bar.toml with its ring hidden differs from six_bar.toml: " << dir / "no_ring.png";

  // where the legs run: the ring's silhouette is what differs. Measured: 512 pixels differ by more
  // than 16 levels, 95 % of them within 2 px of the ring's silhouette (its antialiased edge); the
  // rest are its shadows on the ribs and the hub's plate, which the silhouette cannot include.
  // 80 % leaves room for another Mesa's shadows; a ring drawn anywhere else gives far less.
  const Image& mask_image = images["ring_only"];
  const int w = mask_image.width, h = mask_image.height;
  std::vector<char> near_ring(static_cast<std::size_t>(w) * h, 0);
  long long silhouette = 0;
  for (int y = 0; y < h; ++y) {
    // the background is a vertical gradient and column 0 is empty: its pixel is the row's background
    const std::uint8_t* background = mask_image.Pixel(0, y);
    for (int x = 0; x < w; ++x) {
      if (MaxChannelDifference(mask_image.Pixel(x, y), background) <= 2) continue;
      ++silhouette;
      for (int yy = std::max(0, y - 2); yy <= std::min(h - 1, y + 2); ++yy) {
        for (int xx = std::max(0, x - 2); xx <= std::min(w - 1, x + 2); ++xx) near_ring[yy * w + xx] = 1;
      }
    }
  }
  long long differ = 0, differ_near_ring = 0;
  for (int y = 0; y < h; ++y) {
    for (int x = 0; x < w; ++x) {
      if (MaxChannelDifference(images["six"].Pixel(x, y), images["seven"].Pixel(x, y)) <= 16) continue;
      ++differ;
      differ_near_ring += near_ring[y * w + x];
    }
  }
  EXPECT_GT(silhouette, 500);  // the ring is in the picture (1139 pixels measured)
  EXPECT_GT(differ, silhouette / 4) << "the ring is drawn in front of little";
  EXPECT_GE(differ_near_ring, 0.8 * differ) << differ_near_ring << " of " << differ << " differing pixels near the ring";
}

}  // namespace
}  // namespace unfurl
