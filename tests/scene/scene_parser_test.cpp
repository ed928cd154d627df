// Tests of scene/scene_parser.cpp: the default scene's values and locations, defaults, part paths,
// and the exact text of every error message.
#include "scene/parse_error.h"
#include "scene/scene_parser.h"

#include <gtest/gtest.h>

#include <fstream>

#include <string>
#include <string_view>

namespace unfurl {
namespace {

// The message ParseScene throws for `text`, or "no error".
using testing::ErrorOf;

bool EndsWith(const std::string& s, std::string_view suffix) {
  return s.size() >= suffix.size() &&
         s.compare(s.size() - suffix.size(), suffix.size(), suffix) == 0;
}

TEST(SceneParserTest, DefaultSceneHasTheThesisValues) {
  const std::string path = std::string(UNFURL_SOURCE_DIR) + "/scenes/six_bar.toml";
  const SceneDesc scene = LoadScene(path);
  EXPECT_EQ(scene.path, path);
  EXPECT_EQ(scene.name.value, "six_bar");
  EXPECT_EQ(scene.mechanism.type.value, "six_bar");
  EXPECT_EQ(scene.mechanism.L0_mm.value, 60.0);
  EXPECT_EQ(scene.mechanism.L4_mm.value, 210.0);
  EXPECT_EQ(scene.mechanism.L4_mm.loc.file, path);
  EXPECT_EQ(scene.mechanism.L4_mm.loc.line, 15);
  EXPECT_EQ(scene.mechanism.L4_mm.loc.column, 9);
  EXPECT_EQ(scene.mechanism.loc.line, 10);
  EXPECT_EQ(scene.mechanism.gamma_deg.value, 70.0);
  EXPECT_EQ(scene.mechanism.branch.value, "open");
  EXPECT_EQ(scene.drive.theta1_rate_deg_s.value, 9.0);
  EXPECT_EQ(scene.drive.t_end_s.value, 8.0);
  EXPECT_EQ(scene.layout.ribs.value, 8);
  EXPECT_EQ(scene.layout.azimuth0_deg.value, 22.5);
  EXPECT_EQ(scene.render.width.value, 960);
  EXPECT_EQ(scene.render.height.value, 540);
  EXPECT_EQ(scene.render.msaa.value, 4);
  EXPECT_EQ(scene.render.png_level.value, 1);  // the fastest, with no filter
  EXPECT_EQ(scene.render.background_top.value, Eigen::Vector3d(0.32, 0.40, 0.52));
  ASSERT_EQ(scene.views.size(), 5u);
  EXPECT_EQ(scene.views[0].name.value, "iso");
  EXPECT_EQ(scene.views[0].fov_deg.value, 30.0);
  EXPECT_EQ(scene.views[1].name.value, "review");  // labelled, with the legend
  EXPECT_TRUE(scene.views[1].legend.value);
  EXPECT_FALSE(scene.views[1].figures_only.value);
  // the close-ups of the thesis's Figs 3.7, 3.9-3.11: figures alone, each drawing some of the parts
  for (std::size_t i = 2; i < scene.views.size(); ++i) {
    EXPECT_TRUE(scene.views[i].figures_only.value) << scene.views[i].name.value;
    EXPECT_NE(scene.views[i].show.empty(), scene.views[i].hide.empty()) << scene.views[i].name.value;
  }
  EXPECT_EQ(scene.labels.size(), 6u + 5u + 1u + 5u);  // review, latch, mechanism, six-bar and rope
  ASSERT_EQ(scene.parts.size(), 23u);
  EXPECT_EQ(scene.parts[0].name.value, "base plate");
  // the first [[part]] header's line, found in the file rather than written here
  std::ifstream in(path);
  int line = 0, first_part_line = 0;
  for (std::string text; std::getline(in, text) && first_part_line == 0;) {
    ++line;
    if (text == "[[part]]") first_part_line = line;
  }
  EXPECT_EQ(scene.parts[0].loc.line, first_part_line);
  const PartDesc& rib = scene.parts[9];
  EXPECT_EQ(rib.body.value, "rocker");
  EXPECT_EQ(rib.material.value, "honeycomb");
  EXPECT_EQ(rib.file.value, "../assets/rib.glb");
  EXPECT_TRUE(EndsWith(rib.resolved_path, "/assets/rib.glb")) << rib.resolved_path;
  EXPECT_EQ(rib.resolved_path.find(".."), std::string::npos) << rib.resolved_path;
  EXPECT_EQ(rib.rotate_deg.value, Eigen::Vector3d(0.0, 0.0, -0.5715));
  EXPECT_EQ(rib.translate_mm.value, Eigen::Vector3d::Zero());
  EXPECT_FALSE(rib.has_color);
}

TEST(SceneParserTest, EmptySceneTakesEveryDefault) {
  const SceneDesc scene = ParseScene("", "scenes/empty.toml");
  EXPECT_EQ(scene.dir, "scenes");
  EXPECT_EQ(scene.name.value, "empty");
  EXPECT_EQ(scene.title.value, "empty");
  EXPECT_EQ(scene.mechanism.type.value, "six_bar");
  EXPECT_EQ(scene.mechanism.L1_mm.value, 175.0);
  EXPECT_EQ(scene.mechanism.C4_mm.value, 200.0);
  EXPECT_EQ(scene.mechanism.L1_mm.loc.file, "scenes/empty.toml");
  EXPECT_EQ(scene.mechanism.L1_mm.loc.line, 0);
  EXPECT_EQ(scene.drive.t_start_s.value, 0.0);
  EXPECT_EQ(scene.drive.t_end_s.value, 8.0);
  EXPECT_EQ(scene.layout.ribs.value, 8);
  EXPECT_EQ(scene.layout.p1_radius_mm.value, 270.0);
  EXPECT_EQ(scene.layout.azimuth0_deg.value, 0.0);
  EXPECT_EQ(scene.render.frames.value, 24);
  EXPECT_EQ(scene.render.background_bottom.value, Eigen::Vector3d(0.86, 0.88, 0.90));
  ASSERT_EQ(scene.views.size(), 1u);
  EXPECT_EQ(scene.views[0].name.value, "iso");
  EXPECT_EQ(scene.views[0].azimuth_deg.value, -60.0);
  EXPECT_EQ(scene.views[0].elevation_deg.value, 24.0);
  EXPECT_EQ(scene.views[0].loc.line, 0);
  EXPECT_TRUE(scene.parts.empty());
}

TEST(SceneParserTest, OmittedKeyIsLocatedAtItsTableHeader) {
  const SceneDesc scene = ParseScene(R"(
  [mechanism]
L0_mm = 61
)",
                                     "s.toml");
  EXPECT_EQ(scene.mechanism.L0_mm.value, 61.0);  // an integer where a float is expected
  EXPECT_EQ(scene.mechanism.L0_mm.loc.line, 3);
  EXPECT_EQ(scene.mechanism.L0_mm.loc.column, 9);
  EXPECT_EQ(scene.mechanism.L1_mm.loc.line, 2);
  EXPECT_EQ(scene.mechanism.L1_mm.loc.column, 3);
}

TEST(SceneParserTest, TitleDefaultsToName) {
  const SceneDesc scene = ParseScene("[scene]\nname = \"demo-1.b\"\n", "x/y.toml");
  EXPECT_EQ(scene.name.value, "demo-1.b");
  EXPECT_EQ(scene.title.value, "demo-1.b");
  EXPECT_EQ(scene.title.loc.line, 2);
}

TEST(SceneParserTest, DefaultNameFromAnUnsafeStemIsMadeSafe) {
  EXPECT_EQ(ParseScene("", "my scene.toml").name.value, "my_scene");
}

TEST(SceneParserTest, PartFilesResolveAgainstTheSceneFolder) {
  const std::string text = R"(
[[part]]
name = "a"
file = "../assets/a.glb"
body = "hub"
[[part]]
name = "b"
file = "/opt/parts/./b.glb"
body = "rocker"
material = "brass"
color = [1, 0.5, 0]
translate_mm = [1, 2, 3]
)";
  const SceneDesc scene = ParseScene(text, "scenes/deep/s.toml");
  ASSERT_EQ(scene.parts.size(), 2u);
  EXPECT_EQ(scene.parts[0].resolved_path, "scenes/assets/a.glb");
  EXPECT_EQ(scene.parts[0].material.value, "aluminium");
  EXPECT_EQ(scene.parts[0].material.loc.line, 2);
  EXPECT_FALSE(scene.parts[0].has_color);
  EXPECT_EQ(scene.parts[1].resolved_path, "/opt/parts/./b.glb");
  EXPECT_TRUE(scene.parts[1].has_color);
  EXPECT_EQ(scene.parts[1].color.value, Eigen::Vector3d(1.0, 0.5, 0.0));
  EXPECT_EQ(scene.parts[1].translate_mm.value, Eigen::Vector3d(1.0, 2.0, 3.0));

  // a scene in the working directory: its folder is "."
  const SceneDesc here = ParseScene(text, "s.toml");
  EXPECT_EQ(here.dir, ".");
  EXPECT_EQ(here.parts[0].resolved_path, "../assets/a.glb");
}

TEST(SceneParserTest, SeveralViews) {
  const SceneDesc scene = ParseScene(R"(
[[view]]
name = "front"
azimuth_deg = 0
[[view]]
name = "top"
elevation_deg = 89
fov_deg = 45.5
)",
                                     "s.toml");
  ASSERT_EQ(scene.views.size(), 2u);
  EXPECT_EQ(scene.views[0].name.value, "front");
  EXPECT_EQ(scene.views[0].azimuth_deg.value, 0.0);
  EXPECT_EQ(scene.views[0].elevation_deg.value, 24.0);
  EXPECT_EQ(scene.views[1].elevation_deg.value, 89.0);
  EXPECT_EQ(scene.views[1].fov_deg.value, 45.5);
  EXPECT_EQ(scene.views[1].loc.line, 5);
}

TEST(SceneParserTest, ViewOverlaysAreOffUnlessAsked) {
  const SceneDesc scene = ParseScene(R"(
[[view]]
name = "plain"
[[view]]
name = "annotated"
caption = true
scale_bar = true
)",
                                     "s.toml");
  ASSERT_EQ(scene.views.size(), 2u);
  EXPECT_FALSE(scene.views[0].caption.value);
  EXPECT_FALSE(scene.views[0].scale_bar.value);
  EXPECT_TRUE(scene.views[1].caption.value);
  EXPECT_TRUE(scene.views[1].scale_bar.value);
  EXPECT_EQ(scene.views[1].scale_bar.loc.line, 7);
  // the view made when there is none has neither
  const SceneDesc none = ParseScene("", "s.toml");
  EXPECT_FALSE(none.views[0].caption.value);
  EXPECT_FALSE(none.views[0].scale_bar.value);
}

// error paths: each checks the whole message

TEST(SceneParserErrorTest, MissingFile) {
  try {
    LoadScene("no/such/scene.toml");
    FAIL() << "no error";
  } catch (const InputError& e) {
    EXPECT_STREQ(e.what(),
                 "no/such/scene.toml: error: cannot open scene file: No such file or directory");
    EXPECT_EQ(e.loc().line, 0);
  }
}

TEST(SceneParserErrorTest, FolderIsNotAScene) {
  try {
    LoadScene(UNFURL_SOURCE_DIR);
    FAIL() << "no error";
  } catch (const InputError& e) {
    EXPECT_EQ(std::string(e.what()),
              std::string(UNFURL_SOURCE_DIR) + ": error: cannot open scene file: Is a directory");
  }
}

TEST(SceneParserErrorTest, MalformedToml) {
  EXPECT_EQ(ErrorOf("[mechanism]\nL0_mm = \n"),
            "s.toml:2:9: error: Error while parsing key-value pair: expected value, saw '\\n'");
  EXPECT_EQ(ErrorOf("[drive]\nt_end_s = 1\nt_end_s = 2\n"),
            "s.toml:3:11: error: Error while parsing key-value pair: cannot redefine existing "
            "integer 't_end_s'");
}

TEST(SceneParserErrorTest, UnknownKeyWithSuggestion) {
  EXPECT_EQ(ErrorOf("[mechanism]\nL0_mm = 60\n  L3_mm = 10\n"),
            "s.toml:3:3: error: unknown key 'L3_mm' in [mechanism]; did you mean 'L2_mm'?");
}

TEST(SceneParserErrorTest, UnknownKeyFarFromAnyListsTheValidKeys) {
  EXPECT_EQ(ErrorOf("[drive]\nspeed = 9\n"),
            "s.toml:2:1: error: unknown key 'speed' in [drive]; valid keys: driver, theta1_start_deg, "
            "theta1_rate_deg_s, x_start_mm, x_rate_mm_s, t_start_s, t_end_s, sample_interval_s, profile, "
            "accel_fraction, steps, hold_stowed_s, hold_deployed_s");
}

TEST(SceneParserErrorTest, RingAndItsPerturbations) {
  EXPECT_EQ(ErrorOf("[ring]\nstroke_min_mm = 50\nstroke_max_mm = 40\n"),
            "s.toml:3:17: error: 'stroke_max_mm' must be greater than stroke_min_mm (50), got 40");
  EXPECT_EQ(ErrorOf("[ring]\n[[ring_perturbation]]\njoint = \"loop0_u1\"\ndirection = [0, 0, 0]\n"),
            "s.toml:4:13: error: 'direction' must not be zero");
  EXPECT_EQ(ErrorOf("[ring]\n[[ring_perturbation]]\njoint = \"loop0_u1\"\nkind = \"bend\"\n"),
            "s.toml:4:8: error: 'kind' must be 'axis_tilt' (amount in deg) or 'point_shift' (mm), got 'bend'");
  EXPECT_EQ(ErrorOf("[[ring_perturbation]]\njoint = \"loop0_u1\"\n"),
            "s.toml:1:1: error: [[ring_perturbation]] needs a [ring] table");
  EXPECT_EQ(ErrorOf("[ring]\n[[ring_perturbation]]\namount = 0.1\n"),
            "s.toml:2:1: error: missing required key 'joint' in [[ring_perturbation]]");
}

TEST(SceneParserErrorTest, RingBodyNeedsARing) {
  EXPECT_EQ(ErrorOf("[[part]]\nname = \"leg\"\nfile = \"l.glb\"\nbody = \"ring_rod\"\n"),
            "s.toml:4:8: error: body 'ring_rod' belongs to the seven-bar ring: add a [ring] table");
}

TEST(SceneParserTest, RingIsPresentOnlyWhenGiven) {
  EXPECT_FALSE(ParseScene("", "s.toml").ring.present);
  const SceneDesc scene = ParseScene("[ring]\nmount_distance_mm = 300\n", "s.toml");
  EXPECT_TRUE(scene.ring.present);
  EXPECT_EQ(scene.ring.mount_distance_mm.value, 300.0);
  EXPECT_EQ(scene.ring.mobility.value, 1);
}

TEST(SceneParserTest, ReflectorIsPresentOnlyWhenGivenWithTheThesisDefaults) {
  EXPECT_FALSE(ParseScene("", "s.toml").reflector.present);
  const ReflectorDesc d = ParseScene("[reflector]\nvertex_height_mm = 271.234\n", "s.toml").reflector;
  EXPECT_TRUE(d.present);
  EXPECT_EQ(d.vertex_height_mm.value, 271.234);
  EXPECT_EQ(d.focal_length_mm.value, 1600.0);
  EXPECT_EQ(d.rim_radius_mm.value, 1200.0);
  EXPECT_EQ(d.edge_sample_mm.value, 25.0);
  EXPECT_EQ(d.material.value, "gold_mesh");
  EXPECT_FALSE(d.color_by_deviation.value);
}

TEST(SceneParserErrorTest, ReflectorMistakesAreNamed) {
  EXPECT_EQ(ErrorOf("[reflector]\ninner_radius_mm = 500\nrim_radius_mm = 400\n"),
            "s.toml:3:17: error: 'rim_radius_mm' must be larger than inner_radius_mm (500), got 400");
  EXPECT_EQ(ErrorOf("[reflector]\naperture_efficiency = 1.2\n"),
            "s.toml:2:23: error: 'aperture_efficiency' must be in (0, 1], got 1.2");
  EXPECT_EQ(ErrorOf("[reflector]\ndeviation_range_mm = -1\n"),
            "s.toml:2:22: error: 'deviation_range_mm' must not be negative (0: the deployed peak), got -1");
  EXPECT_EQ(ErrorOf("[reflector]\nfocal_length_mm = 0\n"),
            "s.toml:2:19: error: 'focal_length_mm' must be positive, got 0");
  EXPECT_EQ(ErrorOf("[reflector]\nedge_sample_mm = 0.01\n"),
            "s.toml:2:18: error: 'edge_sample_mm' gives more than 10000 points along a rib");
  EXPECT_EQ(ErrorOf("[reflector]\nfocal_lenght_mm = 1600\n"),
            "s.toml:2:1: error: unknown key 'focal_lenght_mm' in [reflector]; did you mean 'focal_length_mm'?");
  EXPECT_EQ(ErrorOf("[reflector]\nmaterial = \"gold\"\n").rfind("s.toml:2:12: error: unknown material 'gold'", 0), 0u);
}

TEST(SceneParserTest, FeatureLinesAreOffUnlessAsked) {
  EXPECT_FALSE(ParseScene("", "s.toml").views[0].feature_lines.value);
  EXPECT_TRUE(ParseScene("[[view]]\nname = \"a\"\nfeature_lines = true\n", "s.toml").views[0].feature_lines.value);
  EXPECT_EQ(ErrorOf("[[view]]\nname = \"a\"\nfeature_lines = 1\n"),
            "s.toml:3:17: error: 'feature_lines' must be true or false");
}

TEST(SceneParserTest, ViewPlacedByHand) {
  const ViewDesc v = ParseScene("[[view]]\nname = \"a\"\nposition_mm = [900, -1400, 700]\ntarget_mm = [0, 0, 250]\n",
                                "s.toml").views[0];
  EXPECT_TRUE(v.has_position);
  EXPECT_EQ(v.position_mm.value, Eigen::Vector3d(900, -1400, 700));
  EXPECT_EQ(v.target_mm.value, Eigen::Vector3d(0, 0, 250));
  EXPECT_EQ(v.up.value, Eigen::Vector3d::UnitZ());
  EXPECT_FALSE(ParseScene("", "s.toml").views[0].has_position);
}

TEST(SceneParserErrorTest, ViewPlacedByHandMustLookSomewhere) {
  const std::string head = "[[view]]\nname = \"a\"\n";
  EXPECT_EQ(ErrorOf(head + "target_mm = [0, 0, 1]\n"),
            "s.toml:3:13: error: 'target_mm' and 'up' place a camera with 'position_mm', which this view does not give");
  EXPECT_EQ(ErrorOf(head + "position_mm = [1, 2, 3]\ntarget_mm = [1, 2, 3]\n"),
            "s.toml:4:13: error: 'target_mm' is where the camera is ('position_mm'): it looks nowhere");
  EXPECT_EQ(ErrorOf(head + "position_mm = [0, 0, 3000]\ntarget_mm = [0, 0, 0]\n"),
            "s.toml:1:1: error: 'up' is along the line of sight from 'position_mm' to 'target_mm'");
  EXPECT_EQ(ErrorOf(head + "position_mm = [0, -3000, 0]\nup = [0, 0, 0]\n"), "s.toml:4:6: error: 'up' must not be zero");
}

TEST(SceneParserTest, ViewProjectionIsPerspectiveUnlessAsked) {
  EXPECT_EQ(ParseScene("", "s.toml").views[0].projection.value, "perspective");
  EXPECT_EQ(ParseScene("[[view]]\nname = \"front\"\nprojection = \"orthographic\"\n", "s.toml").views[0].projection.value,
            "orthographic");
  EXPECT_EQ(ErrorOf("[[view]]\nname = \"front\"\nprojection = \"ortho\"\n").rfind(
                "s.toml:3:14: error: unknown projection 'ortho'", 0),
            0u);
}

TEST(SceneParserErrorTest, LoadKeysAreTyped) {
  EXPECT_EQ(ErrorOf("[load]\ngravity = 1\n"), "s.toml:2:11: error: 'gravity' must be true or false");
  EXPECT_EQ(ErrorOf("[load]\nrib_mass_kg = -0.4\n"),
            "s.toml:2:15: error: 'rib_mass_kg' must be positive, got -0.4");
}

TEST(SceneParserErrorTest, FigureMistakesAreNamed) {
  const std::string unknown_view = ErrorOf("[[view]]\nname = \"iso\"\n[[figure]]\nname = \"a\"\nview = \"top\"\n");
  EXPECT_EQ(unknown_view.rfind("s.toml:5:8: error: ", 0), 0u) << unknown_view;
  EXPECT_NE(unknown_view.find("'top'"), std::string::npos) << unknown_view;
  EXPECT_EQ(ErrorOf("[[figure]]\nname = \"a b\"\n"),
            "s.toml:2:8: error: figure name 'a b' must be letters, digits, '_', '-' or '.' (it names figures/<name>.png)");
  EXPECT_EQ(ErrorOf("[[figure]]\nname = \"a\"\n[[figure]]\nname = \"a\"\n"), "s.toml:4:8: error: figure 'a' is named twice");
  EXPECT_EQ(ErrorOf("[[figure]]\nname = \"a\"\nat = 1.5\n"),
            "s.toml:3:6: error: 'at' is a deployment fraction, within [0, 1], got 1.5");
  EXPECT_EQ(ErrorOf("[[figure]]\nview = \"iso\"\n").rfind("s.toml:1:1: error: ", 0), 0u);  // no name
}

TEST(SceneParserErrorTest, DriverMustBeACoordinateOfTheSixBar) {
  EXPECT_EQ(ErrorOf("[drive]\nprofile = \"ramp\"\n"),
            "s.toml:2:11: error: 'profile' must be 'constant', 'trapezoid', 's_curve' or 'stepper', got 'ramp'");
  EXPECT_EQ(ErrorOf("[drive]\nprofile = \"trapezoid\"\naccel_fraction = 0.6\n"),
            "s.toml:3:18: error: 'accel_fraction' must be within (0, 0.5] (the share of the move spent speeding "
            "up, the same slowing down), got 0.6");
  EXPECT_EQ(ErrorOf("[drive]\nhold_deployed_s = -1\n"), "s.toml:2:19: error: a hold must be zero or more seconds, got -1");
  EXPECT_EQ(ErrorOf("[drive]\ndriver = \"rope\"\n"),
            "s.toml:2:10: error: 'driver' must be 'theta1' (the crank) or 'x' (the slider), got 'rope'");
  EXPECT_EQ(ErrorOf("[drive]\nsample_interval_s = 0\n"),
            "s.toml:2:21: error: 'sample_interval_s' must be positive, got 0");
}

TEST(SceneParserErrorTest, FirstUnknownKeyInFileOrderIsBlamed) {
  EXPECT_EQ(ErrorOf("[render]\nwidht = 1\nbackground = 2\n"),
            "s.toml:2:1: error: unknown key 'widht' in [render]; did you mean 'width'?");
  // a forgotten unit suffix is suggested however far the edit distance
  EXPECT_EQ(ErrorOf("[mechanism]\nL0 = 60\n"),
            "s.toml:2:1: error: unknown key 'L0' in [mechanism]; did you mean 'L0_mm'?");
}

TEST(SceneParserErrorTest, UnknownKeyInPartAndView) {
  EXPECT_EQ(ErrorOf("[[part]]\nname = \"a\"\ncolour = [1, 1, 1]\n"),
            "s.toml:3:1: error: unknown key 'colour' in [[part]]; did you mean 'color'?");
  EXPECT_EQ(ErrorOf("[[view]]\nname = \"a\"\n[[view]]\nname = \"b\"\nfov = 20\n"),
            "s.toml:5:1: error: unknown key 'fov' in [[view]]; did you mean 'fov_deg'?");
}

TEST(SceneParserErrorTest, ViewOverlayKeysAreTyped) {
  EXPECT_EQ(ErrorOf("[[view]]\nname = \"a\"\ncaption = 1\n"), "s.toml:3:11: error: 'caption' must be true or false");
  EXPECT_EQ(ErrorOf("[[view]]\nname = \"a\"\nscale_bar = \"yes\"\n"),
            "s.toml:3:13: error: 'scale_bar' must be true or false");
  EXPECT_EQ(ErrorOf("[[view]]\nname = \"a\"\nscalebar = true\n"),
            "s.toml:3:1: error: unknown key 'scalebar' in [[view]]; did you mean 'scale_bar'?");
}

TEST(SceneParserErrorTest, UnknownTable) {
  EXPECT_EQ(ErrorOf("[scene]\nname = \"a\"\n\n[mechansim]\nL0_mm = 60\n"),
            "s.toml:4:2: error: unknown table [mechansim]; did you mean [mechanism]?");
  EXPECT_EQ(ErrorOf("[[parts]]\nname = \"a\"\n"),
            "s.toml:1:3: error: unknown table [[parts]]; did you mean [[part]]?");
  EXPECT_EQ(ErrorOf("[camera]\n"),
            "s.toml:1:2: error: unknown table [camera]; valid tables: scene, mechanism, drive, "
            "layout, load, rope, ring, release, render, view, part, ring_perturbation, reflector, label, legend, figure, composite");
  EXPECT_EQ(ErrorOf("name = \"x\"\n"),
            "s.toml:1:1: error: unknown top-level key 'name'; valid tables: scene, mechanism, "
            "drive, layout, load, rope, ring, release, render, view, part, ring_perturbation, reflector, label, legend, figure, composite");
}

TEST(SceneParserErrorTest, SectionOfTheWrongKind) {
  EXPECT_EQ(ErrorOf("mechanism = 3\n"), "s.toml:1:13: error: 'mechanism' must be a table");
  EXPECT_EQ(ErrorOf("[view]\nname = \"a\"\n"),
            "s.toml:1:1: error: 'view' must be an array of tables ([[view]])");
}

TEST(SceneParserErrorTest, WrongType) {
  EXPECT_EQ(ErrorOf("[mechanism]\nL0_mm = \"60\"\n"),
            "s.toml:2:9: error: 'L0_mm' must be a number");
  EXPECT_EQ(ErrorOf("[mechanism]\nbranch = 1\n"), "s.toml:2:10: error: 'branch' must be a string");
  EXPECT_EQ(ErrorOf("[layout]\nribs = 8.0\n"), "s.toml:2:8: error: 'ribs' must be an integer");
  EXPECT_EQ(ErrorOf("[render]\nframes = 2.5\n"), "s.toml:2:10: error: 'frames' must be an integer");
  EXPECT_EQ(ErrorOf("[render]\nbackground_top = [0.1, 0.2]\n"),
            "s.toml:2:18: error: 'background_top' must be an array of 3 numbers");
  EXPECT_EQ(ErrorOf("[[part]]\nname = \"a\"\nfile = \"a.glb\"\nbody = \"hub\"\n"
                    "translate_mm = [0, \"1\", 2]\n"),
            "s.toml:5:20: error: 'translate_mm' must be an array of 3 numbers");
  EXPECT_EQ(ErrorOf("[drive]\nt_end_s = nan\n"),
            "s.toml:2:11: error: 't_end_s' must be a finite number, got nan");
}

TEST(SceneParserErrorTest, NegativeLength) {
  EXPECT_EQ(ErrorOf("[mechanism]\nL0_mm = -60\n"),
            "s.toml:2:9: error: 'L0_mm' must be positive, got -60");
  EXPECT_EQ(ErrorOf("[mechanism]\nC2_mm = 0.0\n"),
            "s.toml:2:9: error: 'C2_mm' must be positive, got 0");
  EXPECT_EQ(ErrorOf("[layout]\np1_radius_mm = -0.5\n"),
            "s.toml:2:16: error: 'p1_radius_mm' must be positive, got -0.5");
}

TEST(SceneParserErrorTest, OutOfRange) {
  EXPECT_EQ(ErrorOf("[mechanism]\ngamma_deg = 180\n"),
            "s.toml:2:13: error: 'gamma_deg' must be in (0, 180), got 180");
  EXPECT_EQ(ErrorOf("[layout]\nribs = 65\n"),
            "s.toml:2:8: error: 'ribs' must be in [1, 64], got 65");
  EXPECT_EQ(ErrorOf("[render]\nframes = 0\n"),
            "s.toml:2:10: error: 'frames' must be in [1, 100000], got 0");
  EXPECT_EQ(ErrorOf("[[view]]\nname = \"a\"\nfov_deg = 170\n"),
            "s.toml:3:11: error: 'fov_deg' must be in (1, 170), got 170");
  EXPECT_EQ(ErrorOf("[[view]]\nname = \"a\"\nelevation_deg = -90\n"),
            "s.toml:3:17: error: 'elevation_deg' must be in [-89, 89], got -90");
  EXPECT_EQ(ErrorOf("[render]\nbackground_bottom = [0.5, 1.5, 0]\n"),
            "s.toml:2:27: error: 'background_bottom' components must be in [0, 1], got 1.5");
}

TEST(SceneParserErrorTest, WidthZero) {
  EXPECT_EQ(ErrorOf("[render]\nwidth = 0\n"),
            "s.toml:2:9: error: 'width' must be in [16, 8192], got 0");
  EXPECT_EQ(ErrorOf("[render]\nheight = 8193\n"),
            "s.toml:2:10: error: 'height' must be in [16, 8192], got 8193");
}

TEST(SceneParserErrorTest, BadMsaa) {
  EXPECT_EQ(ErrorOf("[render]\nmsaa = 3\n"),
            "s.toml:2:8: error: 'msaa' must be 1, 2, 4 or 8, got 3");
  EXPECT_EQ(ErrorOf("[render]\nmsaa = 16\n"),
            "s.toml:2:8: error: 'msaa' must be 1, 2, 4 or 8, got 16");
}

TEST(SceneParserErrorTest, PngLevel) {
  EXPECT_EQ(ErrorOf("[render]\npng_level = 10\n"),
            "s.toml:2:13: error: 'png_level' must be in [0, 9], got 10");
  EXPECT_EQ(ErrorOf("[render]\npng_level = -1\n"),
            "s.toml:2:13: error: 'png_level' must be in [0, 9], got -1");
  EXPECT_EQ(ErrorOf("[render]\npng_levl = 3\n"),
            "s.toml:2:1: error: unknown key 'png_levl' in [render]; did you mean 'png_level'?");
}

TEST(SceneParserErrorTest, EndNotAfterStart) {
  EXPECT_EQ(ErrorOf("[drive]\nt_start_s = 2\nt_end_s = 2.0\n"),
            "s.toml:3:11: error: 't_end_s' must be greater than t_start_s (2), got 2");
  // an omitted t_end_s (8 s) is blamed at the [drive] header
  EXPECT_EQ(ErrorOf("[drive]\nt_start_s = 9.5\n"),
            "s.toml:1:1: error: 't_end_s' must be greater than t_start_s (9.5), got 8");
}

TEST(SceneParserErrorTest, UnknownMechanismType) {
  EXPECT_EQ(ErrorOf("[mechanism]\ntype = \"seven_bar\"\nslopes = 2\n"),
            "s.toml:2:8: error: unknown mechanism type 'seven_bar'; this version has: six_bar, torsion_spring");
}

TEST(SceneParserErrorTest, BadBranch) {
  EXPECT_EQ(ErrorOf("[mechanism]\nbranch = \"cross\"\n"),
            "s.toml:2:10: error: 'branch' must be 'open' or 'crossed', got 'cross'");
}

TEST(SceneParserErrorTest, BadBody) {
  EXPECT_EQ(ErrorOf("[[part]]\nname = \"r\"\nfile = \"r.glb\"\nbody = \"rockr\"\n"),
            "s.toml:4:8: error: unknown body 'rockr'; did you mean 'rocker'?");
  EXPECT_EQ(ErrorOf("[[part]]\nname = \"r\"\nfile = \"r.glb\"\nbody = \"antenna\"\n"),
            "s.toml:4:8: error: unknown body 'antenna'; valid names: hub, bay, bell_crank, "
            "link_L2, slider, link_L4, rocker, ring_cross_a, ring_housing, ring_stage, ring_rod, "
            "ring_cross_b, release_bay, release_rib, release_spring");
}

TEST(SceneParserErrorTest, BadMaterial) {
  EXPECT_EQ(ErrorOf("[[part]]\nname = \"r\"\nfile = \"r.glb\"\nbody = \"hub\"\n"
                    "material = \"anodized_blue\"\n"),
            "s.toml:5:12: error: unknown material 'anodized_blue'; did you mean 'anodised_blue'?");
  EXPECT_EQ(ErrorOf("[[part]]\nname = \"r\"\nfile = \"r.glb\"\nbody = \"hub\"\n"
                    "material = \"plastic\"\n"),
            "s.toml:5:12: error: unknown material 'plastic'; valid names: aluminium, "
            "anodised_grey, anodised_blue, anodised_red, honeycomb, steel, brass, rubber, gold_mesh, "
            "stainless_steel, bearing_steel, spring_steel, ptfe, cotton_rope");
}

TEST(SceneParserErrorTest, MissingRequiredPartKey) {
  EXPECT_EQ(ErrorOf("\n[[part]]\nname = \"r\"\nfile = \"r.glb\"\n"),
            "s.toml:2:1: error: missing required key 'body' in [[part]]");
  EXPECT_EQ(ErrorOf("[[part]]\nname = \"\"\n"), "s.toml:2:8: error: 'name' must not be empty");
}

TEST(SceneParserErrorTest, DuplicateViewName) {
  EXPECT_EQ(
      ErrorOf("[[view]]\nname = \"iso\"\n[[view]]\nname = \"top\"\n[[view]]\nname = \"iso\"\n"),
      "s.toml:6:8: error: duplicate view name 'iso' (first at line 2)");
}

TEST(SceneParserErrorTest, DuplicatePartName) {
  EXPECT_EQ(ErrorOf("[[part]]\nname = \"a\"\nfile = \"a.glb\"\nbody = \"hub\"\n"
                    "[[part]]\nname = \"a\"\nfile = \"b.glb\"\nbody = \"bay\"\n"),
            "s.toml:6:8: error: duplicate part name 'a' (first at line 2)");
}

TEST(SceneParserErrorTest, UnsafeNames) {
  EXPECT_EQ(ErrorOf("[scene]\nname = \"my scene\"\n"),
            "s.toml:2:8: error: 'name' must be a safe folder name ([A-Za-z0-9_.-]+, not '.' or "
            "'..'), got 'my scene'");
  EXPECT_EQ(ErrorOf("[scene]\nname = \"..\"\n"),
            "s.toml:2:8: error: 'name' must be a safe folder name ([A-Za-z0-9_.-]+, not '.' or "
            "'..'), got '..'");
  EXPECT_EQ(ErrorOf("[[view]]\nname = \"a/b\"\n"),
            "s.toml:2:8: error: 'name' must be a safe file name ([A-Za-z0-9_.-]+, not '.' or "
            "'..'), got 'a/b'");
}

}  // namespace
}  // namespace unfurl
