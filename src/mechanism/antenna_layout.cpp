// Placement of the planar six-bar in the rib planes of the hub.
#include "mechanism/antenna_layout.h"

#include <cmath>

namespace unfurl {

namespace {

constexpr double kPi = 3.14159265358979323846;

// thesis frame to bay frame: the mirror x -> -x (docs/frames.md)
Eigen::Vector3d ToBay(const Eigen::Vector2d& p_thesis) {
  return Eigen::Vector3d(-p_thesis.x(), p_thesis.y(), 0.0);
}

// a planar body in the bay: origin at `from`, x axis toward `to`
Eigen::Isometry3d LinkFrame(const Eigen::Vector2d& from_thesis, const Eigen::Vector2d& to_thesis) {
  const Eigen::Vector3d p_from = ToBay(from_thesis);
  const Eigen::Vector3d d = ToBay(to_thesis) - p_from;
  Eigen::Isometry3d X = Eigen::Isometry3d::Identity();
  X.translate(p_from);
  X.rotate(Eigen::AngleAxisd(std::atan2(d.y(), d.x()), Eigen::Vector3d::UnitZ()));
  return X;
}

}  // namespace

const std::array<const char*, kBodyCount>& BodyNames() {
  static const std::array<const char*, kBodyCount> names = {
      "hub", "bay", "bell_crank", "link_L2", "slider", "link_L4", "rocker"};
  return names;
}

std::optional<BodyId> BodyFromName(const std::string& name) {
  for (int i = 0; i < kBodyCount; ++i) {
    if (name == BodyNames()[i]) return static_cast<BodyId>(i);
  }
  return std::nullopt;
}

Eigen::Isometry3d BayFrame(const BayLayout& layout, int rib) {
  const double azimuth = layout.azimuth0_rad + 2.0 * kPi * rib / layout.ribs;
  const Eigen::Vector3d e_r(std::cos(azimuth), std::sin(azimuth), 0.0);
  const Eigen::Vector3d e_theta(-std::sin(azimuth), std::cos(azimuth), 0.0);
  Eigen::Matrix3d R_WB;
  R_WB.col(0) = e_r;
  R_WB.col(1) = Eigen::Vector3d::UnitZ();
  R_WB.col(2) = -e_theta;
  Eigen::Isometry3d X_WB = Eigen::Isometry3d::Identity();
  X_WB.linear() = R_WB;
  X_WB.translation() = layout.p1_radius_mm * e_r + layout.p1_height_mm * Eigen::Vector3d::UnitZ();
  return X_WB;
}

std::vector<RibBodyPoses> PlaceSixBars(const SixBarPose& pose, const BayLayout& layout) {
  // body frames in the bay, the same for every rib
  RibBodyPoses X_B;
  X_B[static_cast<int>(BodyId::kHub)] = Eigen::Isometry3d::Identity();
  X_B[static_cast<int>(BodyId::kBay)] = Eigen::Isometry3d::Identity();
  X_B[static_cast<int>(BodyId::kBellCrank)] = LinkFrame(pose.p1_mm, pose.p2_mm);
  X_B[static_cast<int>(BodyId::kLinkL2)] = LinkFrame(pose.p2_mm, pose.p3_mm);
  X_B[static_cast<int>(BodyId::kSlider)] =
      Eigen::Isometry3d(Eigen::Translation3d(ToBay(pose.p3_mm)));
  X_B[static_cast<int>(BodyId::kLinkL4)] = LinkFrame(pose.p4_mm, pose.p5_mm);
  X_B[static_cast<int>(BodyId::kRocker)] = LinkFrame(pose.p6_mm, pose.p5_mm);

  std::vector<RibBodyPoses> ribs(static_cast<std::size_t>(layout.ribs));
  for (int k = 0; k < layout.ribs; ++k) {
    const Eigen::Isometry3d X_WBay = BayFrame(layout, k);
    RibBodyPoses& X_W = ribs[static_cast<std::size_t>(k)];
    for (int b = 0; b < kBodyCount; ++b) X_W[b] = X_WBay * X_B[b];
    X_W[static_cast<int>(BodyId::kHub)] = Eigen::Isometry3d::Identity();
  }
  return ribs;
}

}  // namespace unfurl
