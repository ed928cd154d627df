// What a [[view]] draws of the frame (animate/antenna_animation.h ViewFrameAt): show, hide, ribs,
// ribs_of and every_rib on the seven-bar scene's parts, ring loops, rope and reflector; the labels
// and legend of what is left; and the close-up framing of frame_on and frame_at.
#include "animate/antenna_animation.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <string>
#include <vector>

#include "scene/scene_parser.h"

namespace unfurl {
namespace {

const AntennaAnimation& SevenBar() {
  static const AntennaAnimation animation(LoadScene(std::string(UNFURL_SOURCE_DIR) + "/scenes/seven_bar.toml"));
  return animation;
}

// the scene's first view with the given selection
ViewDesc Selecting(const std::vector<std::string>& show, const std::vector<std::string>& hide,
                   const std::vector<int>& ribs) {
  ViewDesc view = SevenBar().scene().views.front();
  for (const std::string& name : show) view.show.push_back({name, {}});
  for (const std::string& name : hide) view.hide.push_back({name, {}});
  for (int rib : ribs) view.ribs.push_back({rib, {}});
  return view;
}

int PartIndex(const std::string& name) {
  const std::vector<PartDesc>& parts = SevenBar().scene().parts;
  for (std::size_t k = 0; k < parts.size(); ++k) {
    if (parts[k].name.value == name) return static_cast<int>(k);
  }
  return -100;
}

// the (part, instance) pairs of a frame
std::vector<std::pair<int, int>> Items(const DrawList& list) {
  std::vector<std::pair<int, int>> items;
  for (const DrawItem& item : list.items) items.emplace_back(item.part, item.instance);
  return items;
}

TEST(ViewSelectionTest, NoSelectionDrawsTheWholeFrame) {
  const AntennaAnimation& a = SevenBar();
  const double t = a.TimeAt(0.5);
  EXPECT_EQ(Items(a.ViewFrameAt(Selecting({}, {}, {}), t, Camera{})), Items(a.FrameAt(t, Camera{})));
}

TEST(ViewSelectionTest, HideLeavesOutTheNamedThingsOnly) {
  const AntennaAnimation& a = SevenBar();
  const double t = a.TimeAt(1.0);
  const DrawList all = a.FrameAt(t, Camera{});
  const DrawList some = a.ViewFrameAt(Selecting({}, {"reflector", "ropes", "parabolic rib"}, {}), t, Camera{});
  // one reflector, one rope loop, eight ribs
  EXPECT_EQ(some.items.size(), all.items.size() - 1 - 1 - 8);
  for (const DrawItem& item : some.items) {
    EXPECT_NE(item.part, DrawItem::kReflectorItem);
    EXPECT_NE(item.part, DrawItem::kRopeItem);
    EXPECT_NE(item.part, PartIndex("parabolic rib"));
  }
}

TEST(ViewSelectionTest, ShowAndRibsKeepTheNamedPartsOnThoseRibs) {
  const AntennaAnimation& a = SevenBar();
  const double t = a.TimeAt(0.0);
  // one rib's slider, and a hub part once whatever the ribs
  const DrawList one = a.ViewFrameAt(Selecting({"slider", "central hub"}, {}, {2}), t, Camera{});
  EXPECT_EQ(Items(one), (std::vector<std::pair<int, int>>{{PartIndex("central hub"), 0}, {PartIndex("slider"), 2}}));
  // a ring loop k is drawn where both its ribs k and k + 1 are: ribs 0, 1 and 7 hold loops 0 and 7
  const DrawList loops = a.ViewFrameAt(Selecting({"ring linear guide"}, {}, {7, 0, 1}), t, Camera{});
  EXPECT_EQ(Items(loops), (std::vector<std::pair<int, int>>{{PartIndex("ring linear guide"), 0},
                                                             {PartIndex("ring linear guide"), 7}}));
}

TEST(ViewSelectionTest, RibsOfAndEveryRibOverrideRibs) {
  const AntennaAnimation& a = SevenBar();
  ViewDesc view = Selecting({"slider", "bell crank", "ring linear guide"}, {}, {1});
  view.every_rib.push_back({"slider", {}});
  view.ribs_of.push_back({{"ring linear guide", {}}, {{3, {}}}});
  int sliders = 0, cranks = 0;
  std::vector<int> loops;
  for (const DrawItem& item : a.ViewFrameAt(view, a.TimeAt(0.5), Camera{}).items) {
    if (item.part == PartIndex("slider")) ++sliders;
    if (item.part == PartIndex("bell crank")) {
      ++cranks;
      EXPECT_EQ(item.instance, 1);
    }
    if (item.part == PartIndex("ring linear guide")) loops.push_back(item.instance);
  }
  EXPECT_EQ(sliders, 8);
  EXPECT_EQ(cranks, 1);
  EXPECT_EQ(loops, std::vector<int>{3});  // ribs_of names a ring part's loops
}

TEST(ViewSelectionTest, LabelsAndLegendFollowWhatIsDrawn) {
  const AntennaAnimation& a = SevenBar();
  ViewDesc review = a.scene().views[1];
  ASSERT_EQ(review.name.value, "review");
  const std::size_t labels = a.LabelAnchorsAt(review, 0.0).size();
  // the slider's label is on rib 6 and the knit's on the reflector: both leave with them
  ViewDesc fewer = review;
  fewer.ribs.push_back({0, {}});
  fewer.hide.push_back({"reflector", {}});
  std::vector<std::string> texts;
  for (const AntennaAnimation::LabelAnchor& anchor : a.LabelAnchorsAt(fewer, 0.0)) texts.push_back(anchor.text);
  EXPECT_EQ(texts.size(), labels - 4);  // the rib, the knit, the slider and the ring's loop 6
  EXPECT_EQ(std::count(texts.begin(), texts.end(), "six-bar slider"), 0);
  EXPECT_EQ(std::count(texts.begin(), texts.end(), "gold-plated Mo knit"), 0);
  EXPECT_EQ(std::count(texts.begin(), texts.end(), "central hub"), 1);
  // the legend lists only the slider's material
  const ViewDesc slider = Selecting({"slider"}, {}, {});
  const std::vector<AntennaAnimation::LegendItem> legend = a.LegendItems(&slider);
  ASSERT_EQ(legend.size(), 1u);
  EXPECT_GT(a.LegendItems().size(), 4u);
}

TEST(ViewSelectionTest, FrameOnAndFrameAtMoveTheCameraIn) {
  const AntennaAnimation& a = SevenBar();
  const double aspect = 16.0 / 9.0;
  const ViewDesc all = Selecting({}, {}, {});
  ViewDesc close = Selecting({}, {}, {0});
  close.frame_on.push_back({"slider", {}});
  close.frame_at.push_back({1.0, {}});
  const Camera far = a.FrameView(all, aspect);
  const Camera near = a.FrameView(close, aspect);
  const double far_mm = (far.p_WEye - far.p_WTarget).norm(), near_mm = (near.p_WEye - near.p_WTarget).norm();
  EXPECT_LT(near_mm, 0.2 * far_mm);
  // aimed at rib 0's deployed slider, and the clipping planes hold what runs out of the picture
  Eigen::Vector3d slider = Eigen::Vector3d::Zero();
  for (const DrawItem& item : a.FrameAt(a.TimeAt(1.0), Camera{}).items) {
    if (item.part == PartIndex("slider") && item.instance == 0) slider = item.X_WM.translation();
  }
  EXPECT_LT((near.p_WTarget - slider).norm(), 60.0);
  EXPECT_GT(near.far_mm, near_mm + 1000.0);
}

}  // namespace
}  // namespace unfurl
