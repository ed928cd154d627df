// Tests of scene/scene_parser.cpp's camera paths ([[view]] orbit_deg, dolly_to, [[view.keyframe]]),
// part labels ([[label]]) and legends ([[legend]], legend = true): values and every error's text.
#include <gtest/gtest.h>

#include <string>
#include <string_view>

#include "scene/parse_error.h"
#include "scene/scene_parser.h"

namespace unfurl {
namespace {

using testing::ErrorOf;

// the default six-bar drive runs from t = 0 to 8 s
const std::string kView = "[[view]]\nname = \"a\"\n";

TEST(SceneParserViewPathTest, OrbitAndDollyDefaultToAStillCamera) {
  const ViewDesc still = ParseScene("", "s.toml").views[0];
  EXPECT_EQ(still.orbit_deg.value, 0.0);
  EXPECT_EQ(still.dolly_to.value, 1.0);
  EXPECT_TRUE(still.keyframes.empty());
  EXPECT_FALSE(still.legend.value);
  const ViewDesc v = ParseScene(kView + "orbit_deg = 90\ndolly_to = 0.8\nlegend = true\n", "s.toml").views[0];
  EXPECT_EQ(v.orbit_deg.value, 90.0);
  EXPECT_EQ(v.dolly_to.value, 0.8);
  EXPECT_TRUE(v.legend.value);
}

TEST(SceneParserViewPathTest, KeyframesByTimeOrShare) {
  const ViewDesc v = ParseScene(kView +
                                    "[[view.keyframe]]\nt_s = 0\nazimuth_deg = -60\n"
                                    "[[view.keyframe]]\nat = 0.5\nelevation_deg = 40\ndistance = 0.9\n",
                                "s.toml")
                         .views[0];
  ASSERT_EQ(v.keyframes.size(), 2u);
  EXPECT_EQ(v.keyframes[0].t_s.value, 0.0);
  EXPECT_EQ(v.keyframes[1].t_s.value, 4.0);  // half of 0..8 s
  EXPECT_EQ(v.keyframes[1].azimuth_deg.value, -60.0);  // the view's where left out
  EXPECT_EQ(v.keyframes[1].elevation_deg.value, 40.0);
  EXPECT_EQ(v.keyframes[1].distance.value, 0.9);
  EXPECT_EQ(v.keyframes[1].loc.line, 6);
}

TEST(SceneParserViewPathErrorTest, UnknownKeyframeKeySuggestsTheNearest) {
  EXPECT_EQ(ErrorOf(kView + "[[view.keyframe]]\nt_s = 1\nazimuth_dg = 10\n"),
            "s.toml:5:1: error: unknown key 'azimuth_dg' in [[view.keyframe]]; did you mean 'azimuth_deg'?");
  EXPECT_EQ(ErrorOf(kView + "orbit = 90\n"), "s.toml:3:1: error: unknown key 'orbit' in [[view]]; did you mean 'orbit_deg'?");
  EXPECT_EQ(ErrorOf(kView + "doly_to = 0.5\n"),
            "s.toml:3:1: error: unknown key 'doly_to' in [[view]]; did you mean 'dolly_to'?");
}

TEST(SceneParserViewPathErrorTest, KeyframesOutOfOrder) {
  EXPECT_EQ(ErrorOf(kView + "[[view.keyframe]]\nt_s = 4\n[[view.keyframe]]\nt_s = 2\n"),
            "s.toml:6:7: error: keyframes out of order: t = 2 s comes after t = 4 s (line 3); a view's keyframes "
            "must be in increasing time");
  EXPECT_EQ(ErrorOf(kView + "[[view.keyframe]]\nat = 0.5\n[[view.keyframe]]\nt_s = 4\n"),
            "s.toml:6:7: error: keyframes out of order: t = 4 s comes after t = 4 s (line 3); a view's keyframes "
            "must be in increasing time");
}

TEST(SceneParserViewPathErrorTest, KeyframeTimeOutsideTheAnimation) {
  EXPECT_EQ(ErrorOf(kView + "[[view.keyframe]]\nt_s = 9\n"),
            "s.toml:4:7: error: keyframe time t_s = 9 s is outside the animation (0 to 8 s)");
  EXPECT_EQ(ErrorOf(kView + "[[view.keyframe]]\nat = 1.5\n"), "s.toml:4:6: error: 'at' must be in [0, 1], got 1.5");
  EXPECT_EQ(ErrorOf(kView + "[[view.keyframe]]\nazimuth_deg = 3\n"),
            "s.toml:3:1: error: a keyframe needs its time: 't_s' (s) or 'at' (0 stowed .. 1 deployed)");
  EXPECT_EQ(ErrorOf(kView + "[[view.keyframe]]\nt_s = 1\nat = 0.5\n"),
            "s.toml:3:1: error: a keyframe gives 't_s' or 'at', not both");
}

TEST(SceneParserViewPathErrorTest, KeyframeUpMustNotBeZero) {
  EXPECT_EQ(ErrorOf(kView + "[[view.keyframe]]\nt_s = 1\nposition_mm = [0, -3000, 500]\nup = [0, 0, 0]\n"),
            "s.toml:6:6: error: 'up' must not be zero");
  EXPECT_EQ(ErrorOf(kView + "[[view.keyframe]]\nt_s = 1\nposition_mm = [0, 0, 3000]\ntarget_mm = [0, 0, 0]\n"),
            "s.toml:3:1: error: 'up' is along the line of sight from 'position_mm' to 'target_mm'");
}

TEST(SceneParserViewPathErrorTest, OnePathKindAView) {
  EXPECT_EQ(ErrorOf(kView + "orbit_deg = 90\n[[view.keyframe]]\nt_s = 1\n"),
            "s.toml:3:13: error: 'orbit_deg' and 'dolly_to' and [[view.keyframe]] both move the camera: use one or "
            "the other");
  EXPECT_EQ(ErrorOf(kView + "[[view.keyframe]]\nt_s = 1\n[[view.keyframe]]\nt_s = 2\nposition_mm = [0, -3000, 500]\n"),
            "s.toml:5:1: error: this keyframe is placed by 'position_mm', the one at line 3 by azimuth, elevation and "
            "distance: a view's keyframes use one kind");
  EXPECT_EQ(ErrorOf(kView + "position_mm = [0, -3000, 500]\norbit_deg = 30\n"),
            "s.toml:4:13: error: 'orbit_deg' and 'dolly_to' move a camera framed by azimuth and elevation; this view "
            "is placed by 'position_mm' (use [[view.keyframe]] instead)");
  EXPECT_EQ(ErrorOf(kView + "dolly_to = 0\n"), "s.toml:3:12: error: 'dolly_to' must be positive, got 0");
  EXPECT_EQ(ErrorOf(kView + "[[view.keyframe]]\nt_s = 1\ndistance = -1\n"),
            "s.toml:5:12: error: 'distance' must be positive, got -1");
}

TEST(SceneParserLabelTest, LabelsAndLegendEntries) {
  const SceneDesc scene = ParseScene(kView +
                                         "[[label]]\ntext = \"feed\"\npoint_mm = [0, 0, 1800]\nviews = [\"a\"]\n"
                                         "[[legend]]\ntext = \"knit\"\ncolor = [1, 0.8, 0]\n",
                                     "s.toml");
  ASSERT_EQ(scene.labels.size(), 1u);
  EXPECT_EQ(scene.labels[0].text.value, "feed");
  EXPECT_TRUE(scene.labels[0].has_point);
  EXPECT_EQ(scene.labels[0].point_mm.value, Eigen::Vector3d(0, 0, 1800));
  EXPECT_EQ(scene.labels[0].views.value, std::vector<std::string>{"a"});
  ASSERT_EQ(scene.legend.size(), 1u);
  EXPECT_EQ(scene.legend[0].color.value, Eigen::Vector3d(1, 0.8, 0));
}

TEST(SceneParserLabelErrorTest, EveryLabelMistakeIsNamed) {
  const std::string part = "[[part]]\nname = \"hub\"\nfile = \"hub.glb\"\nbody = \"hub\"\n";
  EXPECT_EQ(ErrorOf(kView + "[[label]]\ntext = \"x\"\npointmm = [0, 0, 0]\n"),
            "s.toml:5:1: error: unknown key 'pointmm' in [[label]]; did you mean 'point_mm'?");
  EXPECT_EQ(ErrorOf(part + "[[label]]\ntext = \"x\"\npart = \"hbu\"\n"),
            "s.toml:7:8: error: unknown part 'hbu'; did you mean 'hub'?");
  EXPECT_EQ(ErrorOf("[[view]]\nname = \"iso\"\n[[label]]\ntext = \"x\"\npoint_mm = [0, 0, 0]\nviews = [\"isoo\"]\n"),
            "s.toml:6:9: error: unknown view 'isoo'; did you mean 'iso'?");
  EXPECT_EQ(ErrorOf("[[label]]\ntext = \"x\"\n"),
            "s.toml:1:1: error: a label needs its anchor: 'part' (with 'point_mm' in its frame, or its centre) or "
            "'point_mm' (a world point)");
  EXPECT_EQ(ErrorOf("[[label]]\npoint_mm = [0, 0, 0]\n"), "s.toml:1:1: error: missing required key 'text' in [[label]]");
  EXPECT_EQ(ErrorOf(part + "[[label]]\ntext = \"x\"\npart = \"hub\"\nrib = 8\n"),
            "s.toml:8:7: error: 'rib' must be in [0, 7], got 8");
  EXPECT_EQ(ErrorOf("[[legend]]\ntext = \"x\"\n"), "s.toml:1:1: error: missing required key 'color' in [[legend]]");
  EXPECT_EQ(ErrorOf("[[legend]]\ntext = \"x\"\ncolour = [1, 1, 1]\n"),
            "s.toml:3:1: error: unknown key 'colour' in [[legend]]; did you mean 'color'?");
}

}  // namespace
}  // namespace unfurl
