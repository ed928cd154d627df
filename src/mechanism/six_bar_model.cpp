// The six-bar as bodies, joints and a driver for the general solver (thesis Fig. 3.2, App. A.1).
#include "mechanism/six_bar_model.h"

#include <algorithm>
#include <cmath>

namespace unfurl {

namespace {

constexpr double kPi = 3.14159265358979323846;

double WrapPositive(double angle_rad) {
  double wrapped = std::fmod(angle_rad, 2.0 * kPi);
  if (wrapped < 0) wrapped += 2.0 * kPi;
  return wrapped;
}

double Angle(const Eigen::Vector2d& d) { return std::atan2(d.y(), d.x()); }

Eigen::Isometry3d At(const Eigen::Vector2d& p_mm) {
  Eigen::Isometry3d X = Eigen::Isometry3d::Identity();
  X.translation() = Eigen::Vector3d(p_mm.x(), p_mm.y(), 0.0);
  return X;
}

JointSpec Revolute(const std::string& name, const std::string& a, const Eigen::Vector2d& p_AF,
                   const std::string& b, const Eigen::Vector2d& p_BM) {
  JointSpec joint;
  joint.name = name;
  joint.kind = JointKind::kRevolute;
  joint.body_a = a;
  joint.body_b = b;
  joint.X_AF = At(p_AF);
  joint.X_BM = At(p_BM);
  joint.axis_F = Eigen::Vector3d::UnitZ();
  return joint;
}

}  // namespace

SixBarPose SixBarGuess(const SixBarGeometry& g, double theta1_rad) {
  SixBarPose pose;
  pose.theta1_rad = theta1_rad;
  pose.p1_mm = Eigen::Vector2d::Zero();
  pose.p2_mm = g.L0_mm * Eigen::Vector2d(std::cos(theta1_rad), std::sin(theta1_rad));
  pose.p3_mm = Eigen::Vector2d(pose.p2_mm.x() + g.L2_mm, 0.0);
  pose.p4_mm = g.L1_mm * Eigen::Vector2d(std::cos(theta1_rad + g.gamma_rad), std::sin(theta1_rad + g.gamma_rad));
  pose.p6_mm = Eigen::Vector2d(g.C3_mm(), g.C4_mm);
  pose.p7_mm = Eigen::Vector2d(g.C3_mm(), 0.0);
  const Eigen::Vector2d u = (pose.p4_mm - pose.p6_mm).normalized();
  const Eigen::Vector2d u_cw(u.y(), -u.x());
  const double side = g.branch == AssemblyBranch::kOpen ? 1.0 : -1.0;
  pose.p5_mm = pose.p6_mm + side * g.L5_mm * u_cw;
  return pose;
}

SixBarModel BuildSixBarModel(const SixBarGeometry& g, const SixBarPose& seed, SixBarDriver driver,
                             const DriverProfile& profile) {
  SixBarModel s;
  KinematicModel& m = s.model;
  // bodies at the seed's poses; each body's x axis runs from its first joint to its second
  s.bell_crank = m.AddPlanarBody("bell_crank", 0.0, 0.0, Angle(seed.p2_mm - seed.p1_mm));
  s.rod = m.AddPlanarBody("rod_L2", seed.p2_mm.x(), seed.p2_mm.y(), Angle(seed.p3_mm - seed.p2_mm));
  s.slider = m.AddPlanarBody("slider", seed.p3_mm.x(), 0.0, 0.0);
  s.coupler = m.AddPlanarBody("coupler_L4", seed.p4_mm.x(), seed.p4_mm.y(), Angle(seed.p5_mm - seed.p4_mm));
  s.rocker = m.AddPlanarBody("rocker", g.C3_mm(), g.C4_mm, Angle(seed.p5_mm - seed.p6_mm));

  // joint points on the bodies: the bell crank is one piece with its arms gamma apart
  const Eigen::Vector2d p2_B(g.L0_mm, 0.0);
  const Eigen::Vector2d p4_B = g.L1_mm * Eigen::Vector2d(std::cos(g.gamma_rad), std::sin(g.gamma_rad));
  const Eigen::Vector2d p3_B(g.L2_mm, 0.0);
  const Eigen::Vector2d p5_B(g.L4_mm, 0.0);
  const Eigen::Vector2d p5_R(g.L5_mm, 0.0);
  const Eigen::Vector2d origin = Eigen::Vector2d::Zero();
  s.p2_B = Eigen::Vector3d(p2_B.x(), p2_B.y(), 0.0);
  s.p4_B = Eigen::Vector3d(p4_B.x(), p4_B.y(), 0.0);
  s.p3_B = Eigen::Vector3d(p3_B.x(), p3_B.y(), 0.0);
  s.p5_B = Eigen::Vector3d(p5_B.x(), p5_B.y(), 0.0);
  s.p5_R = Eigen::Vector3d(p5_R.x(), p5_R.y(), 0.0);

  // p1's frames are the world's and the bell crank's own, so its coordinate is theta1
  m.AddJoint(Revolute("p1", "ground", origin, "bell_crank", origin));
  m.AddJoint(Revolute("p2", "bell_crank", p2_B, "rod_L2", origin));
  m.AddJoint(Revolute("p3", "rod_L2", p3_B, "slider", origin));
  JointSpec slider;
  slider.name = "slider";
  slider.kind = JointKind::kPrismatic;
  slider.body_a = "ground";
  slider.body_b = "slider";
  slider.X_AF = At(Eigen::Vector2d(g.C3_mm(), 0.0));  // p7, from which the thesis measures x
  slider.axis_F = -Eigen::Vector3d::UnitX();           // x = C3 - p3.x grows as p3 moves toward -x
  m.AddJoint(slider);
  m.AddJoint(Revolute("p4", "bell_crank", p4_B, "coupler_L4", origin));
  m.AddJoint(Revolute("p5", "coupler_L4", p5_B, "rocker", p5_R));
  m.AddJoint(Revolute("p6", "ground", Eigen::Vector2d(g.C3_mm(), g.C4_mm), "rocker", origin));

  if (driver == SixBarDriver::kTheta1) {
    m.AddDriver("theta1", "p1", profile);
  } else {
    m.AddDriver("x", "slider", profile);
  }
  return s;
}

SixBarPose SixBarPoseFromState(const SixBarModel& s, const SixBarGeometry& g, const KinematicState& state) {
  SixBarPose pose;
  pose.p1_mm = state.p_WB_mm[s.bell_crank].head<2>();
  pose.p2_mm = state.PointInWorld(s.bell_crank, s.p2_B).head<2>();
  pose.p3_mm = state.p_WB_mm[s.slider].head<2>();
  pose.p4_mm = state.PointInWorld(s.bell_crank, s.p4_B).head<2>();
  pose.p5_mm = state.PointInWorld(s.rocker, s.p5_R).head<2>();
  pose.p6_mm = state.p_WB_mm[s.rocker].head<2>();
  pose.p7_mm = Eigen::Vector2d(g.C3_mm(), 0.0);
  pose.theta1_rad = state.angle_rad[s.bell_crank];
  pose.theta2_rad = -state.angle_rad[s.rod];
  pose.theta3_rad = pose.theta1_rad + g.gamma_rad - std::atan2(g.C4_mm, g.C3_mm());
  // directions from +x; theta0 is the thesis's output angle, the rocker's direction + pi - gamma
  // (App. A.3 with 2 pi exact; six_bar.h), both in [0, 2 pi)
  const Eigen::Vector2d d_45 = pose.p5_mm - pose.p4_mm;
  const Eigen::Vector2d d_65 = pose.p5_mm - pose.p6_mm;
  pose.coupler_rad = std::atan2(d_45.y(), d_45.x());
  pose.rocker_rad = WrapPositive(std::atan2(d_65.y(), d_65.x()));
  pose.theta0_rad = WrapPositive(pose.rocker_rad + kPi - g.gamma_rad);
  pose.x_mm = g.C3_mm() - pose.p3_mm.x();
  const double cos_mu = d_45.dot(d_65) / (d_45.norm() * d_65.norm());
  pose.transmission_rad = std::acos(std::clamp(cos_mu, -1.0, 1.0));
  return pose;
}

}  // namespace unfurl
