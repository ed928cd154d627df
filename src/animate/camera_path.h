// A view's camera over the animation: the orbit, dolly or keyframes a [[view]] gives, evaluated at
// any instant and framed once for the whole path, and the projection of world points to pixels.
#pragma once

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <vector>

#include "animate/draw_list.h"
#include "scene/scene_desc.h"

namespace unfurl {

// Where a view's camera is at one instant, before framing: by angles about the antenna (azimuth
// from W +x toward +y, elevation above the base plate's plane, deg; the distance a factor on the
// framed one), or placed by hand (eye, target and up, W mm).
struct CameraPose {
  bool placed = false;
  double azimuth_deg = 0, elevation_deg = 0, distance_scale = 1;
  Eigen::Vector3d p_WEye = Eigen::Vector3d::Zero();
  Eigen::Vector3d p_WTarget = Eigen::Vector3d::Zero();
  Eigen::Vector3d up_W = Eigen::Vector3d::UnitZ();
};

// whether `view` moves its camera: orbit_deg not 0, dolly_to not 1, or keyframes
bool HasCameraPath(const ViewDesc& view);

// The pose of `view`'s camera at t_s, for an animation from t0_s to t1_s (t1_s > t0_s).
// orbit/dolly: the azimuth turns at a constant rate, azimuth_deg + orbit_deg * s, and the distance
// scales geometrically, dolly_to^s, with s = (t - t0) / (t1 - t0) clamped to [0, 1].
// keyframes: a cubic Hermite spline through every key (tangents Catmull-Rom's, from the
// neighbouring keys over their time spans; zero at the first and last keys, so the camera starts
// and stops gently) on azimuth, elevation and log(distance), or on position, target and up (up
// normalised after); held before the first key and after the last. Elevation clamped to +-89 deg.
// A view without a path gives its fixed pose.
CameraPose CameraPoseAt(const ViewDesc& view, double t0_s, double t1_s, double t_s);

// A world point in a picture `width` x `height` px seen by `camera`, as the renderer projects it:
// x from the left edge, y down from the top, px (a pixel's centre at +0.5); depth along the line
// of sight, mm, positive in front of the eye.
struct PixelPoint {
  Eigen::Vector2d px = Eigen::Vector2d::Zero();
  double depth_mm = 0;
  bool in_front() const { return depth_mm > 0; }
};
PixelPoint ProjectToPixel(const Camera& camera, const Eigen::Vector3d& p_W, int width, int height);

// Where the items of `list` cover the picture, row by row: for each of `height` rows, the least
// and greatest x (px) that a triangle reaches in it (conservatively, each triangle's bounds), or
// lo > hi where nothing is drawn; triangles with a vertex behind the eye are left out.
struct RowSpan {
  double lo = 1e300, hi = -1e300;
  bool empty() const { return lo > hi; }
};
std::vector<RowSpan> ProjectedRowSpans(const DrawList& list, int width, int height);

// Throws InputError at `view`'s line, naming the view and t_s, when `camera` (the view's at t_s)
// is one the renderer cannot draw with: an eye, target or up that is not finite, the eye on the
// target, a zero up, or a depth range that is not finite 0 < near < far (an
// orthographic half-height that is not finite and positive). A scene's own values give these (a
// huge dolly_to or keyframe distance, keyframes whose path runs the eye through its target), so the
// renderer's own checks of them, which know no scene line, are never the ones that fire.
void CheckViewCamera(const ViewDesc& view, double t_s, const Camera& camera);

// A view's camera at every instant: fixed, or a path framed once over the whole animation so that
// it neither pumps nor loses the antenna.
class ViewCamera {
 public:
  // a camera that does not move
  explicit ViewCamera(const Camera& fixed) : fixed_(fixed) {}

  // `view`'s path over [t0_s, t1_s], framed on `points` (W mm, every vertex drawn at the instants
  // that bound the motion): with angles, the target is the points' box centre and one base
  // distance (perspective) or half-height (orthographic) holds every point inside kFill of the
  // picture at every sampled instant, each instant's own distance that times its scale; placed by
  // hand (perspective), exactly where the keys say. `aspect` and `reserve_right` as
  // AntennaAnimation::FrameView's. Throws InputError at the view's line when a placed path takes
  // the eye inside the points' bounding box (the camera would sit inside the antenna).
  ViewCamera(const ViewDesc& view, double t0_s, double t1_s, const std::vector<Eigen::Vector3d>& points,
             double aspect, double reserve_right);

  // the camera at t_s; throws as CheckViewCamera for a path that leaves the renderer no camera
  Camera At(double t_s) const;
  bool moving() const { return moving_; }

 private:
  Camera Path(double t_s) const;  // At() before its check

  Camera fixed_;
  bool moving_ = false;
  ViewDesc view_;
  double t0_s_ = 0, t1_s_ = 1;
  Eigen::AlignedBox3d box_;
  Eigen::Vector3d target_ = Eigen::Vector3d::Zero();
  double base_ = 1;  // distance (perspective) or half-height (orthographic) at distance_scale 1, mm
  double aspect_ = 1, keep_ = 1;
};

}  // namespace unfurl
