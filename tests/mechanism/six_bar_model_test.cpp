// The six-bar in the general solver against the closed form (SolveSixBar) over the thesis's drive:
// joints to 1e-9 mm, link lengths, mobility, rates against central differences, and the failure
// value past the four-bar's reach.
#include "mechanism/six_bar_model.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "mechanism/kinematic_solver.h"

namespace unfurl {
namespace {

constexpr double kDeg = 3.14159265358979323846 / 180.0;
constexpr double kRate = 9.0 * kDeg;  // thesis drive: theta1 = 9 deg/s * t, t in [0, 8] s

bool Contains(const std::vector<std::string>& names, const std::string& name) {
  return std::find(names.begin(), names.end(), name) != names.end();
}

// All joint points of the state, each from both bodies it joins.
struct Points {
  Eigen::Vector2d p2_crank, p2_rod, p3_rod, p3_slider, p4_crank, p4_coupler, p5_coupler, p5_rocker, p6;
};

Points PointsOf(const SixBarModel& s, const KinematicState& q) {
  Points p;
  p.p2_crank = q.PointInWorld(s.bell_crank, s.p2_B).head<2>();
  p.p2_rod = q.p_WB_mm[s.rod].head<2>();
  p.p3_rod = q.PointInWorld(s.rod, s.p3_B).head<2>();
  p.p3_slider = q.p_WB_mm[s.slider].head<2>();
  p.p4_crank = q.PointInWorld(s.bell_crank, s.p4_B).head<2>();
  p.p4_coupler = q.p_WB_mm[s.coupler].head<2>();
  p.p5_coupler = q.PointInWorld(s.coupler, s.p5_B).head<2>();
  p.p5_rocker = q.PointInWorld(s.rocker, s.p5_R).head<2>();
  p.p6 = q.p_WB_mm[s.rocker].head<2>();
  return p;
}

class SixBarModelTest : public ::testing::Test {
 protected:
  SixBarGeometry g_;
};

TEST_F(SixBarModelTest, AgreesWithTheClosedFormOverTheWholeDrive) {
  const SixBarSolution first = SolveSixBar(g_, 0.0);
  ASSERT_TRUE(first.ok());
  const SixBarModel s = BuildSixBarModel(g_, first.pose, SixBarDriver::kTheta1, DriverProfile{0.0, kRate, 0.0, 0.0});
  KinematicSolver solver(s.model);
  ASSERT_TRUE(solver.problems().empty());
  KinematicState q = solver.InitialState();
  const int steps = 160;  // theta1 in [0, 72] deg, 0.45 deg a step
  for (int i = 0; i <= steps; ++i) {
    const double t = 8.0 * i / steps;
    const SolveResult result = solver.SolvePosition(t, &q);
    ASSERT_TRUE(result.ok()) << result.detail;
    const SixBarSolution closed = SolveSixBar(g_, kRate * t);
    ASSERT_TRUE(closed.ok());
    const Points p = PointsOf(s, q);
    const SixBarPose& c = closed.pose;
    for (const Eigen::Vector2d& p2 : {p.p2_crank, p.p2_rod}) EXPECT_LT((p2 - c.p2_mm).norm(), 1e-9);
    for (const Eigen::Vector2d& p3 : {p.p3_rod, p.p3_slider}) EXPECT_LT((p3 - c.p3_mm).norm(), 1e-9);
    for (const Eigen::Vector2d& p4 : {p.p4_crank, p.p4_coupler}) EXPECT_LT((p4 - c.p4_mm).norm(), 1e-9);
    for (const Eigen::Vector2d& p5 : {p.p5_coupler, p.p5_rocker}) EXPECT_LT((p5 - c.p5_mm).norm(), 1e-9);
    // each link's length, measured between points taken from the bodies at its two ends
    EXPECT_NEAR(p.p2_crank.norm(), g_.L0_mm, 1e-9);
    EXPECT_NEAR((p.p3_slider - p.p2_crank).norm(), g_.L2_mm, 1e-9);
    EXPECT_NEAR(p.p4_crank.norm(), g_.L1_mm, 1e-9);
    EXPECT_NEAR((p.p5_rocker - p.p4_crank).norm(), g_.L4_mm, 1e-9);
    EXPECT_NEAR((p.p5_coupler - p.p6).norm(), g_.L5_mm, 1e-9);
    EXPECT_NEAR((p.p6 - Eigen::Vector2d(g_.C3_mm(), g_.C4_mm)).norm(), 0.0, 1e-9);
    EXPECT_NEAR(p.p3_slider.y(), 0.0, 1e-9);
    const SixBarPose pose = SixBarPoseFromState(s, g_, q);
    EXPECT_NEAR(pose.x_mm, c.x_mm, 1e-9);
    EXPECT_NEAR(pose.theta0_rad, c.theta0_rad, 1e-11);
    EXPECT_NEAR(pose.rocker_rad, c.rocker_rad, 1e-11);
    EXPECT_NEAR(pose.coupler_rad, c.coupler_rad, 1e-11);
    EXPECT_NEAR(pose.theta2_rad, c.theta2_rad, 1e-11);
    EXPECT_NEAR(pose.transmission_rad, c.transmission_rad, 1e-9);
  }
}

TEST_F(SixBarModelTest, GeometryGuessLandsOnTheChosenBranch) {
  for (AssemblyBranch branch : {AssemblyBranch::kOpen, AssemblyBranch::kCrossed}) {
    SixBarGeometry g = g_;
    g.branch = branch;
    const double theta1 = 30 * kDeg;
    const SixBarModel s = BuildSixBarModel(g, SixBarGuess(g, theta1), SixBarDriver::kTheta1,
                                           DriverProfile{theta1, 0.0, 0.0, 0.0});
    KinematicSolver solver(s.model);
    KinematicState q = solver.InitialState();
    const SolveResult result = solver.SolvePosition(0.0, &q);
    ASSERT_TRUE(result.ok()) << result.detail;
    const SixBarSolution closed = SolveSixBar(g, theta1);
    EXPECT_LT((SixBarPoseFromState(s, g, q).p5_mm - closed.pose.p5_mm).norm(), 1e-9);
  }
}

TEST_F(SixBarModelTest, SliderDriverReproducesTheta1) {
  // theta1 = 0 is the slider-crank's dead centre (crank and rod aligned, dx/dtheta1 = 0): there x
  // cannot tell theta1 from -theta1, so the drive starts one step in, seeded from the closed form
  const SixBarSolution first = SolveSixBar(g_, 1.8 * kDeg);
  const SixBarModel s = BuildSixBarModel(g_, first.pose, SixBarDriver::kSliderX,
                                         DriverProfile{first.pose.x_mm, 0.0, 0.0, 0.0});
  KinematicSolver solver(s.model);
  KinematicState q = solver.InitialState();
  for (int i = 1; i <= 40; ++i) {
    const SixBarSolution closed = SolveSixBar(g_, 72.0 * kDeg * i / 40);
    solver.SetDriverProfile(0, DriverProfile{closed.pose.x_mm, 0.0, 0.0, 0.0});
    const SolveResult result = solver.SolvePosition(0.0, &q);
    ASSERT_TRUE(result.ok()) << result.detail;
    EXPECT_NEAR(q.angle_rad[s.bell_crank], closed.pose.theta1_rad, 1e-11);
    EXPECT_LT((SixBarPoseFromState(s, g_, q).p5_mm - closed.pose.p5_mm).norm(), 1e-9);
  }
}

TEST_F(SixBarModelTest, MobilityByRankIsOneWithGrublerOne) {
  const SixBarModel s = BuildSixBarModel(g_, SolveSixBar(g_, 0.3).pose, SixBarDriver::kTheta1,
                                         DriverProfile{0.3, 0.0, 0.0, 0.0});
  KinematicSolver solver(s.model);
  KinematicState q = solver.InitialState();
  ASSERT_TRUE(solver.SolvePosition(0.0, &q).ok());
  const MobilityReport report = solver.AnalyzeMobility(q, 0.0);
  EXPECT_EQ(report.coordinates, 15);
  EXPECT_EQ(report.constraint_rows, 14);
  EXPECT_EQ(report.kutzbach, 1);
  EXPECT_EQ(report.rank_without_drivers, 14);
  EXPECT_EQ(report.mobility, 1);
  EXPECT_EQ(report.redundant_constraints, 0);
  EXPECT_TRUE(report.redundant_joints.empty());
  EXPECT_EQ(report.mobility_with_drivers, 0);
}

TEST_F(SixBarModelTest, RatesMatchCentralDifferencesOfPositions) {
  // positions at t +- h from the solver (converged to ~1e-13 mm); h = 1e-3 s. Velocity: truncation
  // h^2/6 |q'''| with |q'''| < 50 mm/s^3 here gives < 1e-5 mm/s, round-off 1e-13 / 1e-3 = 1e-10.
  // Acceleration: truncation h^2/12 |q''''| < 1e-5 mm/s^2, round-off 1e-13 / 1e-6 = 1e-7 mm/s^2.
  const SixBarModel s = BuildSixBarModel(g_, SolveSixBar(g_, 0.0).pose, SixBarDriver::kTheta1,
                                         DriverProfile{0.0, kRate, 0.0, 0.0});
  KinematicSolver solver(s.model);
  KinematicState q = solver.InitialState();
  const double h = 1e-3;
  const int n = s.model.coordinate_count();
  double worst_v = 0, worst_a = 0;
  for (int i = 0; i <= 16; ++i) {
    const double t = 0.5 * i;
    KinematicState minus = q, center = q, plus = q;
    ASSERT_TRUE(solver.SolvePosition(t - h, &minus).ok());
    ASSERT_TRUE(solver.Solve(t, &center).ok());
    ASSERT_TRUE(solver.SolvePosition(t + h, &plus).ok());
    q = center;
    // planar coordinates add, so differences of (x, y, angle) are exact finite differences
    for (int b = 1; b < s.model.body_count(); ++b) {
      const int o = s.model.CoordinateOffset(b);
      const Eigen::Vector3d c(center.p_WB_mm[b].x(), center.p_WB_mm[b].y(), center.angle_rad[b]);
      const Eigen::Vector3d m(minus.p_WB_mm[b].x(), minus.p_WB_mm[b].y(), minus.angle_rad[b]);
      const Eigen::Vector3d p(plus.p_WB_mm[b].x(), plus.p_WB_mm[b].y(), plus.angle_rad[b]);
      const Eigen::Vector3d v_fd = (p - m) / (2 * h);
      const Eigen::Vector3d a_fd = (p - 2 * c + m) / (h * h);
      worst_v = std::max(worst_v, (v_fd - center.v.segment<3>(o)).cwiseAbs().maxCoeff());
      worst_a = std::max(worst_a, (a_fd - center.a.segment<3>(o)).cwiseAbs().maxCoeff());
    }
    EXPECT_EQ(center.v.size(), n);
  }
  EXPECT_LT(worst_v, 1e-5);
  EXPECT_LT(worst_a, 1e-4);
  // the slider's rate agrees with the derivative of thesis eq. (3.1) (eq. A.3, braces restored):
  // x_dot = L0 theta1_dot sin(theta1) (1 + L0 cos(theta1) / sqrt(L2^2 - L0^2 sin^2(theta1)))
  KinematicState at4 = q;
  ASSERT_TRUE(solver.Solve(4.0, &at4).ok());
  const double th = 4.0 * kRate;
  const double x_dot = g_.L0_mm * kRate * std::sin(th) *
                       (1 + g_.L0_mm * std::cos(th) /
                                std::sqrt(g_.L2_mm * g_.L2_mm - g_.L0_mm * g_.L0_mm * std::sin(th) * std::sin(th)));
  EXPECT_NEAR(-at4.v[s.model.CoordinateOffset(s.slider)], x_dot, 1e-9);
}

TEST_F(SixBarModelTest, DrivingPastTheFourBarsReachIsAValueNamingP4P5P6) {
  // at theta1 = 80 deg, E = |p6 - p4| exceeds L4 + L5 = 360 mm: the coupler and rocker cannot meet
  ASSERT_EQ(SolveSixBar(g_, 80 * kDeg).status, SixBarStatus::kFourBarOpen);
  const SixBarModel s = BuildSixBarModel(g_, SolveSixBar(g_, 72 * kDeg).pose, SixBarDriver::kTheta1,
                                         DriverProfile{72 * kDeg, 0.0, 0.0, 0.0});
  KinematicSolver solver(s.model);
  KinematicState q = solver.InitialState();
  ASSERT_TRUE(solver.SolvePosition(0.0, &q).ok());
  solver.SetDriverProfile(0, DriverProfile{80 * kDeg, 0.0, 0.0, 0.0});
  const SolveResult result = solver.SolvePosition(0.0, &q);
  EXPECT_EQ(result.status, SolveStatus::kDriverOutOfRange) << result.detail;
  EXPECT_TRUE(Contains(result.joints_at_fault, "p4")) << result.detail;
  EXPECT_TRUE(Contains(result.joints_at_fault, "p5")) << result.detail;
  EXPECT_TRUE(Contains(result.joints_at_fault, "p6")) << result.detail;
  EXPECT_FALSE(Contains(result.joints_at_fault, "p2")) << result.detail;
  EXPECT_FALSE(Contains(result.joints_at_fault, "p3")) << result.detail;
  EXPECT_FALSE(Contains(result.joints_at_fault, "slider")) << result.detail;
  EXPECT_GT(result.residual_norm, 1.0);
  // the least-squares point leaves the 2 mm gap spread over the four-bar's joints: equal shares at
  // p4, p5, p6 (one force along the aligned coupler and rocker) in model order, then p1
  EXPECT_EQ(result.detail,
            "driver 'theta1' out of range at t = 0 s (largest residual 1.93): the joints cannot all close "
            "(joints p4, p5, p6, p1)");
  for (const Eigen::Vector3d& p : q.p_WB_mm) EXPECT_TRUE(p.allFinite());
  // back in range, the same solver recovers from the failed iterate's neighbourhood
  solver.SetDriverProfile(0, DriverProfile{70 * kDeg, 0.0, 0.0, 0.0});
  q = solver.InitialState();
  const SolveResult back = solver.SolvePosition(0.0, &q);
  EXPECT_TRUE(back.ok()) << back.detail;
}

}  // namespace
}  // namespace unfurl
