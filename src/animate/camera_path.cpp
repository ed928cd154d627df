// Camera paths (camera_path.h): evaluation of orbit, dolly and keyframes, their framing, and the
// projection the renderer uses.
#include "animate/camera_path.h"

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "core/error.h"

namespace unfurl {

namespace {

constexpr double kDeg = 3.14159265358979323846 / 180.0;
constexpr double kFill = 0.94;  // as FrameView: the widest point reaches 94 % of the half-picture
constexpr int kPathSamples = 121;

// the cubic Hermite spline through (times[i], values[i]) at t: Catmull-Rom tangents inside, zero
// at the ends; held outside [times.front(), times.back()]
template <typename V>
V Hermite(const std::vector<double>& times, const std::vector<V>& values, double t) {
  const std::size_t n = times.size();
  if (n == 1 || t <= times.front()) return values.front();
  if (t >= times.back()) return values.back();
  std::size_t i = 0;
  while (i + 2 < n && t > times[i + 1]) ++i;
  auto tangent = [&](std::size_t k) -> V {
    if (k == 0 || k + 1 == n) return values[k] * 0.0;
    return 0.5 * ((values[k] - values[k - 1]) / (times[k] - times[k - 1]) +
                  (values[k + 1] - values[k]) / (times[k + 1] - times[k]));
  };
  const double h = times[i + 1] - times[i];
  const double s = (t - times[i]) / h;
  const double s2 = s * s, s3 = s2 * s;
  return (2 * s3 - 3 * s2 + 1) * values[i] + (s3 - 2 * s2 + s) * h * tangent(i) + (-2 * s3 + 3 * s2) * values[i + 1] +
         (s3 - s2) * h * tangent(i + 1);
}

// the camera's axes for a pose: back (from the target toward the eye), right and up
struct Axes {
  Eigen::Vector3d back, right, up, up_hint;
};

Axes AxesOf(const CameraPose& pose) {
  Axes a;
  if (pose.placed) {
    a.back = (pose.p_WEye - pose.p_WTarget).normalized();
    a.up_hint = pose.up_W.normalized();
  } else {
    const double az = pose.azimuth_deg * kDeg, el = pose.elevation_deg * kDeg;
    a.back = Eigen::Vector3d(std::cos(el) * std::cos(az), std::cos(el) * std::sin(az), std::sin(el));
    a.up_hint = Eigen::Vector3d::UnitZ();
  }
  a.right = a.up_hint.cross(a.back).normalized();
  a.up = a.back.cross(a.right);
  return a;
}

// a length for a message whatever its size: "1200", "1e+300"
std::string Length(double v) {
  char buffer[32];
  std::snprintf(buffer, sizeof buffer, "%.6g", v);
  return buffer;
}

std::string Mm(double v) {
  char buffer[32];
  std::snprintf(buffer, sizeof buffer, "%.0f", v);
  return buffer;
}

}  // namespace

bool HasCameraPath(const ViewDesc& view) {
  return view.orbit_deg.value != 0.0 || view.dolly_to.value != 1.0 || !view.keyframes.empty();
}

CameraPose CameraPoseAt(const ViewDesc& view, double t0_s, double t1_s, double t_s) {
  CameraPose pose;
  pose.azimuth_deg = view.azimuth_deg.value;
  pose.elevation_deg = view.elevation_deg.value;
  if (view.has_position) {
    pose.placed = true;
    pose.p_WEye = view.position_mm.value;
    pose.p_WTarget = view.target_mm.value;
    pose.up_W = view.up.value;
  }
  if (view.keyframes.empty()) {
    const double s = std::clamp((t_s - t0_s) / (t1_s - t0_s), 0.0, 1.0);
    pose.azimuth_deg += view.orbit_deg.value * s;
    pose.distance_scale = std::pow(view.dolly_to.value, s);
    return pose;
  }
  std::vector<double> times;
  for (const KeyframeDesc& k : view.keyframes) times.push_back(k.t_s.value);
  if (view.keyframes.front().has_position) {
    std::vector<Eigen::Vector3d> eye, target, up;
    for (const KeyframeDesc& k : view.keyframes) {
      eye.push_back(k.position_mm.value);
      target.push_back(k.target_mm.value);
      up.push_back(k.up.value.normalized());
    }
    pose.placed = true;
    pose.p_WEye = Hermite(times, eye, t_s);
    pose.p_WTarget = Hermite(times, target, t_s);
    pose.up_W = Hermite(times, up, t_s).normalized();
    return pose;
  }
  // azimuths as written: from 350 to 10 deg turns back 340 deg; write -10 for the short way
  std::vector<double> azimuth, elevation, log_distance;
  for (const KeyframeDesc& k : view.keyframes) {
    azimuth.push_back(k.azimuth_deg.value);
    elevation.push_back(k.elevation_deg.value);
    log_distance.push_back(std::log(k.distance.value));
  }
  pose.placed = false;
  pose.azimuth_deg = Hermite(times, azimuth, t_s);
  pose.elevation_deg = std::clamp(Hermite(times, elevation, t_s), -89.0, 89.0);
  pose.distance_scale = std::exp(Hermite(times, log_distance, t_s));
  return pose;
}

PixelPoint ProjectToPixel(const Camera& camera, const Eigen::Vector3d& p_W, int width, int height) {
  // the renderer's camera frame (render/renderer.cpp CameraFromWorld) and projection
  const Eigen::Vector3d z = (camera.p_WEye - camera.p_WTarget).normalized();
  Eigen::Vector3d up = camera.up_W;
  if (up.cross(z).norm() < 1e-9 * std::max(up.norm(), 1.0)) {
    up = std::abs(z.z()) < 0.9 ? Eigen::Vector3d::UnitZ() : Eigen::Vector3d::UnitY();
  }
  const Eigen::Vector3d x = up.cross(z).normalized();
  const Eigen::Vector3d y = z.cross(x);
  const Eigen::Vector3d c = p_W - camera.p_WEye;
  const double aspect = static_cast<double>(width) / height;
  PixelPoint p;
  p.depth_mm = -c.dot(z);
  double ndc_x = 0, ndc_y = 0;
  if (camera.orthographic) {
    ndc_x = c.dot(x) / (camera.ortho_half_height_mm * aspect);
    ndc_y = c.dot(y) / camera.ortho_half_height_mm;
  } else {
    const double f = 1.0 / std::tan(camera.fov_y_deg * kDeg / 2);
    const double depth = std::max(p.depth_mm, 1e-9);
    ndc_x = f / aspect * c.dot(x) / depth;
    ndc_y = f * c.dot(y) / depth;
  }
  p.px = Eigen::Vector2d(0.5 * (ndc_x + 1.0) * width, 0.5 * (1.0 - ndc_y) * height);
  return p;
}

std::vector<RowSpan> ProjectedRowSpans(const DrawList& list, int width, int height) {
  std::vector<RowSpan> rows(static_cast<std::size_t>(height));
  for (const DrawItem& item : list.items) {
    std::vector<PixelPoint> px;
    px.reserve(item.mesh->positions_mm.size());
    for (const Eigen::Vector3f& p_M : item.mesh->positions_mm) {
      px.push_back(ProjectToPixel(list.camera, item.X_WM * p_M.cast<double>(), width, height));
    }
    const std::vector<std::uint32_t>& index = item.mesh->indices;
    for (std::size_t i = 0; i + 2 < index.size(); i += 3) {
      const PixelPoint& a = px[index[i]];
      const PixelPoint& b = px[index[i + 1]];
      const PixelPoint& c = px[index[i + 2]];
      if (!a.in_front() || !b.in_front() || !c.in_front()) continue;
      const double y0 = std::min({a.px.y(), b.px.y(), c.px.y()}), y1 = std::max({a.px.y(), b.px.y(), c.px.y()});
      const double x0 = std::min({a.px.x(), b.px.x(), c.px.x()}), x1 = std::max({a.px.x(), b.px.x(), c.px.x()});
      const int r0 = std::max(0, static_cast<int>(std::floor(y0))), r1 = std::min(height - 1, static_cast<int>(std::floor(y1)));
      for (int r = r0; r <= r1; ++r) {
        RowSpan& row = rows[static_cast<std::size_t>(r)];
        row.lo = std::min(row.lo, x0), row.hi = std::max(row.hi, x1);
      }
    }
  }
  return rows;
}

ViewCamera::ViewCamera(const ViewDesc& view, double t0_s, double t1_s, const std::vector<Eigen::Vector3d>& points,
                       double aspect, double reserve_right)
    : moving_(true), view_(view), t0_s_(t0_s), t1_s_(t1_s) {
  keep_ = 1.0 - std::clamp(reserve_right, 0.0, 0.5);
  aspect_ = aspect;
  for (const Eigen::Vector3d& p : points) box_.extend(p);
  if (points.empty()) box_.extend(Eigen::Vector3d(-500, -500, 0)).extend(Eigen::Vector3d(500, 500, 500));
  std::vector<Eigen::Vector3d> corners;
  for (int i = 0; i < 8; ++i) corners.push_back(box_.corner(static_cast<Eigen::AlignedBox3d::CornerType>(i)));
  const std::vector<Eigen::Vector3d>& fit = points.empty() ? corners : points;
  target_ = box_.center();

  // the instants framed: evenly over the animation and every keyframe's
  std::vector<double> times;
  for (int i = 0; i < kPathSamples; ++i) times.push_back(t0_s + (t1_s - t0_s) * i / (kPathSamples - 1));
  for (const KeyframeDesc& k : view.keyframes) times.push_back(k.t_s.value);

  const bool ortho = view.projection.value == "orthographic";
  const double tan_y = std::tan(0.5 * view.fov_deg.value * kDeg);
  const double tan_x = tan_y * aspect * keep_;
  base_ = 1.0;
  for (double t : times) {
    const CameraPose pose = CameraPoseAt(view, t0_s, t1_s, t);
    if (pose.placed && !ortho) {
      // placed by hand: the eye must stay outside the antenna's box
      if (box_.contains(pose.p_WEye)) {
        char when[64];
        std::snprintf(when, sizeof when, "%.3f", t);
        throw InputError(view.loc, "view '" + view.name.value + "': its camera path enters the antenna's bounding box at t = " +
                                       when + " s (eye at [" + Mm(pose.p_WEye.x()) + ", " + Mm(pose.p_WEye.y()) + ", " +
                                       Mm(pose.p_WEye.z()) + "] mm, the box from [" + Mm(box_.min().x()) + ", " +
                                       Mm(box_.min().y()) + ", " + Mm(box_.min().z()) + "] to [" + Mm(box_.max().x()) +
                                       ", " + Mm(box_.max().y()) + ", " + Mm(box_.max().z()) + "] mm)");
      }
      continue;
    }
    const Axes a = AxesOf(pose);
    double need = 0;
    for (const Eigen::Vector3d& p : fit) {
      const Eigen::Vector3d c = p - target_;
      if (ortho) {
        need = std::max({need, std::abs(c.dot(a.up)) / kFill, std::abs(c.dot(a.right)) / (aspect * keep_ * kFill)});
      } else {
        need = std::max({need, c.dot(a.back) + std::abs(c.dot(a.right)) / (tan_x * kFill),
                         c.dot(a.back) + std::abs(c.dot(a.up)) / (tan_y * kFill)});
      }
    }
    base_ = std::max(base_, need / pose.distance_scale);
  }
}

void CheckViewCamera(const ViewDesc& view, double t_s, const Camera& camera) {
  const Eigen::Vector3d back = camera.p_WEye - camera.p_WTarget;
  std::string fault;
  if (!camera.p_WEye.allFinite() || !camera.p_WTarget.allFinite()) {
    fault = "its eye or target is not a finite point (eye at [" + Length(camera.p_WEye.x()) + ", " + Length(camera.p_WEye.y()) +
            ", " + Length(camera.p_WEye.z()) + "] mm)";
  } else if (!(back.norm() >= 1e-9 * std::max(1.0, camera.p_WTarget.norm()))) {
    fault = "its eye reaches its target, so it looks nowhere";
  } else if (!camera.up_W.allFinite() || !(camera.up_W.norm() > 1e-12)) {
    fault = "its 'up' is zero (keyframes whose up directions turn through zero between them)";
  } else if (camera.orthographic && !(camera.ortho_half_height_mm > 0 && std::isfinite(camera.ortho_half_height_mm))) {
    fault = "its picture's half-height is not usable (" + Length(camera.ortho_half_height_mm) +
            " mm: the parts it frames are too far apart)";
  } else if (!(camera.near_mm > 0 && std::isfinite(camera.far_mm) && camera.far_mm > camera.near_mm)) {
    fault = "its depth range is not usable (near " + Length(camera.near_mm) + " mm, far " + Length(camera.far_mm) +
            " mm: the camera is too far away, or the parts it frames are)";
  } else if (!(camera.orthographic || (camera.fov_y_deg > 0 && camera.fov_y_deg < 180))) {
    fault = "its fov_deg is not within (0, 180)";
  }
  if (fault.empty()) return;
  char when[48];
  std::snprintf(when, sizeof when, "%.3f", t_s);
  throw InputError(view.loc, "view '" + view.name.value + "': at t = " + when + " s " + fault);
}

Camera ViewCamera::At(double t_s) const {
  if (!moving_) return fixed_;
  Camera camera = Path(t_s);
  CheckViewCamera(view_, t_s, camera);
  return camera;
}

Camera ViewCamera::Path(double t_s) const {
  const CameraPose pose = CameraPoseAt(view_, t0_s_, t1_s_, t_s);
  const Axes a = AxesOf(pose);
  const bool ortho = view_.projection.value == "orthographic";
  const double radius = 0.5 * box_.diagonal().norm();
  Camera camera;
  camera.fov_y_deg = view_.fov_deg.value;
  camera.up_W = a.up_hint;
  if (pose.placed && !ortho) {
    camera.p_WEye = pose.p_WEye;
    camera.p_WTarget = pose.p_WTarget;
    double nearest = 1e300, farthest = 0;
    for (int i = 0; i < 8; ++i) {
      const double depth = (camera.p_WEye - box_.corner(static_cast<Eigen::AlignedBox3d::CornerType>(i))).dot(a.back);
      nearest = std::min(nearest, depth), farthest = std::max(farthest, depth);
    }
    camera.near_mm = std::max(1.0, 0.8 * nearest);
    camera.far_mm = std::max(camera.near_mm * 2, 1.2 * farthest);
    return camera;
  }
  const double full_tan_x = std::tan(0.5 * view_.fov_deg.value * kDeg) * aspect_;
  if (ortho) {
    // the free part's centre sits (1 - keep) / 2 of the full width left of the picture's centre
    const double half = base_ * pose.distance_scale;
    camera.orthographic = true;
    camera.ortho_half_height_mm = half;
    camera.p_WTarget = target_ + (1.0 - keep_) * half * aspect_ * a.right;
    const double depth = std::max(2.0 * radius, 1.0);
    camera.p_WEye = camera.p_WTarget + depth * a.back;
    camera.near_mm = 0.25 * depth;
    camera.far_mm = 1.75 * depth;
    return camera;
  }
  const double distance = base_ * pose.distance_scale;
  camera.p_WTarget = target_ + distance * (1.0 - keep_) * full_tan_x * a.right;
  camera.p_WEye = camera.p_WTarget + distance * a.back;
  const double reach = radius + (box_.center() - camera.p_WTarget).norm();
  camera.near_mm = std::max(1.0, distance - reach * 1.2);
  camera.far_mm = distance + reach * 1.2;
  return camera;
}

}  // namespace unfurl
