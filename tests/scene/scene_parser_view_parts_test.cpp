// Tests of scene/scene_parser.cpp's per-view part selection ([[view]] show, hide, ribs): values and
// every error's text and line.
#include <gtest/gtest.h>

#include <string>
#include <string_view>

#include "scene/parse_error.h"
#include "scene/scene_parser.h"

namespace unfurl {
namespace {

using testing::ErrorOf;

// two parts (lines 1-7) and a view (line 8 on); parts are read lexically, no file is opened
const std::string kParts =
    "[[part]]\nname = \"latch pin\"\nfile = \"pin.glb\"\nbody = \"bay\"\n"
    "[[part]]\nname = \"slider\"\nfile = \"slider.glb\"\nbody = \"slider\"\n";
const std::string kView = kParts + "[[view]]\nname = \"latch\"\n";

TEST(SceneParserViewPartsTest, ShowHideAndRibsKeepTheirNamesAndLines) {
  const ViewDesc all = ParseScene(kView, "s.toml").views[0];
  EXPECT_TRUE(all.show.empty());
  EXPECT_TRUE(all.hide.empty());
  EXPECT_TRUE(all.ribs.empty());
  const ViewDesc v = ParseScene(kView + "show = [\"latch pin\", \"slider\"]\nribs = [0, 7]\n", "s.toml").views[0];
  ASSERT_EQ(v.show.size(), 2u);
  EXPECT_EQ(v.show[1].value, "slider");
  EXPECT_EQ(v.show[1].loc.line, 11);
  EXPECT_EQ(v.show[1].loc.column, 22);
  ASSERT_EQ(v.ribs.size(), 2u);
  EXPECT_EQ(v.ribs[1].value, 7);
  const ViewDesc h = ParseScene(kView + "hide = [\"slider\"]\n", "s.toml").views[0];
  ASSERT_EQ(h.hide.size(), 1u);
  EXPECT_EQ(h.hide[0].value, "slider");
}

TEST(SceneParserViewPartsTest, ReflectorAndRopesAreNamesWhereTheSceneDrawsThem) {
  const std::string reflector = "[reflector]\n[rope]\n" + kView + "hide = [\"reflector\", \"ropes\"]\n";
  EXPECT_EQ(ParseScene(reflector, "s.toml").views[0].hide.size(), 2u);
  // a torsion-spring scene has its ropes without a [rope] table
  EXPECT_EQ(ErrorOf("[mechanism]\ntype = \"torsion_spring\"\n[[view]]\nname = \"v\"\nshow = [\"ropes\"]\n"), "no error");
  // without a [reflector], there is none to name
  EXPECT_EQ(ErrorOf(kView + "hide = [\"reflector\"]\n"),
            "s.toml:11:9: error: view 'latch': hide: no part named 'reflector' (the scene has: latch pin, slider)");
}

TEST(SceneParserViewPartsErrorTest, AnUnknownNameSuggestsTheNearest) {
  EXPECT_EQ(ErrorOf(kView + "show = [\"latch pin\", \"latch pn\"]\n"),
            "s.toml:11:22: error: view 'latch': show: no part named 'latch pn' (did you mean 'latch pin'?)");
  EXPECT_EQ(ErrorOf(kView + "hide = [\"slidr\"]\n"),
            "s.toml:11:9: error: view 'latch': hide: no part named 'slidr' (did you mean 'slider'?)");
  EXPECT_EQ(ErrorOf("[rope]\n" + kView + "hide = [\"rope\"]\n"),
            "s.toml:12:9: error: view 'latch': hide: no part named 'rope' (did you mean 'ropes'?)");
}

TEST(SceneParserViewPartsErrorTest, ShowAndHideTogetherAreRefusedAtTheSecond) {
  EXPECT_EQ(ErrorOf(kView + "show = [\"slider\"]\nhide = [\"latch pin\"]\n"),
            "s.toml:12:8: error: view 'latch': 'show' and 'hide' both given: use one ('show' draws only the parts "
            "it names, 'hide' all but those)");
  EXPECT_EQ(ErrorOf(kView + "hide = [\"latch pin\"]\nfov_deg = 20\nshow = [\"slider\"]\n"),
            "s.toml:13:8: error: view 'latch': 'show' and 'hide' both given: use one ('show' draws only the parts "
            "it names, 'hide' all but those)");
}

TEST(SceneParserViewPartsErrorTest, EmptyListsAndBadValues) {
  EXPECT_EQ(ErrorOf(kView + "show = []\n"), "s.toml:11:8: error: view 'latch': 'show' names no part: the view would be empty");
  EXPECT_EQ(ErrorOf(kView + "show = \"slider\"\n"), "s.toml:11:8: error: 'show' must be an array of strings");
  EXPECT_EQ(ErrorOf(kView + "hide = [\"\"]\n"), "s.toml:11:9: error: 'hide' must be an array of non-empty strings");
  EXPECT_EQ(ErrorOf(kView + "ribs = [0, 8]\n"), "s.toml:11:12: error: 'ribs' must hold integers in [0, 7], got 8");
  EXPECT_EQ(ErrorOf(kView + "ribs = [1.0]\n"), "s.toml:11:9: error: 'ribs' must be an array of integers");
  EXPECT_EQ(ErrorOf(kView + "ribs = []\n"), "s.toml:11:8: error: view 'latch': 'ribs' names no rib (leave it out for all)");
  EXPECT_EQ(ErrorOf(kView + "shw = [\"slider\"]\n"), "s.toml:11:1: error: unknown key 'shw' in [[view]]; did you mean 'show'?");
}

TEST(SceneParserViewPartsTest, CloseUpFramingAndFiguresOnly) {
  const ViewDesc all = ParseScene(kView, "s.toml").views[0];
  EXPECT_FALSE(all.figures_only.value);
  EXPECT_TRUE(all.frame_at.empty());
  EXPECT_TRUE(all.frame_on.empty());
  EXPECT_FALSE(ParseScene("", "s.toml").views[0].figures_only.value);  // the default view
  const ViewDesc v =
      ParseScene(kView + "figures_only = true\nframe_at = [1.0, 0]\nframe_on = [\"latch pin\"]\n", "s.toml").views[0];
  EXPECT_TRUE(v.figures_only.value);
  ASSERT_EQ(v.frame_at.size(), 2u);
  EXPECT_EQ(v.frame_at[1].value, 0.0);
  ASSERT_EQ(v.frame_on.size(), 1u);
  EXPECT_EQ(v.frame_on[0].loc.line, 13);
  const ViewDesc e = ParseScene(kView + "ribs = [1]\nevery_rib = [\"slider\"]\n", "s.toml").views[0];
  ASSERT_EQ(e.every_rib.size(), 1u);
  EXPECT_EQ(e.every_rib[0].value, "slider");
}

TEST(SceneParserViewPartsErrorTest, CloseUpFramingErrors) {
  EXPECT_EQ(ErrorOf(kView + "frame_at = [1.5]\n"), "s.toml:11:13: error: 'frame_at' must hold numbers in [0, 1], got 1.5");
  EXPECT_EQ(ErrorOf(kView + "frame_at = []\n"),
            "s.toml:11:12: error: view 'latch': 'frame_at' names no instant (leave it out for stowed to deployed)");
  EXPECT_EQ(ErrorOf(kView + "frame_on = [\"latch pins\"]\n"),
            "s.toml:11:13: error: view 'latch': frame_on: no part named 'latch pins' (did you mean 'latch pin'?)");
  EXPECT_EQ(ErrorOf(kView + "hide = [\"slider\"]\nframe_on = [\"slider\"]\n"),
            "s.toml:12:13: error: view 'latch': frame_on: 'slider' is not drawn by this view (it is in 'hide')");
  EXPECT_EQ(ErrorOf(kView + "show = [\"latch pin\"]\nframe_on = [\"slider\"]\n"),
            "s.toml:12:13: error: view 'latch': frame_on: 'slider' is not drawn by this view (it is not in 'show')");
  EXPECT_EQ(ErrorOf(kView + "position_mm = [0, -900, 300]\nframe_at = [1]\n"),
            "s.toml:12:12: error: view 'latch': 'frame_at' and 'frame_on' frame an automatic camera; this one is "
            "placed by 'position_mm'");
  EXPECT_EQ(ErrorOf(kView + "figures_only = 1\n"), "s.toml:11:16: error: 'figures_only' must be true or false");
  EXPECT_EQ(ErrorOf(kView + "every_rib = [\"slider\"]\n"),
            "s.toml:11:13: error: view 'latch': 'every_rib' exempts names from 'ribs', which this view does not give");
  EXPECT_EQ(ErrorOf(kView + "ribs = [0]\nevery_rib = [\"slidr\"]\n"),
            "s.toml:12:14: error: view 'latch': every_rib: no part named 'slidr' (did you mean 'slider'?)");
}

TEST(SceneParserViewPartsTest, RibsOfGivesANameItsOwnInstances) {
  const ViewDesc v =
      ParseScene(kView + "ribs = [0]\nribs_of = { \"slider\" = [1, 2], \"latch pin\" = [3] }\n", "s.toml").views[0];
  ASSERT_EQ(v.ribs_of.size(), 2u);
  EXPECT_EQ(v.ribs_of[0].name.value, "slider");  // in file order
  ASSERT_EQ(v.ribs_of[0].ribs.size(), 2u);
  EXPECT_EQ(v.ribs_of[0].ribs[1].value, 2);
  EXPECT_EQ(v.ribs_of[1].name.value, "latch pin");
  EXPECT_EQ(v.ribs_of[1].name.loc.line, 12);
}

TEST(SceneParserViewPartsErrorTest, RibsOfErrors) {
  EXPECT_EQ(ErrorOf(kView + "ribs_of = [0]\n"),
            "s.toml:11:11: error: 'ribs_of' must be a table of names and arrays of integers");
  EXPECT_EQ(ErrorOf(kView + "ribs_of = { \"slider\" = 1 }\n"),
            "s.toml:11:24: error: 'ribs_of': 'slider' must be an array of integers");
  EXPECT_EQ(ErrorOf(kView + "ribs_of = { \"slider\" = [0.5] }\n"),
            "s.toml:11:25: error: 'ribs_of': 'slider' must be an array of integers");
  EXPECT_EQ(ErrorOf(kView + "ribs_of = { \"slider\" = [9] }\n"),
            "s.toml:11:25: error: 'ribs_of': 'slider' must hold integers in [0, 7], got 9");
  EXPECT_EQ(ErrorOf(kView + "ribs_of = { \"sldier\" = [1] }\n"),
            "s.toml:11:13: error: view 'latch': ribs_of: no part named 'sldier' (did you mean 'slider'?)");
  // a part on the hub, the knit and the six-bar's rope loop are drawn once
  EXPECT_EQ(ErrorOf("[[part]]\nname = \"plate\"\nfile = \"p.glb\"\nbody = \"hub\"\n" + kView +
                    "ribs_of = { \"plate\" = [1] }\n"),
            "s.toml:15:13: error: view 'latch': ribs_of: 'plate' is drawn once, not on every rib: it has no instances "
            "to choose");
  EXPECT_EQ(ErrorOf("[rope]\n" + kView + "ribs_of = { \"ropes\" = [1] }\n"),
            "s.toml:12:13: error: view 'latch': ribs_of: 'ropes' is drawn once, not on every rib: it has no instances "
            "to choose");
  EXPECT_EQ(ErrorOf("[mechanism]\ntype = \"torsion_spring\"\n[[view]]\nname = \"v\"\nribs_of = { \"ropes\" = [1] }\n"),
            "no error");
}

}  // namespace
}  // namespace unfurl
