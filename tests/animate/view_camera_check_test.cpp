// CheckViewCamera (animate/camera_path.h): a camera the renderer cannot draw with is an InputError
// at the view's scene line, naming the view, the instant and what is wrong (issue 14 item 15: the
// renderer's own "camera: ..." and "light 0: direction_W must not be zero" knew no scene line).
#include "animate/camera_path.h"

#include <gtest/gtest.h>

#include <limits>

#include "scene/scene_parser.h"

namespace unfurl {
namespace {

ViewDesc View() { return ParseScene("\n\n[[view]]\nname = \"iso\"\n", "s.toml").views[0]; }

std::string FaultOf(const Camera& camera) {
  try {
    CheckViewCamera(View(), 2.5, camera);
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

TEST(ViewCameraCheckTest, UsableCameraPasses) {
  EXPECT_EQ(FaultOf(Camera{}), "");
  Camera ortho;
  ortho.orthographic = true;
  EXPECT_EQ(FaultOf(ortho), "");
}

TEST(ViewCameraCheckTest, EachFaultNamesTheViewsLineAndWhen) {
  const std::string at = "s.toml:3:1: error: view 'iso': at t = 2.500 s ";
  Camera far;
  far.p_WEye = Eigen::Vector3d(std::numeric_limits<double>::infinity(), 0, 0);
  EXPECT_EQ(FaultOf(far), at + "its eye or target is not a finite point (eye at [inf, 0, 0] mm)");
  Camera on;
  on.p_WEye = on.p_WTarget = Eigen::Vector3d(0, 0, 3000);
  EXPECT_EQ(FaultOf(on), at + "its eye reaches its target, so it looks nowhere");
  Camera no_up;
  no_up.up_W = Eigen::Vector3d::Zero();
  EXPECT_EQ(FaultOf(no_up), at + "its 'up' is zero (keyframes whose up directions turn through zero between them)");
  Camera flat;
  flat.near_mm = flat.far_mm = 8.6e22;  // dolly_to = 1e20: near and far round to one number
  EXPECT_EQ(FaultOf(flat), at + "its depth range is not usable (near 8.6e+22 mm, far 8.6e+22 mm: the camera is too "
                                "far away, or the parts it frames are)");
  Camera fov;
  fov.fov_y_deg = 180;
  EXPECT_EQ(FaultOf(fov), at + "its fov_deg is not within (0, 180)");
  Camera ortho;
  ortho.orthographic = true;
  ortho.ortho_half_height_mm = std::numeric_limits<double>::quiet_NaN();
  EXPECT_EQ(FaultOf(ortho), at + "its picture's half-height is not usable (nan mm: the parts it frames are too far "
                                 "apart)");
}

}  // namespace
}  // namespace unfurl
