// The general constraint solver: analytic Jacobian, Phi_t and gamma against finite differences,
// validation messages, redundant constraints (mobility by rank next to Kutzbach), the ring test
// double in its dense and sparse paths, and failures as values naming joints.
#include "mechanism/kinematic_solver.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <random>

#include "mechanism/kinematic_ring_example.h"

namespace unfurl {
namespace {

Eigen::Isometry3d Pose(const Eigen::Vector3d& p, const Eigen::Vector3d& rotation_vector) {
  Eigen::Isometry3d X = Eigen::Isometry3d::Identity();
  const double angle = rotation_vector.norm();
  if (angle > 0) X.linear() = Eigen::AngleAxisd(angle, rotation_vector / angle).toRotationMatrix();
  X.translation() = p;
  return X;
}

Eigen::Isometry3d PlanarPose(double x, double y, double angle) {
  return Pose(Eigen::Vector3d(x, y, 0), Eigen::Vector3d(0, 0, angle));
}

bool Contains(const std::vector<std::string>& names, const std::string& name) {
  return std::find(names.begin(), names.end(), name) != names.end();
}

// Every joint type and both driver kinds, spatial and planar, in one (unassembled) model.
KinematicModel EveryJointModel() {
  KinematicModel m;
  m.AddSpatialBody("s1", Pose({100, 20, -30}, {0.1, 0.2, 0.3}));
  m.AddSpatialBody("s2", Pose({150, 80, 10}, {-0.4, 0.1, 0.2}));
  m.AddSpatialBody("s3", Pose({90, 140, 60}, {0.3, -0.5, 0.1}));
  m.AddSpatialBody("s4", Pose({40, 160, 90}, {0.0, 0.6, -0.2}));
  m.AddPlanarBody("c1", 50, 10, 0.3);
  m.AddPlanarBody("c2", 120, 40, -0.2);
  m.AddPlanarBody("c3", 160, 90, 1.1);
  auto add = [&](const std::string& name, JointKind kind, const std::string& a, const Eigen::Isometry3d& X_AF,
                 const std::string& b, const Eigen::Isometry3d& X_BM, const Eigen::Vector3d& axis) {
    JointSpec joint;
    joint.name = name;
    joint.kind = kind;
    joint.body_a = a;
    joint.body_b = b;
    joint.X_AF = X_AF;
    joint.X_BM = X_BM;
    joint.axis_F = axis;
    m.AddJoint(joint);
  };
  add("rev", JointKind::kRevolute, "ground", Pose({10, 0, 5}, {0.2, 0, 0}), "s1", Pose({-20, 5, 0}, {0, 0.3, 0}),
      Eigen::Vector3d(0.2, 0.3, 1.0));
  add("pri", JointKind::kPrismatic, "s1", Pose({30, 10, 0}, {0, 0, 0.4}), "s2", Pose({-10, 0, 7}, {0.1, 0, 0}),
      Eigen::Vector3d(1.0, -0.5, 0.2));
  add("sph", JointKind::kSpherical, "s2", Pose({0, 40, 0}, {0, 0, 0}), "s3", Pose({5, -30, 2}, {0, 0, 0}),
      Eigen::Vector3d::UnitZ());
  add("fix", JointKind::kFixed, "s3", Pose({20, 10, 30}, {0.3, 0.2, 0.1}), "s4", Pose({-5, 15, -25}, {0, -0.2, 0.4}),
      Eigen::Vector3d::UnitZ());
  add("prev", JointKind::kRevolute, "ground", PlanarPose(0, 0, 0.2), "c1", PlanarPose(-10, 5, 0.1),
      -Eigen::Vector3d::UnitZ());
  add("ppri", JointKind::kPrismatic, "c1", PlanarPose(30, 10, 0.4), "c2", PlanarPose(-10, 3, -0.3),
      Eigen::Vector3d(1, 2, 0));
  add("pfix", JointKind::kFixed, "c2", PlanarPose(20, 30, 0.5), "c3", PlanarPose(-15, -5, 0.2),
      Eigen::Vector3d::UnitZ());
  m.AddDriver("d_rev", "rev", DriverProfile{0.3, 0.7, -0.4, 0.0});
  m.AddDriver("d_pri", "pri", DriverProfile{12.0, -3.0, 1.5, 0.0});
  m.AddDriver("d_prev", "prev", DriverProfile{-0.2, 0.5, 0.8, 0.0});
  m.AddDriver("d_ppri", "ppri", DriverProfile{8.0, 2.0, -1.0, 0.0});
  return m;
}

Eigen::VectorXd RandomVector(int n, double scale, std::mt19937* rng) {
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  Eigen::VectorXd x(n);
  for (int i = 0; i < n; ++i) x[i] = scale * u(*rng);
  return x;
}

// velocities of about 0.1 rad/s and 10 mm/s, so that finite differences in time stay accurate
Eigen::VectorXd RandomRates(const KinematicModel& m, std::mt19937* rng) {
  Eigen::VectorXd v = RandomVector(m.coordinate_count(), 10.0, rng);
  for (int b = 1; b < m.body_count(); ++b) {
    const int offset = m.CoordinateOffset(b);
    if (m.body(b).kind == BodyKind::kSpatial) v.segment<3>(offset + 3) *= 0.01;
    if (m.body(b).kind == BodyKind::kPlanar) v[offset + 2] *= 0.01;
  }
  return v;
}

TEST(KinematicSolverTest, JacobianMatchesCentralDifferences) {
  const KinematicModel m = EveryJointModel();
  ASSERT_TRUE(m.Validate().empty());
  KinematicSolver solver(m);
  std::mt19937 rng(7);
  const double t = 0.8;
  for (int trial = 0; trial < 3; ++trial) {
    KinematicState q = m.InitialState();
    RetractState(m, RandomVector(m.coordinate_count(), 0.3, &rng), &q);
    const Eigen::MatrixXd J = Eigen::MatrixXd(solver.Jacobian(q, t));
    // central differences along each retraction direction; step 1e-6: truncation ~1e-12 * |Phi'''|,
    // round-off ~1e-16 * 300 mm / 1e-6 = 3e-8
    const double h = 1e-6;
    for (int i = 0; i < m.coordinate_count(); ++i) {
      KinematicState plus = q, minus = q;
      RetractState(m, h * Eigen::VectorXd::Unit(m.coordinate_count(), i), &plus);
      RetractState(m, -h * Eigen::VectorXd::Unit(m.coordinate_count(), i), &minus);
      const Eigen::VectorXd fd = (solver.Residual(plus, t) - solver.Residual(minus, t)) / (2 * h);
      EXPECT_LT((fd - J.col(i)).cwiseAbs().maxCoeff(), 1e-6) << "coordinate " << i;
    }
  }
}

TEST(KinematicSolverTest, PhiTAndGammaMatchFiniteDifferencesAlongAConstantRateCurve) {
  const KinematicModel m = EveryJointModel();
  KinematicSolver solver(m);
  std::mt19937 rng(11);
  const double t = 0.8;
  for (int trial = 0; trial < 3; ++trial) {
    KinematicState q = m.InitialState();
    RetractState(m, RandomVector(m.coordinate_count(), 0.3, &rng), &q);
    q.v = RandomRates(m, &rng);
    // Phi_t at fixed q
    const double h_t = 1e-5;
    const Eigen::VectorXd phi_t_fd = (solver.Residual(q, t + h_t) - solver.Residual(q, t - h_t)) / (2 * h_t);
    EXPECT_LT((phi_t_fd - solver.TimeDerivative(q, t)).cwiseAbs().maxCoeff(), 1e-7);
    // along q(tau) = q (+) tau v, whose world angular velocity and linear velocity are constant, the
    // acceleration is zero, so d2/dtau2 Phi(q(tau), t + tau) = Phi_q * 0 - gamma. Step 1e-3 s:
    // truncation ~h^2/12 |Phi''''| ~ 1e-7 * 0.05, round-off ~1e-16 * 300 mm / 1e-6 = 3e-8
    const double h = 1e-3;
    KinematicState plus = q, minus = q;
    RetractState(m, h * q.v, &plus);
    RetractState(m, -h * q.v, &minus);
    const Eigen::VectorXd second =
        (solver.Residual(plus, t + h) - 2.0 * solver.Residual(q, t) + solver.Residual(minus, t - h)) / (h * h);
    const Eigen::VectorXd gamma = solver.Gamma(q, t);
    EXPECT_LT((second + gamma).cwiseAbs().maxCoeff(), 1e-6) << "gamma " << gamma.transpose();
    EXPECT_GT(gamma.cwiseAbs().maxCoeff(), 1e-3);  // the test is not vacuous
  }
}

TEST(KinematicSolverTest, ValidationNamesTheBadInput) {
  KinematicModel m;
  m.AddSpatialBody("arm", Eigen::Isometry3d::Identity());
  m.AddPlanarBody("crank", 0, 0, 0);
  m.AddPlanarBody("crank", 1, 0, 0);
  JointSpec zero;
  zero.name = "hinge";
  zero.body_a = "ground";
  zero.body_b = "arm";
  zero.axis_F = Eigen::Vector3d::Zero();
  m.AddJoint(zero);
  JointSpec unknown = zero;
  unknown.name = "pin";
  unknown.body_b = "bracket";
  unknown.axis_F = Eigen::Vector3d::UnitZ();
  m.AddJoint(unknown);
  JointSpec mixed = unknown;
  mixed.name = "mixed";
  mixed.body_a = "arm";
  mixed.body_b = "crank";
  m.AddJoint(mixed);
  JointSpec tilted = unknown;
  tilted.name = "tilted";
  tilted.body_b = "crank";
  tilted.axis_F = Eigen::Vector3d::UnitX();
  m.AddJoint(tilted);
  JointSpec ball = tilted;
  ball.name = "ball";
  ball.kind = JointKind::kSpherical;
  m.AddJoint(ball);
  m.AddDriver("spin", "ball", DriverProfile{});
  m.AddDriver("lost", "nowhere", DriverProfile{});
  const std::vector<std::string> problems = m.Validate();
  const std::vector<std::string> expected = {
      "body 'crank': duplicate name",
      "joint 'hinge': axis is zero",
      "joint 'pin': names unknown body 'bracket'",
      "joint 'mixed': joins planar body and spatial body ('arm', 'crank')",
      "joint 'tilted': planar revolute's axis must be +z or -z",
      "joint 'ball': spherical joint between planar bodies",
      "driver 'spin': joint 'ball' has no coordinate to drive",
      "driver 'lost': names unknown joint 'nowhere'",
  };
  EXPECT_EQ(problems, expected);
  KinematicSolver solver(m);
  KinematicState q = m.InitialState();
  const SolveResult result = solver.SolvePosition(0.0, &q);
  EXPECT_EQ(result.status, SolveStatus::kInvalidModel);
  EXPECT_EQ(result.detail, "body 'crank': duplicate name");
}

// A planar parallelogram with a third, duplicated crank: Grubler 3*4 - 2*6 = 0, true mobility 1.
KinematicModel TripleCrankParallelogram(double crank_angle) {
  KinematicModel m;
  const double L = 100, a = 150;
  const Eigen::Vector2d tip = L * Eigen::Vector2d(std::cos(crank_angle), std::sin(crank_angle));
  for (int i = 0; i < 3; ++i) m.AddPlanarBody("crank" + std::to_string(i), a * i, 0, crank_angle);
  m.AddPlanarBody("coupler", tip.x(), tip.y(), 0);
  for (int i = 0; i < 3; ++i) {
    const std::string crank = "crank" + std::to_string(i);
    m.AddJointAtWorld("ground" + std::to_string(i), JointKind::kRevolute, "ground", crank,
                      Eigen::Vector3d(a * i, 0, 0), Eigen::Vector3d::UnitZ());
    m.AddJointAtWorld("pin" + std::to_string(i), JointKind::kRevolute, crank, "coupler",
                      Eigen::Vector3d(a * i + tip.x(), tip.y(), 0), Eigen::Vector3d::UnitZ());
  }
  return m;
}

TEST(KinematicSolverTest, RedundantParallelogramHasMobilityOneByRankAndZeroByGrubler) {
  KinematicModel m = TripleCrankParallelogram(0.5);
  m.AddDriver("drive", "ground0", DriverProfile{0.0, 0.4, 0.0, 0.0});
  KinematicSolver solver(m);
  KinematicState q = solver.InitialState();
  const MobilityReport report = solver.AnalyzeMobility(q, 0.0);
  EXPECT_EQ(report.coordinates, 12);
  EXPECT_EQ(report.constraint_rows, 12);
  EXPECT_EQ(report.kutzbach, 0);
  EXPECT_EQ(report.rank_without_drivers, 11);
  EXPECT_EQ(report.mobility, 1);
  EXPECT_EQ(report.redundant_constraints, 1);
  EXPECT_EQ(report.rank_with_drivers, 12);
  EXPECT_EQ(report.mobility_with_drivers, 0);
  EXPECT_EQ(report.redundant_joints.size(), 6u);  // every joint of the two loops takes part
  // driving the first crank turns all three together; the redundant rows stay satisfied
  for (int i = 1; i <= 20; ++i) {
    const double t = 0.1 * i;
    const SolveResult result = solver.Solve(t, &q);
    ASSERT_TRUE(result.ok()) << result.detail;
    for (int c = 1; c <= 3; ++c) EXPECT_NEAR(q.angle_rad[c], 0.5 + 0.4 * t, 1e-12);
    EXPECT_LT(solver.Residual(q, t).cwiseAbs().maxCoeff(), 1e-10);
    for (int c = 1; c <= 3; ++c) EXPECT_NEAR(q.v[3 * (c - 1) + 2], 0.4, 1e-12);
  }
}

double RibElevation(const KinematicState& q, BodyIndex rib) { return std::asin(q.R_WB[rib].col(0).z()); }

void CheckRingMobility(int ribs, bool dense) {
  RingExampleGeometry geometry;
  geometry.ribs = ribs;
  const RingExample ring = BuildRingExample(geometry, DriverProfile{0.0, -0.1, 0.0, 0.0});
  ASSERT_TRUE(ring.model.Validate().empty());
  SolverOptions options;
  options.dense_max_coordinates = dense ? 100000 : 0;
  KinematicSolver solver(ring.model, options);
  KinematicState q = solver.InitialState();
  EXPECT_LT(solver.Residual(q, 0.0).cwiseAbs().maxCoeff(), 1e-9);  // built assembled
  const MobilityReport report = solver.AnalyzeMobility(q, 0.0);
  EXPECT_EQ(report.coordinates, 30 * ribs);
  EXPECT_EQ(report.constraint_rows, 30 * ribs);
  EXPECT_EQ(report.kutzbach, 0);
  EXPECT_EQ(report.mobility, 1);
  EXPECT_EQ(report.redundant_constraints, 1);
  EXPECT_EQ(report.mobility_with_drivers, 0);
  // drive rib 0 up by 0.3 rad in 30 frames: every rib follows, in step
  for (int frame = 1; frame <= 30; ++frame) {
    const double t = 0.1 * frame;
    const SolveResult result = solver.Solve(t, &q);
    ASSERT_TRUE(result.ok()) << result.detail;
    for (int k = 0; k < ribs; ++k) {
      EXPECT_NEAR(RibElevation(q, ring.ribs[k]), geometry.elevation_rad + 0.01 * frame, 1e-9) << "rib " << k;
      const double rib_rate = q.v.segment<3>(ring.model.CoordinateOffset(ring.ribs[k]) + 3).norm();
      EXPECT_NEAR(rib_rate, 0.1, 1e-9) << "rib " << k;
    }
  }
}

TEST(KinematicSolverTest, RingOfEightHasMobilityOneDense) { CheckRingMobility(8, true); }
TEST(KinematicSolverTest, RingOfEightHasMobilityOneSparse) { CheckRingMobility(8, false); }
TEST(KinematicSolverTest, RingOfFortyEightHasMobilityOneSparse) { CheckRingMobility(48, false); }

// two 100 mm links from (0, 0) whose end is pinned to ground at (reach_mm, 0)
KinematicModel PinnedChain(double reach_mm) {
  KinematicModel m;
  m.AddPlanarBody("link1", 0, 0, 0.05);
  m.AddPlanarBody("link2", 100 * std::cos(0.05), 100 * std::sin(0.05), -0.05);
  JointSpec base;
  base.kind = JointKind::kRevolute;
  base.name = "o";
  base.body_a = "ground";
  base.body_b = "link1";
  m.AddJoint(base);
  base.name = "j";
  base.body_a = "link1";
  base.body_b = "link2";
  base.X_AF.translation() = Eigen::Vector3d(100, 0, 0);
  m.AddJoint(base);
  base.name = "tip";
  base.body_a = "link2";
  base.body_b = "ground";
  base.X_BM.translation() = Eigen::Vector3d(reach_mm, 0, 0);
  m.AddJoint(base);
  return m;
}

TEST(KinematicSolverTest, StretchedChainIsASingularValueNamingItsJoints) {
  // at full reach only the straight chain closes, and there the Jacobian is rank-deficient; Newton
  // creeps toward it linearly
  SolverOptions options;
  options.max_iterations = 12;
  options.max_least_squares_iterations = 0;  // Levenberg-Marquardt would creep on to the solution
  KinematicSolver solver(PinnedChain(200), options);
  KinematicState q = solver.InitialState();
  const SolveResult result = solver.SolvePosition(0.0, &q);
  EXPECT_EQ(result.status, SolveStatus::kSingular) << result.detail;
  EXPECT_TRUE(Contains(result.joints_at_fault, "o"));
  EXPECT_TRUE(Contains(result.joints_at_fault, "j"));
  EXPECT_TRUE(Contains(result.joints_at_fault, "tip"));
  EXPECT_EQ(result.detail.rfind("singular configuration at t = 0 s (largest residual ", 0), 0u) << result.detail;
  EXPECT_TRUE(q.v.allFinite());
  for (const Eigen::Vector3d& p : q.p_WB_mm) EXPECT_TRUE(p.allFinite());
}

TEST(KinematicSolverTest, ChainBeyondReachCannotCloseAndNamesItsJoints) {
  // the tip 250 mm away, the links reach 200 mm: the least-squares point stretches the chain toward
  // it and leaves 50 mm spread over the three joints (16.7 mm each)
  KinematicSolver solver(PinnedChain(250));
  KinematicState q = solver.InitialState();
  const SolveResult result = solver.SolvePosition(0.0, &q);
  EXPECT_EQ(result.status, SolveStatus::kCannotClose);
  EXPECT_EQ(result.joints_at_fault.size(), 3u);
  EXPECT_NEAR(result.residual_norm, 50.0 / 3.0, 1e-6);
  EXPECT_EQ(result.detail, "the joints cannot all close at t = 0 s (largest residual 16.7) (joints o, j, tip)");
}

TEST(KinematicSolverTest, IterationLimitIsNotConvergedNamingTheWorstJoints) {
  SolverOptions options;
  options.max_iterations = 1;
  options.max_least_squares_iterations = 0;
  options.reuse_factorization = false;
  KinematicModel m = TripleCrankParallelogram(0.5);
  m.AddDriver("drive", "ground0", DriverProfile{1.5, 0.0, 0.0, 0.0});  // one radian from the guess
  KinematicSolver solver(m, options);
  KinematicState q = solver.InitialState();
  const SolveResult result = solver.SolvePosition(0.0, &q);
  EXPECT_EQ(result.status, SolveStatus::kNotConverged);
  EXPECT_FALSE(result.joints_at_fault.empty());
  EXPECT_EQ(result.detail.rfind("no convergence in 1 iterations at t = 0 s (largest residual ", 0), 0u)
      << result.detail;
}

}  // namespace
}  // namespace unfurl
