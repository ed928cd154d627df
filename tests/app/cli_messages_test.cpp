// The command line's argument mistakes and the scene mistakes found after parsing that no other
// test reached (tools/untested-throws.py): exit code 2 and the exact one-line message. No GL.
#include <gtest/gtest.h>

#include <algorithm>

#include "app/run_unfurl.h"

namespace unfurl {
namespace {

namespace fs = std::filesystem;
using testing::ReadText;
using testing::RunResult;
using testing::RunUnfurl;
using testing::ScratchDir;
using testing::WriteText;

// `scenes/<name>.toml` with its part files made absolute, so that a copy anywhere still finds them
std::string SceneText(const std::string& name) {
  std::string text = ReadText(std::string(UNFURL_SOURCE_DIR) + "/scenes/" + name + ".toml");
  const std::string assets = std::string(UNFURL_SOURCE_DIR) + "/assets/";
  for (std::size_t at = text.find("../assets/"); at != std::string::npos; at = text.find("../assets/", at)) {
    text.replace(at, 10, assets);
  }
  return text;
}

// 1-based line of the first occurrence of `needle` in `text`
int LineOf(const std::string& text, const std::string& needle) {
  const std::size_t at = text.find(needle);
  EXPECT_NE(at, std::string::npos) << needle;
  return 1 + static_cast<int>(std::count(text.begin(), text.begin() + static_cast<long>(at), '\n'));
}

void ExpectError(const RunResult& r, const std::string& message) {
  EXPECT_EQ(r.exit_code, 2) << r.err;
  EXPECT_EQ(r.err, message);
  EXPECT_EQ(r.out, "");
}

TEST(CliMessagesTest, AFlagGivenAValue) {
  const fs::path dir = ScratchDir("cli_messages_flag");
  ExpectError(RunUnfurl("still scenes/six_bar.toml --at 0.5 --deviation=yes -o " + (dir / "a.png").string()),
              "error: option '--deviation' takes no value\n");
  EXPECT_FALSE(fs::exists(dir / "a.png"));
}

TEST(CliMessagesTest, SceneArguments) {
  ExpectError(RunUnfurl("check scenes/six_bar.toml scenes/seven_bar.toml"),
              "error: 'unfurl check' takes one scene file, got 2 (scenes/seven_bar.toml?)\n");
  ExpectError(RunUnfurl("solve"), "error: 'unfurl solve' needs a scene file (unfurl solve --help)\n");
  ExpectError(RunUnfurl("check"), "error: 'unfurl check' needs a scene file (unfurl check --help)\n");
}

TEST(CliMessagesTest, StillNeedsAnInstantAndAnOutput) {
  const fs::path dir = ScratchDir("cli_messages_still");
  const std::string out = " -o " + (dir / "a.png").string();
  ExpectError(RunUnfurl("still scenes/six_bar.toml" + out),
              "error: 'unfurl still' needs --at FRACTION (0 stowed .. 1 deployed) or --figure NAME\n");
  ExpectError(RunUnfurl("still scenes/six_bar.toml --at 0.5 --figure deployed_iso" + out),
              "error: 'unfurl still': give --at or --figure, not both (a figure has its own instant)\n");
  ExpectError(RunUnfurl("still scenes/six_bar.toml --at 0.5"), "error: 'unfurl still' needs -o FILE.png\n");
  EXPECT_FALSE(fs::exists(dir / "a.png"));
}

TEST(CliMessagesTest, AssetsTakesNoFile) {
  const fs::path dir = ScratchDir("cli_messages_assets");
  ExpectError(RunUnfurl("assets rib.glb --out " + dir.string()), "error: 'unfurl assets' takes no file, only --out DIR\n");
  EXPECT_TRUE(fs::is_empty(dir));
}

TEST(CliMessagesTest, AssembleArguments) {
  const fs::path dir = ScratchDir("cli_messages_assemble");
  fs::create_directories(dir / "not_a_render");
  ExpectError(RunUnfurl("assemble --out " + (dir / "out").string()),
              "error: 'unfurl assemble' needs the render folders to merge\n");
  ExpectError(RunUnfurl("assemble " + (dir / "not_a_render").string()), "error: 'unfurl assemble' needs --out DIR\n");
  ExpectError(RunUnfurl("assemble " + (dir / "not_a_render").string() + " --out " + (dir / "out").string()),
              (dir / "not_a_render").string() + ": error: no manifest.json: not the output folder of an unfurl render\n");
  EXPECT_FALSE(fs::exists(dir / "out"));
}

TEST(CliMessagesTest, CompareNeedsAFolder) {
  const fs::path dir = ScratchDir("cli_messages_compare");
  ExpectError(RunUnfurl("render scenes/six_bar.toml --compare '' --out " + dir.string()),
              "error: --compare: expected a folder of reference images, got ''\n");
  // refused before anything is drawn
  EXPECT_FALSE(fs::exists(dir / "frames"));
  EXPECT_FALSE(fs::exists(dir / "manifest.json"));
}

TEST(CliMessagesTest, AReflectorNeedsThreeRibs) {
  // the one-rib linkage scene with the six-bar scene's [reflector]: no gores between one rib
  const std::string reflector = "\n[reflector]\nfocal_length_mm = 1600.0\nvertex_height_mm = 271.234375\n"
                                "inner_radius_mm = 100.0\nrim_radius_mm = 1200.0\n";
  const std::string text = SceneText("six_bar_linkage") + reflector;
  const std::string path = WriteText(ScratchDir("cli_messages_reflector") / "one_rib.toml", text);
  ExpectError(RunUnfurl("check " + path), path + ":" + std::to_string(LineOf(text, "[reflector]")) +
                                              ":1: error: [reflector] needs at least 3 ribs to hang gores between, "
                                              "the scene has 1\n");
}

// the six-bar scene with a [ring] and `more` after it: the seven-bar ring between its ribs
std::string RingScene(const std::string& ring) {
  std::string text = SceneText("six_bar");
  text.replace(text.find("name = \"six_bar\""), 16, "name = \"ring\"");
  return text + "\n[ring]\nmount_distance_mm = 400.0\n" + ring;
}

TEST(CliMessagesTest, ARingWhoseLegsLeaveTheStrokeNamesTheSlider) {
  const fs::path dir = ScratchDir("cli_messages_stroke");
  // the design's legs run 124.09 .. 359.71 mm (docs/seven-bar.md): a stroke from 200 mm cannot hold them
  std::string text = RingScene("stroke_min_mm = 200.0\n");
  std::string path = WriteText(dir / "design.toml", text);
  ExpectError(RunUnfurl("check " + path),
              path + ":" + std::to_string(LineOf(text, "[ring]")) +
                  ":1: error: joint 'loop0_slider': the leg needs 124.0937 mm (at 76.68 deg) to 359.7072 mm (at "
                  "0.5715 deg), outside the stroke [200, 400] mm\n");
  // a tilted joint lengthens loop 3's leg past the stroke late in the deployment
  text = RingScene("mobility = 1\n\n[[ring_perturbation]]\njoint = \"loop3_u1\"\nkind = \"axis_tilt\"\n"
                   "direction = [1.0, 0.0, 0.0]\namount = 89.0\n");
  path = WriteText(dir / "tilted.toml", text);
  const RunResult r = RunUnfurl("check " + path);
  EXPECT_EQ(r.exit_code, 2) << r.err;
  EXPECT_EQ(r.err.rfind(path + ":" + std::to_string(LineOf(text, "[ring]")) + ":1: error: joint 'loop3_slider': leg ", 0), 0u)
      << r.err;
  EXPECT_NE(r.err.find(" is outside the stroke [15, 400] mm\n"), std::string::npos) << r.err;
  EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << r.err;
}

TEST(CliMessagesTest, ARingThatCannotCloseNamesItsTableAndJoints) {
  // loop 3's first universal-joint axis tilted 89 deg toward the rib's normal: the ring's loops
  // cannot all close once the ribs start to move
  const std::string text = RingScene("mobility = 1\nstroke_max_mm = 5000.0\n\n[[ring_perturbation]]\n"
                                     "joint = \"loop3_u1\"\nkind = \"axis_tilt\"\ndirection = [0.0, 0.0, 1.0]\n"
                                     "amount = 89.0\n");
  const std::string path = WriteText(ScratchDir("cli_messages_ring") / "tilt.toml", text);
  const RunResult r = RunUnfurl("check " + path);
  EXPECT_EQ(r.exit_code, 2) << r.err;
  const std::string head = path + ":" + std::to_string(LineOf(text, "[ring]")) + ":1: error: seven-bar ring does not close at t = ";
  EXPECT_EQ(r.err.rfind(head, 0), 0u) << r.err;
  EXPECT_NE(r.err.find("the joints cannot all close (joints "), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("loop3_u1"), std::string::npos) << r.err;
  EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << r.err;
}

}  // namespace
}  // namespace unfurl
