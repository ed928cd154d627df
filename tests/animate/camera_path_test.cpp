// Camera paths (animate/camera_path.cpp): an orbit ends where it says, keyframes are passed
// through and held, the projection lands where the pinhole model says, a framed orbit keeps every
// vertex in the picture at every frame without zooming, a placed path may not enter the antenna;
// and the labels' anchors and the legend's entries of the default scene.
#include "animate/camera_path.h"

#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <sstream>

#include "animate/antenna_animation.h"
#include "scene/scene_parser.h"

namespace unfurl {
namespace {

const std::string kSixBar = std::string(UNFURL_SOURCE_DIR) + "/scenes/six_bar.toml";

std::string SixBarText() {
  std::ifstream in(kSixBar);
  std::stringstream text;
  text << in.rdbuf();
  return text.str();
}

ViewDesc View(const std::string& toml) { return ParseScene("[[view]]\nname = \"a\"\n" + toml, "s.toml").views[0]; }

TEST(CameraPathTest, OrbitEndsAtItsAzimuthPlusTheTurn) {
  const ViewDesc view = View("azimuth_deg = -60\norbit_deg = 90\ndolly_to = 0.5\n");
  EXPECT_TRUE(HasCameraPath(view));
  EXPECT_DOUBLE_EQ(CameraPoseAt(view, 0, 8, 0).azimuth_deg, -60);
  EXPECT_DOUBLE_EQ(CameraPoseAt(view, 0, 8, 4).azimuth_deg, -15);
  EXPECT_DOUBLE_EQ(CameraPoseAt(view, 0, 8, 8).azimuth_deg, 30);
  EXPECT_DOUBLE_EQ(CameraPoseAt(view, 0, 8, 8).distance_scale, 0.5);
  EXPECT_NEAR(CameraPoseAt(view, 0, 8, 4).distance_scale, std::sqrt(0.5), 1e-12);  // geometric
  EXPECT_DOUBLE_EQ(CameraPoseAt(view, 0, 8, 0).distance_scale, 1.0);
  EXPECT_FALSE(HasCameraPath(View("")));
}

TEST(CameraPathTest, KeyframesArePassedThroughAndHeld) {
  const ViewDesc view = View(
      "[[view.keyframe]]\nt_s = 1\nazimuth_deg = -60\nelevation_deg = 20\n"
      "[[view.keyframe]]\nt_s = 3\nazimuth_deg = 0\nelevation_deg = 45\ndistance = 0.8\n"
      "[[view.keyframe]]\nt_s = 7\nazimuth_deg = 90\nelevation_deg = 30\ndistance = 1.2\n");
  const double azimuth[] = {-60, 0, 90}, elevation[] = {20, 45, 30}, distance[] = {1, 0.8, 1.2}, time[] = {1, 3, 7};
  for (int i = 0; i < 3; ++i) {
    const CameraPose pose = CameraPoseAt(view, 0, 8, time[i]);
    EXPECT_NEAR(pose.azimuth_deg, azimuth[i], 1e-9);
    EXPECT_NEAR(pose.elevation_deg, elevation[i], 1e-9);
    EXPECT_NEAR(pose.distance_scale, distance[i], 1e-9);
  }
  // held before the first and after the last; azimuth monotone between keys that rise
  EXPECT_NEAR(CameraPoseAt(view, 0, 8, 0).azimuth_deg, -60, 1e-9);
  EXPECT_NEAR(CameraPoseAt(view, 0, 8, 8).azimuth_deg, 90, 1e-9);
  double last = -1e9;
  for (double t = 1; t <= 7; t += 0.05) {
    const double a = CameraPoseAt(view, 0, 8, t).azimuth_deg;
    EXPECT_GE(a, last - 1e-9) << t;
    last = a;
  }
  // smooth: no jump in the rate across the middle key
  const double h = 1e-4;
  const double before = (CameraPoseAt(view, 0, 8, 3).azimuth_deg - CameraPoseAt(view, 0, 8, 3 - h).azimuth_deg) / h;
  const double after = (CameraPoseAt(view, 0, 8, 3 + h).azimuth_deg - CameraPoseAt(view, 0, 8, 3).azimuth_deg) / h;
  EXPECT_NEAR(before, after, 1e-2);
}

TEST(CameraPathTest, PlacedKeyframesArePassedThrough) {
  const ViewDesc view = View(
      "[[view.keyframe]]\nat = 0\nposition_mm = [0, -4000, 1000]\ntarget_mm = [0, 0, 500]\n"
      "[[view.keyframe]]\nat = 1\nposition_mm = [4000, 0, 2000]\ntarget_mm = [0, 0, 800]\nup = [0, 0, 2]\n");
  const CameraPose start = CameraPoseAt(view, 0, 8, 0), end = CameraPoseAt(view, 0, 8, 8);
  EXPECT_TRUE(start.placed);
  EXPECT_TRUE(start.p_WEye.isApprox(Eigen::Vector3d(0, -4000, 1000)));
  EXPECT_TRUE(end.p_WEye.isApprox(Eigen::Vector3d(4000, 0, 2000)));
  EXPECT_TRUE(end.p_WTarget.isApprox(Eigen::Vector3d(0, 0, 800)));
  EXPECT_TRUE(end.up_W.isApprox(Eigen::Vector3d::UnitZ()));
  // two keys and zero end tangents: the smoothstep, halfway at the middle time
  EXPECT_TRUE(CameraPoseAt(view, 0, 8, 4).p_WEye.isApprox(Eigen::Vector3d(2000, -2000, 1500)));
}

TEST(CameraPathTest, ProjectionIsThePinholeModel) {
  Camera camera;
  camera.p_WEye = Eigen::Vector3d(0, -1000, 0);
  camera.p_WTarget = Eigen::Vector3d::Zero();
  camera.up_W = Eigen::Vector3d::UnitZ();
  camera.fov_y_deg = 90;  // tan(45 deg) = 1: 1000 mm away, the half-height is 1000 mm
  const PixelPoint centre = ProjectToPixel(camera, Eigen::Vector3d::Zero(), 200, 100);
  EXPECT_NEAR(centre.px.x(), 100, 1e-9);
  EXPECT_NEAR(centre.px.y(), 50, 1e-9);
  EXPECT_NEAR(centre.depth_mm, 1000, 1e-9);
  // 100 mm right: a tenth of the half-height, over the aspect 2 -> 0.05 of the half-width
  EXPECT_NEAR(ProjectToPixel(camera, Eigen::Vector3d(100, 0, 0), 200, 100).px.x(), 105, 1e-9);
  // 100 mm up: a tenth of the half-height (50 px) above the centre
  EXPECT_NEAR(ProjectToPixel(camera, Eigen::Vector3d(0, 0, 100), 200, 100).px.y(), 45, 1e-9);
  EXPECT_FALSE(ProjectToPixel(camera, Eigen::Vector3d(0, -2000, 0), 200, 100).in_front());
}

TEST(CameraPathTest, AFramedOrbitKeepsEveryVertexInThePictureWithoutZooming) {
  SceneDesc scene = LoadScene(kSixBar);
  scene.views[0].orbit_deg.value = 150;
  const AntennaAnimation animation(scene);
  const int width = 320, height = 180, frames = 9;
  const ViewCamera cameras = animation.CameraFor(scene.views[0], static_cast<double>(width) / height);
  ASSERT_TRUE(cameras.moving());
  double distance = -1;
  double first_azimuth = 0, last_azimuth = 0;
  for (int i = 0; i < frames; ++i) {
    const double t = animation.TimeAt(static_cast<double>(i) / (frames - 1));
    const Camera camera = cameras.At(t);
    const double d = (camera.p_WEye - camera.p_WTarget).norm();
    if (distance < 0) distance = d;
    EXPECT_NEAR(d, distance, 1e-6) << "frame " << i;  // one distance: no zoom pumping
    const Eigen::Vector3d back = camera.p_WEye - camera.p_WTarget;
    (i == 0 ? first_azimuth : last_azimuth) = std::atan2(back.y(), back.x()) * 180 / M_PI;
    double x_lo = 1e9, x_hi = -1e9, y_lo = 1e9, y_hi = -1e9;
    for (const DrawItem& item : animation.FrameAt(t, camera).items) {
      for (const Eigen::Vector3f& p_M : item.mesh->positions_mm) {
        const PixelPoint p = ProjectToPixel(camera, item.X_WM * p_M.cast<double>(), width, height);
        ASSERT_TRUE(p.in_front());
        x_lo = std::min(x_lo, p.px.x()), x_hi = std::max(x_hi, p.px.x());
        y_lo = std::min(y_lo, p.px.y()), y_hi = std::max(y_hi, p.px.y());
      }
    }
    EXPECT_GE(x_lo, 0) << "frame " << i;
    EXPECT_LE(x_hi, width) << "frame " << i;
    EXPECT_GE(y_lo, 0) << "frame " << i;
    EXPECT_LE(y_hi, height) << "frame " << i;
  }
  EXPECT_NEAR(first_azimuth, -60, 1e-6);
  EXPECT_NEAR(last_azimuth, 90, 1e-6);
}

TEST(CameraPathTest, APlacedPathMayNotEnterTheAntenna) {
  // a fly-through from outside to the hub's middle: refused at the view's line
  const std::string text = SixBarText();
  const int line = static_cast<int>(std::count(text.begin(), text.end(), '\n')) + 1;
  const SceneDesc scene = ParseScene(text + "[[view]]\nname = \"fly\"\n"
                                            "[[view.keyframe]]\nat = 0\nposition_mm = [0, -5000, 1000]\n"
                                            "[[view.keyframe]]\nat = 1\nposition_mm = [0, 0, 400]\ntarget_mm = [0, 100, 400]\n",
                                     kSixBar);
  try {
    const AntennaAnimation animation(scene);
    FAIL() << "no error";
  } catch (const InputError& e) {
    const std::string what = e.what();
    EXPECT_EQ(what.rfind(kSixBar + ":" + std::to_string(line) + ":1: error: view 'fly': its camera path enters the "
                                                                 "antenna's bounding box at t = ",
                         0),
              0u)
        << what;
  }
}

TEST(CameraPathTest, LabelAnchorsAndLegendOfTheDefaultScene) {
  SceneDesc scene = LoadScene(kSixBar);
  scene.labels.clear();
  LabelDesc world;
  world.text = {"focus", {}};
  world.has_point = true;
  world.point_mm = {Eigen::Vector3d(0, 0, 1871.234375), {}};
  scene.labels.push_back(world);
  LabelDesc hub = world;
  hub.text = {"hub", {}};
  hub.part = {"central hub", {}};
  hub.has_point = false;
  scene.labels.push_back(hub);
  LabelDesc other = world;
  other.views = {{"elsewhere"}, {}};
  scene.labels.push_back(other);
  const AntennaAnimation animation(scene);
  const std::vector<AntennaAnimation::LabelAnchor> anchors = animation.LabelAnchorsAt(scene.views[0], 0.0);
  ASSERT_EQ(anchors.size(), 2u);  // the third is for another view
  EXPECT_EQ(anchors[0].text, "focus");
  EXPECT_TRUE(anchors[0].p_W.isApprox(Eigen::Vector3d(0, 0, 1871.234375)));
  // the hub's centre: on the axis
  EXPECT_NEAR(anchors[1].p_W.x(), 0, 1.0);
  EXPECT_NEAR(anchors[1].p_W.y(), 0, 1.0);

  // a world anchor in front of a camera that looks at it lands at the picture's centre
  Camera camera;
  camera.p_WTarget = anchors[0].p_W;
  camera.p_WEye = anchors[0].p_W + Eigen::Vector3d(0, -3000, 0);
  const PixelPoint p = ProjectToPixel(camera, anchors[0].p_W, 960, 540);
  EXPECT_NEAR(p.px.x(), 480, 1e-9);
  EXPECT_NEAR(p.px.y(), 270, 1e-9);

  std::vector<std::string> names;
  for (const AntennaAnimation::LegendItem& item : animation.LegendItems()) names.push_back(item.text);
  for (const char* expected : {"aluminium 6061", "gold-plated Mo knit", "aluminium honeycomb panel", "stainless steel",
                               "brass", "cotton rope"}) {
    EXPECT_NE(std::find(names.begin(), names.end(), expected), names.end()) << expected;
  }
  EXPECT_EQ(std::count(names.begin(), names.end(), "aluminium 6061"), 1);  // each once
}

}  // namespace
}  // namespace unfurl
