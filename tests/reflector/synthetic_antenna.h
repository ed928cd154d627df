// A synthetic antenna for the reflector tests: N parabolic ribs z = r^2 / (4 F) from a hinge at
// r_h to the rim, each folded about its hinge (a tangential axis) so that its tip rises.
#pragma once

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <vector>

#include "reflector/gore_surface.h"

namespace unfurl {

constexpr double kTestPi = 3.14159265358979323846;
constexpr double kTestDeg = kTestPi / 180.0;
// stowed: the rib's hinge-to-tip chord, 11.2 deg above radial when deployed, at 86.2 deg
constexpr double kStowedFoldRad = 75.0 * kTestDeg;
constexpr double kHalfFoldRad = 37.5 * kTestDeg;

struct SyntheticAntenna {
  int ribs = 8;
  double focal_length_mm = 1600;
  double rim_radius_mm = 1200;
  double hinge_radius_mm = 70;
  double pitch_mm = 150;  // edge points at most this far apart in deployed radius
  double azimuth0_rad = 0;

  double EdgeHeight(double r_mm) const { return r_mm * r_mm / (4.0 * focal_length_mm); }

  // radii of the edge points, deployed, evenly from the hinge to the rim
  std::vector<double> Radii() const {
    const int n = std::max(1, static_cast<int>(std::ceil((rim_radius_mm - hinge_radius_mm) / pitch_mm - 1e-9)));
    std::vector<double> r;
    for (int j = 0; j <= n; ++j) r.push_back(hinge_radius_mm + (rim_radius_mm - hinge_radius_mm) * j / n);
    return r;
  }

  double Azimuth(int k) const { return azimuth0_rad + 2.0 * kTestPi * k / ribs; }

  // X_WR for rib k folded by fold_rad; R is the deployed rib's frame: x radial, y tangential, z up,
  // origin on the axis, so the deployed edge is (r, 0, r^2 / (4 F)) in R
  Eigen::Isometry3d RibPose(int k, double fold_rad) const {
    const Eigen::Vector3d p_RH(hinge_radius_mm, 0, EdgeHeight(hinge_radius_mm));
    Eigen::Isometry3d X = Eigen::Isometry3d::Identity();
    X.rotate(Eigen::AngleAxisd(Azimuth(k), Eigen::Vector3d::UnitZ()));
    X.translate(p_RH);
    X.rotate(Eigen::AngleAxisd(-fold_rad, Eigen::Vector3d::UnitY()));
    X.translate(-p_RH);
    return X;
  }

  GoreSurfaceInput Input(double fold_rad) const {
    GoreSurfaceInput in;
    for (int k = 0; k < ribs; ++k) {
      RibEdge rib;
      const Eigen::Isometry3d X_WR = RibPose(k, fold_rad), X_WR0 = RibPose(k, 0.0);
      for (double r : Radii()) {
        const Eigen::Vector3d p_RE(r, 0, EdgeHeight(r));
        rib.p_WE.push_back(X_WR * p_RE);
        rib.p_WE_deployed.push_back(X_WR0 * p_RE);
      }
      in.ribs.push_back(rib);
    }
    return in;
  }
};

}  // namespace unfurl
