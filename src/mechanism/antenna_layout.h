// Where each rib's six-bar sits in the hub: the thesis's planar solution placed in every rib's
// radial plane, as world poses of every body (frames in docs/frames.md).
#pragma once

#include <Eigen/Geometry>
#include <array>
#include <optional>
#include <string>
#include <vector>

#include "mechanism/six_bar.h"

namespace unfurl {

enum class BodyId { kHub, kBay, kBellCrank, kLinkL2, kSlider, kLinkL4, kRocker };
constexpr int kBodyCount = 7;

// scene names of the bodies, indexed by BodyId: "hub", "bay", "bell_crank", ...
const std::array<const char*, kBodyCount>& BodyNames();
std::optional<BodyId> BodyFromName(const std::string& name);
// true for bodies with one instance per rib (all but the hub)
inline bool IsPerRib(BodyId body) { return body != BodyId::kHub; }

struct BayLayout {
  int ribs = 8;
  double p1_radius_mm = 270;  // p1's distance from the antenna's axis
  double p1_height_mm = 50;   // p1's height above the base plate's top (world z = 0)
  double azimuth0_rad = 0;    // rib 0's radial plane, from world +x toward +y
};

// X_WB for every body of one rib's six-bar. X_WB[kHub] is the identity.
using RibBodyPoses = std::array<Eigen::Isometry3d, kBodyCount>;

// The bay frame of rib k: origin p1, x radially outward, y up (world z), z = -e_theta.
Eigen::Isometry3d BayFrame(const BayLayout& layout, int rib);

// Places one planar solution (the same for every rib: the rope makes them move together) in every
// rib's plane. The thesis point (x, y) is the bay point (-x, y, 0): its +x points toward the axis.
std::vector<RibBodyPoses> PlaceSixBars(const SixBarPose& pose, const BayLayout& layout);

}  // namespace unfurl
