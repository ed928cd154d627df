// Binding the default scene's parts to the six-bar, and framing: the rib on the paraboloid when
// deployed, every scene name known downstream, the camera holding every state.
#include "animate/antenna_animation.h"

#include <gtest/gtest.h>

#include <cmath>

#include "animate/materials.h"
#include "assets/thesis_parts.h"
#include "scene/scene_parser.h"

namespace unfurl {
namespace {

SceneDesc DefaultScene() { return LoadScene(std::string(UNFURL_SOURCE_DIR) + "/scenes/six_bar.toml"); }

TEST(AntennaAnimationTest, EverySceneNameHasADownstreamMeaning) {
  for (std::string_view name : kMaterialNames) EXPECT_TRUE(BuiltinMaterial(std::string(name))) << name;
  for (std::string_view name : kSixBarBodyNames) EXPECT_TRUE(BodyFromName(std::string(name))) << name;
  for (std::string_view name : kRingBodyNames) EXPECT_TRUE(RingBodyFromName(std::string(name))) << name;
}

TEST(AntennaAnimationTest, PerRibPartsAreInstancedEightTimes) {
  const AntennaAnimation animation(DefaultScene());
  const DrawList list = animation.FrameAt(0.0, Camera{});
  // 7 hub parts once (plate, hub, rib-mount bearings, fixed pulleys, drum, feed horn and struts),
  // 16 per-rib parts (the rib among them) eight times
  EXPECT_EQ(list.items.size(), 7u + 16u * 8u);
  EXPECT_EQ(list.lights.size(), 3u);
}

// The deployed rib's upper edge must lie on the paraboloid z = r^2 / (4 f) + z0 (f = 1600 mm):
// the scene mounts it 0.5715 deg off the rocker for that. Sample the rib mesh's top vertices.
TEST(AntennaAnimationTest, DeployedRibFollowsTheParaboloid) {
  const AntennaAnimation animation(DefaultScene());
  const DrawList list = animation.FrameAt(animation.TimeAt(1.0), Camera{});
  const DrawItem* rib = nullptr;
  for (const DrawItem& item : list.items) {
    if (item.mesh->name == "rib") rib = &item;
  }
  ASSERT_NE(rib, nullptr);
  // the highest world z at each radius band is the rib's upper edge
  auto top_at = [&](double radius) {
    double top = -1e9;
    for (const Eigen::Vector3f& p_M : rib->mesh->positions_mm) {
      const Eigen::Vector3d p_W = rib->X_WM * p_M.cast<double>();
      if (std::abs(std::hypot(p_W.x(), p_W.y()) - radius) < 15.0) top = std::max(top, p_W.z());
    }
    return top;
  };
  const double f = 1600.0;
  const double z0 = top_at(300.0) - 300.0 * 300.0 / (4 * f);
  for (double r : {600.0, 900.0, 1150.0}) {
    EXPECT_NEAR(top_at(r) - z0, r * r / (4 * f), 3.0) << "radius " << r;
  }
}

// the ribs' bounds at a deployment fraction (the feed above them is not a rib)
Eigen::AlignedBox3d RibBounds(const AntennaAnimation& animation, double fraction) {
  Eigen::AlignedBox3d box;
  for (const DrawItem& item : animation.FrameAt(animation.TimeAt(fraction), Camera{}).items) {
    if (item.mesh->name != "rib") continue;
    for (const Eigen::Vector3f& p_M : item.mesh->positions_mm) box.extend(item.X_WM * p_M.cast<double>());
  }
  return box;
}

TEST(AntennaAnimationTest, StowedRibsStandNearlyAxial) {
  const AntennaAnimation animation(DefaultScene());
  const Eigen::AlignedBox3d stowed = RibBounds(animation, 0.0);
  const Eigen::AlignedBox3d deployed = RibBounds(animation, 1.0);
  EXPECT_GT(stowed.sizes().z(), 1000.0);   // ribs up
  EXPECT_LT(stowed.sizes().x(), 1000.0);   // inside a metre
  EXPECT_GT(deployed.sizes().x(), 2200.0); // the 2.4 m aperture
  EXPECT_LT(deployed.sizes().z(), 700.0);
}

// The scene's mounts put the parts where the generator meant them: the feed horn's mouth at the
// ribs' focus, and, deployed, each latch pin's tip 0.5 short of the floor of its slider's seat.
TEST(AntennaAnimationTest, FeedIsAtTheFocusAndTheLatchesSeatWhenDeployed) {
  const AntennaAnimation animation(DefaultScene());
  const DrawList list = animation.FrameAt(animation.TimeAt(1.0), Camera{});
  // per rib, in draw order: the tip of each pin (its lowest bay x) and the floor of each seat
  std::vector<Eigen::Vector3d> tips, floors;
  double mouth = 1e9;
  for (const DrawItem& item : list.items) {
    if (item.mesh->name == "feed_horn") {
      for (const Eigen::Vector3f& p : item.mesh->positions_mm) mouth = std::min(mouth, (item.X_WM * p.cast<double>()).z());
    }
    if (item.mesh->name != "latch_pin" && item.mesh->name != "latch_catch") continue;
    // on the pin's axis (bay y -25, z 8): the pin's innermost point, the seat's outermost (its
    // floor; the cup's back is further in)
    const bool pin = item.mesh->name == "latch_pin";
    Eigen::Vector3f best = Eigen::Vector3f::Zero();
    bool found = false;
    for (const Eigen::Vector3f& p : item.mesh->positions_mm) {
      if (std::hypot(p.y() + 25, p.z() - 8) > 1e-3) continue;
      if (!found || (pin ? p.x() < best.x() : p.x() > best.x())) best = p;
      found = true;
    }
    ASSERT_TRUE(found) << item.mesh->name;
    (pin ? tips : floors).push_back(item.X_WM * best.cast<double>());
  }
  EXPECT_NEAR(mouth, SixBarFocusZ(ThesisPartDimensions{}), 1e-3);
  ASSERT_EQ(tips.size(), 8u);
  ASSERT_EQ(floors.size(), 8u);
  for (std::size_t k = 0; k < tips.size(); ++k) EXPECT_NEAR((tips[k] - floors[k]).norm(), 0.5, 1e-3) << k;
}

TEST(AntennaAnimationTest, CameraLooksFromTheViewsDirectionAtTheAntenna) {
  const SceneDesc scene = DefaultScene();
  const AntennaAnimation animation(scene);
  const Camera camera = animation.FrameView(scene.views[0], 16.0 / 9.0);
  const Eigen::Vector3d back = (camera.p_WEye - camera.p_WTarget).normalized();
  const double kDeg = M_PI / 180.0;
  EXPECT_NEAR(std::asin(back.z()) / kDeg, scene.views[0].elevation_deg.value, 1e-9);
  EXPECT_NEAR(std::atan2(back.y(), back.x()) / kDeg, scene.views[0].azimuth_deg.value, 1e-9);
  // the target is over the hub, within the stowed antenna's height
  EXPECT_LT(std::hypot(camera.p_WTarget.x(), camera.p_WTarget.y()), 400.0);
  EXPECT_GT(camera.near_mm, 0.0);
  EXPECT_GT(camera.far_mm, (camera.p_WEye - camera.p_WTarget).norm());
}

TEST(AntennaAnimationTest, UnknownMeshIsBlamedOnTheSceneLine) {
  SceneDesc scene = DefaultScene();
  scene.parts[3].resolved_path = "/nonexistent/guide.glb";
  scene.parts[3].file.loc = SourceLoc{"s.toml", 42, 8};
  try {
    AntennaAnimation animation(scene);
    FAIL();
  } catch (const InputError& e) {
    EXPECT_STREQ(e.what(), "s.toml:42:8: error: /nonexistent/guide.glb: cannot open mesh file");
  }
}

}  // namespace
}  // namespace unfurl
