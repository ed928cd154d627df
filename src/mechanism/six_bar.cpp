// Six-bar position solution: thesis App. A.1 and A.3, with the printed typos corrected
// (each correction is listed, with numbers, in docs/kinematics.md).
#include "mechanism/six_bar.h"

#include <cmath>
#include <algorithm>
#include <cstdio>

namespace unfurl {

namespace {

constexpr double kPi = 3.14159265358979323846;

std::string Format(const char* format, double a, double b, double c) {
  char buffer[256];
  std::snprintf(buffer, sizeof(buffer), format, a, b, c);
  return buffer;
}

}  // namespace

double SixBarGeometry::L6_mm() const { return std::hypot(C3_mm(), C4_mm); }


SixBarSolution SolveSixBar(const SixBarGeometry& g, double theta1_rad) {
  SixBarSolution solution;
  SixBarPose& pose = solution.pose;
  const double theta1 = theta1_rad;

  // slider-crank: the rod L2 runs from p2 down to the slider's line y = 0, thesis eq. (3.1)
  const double sin_theta2 = g.L0_mm * std::sin(theta1) / g.L2_mm;
  if (std::abs(sin_theta2) > 1.0) {
    solution.status = SixBarStatus::kSliderCrankOpen;
    solution.detail = Format(
        "slider-crank cannot close: L0 sin(theta1) = %.3f mm exceeds L2 = %.3f mm "
        "(joints p2, p3; theta1 = %.3f deg)",
        g.L0_mm * std::sin(theta1), g.L2_mm, theta1 * 180.0 / kPi);
    return solution;
  }
  const double theta2 = std::asin(sin_theta2);
  pose.theta1_rad = theta1;
  pose.theta2_rad = theta2;
  pose.p1_mm = Eigen::Vector2d::Zero();
  pose.p2_mm = g.L0_mm * Eigen::Vector2d(std::cos(theta1), std::sin(theta1));
  pose.p3_mm = Eigen::Vector2d(g.L0_mm * std::cos(theta1) + g.L2_mm * std::cos(theta2), 0.0);
  pose.p7_mm = Eigen::Vector2d(g.C3_mm(), 0.0);
  pose.x_mm = g.C3_mm() - pose.p3_mm.x();

  // four-bar: ground p1 p6, crank L1 on the bell crank at gamma ahead of L0, coupler L4, rocker L5
  pose.p6_mm = Eigen::Vector2d(g.C3_mm(), g.C4_mm);
  const double phi = std::atan2(g.C4_mm, g.C3_mm());
  pose.theta3_rad = theta1 + g.gamma_rad - phi;
  const double arm_angle = theta1 + g.gamma_rad;
  pose.p4_mm = g.L1_mm * Eigen::Vector2d(std::cos(arm_angle), std::sin(arm_angle));

  // p5 is where the circles of radius L5 about p6 and L4 about p4 meet (App. A.1's E, alpha, beta)
  const Eigen::Vector2d d_64 = pose.p4_mm - pose.p6_mm;
  const double E = d_64.norm();
  if (E > g.L4_mm + g.L5_mm || E < std::abs(g.L4_mm - g.L5_mm)) {
    solution.status = SixBarStatus::kFourBarOpen;
    solution.detail = Format(
        "four-bar cannot close: |p6 - p4| = %.3f mm is outside [|L4 - L5|, L4 + L5] = "
        "[%.3f, %.3f] mm (joints p4, p5, p6)",
        E, std::abs(g.L4_mm - g.L5_mm), g.L4_mm + g.L5_mm);
    return solution;
  }
  const Eigen::Vector2d u = d_64 / E;
  // distance from p6 along u to the chord, and half the chord (cos(beta) = a / L5, eq. A.1 corrected)
  const double a = (g.L5_mm * g.L5_mm - g.L4_mm * g.L4_mm + E * E) / (2.0 * E);
  const double h = std::sqrt(std::max(0.0, g.L5_mm * g.L5_mm - a * a));
  const Eigen::Vector2d u_cw(u.y(), -u.x());
  const double side = g.branch == AssemblyBranch::kOpen ? 1.0 : -1.0;
  pose.p5_mm = pose.p6_mm + a * u + side * h * u_cw;

  // the rocker's angle; the thesis's theta0 = 2*3.14 - ((gamma - phi) + (alpha + beta)) differs from
  // it by the constant pi - gamma (docs/kinematics.md), so we report the rocker's direction itself
  const Eigen::Vector2d d_65 = pose.p5_mm - pose.p6_mm;
  double theta0 = std::atan2(d_65.y(), d_65.x());
  if (theta0 < 0) theta0 += 2.0 * kPi;
  pose.theta0_rad = theta0;

  // transmission angle: between coupler p4->p5 and rocker p6->p5
  const Eigen::Vector2d d_45 = pose.p5_mm - pose.p4_mm;
  const double cos_mu = d_45.dot(d_65) / (d_45.norm() * d_65.norm());
  pose.transmission_rad = std::acos(std::clamp(cos_mu, -1.0, 1.0));
  return solution;
}

}  // namespace unfurl
