// Tests of scene/scene_parser.cpp's [[composite]] and [[composite.plot]]: values and every error's
// text. Whether a plot's columns exist is app/composite's to say (tests/app/composite_test.cpp).
#include <gtest/gtest.h>

#include <string>
#include <string_view>

#include "scene/parse_error.h"
#include "scene/scene_parser.h"

namespace unfurl {
namespace {

using testing::ErrorOf;

const std::string kViews = "[[view]]\nname = \"iso\"\n[[view]]\nname = \"side\"\n";  // lines 1-4

TEST(SceneParserCompositeTest, KeysAndDefaults) {
  const SceneDesc scene = ParseScene(kViews +
                                         "[[composite]]\nname = \"c\"\n"
                                         "[[composite.plot]]\ny = [\"x_mm\"]\n"
                                         "[[composite.plot]]\nx = \"x_mm\"\ny = [\"theta0_deg\", \"theta1_deg\"]\n"
                                         "title = \"T\"\ny_label = \"angle\"\n"
                                         "[[composite]]\nname = \"d\"\nview = \"side\"\nlayout = \"below\"\n"
                                         "plot_share = 0.5\ntitle = \"Whole\"\n[[composite.plot]]\ny = [\"t_s\"]\n",
                                     "s.toml");
  ASSERT_EQ(scene.composites.size(), 2u);
  const CompositeDesc& c = scene.composites[0];
  EXPECT_EQ(c.name.value, "c");
  EXPECT_EQ(c.view.value, "iso");  // the first view
  EXPECT_EQ(c.layout.value, "right");
  EXPECT_EQ(c.plot_share.value, 0.4);
  EXPECT_EQ(c.title.value, "");
  ASSERT_EQ(c.plots.size(), 2u);
  EXPECT_EQ(c.plots[0].x.value, "t_s");
  EXPECT_EQ(c.plots[0].y.value, std::vector<std::string>{"x_mm"});
  EXPECT_EQ(c.plots[1].x.value, "x_mm");
  EXPECT_EQ(c.plots[1].y.value, (std::vector<std::string>{"theta0_deg", "theta1_deg"}));
  EXPECT_EQ(c.plots[1].title.value, "T");
  EXPECT_EQ(c.plots[1].y_label.value, "angle");
  EXPECT_EQ(c.plots[1].loc.line, 9);
  const CompositeDesc& d = scene.composites[1];
  EXPECT_EQ(d.view.value, "side");
  EXPECT_EQ(d.layout.value, "below");
  EXPECT_EQ(d.plot_share.value, 0.5);
  EXPECT_EQ(d.title.value, "Whole");
  EXPECT_TRUE(ParseScene(kViews, "s.toml").composites.empty());
}

TEST(SceneParserCompositeTest, MistakesAreNamedWithTheirLine) {
  const std::string plot = "[[composite.plot]]\ny = [\"x_mm\"]\n";
  EXPECT_EQ(ErrorOf(kViews + "[[composite]]\nname = \"c\"\nlayuot = \"below\"\n" + plot),
            "s.toml:7:1: error: unknown key 'layuot' in [[composite]]; did you mean 'layout'?");
  EXPECT_EQ(ErrorOf(kViews + "[[composite]]\nname = \"c\"\nlayout = \"left\"\n" + plot),
            "s.toml:7:10: error: unknown layout 'left'; valid names: right, below");
  EXPECT_EQ(ErrorOf(kViews + "[[composite]]\nname = \"c\"\nview = \"top\"\n" + plot).rfind("s.toml:7:8: error: unknown view 'top'", 0),
            0u);
  EXPECT_EQ(ErrorOf(kViews + "[[composite]]\nname = \"iso\"\n" + plot),
            "s.toml:6:8: error: composite 'iso' has a view's name: its frames would overwrite the view's");
  EXPECT_EQ(ErrorOf(kViews + "[[composite]]\nname = \"c\"\n" + plot + "[[composite]]\nname = \"c\"\n" + plot),
            "s.toml:10:8: error: composite 'c' is named twice");
  EXPECT_EQ(ErrorOf(kViews + "[[composite]]\nname = \"a/b\"\n" + plot).rfind("s.toml:6:8: error: 'name' must be a safe file name", 0),
            0u);
  EXPECT_EQ(ErrorOf(kViews + "[[composite]]\nname = \"c\"\n"),
            "s.toml:5:1: error: composite 'c' has no [[composite.plot]]: give it at least one");
  EXPECT_EQ(ErrorOf(kViews + "[[composite]]\nname = \"c\"\n[[composite.plot]]\nx = \"t_s\"\n"),
            "s.toml:7:1: error: a [[composite.plot]] needs 'y', the columns it draws (as `unfurl solve` names them), "
            "e.g. y = [\"theta0_deg\"]");
  EXPECT_EQ(ErrorOf(kViews + "[[composite]]\nname = \"c\"\n[[composite.plot]]\ny = []\n"),
            "s.toml:8:5: error: a [[composite.plot]] needs 'y', the columns it draws (as `unfurl solve` names them), "
            "e.g. y = [\"theta0_deg\"]");
  EXPECT_EQ(ErrorOf(kViews + "[[composite]]\nname = \"c\"\nplot_share = 0.9\n" + plot),
            "s.toml:7:14: error: 'plot_share' must be in [0.2, 0.7], got 0.9");
  EXPECT_EQ(ErrorOf(kViews + "[[composite]]\nname = \"c\"\n" + plot + plot + plot + plot + plot),
            "s.toml:15:1: error: composite 'c' has 5 plots; at most 4 fit beside a view");
  EXPECT_EQ(ErrorOf(kViews + "[[composite]]\nname = \"c\"\n[[composite.plot]]\ny = [\"x_mm\"]\ncolour = 1\n"),
            "s.toml:9:1: error: unknown key 'colour' in [[composite.plot]]; valid keys: x, y, title, y_label");
}

}  // namespace
}  // namespace unfurl
