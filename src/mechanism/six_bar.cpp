// Six-bar kinematics in closed form: thesis eqs. (3.1), (A.1)-(A.4) and App. A.3, with the printed
// typos corrected (each correction is listed, with numbers, in docs/kinematics.md).
#include "mechanism/six_bar.h"

#include <Eigen/LU>
#include <algorithm>
#include <cmath>
#include <cstdio>

namespace unfurl {

namespace {

constexpr double kPi = 3.14159265358979323846;
constexpr double kDeg = kPi / 180.0;

std::string Format(const char* format, double a, double b = 0, double c = 0) {
  char buffer[256];
  std::snprintf(buffer, sizeof(buffer), format, a, b, c);
  return buffer;
}

Eigen::Vector2d Unit(double angle) { return Eigen::Vector2d(std::cos(angle), std::sin(angle)); }
// the unit vector turned a quarter counter-clockwise: d/d(angle) of Unit(angle)
Eigen::Vector2d Normal(double angle) { return Eigen::Vector2d(-std::sin(angle), std::cos(angle)); }

// an angle within one turn of [0, 2 pi) into it (atan2 results and sums of two of them)
double WrapPositive(double angle) {
  if (angle < 0) angle += 2.0 * kPi;
  if (angle >= 2.0 * kPi) angle -= 2.0 * kPi;
  return angle;
}

// |p6 - p4| for a crank angle: the four-bar's diagonal E of App. A.1
double Diagonal(const SixBarGeometry& g, double theta1) {
  const Eigen::Vector2d p4 = g.L1_mm * Unit(theta1 + g.gamma_rad);
  return (Eigen::Vector2d(g.C3_mm(), g.C4_mm) - p4).norm();
}

// which closure condition fails at theta1, or "" when the linkage closes there
std::string ClosureFailure(const SixBarGeometry& g, double theta1) {
  if (std::abs(g.L0_mm * std::sin(theta1)) > g.L2_mm) {
    return "slider-crank: the rod L2 cannot reach the slider line, |L0 sin(theta1)| = L2 "
           "(joints p2, p3)";
  }
  const double E = Diagonal(g, theta1);
  if (E > g.L4_mm + g.L5_mm) {
    return "four-bar toggle: coupler and rocker stretched in line, |p6 - p4| = L4 + L5 "
           "(joints p4, p5, p6)";
  }
  if (E < std::abs(g.L4_mm - g.L5_mm)) {
    return "four-bar toggle: coupler and rocker folded in line, |p6 - p4| = |L4 - L5| "
           "(joints p4, p5, p6)";
  }
  return "";
}

}  // namespace

double SixBarGeometry::L6_mm() const { return std::hypot(C3_mm(), C4_mm); }
// C3 > 0 (lengths are positive), so atan is atan2 here, and cheaper
double SixBarGeometry::phi_rad() const { return std::atan(C4_mm / C3_mm()); }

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
        g.L0_mm * std::sin(theta1), g.L2_mm, theta1 / kDeg);
    return solution;
  }
  const double theta2 = std::asin(sin_theta2);
  pose.theta1_rad = theta1;
  pose.theta2_rad = theta2;
  pose.p1_mm = Eigen::Vector2d::Zero();
  pose.p2_mm = g.L0_mm * Unit(theta1);
  pose.p3_mm = Eigen::Vector2d(g.L0_mm * std::cos(theta1) + g.L2_mm * std::cos(theta2), 0.0);
  pose.p7_mm = Eigen::Vector2d(g.C3_mm(), 0.0);
  pose.x_mm = g.C3_mm() - pose.p3_mm.x();

  // four-bar: ground p1 p6, crank L1 on the bell crank at gamma ahead of L0, coupler L4, rocker L5
  pose.p6_mm = Eigen::Vector2d(g.C3_mm(), g.C4_mm);
  pose.theta3_rad = theta1 + g.gamma_rad - g.phi_rad();
  pose.p4_mm = g.L1_mm * Unit(theta1 + g.gamma_rad);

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

  const Eigen::Vector2d d_65 = pose.p5_mm - pose.p6_mm;
  const Eigen::Vector2d d_45 = pose.p5_mm - pose.p4_mm;
  pose.rocker_rad = WrapPositive(std::atan2(d_65.y(), d_65.x()));
  pose.coupler_rad = std::atan2(d_45.y(), d_45.x());
  // App. A.3's output angle, theta0 = 2 pi - ((gamma - phi) + (alpha + beta)); since the rocker
  // points at pi + phi - (alpha + beta), theta0 = rocker + pi - gamma
  pose.theta0_rad = WrapPositive(pose.rocker_rad + kPi - g.gamma_rad);
  // the transmission angle between coupler and rocker, from their directions: |rocker - coupler|
  // brought into [0, pi]
  double mu = std::abs(pose.rocker_rad - pose.coupler_rad);  // in [0, 3 pi): coupler in (-pi, pi]
  if (mu > 2.0 * kPi) mu -= 2.0 * kPi;
  if (mu > kPi) mu = 2.0 * kPi - mu;
  pose.transmission_rad = mu;
  return solution;
}

SixBarSolution SolveSixBarMotion(const SixBarGeometry& g, double theta1_rad, double theta1_dot,
                                 double theta1_ddot) {
  SixBarSolution solution = SolveSixBar(g, theta1_rad);
  if (!solution.ok()) return solution;
  const SixBarPose& p = solution.pose;
  SixBarRates& r = solution.rates;
  const double theta1 = p.theta1_rad, theta2 = p.theta2_rad;
  r.theta1_dot = theta1_dot;
  r.theta1_ddot = theta1_ddot;

  // slider-crank: differentiate sin(theta2) = L0 sin(theta1) / L2 once and twice (App. A.1)
  const double cos_theta2 = std::cos(theta2);
  if (cos_theta2 < 1e-12) {
    solution.status = SixBarStatus::kToggle;
    solution.detail = Format("slider-crank: the rod stands perpendicular to the slider line at "
                             "theta1 = %.3f deg; rates are unbounded (joints p2, p3)",
                             theta1 / kDeg);
    return solution;
  }
  const double k = g.L0_mm / g.L2_mm;
  r.theta2_dot = k * std::cos(theta1) * theta1_dot / cos_theta2;
  r.theta2_ddot = (k * (std::cos(theta1) * theta1_ddot - std::sin(theta1) * theta1_dot * theta1_dot) +
                   std::sin(theta2) * r.theta2_dot * r.theta2_dot) /
                  cos_theta2;
  r.v_p2 = g.L0_mm * theta1_dot * Normal(theta1);
  r.a_p2 = g.L0_mm * (theta1_ddot * Normal(theta1) - theta1_dot * theta1_dot * Unit(theta1));
  // p3.x = L0 cos(theta1) + L2 cos(theta2); x = C3 - p3.x, so x_dot is eq. (A.2)
  const double v_p3x = -g.L0_mm * std::sin(theta1) * theta1_dot - g.L2_mm * std::sin(theta2) * r.theta2_dot;
  const double a_p3x =
      -g.L0_mm * (std::cos(theta1) * theta1_dot * theta1_dot + std::sin(theta1) * theta1_ddot) -
      g.L2_mm * (std::cos(theta2) * r.theta2_dot * r.theta2_dot + std::sin(theta2) * r.theta2_ddot);
  r.v_p3 = Eigen::Vector2d(v_p3x, 0.0);
  r.a_p3 = Eigen::Vector2d(a_p3x, 0.0);
  r.x_dot_mm_s = -v_p3x;
  r.x_ddot_mm_s2 = -a_p3x;

  // four-bar loop p4 + L4 e(coupler) = p6 + L5 e(rocker), differentiated once and twice:
  //   [L4 n4, -L5 n5] [coupler_dot; rocker_dot] = -v_p4
  //   [L4 n4, -L5 n5] [coupler_ddot; rocker_ddot] = -a_p4 + L4 coupler_dot^2 e4 - L5 rocker_dot^2 e5
  // singular when coupler and rocker align (toggle)
  const double arm = theta1 + g.gamma_rad;
  r.v_p4 = g.L1_mm * theta1_dot * Normal(arm);
  r.a_p4 = g.L1_mm * (theta1_ddot * Normal(arm) - theta1_dot * theta1_dot * Unit(arm));
  const double c = p.coupler_rad, o = p.rocker_rad;
  Eigen::Matrix2d M;
  M.col(0) = g.L4_mm * Normal(c);
  M.col(1) = -g.L5_mm * Normal(o);
  if (std::abs(std::sin(o - c)) < 1e-12) {
    solution.status = SixBarStatus::kToggle;
    solution.detail = Format("four-bar toggle at theta1 = %.3f deg: coupler and rocker in line, "
                             "rates are unbounded (joints p4, p5, p6)",
                             theta1 / kDeg);
    return solution;
  }
  const Eigen::Matrix2d M_inv = M.inverse();
  const Eigen::Vector2d w = M_inv * (-r.v_p4);
  r.coupler_dot = w.x();
  r.theta0_dot = w.y();
  const Eigen::Vector2d rhs = -r.a_p4 + g.L4_mm * w.x() * w.x() * Unit(c) -
                              g.L5_mm * w.y() * w.y() * Unit(o);
  const Eigen::Vector2d alpha = M_inv * rhs;
  r.coupler_ddot = alpha.x();
  r.theta0_ddot = alpha.y();
  r.v_p5 = g.L5_mm * r.theta0_dot * Normal(o);
  r.a_p5 = g.L5_mm * (r.theta0_ddot * Normal(o) - r.theta0_dot * r.theta0_dot * Unit(o));
  return solution;
}

SixBarSolution SolveSixBarFromSlider(const SixBarGeometry& g, double x_mm, double x_dot_mm_s,
                                     double x_ddot_mm_s2) {
  // p3.x = C3 - x; |p3 - p2| = L2 gives cos(theta1) = (s^2 + L0^2 - L2^2) / (2 s L0)
  const double s = g.C3_mm() - x_mm;
  const double cos_theta1 = (s * s + g.L0_mm * g.L0_mm - g.L2_mm * g.L2_mm) / (2.0 * s * g.L0_mm);
  if (!(s > 0.0) || std::abs(cos_theta1) > 1.0) {
    SixBarSolution solution;
    solution.status = SixBarStatus::kSliderCrankOpen;
    solution.detail = Format(
        "slider-crank cannot reach x = %.3f mm: the slider pin must lie between %.3f and %.3f mm "
        "from p1 (joints p1, p2, p3)",
        x_mm, std::abs(g.L2_mm - g.L0_mm), g.L2_mm + g.L0_mm);
    return solution;
  }
  const double theta1 = std::acos(cos_theta1);
  // dx/dtheta1 and d2x/dtheta1^2 are the rates of a unit crank speed
  const SixBarSolution unit = SolveSixBarMotion(g, theta1, 1.0, 0.0);
  if (unit.status == SixBarStatus::kSliderCrankOpen || unit.status == SixBarStatus::kFourBarOpen) {
    return unit;
  }
  const double dx = unit.rates.x_dot_mm_s, ddx = unit.rates.x_ddot_mm_s2;
  if (unit.status == SixBarStatus::kOk && std::abs(dx) < 1e-9 * g.L0_mm) {
    SixBarSolution dead = unit;
    dead.status = SixBarStatus::kDeadCentre;
    dead.detail = Format("slider-crank dead centre at x = %.3f mm (theta1 = %.3f deg): crank and rod "
                         "in line, the slider cannot turn the crank (joints p1, p2, p3)",
                         x_mm, theta1 / kDeg);
    return dead;
  }
  if (!unit.ok()) return unit;
  const double theta1_dot = x_dot_mm_s / dx;
  const double theta1_ddot = (x_ddot_mm_s2 - ddx * theta1_dot * theta1_dot) / dx;
  return SolveSixBarMotion(g, theta1, theta1_dot, theta1_ddot);
}

Theta1Interval FeasibleTheta1(const SixBarGeometry& g, double theta1_rad) {
  Theta1Interval interval;
  // the four-bar's diagonal spans [|L6 - L1|, L6 + L1] as the crank turns: if that never meets
  // [|L4 - L5|, L4 + L5], no crank angle closes it
  const double e_min = std::abs(g.L6_mm() - g.L1_mm), e_max = g.L6_mm() + g.L1_mm;
  if (e_max < std::abs(g.L4_mm - g.L5_mm) || e_min > g.L4_mm + g.L5_mm) {
    interval.never = true;
    interval.detail = Format("the four-bar never closes: |p6 - p4| ranges over [%.3f, %.3f] mm", e_min,
                             e_max) +
                      Format(" and coupler and rocker reach only [%.3f, %.3f] mm (joints p4, p5, p6)",
                             std::abs(g.L4_mm - g.L5_mm), g.L4_mm + g.L5_mm);
    return interval;
  }
  if (!ClosureFailure(g, theta1_rad).empty()) {
    interval.detail = SolveSixBar(g, theta1_rad).detail;
    return interval;
  }
  // the boundaries, in closed form: four-bar E(theta3)^2 = L1^2 + L6^2 - 2 L1 L6 cos(theta3) meets
  // (L4 +- L5)^2, and the slider-crank's |sin(theta1)| = L2 / L0
  std::vector<double> boundaries;
  const double L1 = g.L1_mm, L6 = g.L6_mm();
  for (double reach : {g.L4_mm + g.L5_mm, std::abs(g.L4_mm - g.L5_mm)}) {
    const double c = (L1 * L1 + L6 * L6 - reach * reach) / (2.0 * L1 * L6);
    if (std::abs(c) <= 1.0) {
      const double theta3 = std::acos(c);
      for (double sign : {1.0, -1.0}) boundaries.push_back(sign * theta3 + g.phi_rad() - g.gamma_rad);
    }
  }
  if (g.L2_mm < g.L0_mm) {
    const double b = std::asin(g.L2_mm / g.L0_mm);
    for (double t : {b, -b, kPi - b, kPi + b}) boundaries.push_back(t);
  }
  // nearest boundary on each side, within one turn, past which the linkage opens
  constexpr double kStep = 1e-9;
  interval.exists = true;
  interval.lo_rad = -1e300;
  interval.hi_rad = 1e300;
  for (double b : boundaries) {
    for (int turn = -2; turn <= 2; ++turn) {
      const double t = b + 2.0 * kPi * turn;
      if (t > theta1_rad && t < interval.hi_rad && t - theta1_rad <= 2.0 * kPi &&
          !ClosureFailure(g, t + kStep).empty()) {
        interval.hi_rad = t;
        interval.hi_limit = ClosureFailure(g, t + kStep);
      }
      if (t < theta1_rad && t > interval.lo_rad && theta1_rad - t <= 2.0 * kPi &&
          !ClosureFailure(g, t - kStep).empty()) {
        interval.lo_rad = t;
        interval.lo_limit = ClosureFailure(g, t - kStep);
      }
    }
  }
  if (interval.hi_rad > 1e299 || interval.lo_rad < -1e299) {
    interval.full_turn = true;
    interval.lo_rad = theta1_rad - kPi;
    interval.hi_rad = theta1_rad + kPi;
    interval.lo_limit = interval.hi_limit = "";
  }
  return interval;
}

GrashofClass ClassifyFourBar(const SixBarGeometry& g) {
  struct Link {
    double length;
    const char* role;
  };
  Link links[] = {{g.L6_mm(), "ground"}, {g.L1_mm, "crank"}, {g.L4_mm, "coupler"}, {g.L5_mm, "rocker"}};
  std::sort(std::begin(links), std::end(links),
            [](const Link& a, const Link& b) { return a.length < b.length; });
  GrashofClass result;
  result.s_plus_l_mm = links[0].length + links[3].length;
  result.p_plus_q_mm = links[1].length + links[2].length;
  const double margin = result.p_plus_q_mm - result.s_plus_l_mm;
  const std::string shortest = links[0].role;
  if (std::abs(margin) < 1e-9 * result.p_plus_q_mm) {
    result.grashof = true;
    result.name = "change point";
  } else if (margin < 0) {
    result.name = "triple-rocker (non-Grashof)";
  } else {
    result.grashof = true;
    if (shortest == "ground") result.name = "double-crank";
    else if (shortest == "crank") result.name = "crank-rocker";
    else if (shortest == "rocker") result.name = "rocker-crank";
    else result.name = "double-rocker";
  }
  return result;
}

std::vector<SixBarSingularity> FindSingularities(const Theta1Interval& interval) {
  std::vector<SixBarSingularity> found;
  if (!interval.exists) return found;
  const bool toggles = interval.lo_limit.rfind("four-bar toggle", 0) == 0;
  if (!interval.full_turn && toggles) found.push_back({interval.lo_rad, "four-bar toggle"});
  // dead centres of the slider-crank: crank and rod in line at theta1 = k pi
  const double first = std::ceil(interval.lo_rad / kPi) * kPi;
  for (double t = first; t <= interval.hi_rad + 1e-12; t += kPi) {
    if (t >= interval.lo_rad - 1e-12) found.push_back({t, "slider-crank dead centre"});
  }
  if (!interval.full_turn && interval.hi_limit.rfind("four-bar toggle", 0) == 0) {
    found.push_back({interval.hi_rad, "four-bar toggle"});
  }
  return found;
}

}  // namespace unfurl
