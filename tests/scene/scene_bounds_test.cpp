// Tests of scene/scene_parser.cpp's bounds (scene/scene_limits.h): what a render would trip on is
// refused where it is written, with its key, its line and the limit: a camera's distance, angles,
// coordinates, every list's length, every string's and name's, and the scene text's size.
#include <gtest/gtest.h>

#include <string>
#include <string_view>

#include "scene/parse_error.h"
#include "scene/scene_limits.h"
#include "scene/scene_parser.h"

namespace unfurl {
namespace {

using testing::ErrorOf;

const std::string kView = "[[view]]\nname = \"a\"\n";  // lines 1-2

// `n` copies of `text`
std::string Repeat(std::string_view text, std::size_t n) {
  std::string out;
  out.reserve(text.size() * n);
  for (std::size_t i = 0; i < n; ++i) out += text;
  return out;
}

TEST(SceneBoundsTest, CameraDistanceIsAMultipleARenderCanFrame) {
  // 1e20 made the near and far planes one number and crashed render after check said ok
  EXPECT_EQ(ErrorOf(kView + "dolly_to = 1e20\n"),
            "s.toml:3:12: error: 'dolly_to' must be in [0.01, 100] (a multiple of the framed distance), got 1e+20");
  EXPECT_EQ(ErrorOf(kView + "dolly_to = 1e300\n"),
            "s.toml:3:12: error: 'dolly_to' must be in [0.01, 100] (a multiple of the framed distance), got 1e+300");
  EXPECT_EQ(ErrorOf(kView + "[[view.keyframe]]\nat = 0\ndistance = 1e-300\n"),
            "s.toml:5:12: error: 'distance' must be in [0.01, 100] (a multiple of the framed distance), got 1e-300");
  // the ends themselves are allowed
  EXPECT_EQ(ErrorOf(kView + "dolly_to = 0.01\n"), "no error");
  EXPECT_EQ(ErrorOf(kView + "[[view.keyframe]]\nat = 0\ndistance = 100\n"), "no error");
  // the old messages for zero and negative stay
  EXPECT_EQ(ErrorOf(kView + "dolly_to = 0\n"), "s.toml:3:12: error: 'dolly_to' must be positive, got 0");
}

TEST(SceneBoundsTest, AnglesAreWithinTenTurns) {
  EXPECT_EQ(ErrorOf(kView + "orbit_deg = 1e300\n"),
            "s.toml:3:13: error: 'orbit_deg' must be in [-3600, 3600], got 1e+300");
  EXPECT_EQ(ErrorOf(kView + "azimuth_deg = -4000\n"),
            "s.toml:3:15: error: 'azimuth_deg' must be in [-3600, 3600], got -4000");
  EXPECT_EQ(ErrorOf(kView + "[[view.keyframe]]\nat = 0\nazimuth_deg = 1e20\n"),
            "s.toml:5:15: error: 'azimuth_deg' must be in [-3600, 3600], got 1e+20");
  EXPECT_EQ(ErrorOf("[layout]\nazimuth0_deg = 1e100\n"),
            "s.toml:2:16: error: 'azimuth0_deg' must be in [-3600, 3600], got 1e+100");
  EXPECT_EQ(ErrorOf("[[part]]\nname = \"p\"\nfile = \"p.stl\"\nbody = \"hub\"\nrotate_deg = [0, 1e30, 0]\n"),
            "s.toml:5:18: error: 'rotate_deg' components must be in [-3600, 3600], got 1e+30");
  EXPECT_EQ(ErrorOf(kView + "orbit_deg = 720\nazimuth_deg = -3600\n"), "no error");
}

TEST(SceneBoundsTest, CoordinatesAreWithinAKilometre) {
  // a part translated by 1e30 drew nothing at all
  EXPECT_EQ(ErrorOf("[[part]]\nname = \"p\"\nfile = \"p.stl\"\nbody = \"hub\"\ntranslate_mm = [1e30, 0, 0]\n"),
            "s.toml:5:17: error: 'translate_mm' components must be in [-1000000, 1000000], got 1e+30");
  EXPECT_EQ(ErrorOf(kView + "position_mm = [0, -2e6, 0]\n"),
            "s.toml:3:19: error: 'position_mm' components must be in [-1000000, 1000000], got -2000000");
  EXPECT_EQ(ErrorOf(kView + "position_mm = [0, -2000, 0]\ntarget_mm = [0, 0, 1e300]\n"),
            "s.toml:4:20: error: 'target_mm' components must be in [-1000000, 1000000], got 1e+300");
  EXPECT_EQ(ErrorOf(kView + "position_mm = [0, -2000, 0]\nup = [0, 0, 1e200]\n"),
            "s.toml:4:13: error: 'up' components must be in [-1000000, 1000000], got 1e+200");
  EXPECT_EQ(ErrorOf(kView + "[[view.keyframe]]\nat = 0\nposition_mm = [1e7, 0, 0]\n"),
            "s.toml:5:16: error: 'position_mm' components must be in [-1000000, 1000000], got 10000000");
  EXPECT_EQ(ErrorOf("[[label]]\ntext = \"x\"\npoint_mm = [0, 0, 1e9]\n"),
            "s.toml:3:19: error: 'point_mm' components must be in [-1000000, 1000000], got 1000000000");
  EXPECT_EQ(ErrorOf("[layout]\np1_radius_mm = 1e20\n"),
            "s.toml:2:16: error: 'p1_radius_mm' must be in [0, 1000000], got 1e+20");
  EXPECT_EQ(ErrorOf("[layout]\np1_height_mm = -1e20\n"),
            "s.toml:2:16: error: 'p1_height_mm' must be in [-1000000, 1000000], got -1e+20");
  EXPECT_EQ(ErrorOf(kView + "position_mm = [0, -1e6, 0]\n"), "no error");
}

TEST(SceneBoundsTest, AViewsFrameAtHasAtMostAHundredInstants) {
  // 200,000 took `still` past 60 s and 3.6 GB
  const std::string many = "frame_at = [" + Repeat("0.5, ", 200000) + "1]\n";
  EXPECT_EQ(ErrorOf(kView + many), "s.toml:3:12: error: 'frame_at' has 200001 entries; at most 100 are allowed");
  EXPECT_EQ(ErrorOf(kView + "frame_at = [" + Repeat("0.5, ", 99) + "1]\n"), "no error");
}

TEST(SceneBoundsTest, EveryOtherListIsBounded) {
  const std::string names = "[" + Repeat("\"p\", ", 1000) + "\"p\"]\n";
  EXPECT_EQ(ErrorOf(kView + "hide = " + names), "s.toml:3:8: error: 'hide' has 1001 entries; at most 1000 are allowed");
  EXPECT_EQ(ErrorOf(kView + "ribs = [" + Repeat("0, ", 1000) + "0]\n"),
            "s.toml:3:8: error: 'ribs' has 1001 entries; at most 1000 are allowed");
  EXPECT_EQ(ErrorOf(kView + "ribs_of = { p = [" + Repeat("0, ", 1000) + "0] }\n"),
            "s.toml:3:17: error: 'ribs_of': 'p' has 1001 entries; at most 1000 are allowed");
  EXPECT_EQ(ErrorOf("[release]\nrope_offsets_mm = [" + Repeat("0, ", 1000) + "0]\n"),
            "s.toml:2:19: error: 'rope_offsets_mm' has 1001 entries; at most 1000 are allowed");
  EXPECT_EQ(ErrorOf(kView + Repeat("[[view.keyframe]]\n", 1001)),
            "s.toml:3:1: error: [[view.keyframe]] has 1001 entries; at most 1000 are allowed");
}

TEST(SceneBoundsTest, TablesOfEachKindAreBounded) {
  // about 190 views made a contact sheet taller than Cairo can draw
  std::string views;
  for (int i = 0; i < 190; ++i) views += "[[view]]\nname = \"v" + std::to_string(i) + "\"\n";
  EXPECT_EQ(ErrorOf(views), "s.toml:129:1: error: the scene has 190 [[view]] tables; at most 64 are allowed");
  std::string legend;
  for (int i = 0; i < 65; ++i) legend += "[[legend]]\ntext = \"x\"\ncolor = [0, 0, 0]\n";
  EXPECT_EQ(ErrorOf(legend), "s.toml:193:1: error: the scene has 65 [[legend]] tables; at most 64 are allowed");
  std::string composites;
  for (int i = 0; i < 65; ++i) composites += "[[composite]]\nname = \"c" + std::to_string(i) + "\"\n";
  EXPECT_EQ(ErrorOf(composites), "s.toml:129:1: error: the scene has 65 [[composite]] tables; at most 64 are allowed");
}

TEST(SceneBoundsTest, NamesFitTheFileNamesMadeFromThem) {
  // a 250-character view name failed after 5 files were written
  const std::string long_name(250, 'v');
  EXPECT_EQ(ErrorOf("[[view]]\nname = \"" + long_name + "\"\n"),
            "s.toml:2:8: error: 'name' is 250 characters long; at most 128 are allowed (it names files such as "
            "frames/<name>_NNNNN.png)");
  EXPECT_EQ(ErrorOf("[[view]]\nname = \"" + std::string(128, 'v') + "\"\n"), "no error");
  EXPECT_EQ(ErrorOf("[scene]\nname = \"" + long_name + "\"\n"),
            "s.toml:2:8: error: 'name' is 250 characters long; at most 128 are allowed (it names files such as "
            "frames/<name>_NNNNN.png)");
  EXPECT_EQ(ErrorOf("[[figure]]\nname = \"" + long_name + "\"\n"),
            "s.toml:2:8: error: 'name' is 250 characters long; at most 128 are allowed (it names files such as "
            "frames/<name>_NNNNN.png)");
  EXPECT_EQ(ErrorOf(kView + "[[composite]]\nname = \"" + long_name + "\"\n[[composite.plot]]\ny = [\"t_s\"]\n"),
            "s.toml:4:8: error: 'name' is 250 characters long; at most 128 are allowed (it names files such as "
            "frames/<name>_NNNNN.png)");
  // a scene file's stem names the scene when [scene] does not: cut to fit rather than refused
  EXPECT_EQ(ParseScene("", std::string(200, 's') + ".toml").name.value, std::string(128, 's'));
}

TEST(SceneBoundsTest, StringsAreBounded) {
  EXPECT_EQ(ErrorOf("[scene]\ntitle = \"" + std::string(5000, 't') + "\"\n"),
            "s.toml:2:9: error: 'title' is 5000 characters long; at most 4096 are allowed");
  EXPECT_EQ(ErrorOf(kView + "hide = [\"" + std::string(5000, 'p') + "\"]\n"),
            "s.toml:3:9: error: 'hide' is 5000 characters long; at most 4096 are allowed");
}

TEST(SceneBoundsTest, ACompositePatternIsBounded) {
  // ~100k characters with a '*' overflowed std::regex's stack in check, render and still
  const std::string pattern = "rib" + std::string(100000, 'x') + "*_deg";
  EXPECT_EQ(ErrorOf(kView + "[[composite]]\nname = \"c\"\n[[composite.plot]]\ny = [\"" + pattern + "\"]\n"),
            "s.toml:6:6: error: 'y' is 100008 characters long; at most 128 are allowed (a column of `unfurl solve`, "
            "or a pattern with '*')");
  EXPECT_EQ(ErrorOf(kView + "[[composite]]\nname = \"c\"\n[[composite.plot]]\ny = [\"" + std::string(100000, '*') +
                    "\"]\n"),
            "s.toml:6:6: error: 'y' is 100000 characters long; at most 128 are allowed (a column of `unfurl solve`, "
            "or a pattern with '*')");
  EXPECT_EQ(ErrorOf(kView + "[[composite]]\nname = \"c\"\n[[composite.plot]]\nx = \"" + std::string(200, 'x') +
                    "\"\ny = [\"t_s\"]\n"),
            "s.toml:6:5: error: 'x' is 200 characters long; at most 128 are allowed (a column of `unfurl solve`)");
}

TEST(SceneBoundsTest, RenderKeysAcceptWhatTheCommandLineAccepts) {
  // --fps takes 0.001..1000; the scene took any positive rate
  EXPECT_EQ(ErrorOf("[render]\nfps = 0.0005\n"), "s.toml:2:7: error: 'fps' must be within [0.001, 1000], got 0.0005");
  EXPECT_EQ(ErrorOf("[render]\nfps = 0.001\n"), "no error");
  EXPECT_EQ(ErrorOf("[render]\nmsaa = 3\n"), "s.toml:2:8: error: 'msaa' must be 1, 2, 4 or 8, got 3");
}

TEST(SceneBoundsTest, TheSceneTextIsAtMostFourMebibytes) {
  const std::string big = "# " + std::string(kMaxSceneFileBytes, 'x') + "\n";
  EXPECT_EQ(ErrorOf(big),
            "s.toml: error: scene file is larger than 4 MiB; a scene is a few kB of text (meshes are separate files)");
}

}  // namespace
}  // namespace unfurl
