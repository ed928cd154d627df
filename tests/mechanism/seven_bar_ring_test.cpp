// Tests of the seven-bar ring (src/mechanism/seven_bar_ring.cpp): mobility by rank and Kutzbach,
// ribs in step, joints closed, closed form against the solver, slider rates, tolerance studies, errors.
#include "mechanism/seven_bar_ring.h"

#include <gtest/gtest.h>

#include <Eigen/Dense>
#include <chrono>
#include <cmath>
#include <cstdio>

namespace unfurl {
namespace {

constexpr double kPi = 3.14159265358979323846;
constexpr double kDegToRad = kPi / 180.0;

bool Contains(const std::vector<std::string>& lines, const std::string& text) {
  for (const std::string& line : lines) {
    if (line.find(text) != std::string::npos) return true;
  }
  return false;
}

// the world points of a joint's frames F (on A) and M (on B), and its axis seen from each body
struct JointGap {
  double point_mm = 0;     // |p_WF - p_WM|, for a prismatic only the part across the axis
  double axis_rad = 0;     // angle between the axis carried by A and by B
};
JointGap MeasureJoint(const KinematicModel& model, const KinematicState& state, JointIndex j) {
  const JointSpec& joint = model.joint(j);
  const BodyIndex a = model.FindBody(joint.body_a);
  const BodyIndex b = model.FindBody(joint.body_b);
  const Eigen::Isometry3d X_WF = state.X_WB(a) * joint.X_AF;
  const Eigen::Isometry3d X_WM = state.X_WB(b) * joint.X_BM;
  const Eigen::Vector3d axis_A = X_WF.linear() * joint.axis_F.normalized();
  const Eigen::Vector3d axis_B = X_WM.linear() * joint.axis_F.normalized();
  Eigen::Vector3d gap = X_WM.translation() - X_WF.translation();
  if (joint.kind == JointKind::kPrismatic) gap -= gap.dot(axis_A) * axis_A;
  JointGap result;
  result.point_mm = gap.norm();
  result.axis_rad = std::atan2(axis_A.cross(axis_B).norm(), axis_A.dot(axis_B));
  return result;
}

TEST(SevenBarRing, SingleLoopHasMobilityOneByRankEverywhere) {
  const SevenBarParams params;
  const KinematicModel model = BuildSevenBar(params, SevenBarTopology::kSingleLoop, params.stowed_deg);
  ASSERT_TRUE(model.Validate().empty());
  EXPECT_EQ(model.body_count(), 7);   // ground + 6 moving links
  EXPECT_EQ(model.joint_count(), 7);  // seven one-DOF joints
  EXPECT_EQ(model.KutzbachMobility(), 1);  // 6 (7 - 1) - 5 7
  RingRunOptions options;
  options.analyze_mobility = true;
  options.singular_values = true;
  const RingRun run = RunSevenBar(model, params, LinearDeployment(params, 81), options);
  ASSERT_TRUE(run.ok());
  double sigma_min = HUGE_VAL;
  for (const RingSample& sample : run.samples) {
    EXPECT_EQ(sample.mobility, 1) << "t = " << sample.t_s;
    EXPECT_EQ(sample.rank, 35);
    sigma_min = std::min(sigma_min, sample.sigma_min);
    EXPECT_NEAR(sample.rib_deg[1], sample.rib_deg[0], 1e-9);
  }
  std::printf("single loop, 8 ribs: smallest singular value of [Phi_q; driver] (L = 400 mm) %.6g\n", sigma_min);
  // far from singular everywhere (0.027 stowed, 0.11 mid-way, 0.073 deployed)
  EXPECT_GT(sigma_min, 2e-2);

  SevenBarParams params48;
  params48.ribs = 48;
  const KinematicModel model48 = BuildSevenBar(params48, SevenBarTopology::kSingleLoop, params48.stowed_deg);
  const RingRun run48 = RunSevenBar(model48, params48, LinearDeployment(params48, 81), options);
  ASSERT_TRUE(run48.ok());
  double sigma_min48 = HUGE_VAL;
  for (const RingSample& sample : run48.samples) {
    EXPECT_EQ(sample.mobility, 1);
    sigma_min48 = std::min(sigma_min48, sample.sigma_min);
  }
  std::printf("single loop, 48 ribs: smallest singular value (L = 400 mm) %.6g\n", sigma_min48);
  EXPECT_GT(sigma_min48, 1e-3);
}

TEST(SevenBarRing, RingsOf8And48HaveKutzbachZeroAndMobilityOneByRank) {
  for (const int ribs : {8, 48}) {
    SevenBarParams params;
    params.ribs = ribs;
    ASSERT_TRUE(CheckSevenBarParams(params).empty());
    const KinematicModel model = BuildSevenBarRing(params);
    ASSERT_TRUE(model.Validate().empty());
    EXPECT_EQ(model.body_count(), 1 + 5 * ribs);
    EXPECT_EQ(model.joint_count(), 6 * ribs);
    EXPECT_EQ(model.KutzbachMobility(), 0);  // 6 (5N) - 5 (6N)
    RingRunOptions options;
    options.analyze_mobility = true;
    const RingRun run = RunSevenBar(model, params, LinearDeployment(params, 9), options);
    ASSERT_TRUE(run.ok()) << (run.samples.empty() ? "" : run.samples.back().result.detail);
    for (const RingSample& sample : run.samples) {
      EXPECT_EQ(sample.mobility, 1) << ribs << " ribs, t = " << sample.t_s;
      EXPECT_EQ(sample.rank, 30 * ribs - 1);  // one redundant row: the ring closes on itself
    }
    // the opened ring (a chain with a second copy of rib 0) is a plain one-DOF mechanism
    const KinematicModel open = BuildSevenBar(params, SevenBarTopology::kOpenAtRib0, params.stowed_deg);
    EXPECT_EQ(open.KutzbachMobility(), 1);  // 6 (5N + 1) - 5 (6N + 1)
    std::printf("%d ribs: Kutzbach %d, mobility by rank %d (rank %d of %d coordinates)\n", ribs,
                model.KutzbachMobility(), run.samples.front().mobility, run.samples.front().rank,
                model.coordinate_count());
  }
}

TEST(SevenBarRing, RingOf8KeepsRibsInStepAndJointsClosedOverTheDeployment) {
  const SevenBarParams params;
  const KinematicModel model = BuildSevenBarRing(params);
  const RingRun run = RunSevenBar(model, params, LinearDeployment(params, 161));
  ASSERT_TRUE(run.ok());
  const double mount_mm = std::hypot(std::hypot(params.mount_distance_mm, params.mount_height_mm),
                                     params.mount_offset_mm);
  double worst_step = 0, worst_point = 0, worst_axis = 0, worst_mount = 0, worst_drive = 0;
  for (const RingSample& sample : run.samples) {
    worst_drive = std::max(worst_drive, std::abs(sample.rib_deg[0] - sample.drive_deg));
    for (int k = 0; k < params.ribs; ++k) worst_step = std::max(worst_step, std::abs(sample.out_of_step_deg[k]));
    for (JointIndex j = 0; j < model.joint_count(); ++j) {
      const JointGap gap = MeasureJoint(model, sample.state, j);
      worst_point = std::max(worst_point, gap.point_mm);
      worst_axis = std::max(worst_axis, gap.axis_rad);
    }
    // each rib's link: hinge p6 to its U centres, and the leg along the slider axis
    for (int k = 0; k < params.ribs; ++k) {
      const BodyIndex rib = model.FindBody(RibName(k));
      const BodyIndex cross_a = model.FindBody(LoopBodyName(k, "cross_a"));
      const BodyIndex cross_b = model.FindBody(LoopBodyName((k + params.ribs - 1) % params.ribs, "cross_b"));
      const Eigen::Vector3d p_W_hinge = sample.state.p_WB_mm[rib];
      worst_mount = std::max(worst_mount, std::abs((sample.state.p_WB_mm[cross_a] - p_W_hinge).norm() - mount_mm));
      worst_mount = std::max(worst_mount, std::abs((sample.state.p_WB_mm[cross_b] - p_W_hinge).norm() - mount_mm));
      const Eigen::Vector3d p_W_hinge_nominal = RibPose(params, k, 0.0).translation();
      worst_mount = std::max(worst_mount, (p_W_hinge - p_W_hinge_nominal).norm());
    }
  }
  std::printf("8 ribs: out of step %.3g deg, joint gaps %.3g mm, %.3g rad, link lengths %.3g mm\n", worst_step,
              worst_point, worst_axis, worst_mount);
  EXPECT_LT(worst_drive, 1e-9);  // driving rib 0's hinge sets rib 0's bay angle
  EXPECT_LT(worst_step, 1e-9);   // every rib in step with rib 0, degrees
  EXPECT_LT(worst_point, 1e-9);
  EXPECT_LT(worst_axis, 1e-9);
  EXPECT_LT(worst_mount, 1e-9);
  // deployed at the end: every rib reached the drive's last angle
  EXPECT_NEAR(run.samples.back().rib_deg[params.ribs - 1], params.deployed_deg, 1e-9);
}

TEST(SevenBarRing, RingOf48DeploysInStep) {
  SevenBarParams params;
  params.ribs = 48;
  const KinematicModel model = BuildSevenBarRing(params);
  const std::vector<RibDriveSample> drive = LinearDeployment(params, 161);
  const auto start = std::chrono::steady_clock::now();
  const RingRun run = RunSevenBar(model, params, drive);
  const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  ASSERT_TRUE(run.ok());
  double worst_step = 0;
  for (const RingSample& sample : run.samples) {
    for (int k = 0; k < params.ribs; ++k) worst_step = std::max(worst_step, std::abs(sample.out_of_step_deg[k]));
  }
  std::printf("48 ribs: out of step %.3g deg; %zu samples in %.3f s (with velocities and read-out)\n", worst_step,
              run.samples.size(), seconds);
  EXPECT_LT(worst_step, 1e-9);
}

TEST(SevenBarRing, SymmetricClosedFormAgreesWithTheSolver) {
  const SevenBarParams params;
  const KinematicModel model = BuildSevenBarRing(params);
  // solve far from the guess (the model is guessed stowed) and compare every link with the closed form
  const std::vector<RibDriveSample> drive = LinearDeployment(params, 33);
  const RingRun run = RunSevenBar(model, params, drive);
  ASSERT_TRUE(run.ok());
  double worst_mm = 0, worst_rot = 0;
  for (const RingSample& sample : run.samples) {
    for (int k = 0; k < params.ribs; ++k) {
      const SevenBarLoopPose pose = SymmetricLoopPose(params, k, sample.drive_deg * kDegToRad);
      const std::pair<const char*, Eigen::Isometry3d> parts[] = {{"cross_a", pose.X_W_cross_a},
                                                                 {"housing", pose.X_W_housing},
                                                                 {"rod", pose.X_W_rod},
                                                                 {"cross_b", pose.X_W_cross_b}};
      for (const auto& [part, X_W_expected] : parts) {
        const BodyIndex b = model.FindBody(LoopBodyName(k, part));
        worst_mm = std::max(worst_mm, (sample.state.p_WB_mm[b] - X_W_expected.translation()).norm());
        worst_rot = std::max(worst_rot, (sample.state.R_WB[b] - X_W_expected.linear()).norm());
      }
      const Eigen::Isometry3d X_W_rib = RibPose(params, k, sample.drive_deg * kDegToRad);
      const BodyIndex rib = model.FindBody(RibName(k));
      worst_mm = std::max(worst_mm, (sample.state.p_WB_mm[rib] - X_W_rib.translation()).norm());
      worst_rot = std::max(worst_rot, (sample.state.R_WB[rib] - X_W_rib.linear()).norm());
      EXPECT_NEAR(sample.slider_mm[k], pose.leg_length_mm, 1e-9);
    }
  }
  EXPECT_LT(worst_mm, 1e-9);
  EXPECT_LT(worst_rot, 1e-11);
  // the leg is perpendicular to the bisecting plane: its direction is e_theta at the mid azimuth
  const SevenBarLoopPose pose = SymmetricLoopPose(params, 2, 0.3);
  const double mid = (2.5 * 2.0 * kPi) / params.ribs;
  EXPECT_NEAR(pose.d_W.dot(Eigen::Vector3d(-std::sin(mid), std::cos(mid), 0.0)), 1.0, 1e-14);
  EXPECT_NEAR(pose.n_W.dot(pose.u4_W), 0.0, 1e-14);  // d . (u1 x u4) = 0 by symmetry
}

TEST(SevenBarRing, SliderRateAgreesWithCentralDifferences) {
  const SevenBarParams params;
  const double h = 1e-4;  // s
  for (const double t : {0.5, 4.0, 7.5}) {
    const double rate = (params.deployed_deg - params.stowed_deg) / params.duration_s;
    const KinematicModel model = BuildSevenBar(params, SevenBarTopology::kClosedRing, params.stowed_deg + rate * t);
    std::vector<RibDriveSample> drive;
    for (const double dt : {-h, 0.0, h}) {
      drive.push_back({t + dt, params.stowed_deg + rate * (t + dt), rate});
    }
    const RingRun run = RunSevenBar(model, params, drive);
    ASSERT_TRUE(run.ok());
    for (int k = 0; k < params.ribs; ++k) {
      const double central = (run.samples[2].slider_mm[k] - run.samples[0].slider_mm[k]) / (2 * h);
      // central difference error ~ h^2 L''' / 6, under 1e-6 mm/s here
      EXPECT_NEAR(run.samples[1].slider_mm_s[k], central, 1e-5) << "t = " << t << ", loop " << k;
    }
  }
}

TEST(SevenBarRing, SliderPositionAndRateFollowTheChordOfTheMounts) {
  // Independent of the solver: with every rib at the bay angle beta, the two universal-joint
  // centres of a loop sit at the same height and at the same distance from the axis,
  //   r = R + d_m cos(beta) - h_m sin(beta)        (the rib frame's x and y, docs/seven-bar.md),
  // in the radial planes of two neighbouring ribs, 2 pi / N apart, each moved o_m toward the other
  // across its plane. The leg is the chord between them,
  //   L = 2 [r sin(pi / N) - o_m cos(pi / N)],
  // and, as only r moves, L' = 2 sin(pi / N) (-d_m sin(beta) - h_m cos(beta)) beta'.
  // The ring's closure holds to 1e-9 mm and its velocity solve is linear algebra on the same
  // Jacobian, so both agree with the closed form to rounding: 1e-8 mm and 1e-8 mm/s, a million
  // times under the 0.01 mm a mis-placed mount or a wrong rate sign would give.
  struct Case {
    int ribs;
    double offset_mm, height_mm;
  };
  for (const Case c : {Case{8, 0, 0}, Case{48, 0, 0}, Case{8, 25, 30}}) {
    SevenBarParams params;
    params.ribs = c.ribs;
    params.mount_offset_mm = c.offset_mm;
    params.mount_height_mm = c.height_mm;
    const std::vector<RibDriveSample> drive = LinearDeployment(params, 17);
    const RingRun run = RunSevenBar(BuildSevenBarRing(params), params, drive);
    ASSERT_TRUE(run.ok());
    ASSERT_EQ(run.samples.size(), drive.size());
    const double half_bay = kPi / params.ribs;
    const double rate_rad_s = (params.deployed_deg - params.stowed_deg) / params.duration_s * kDegToRad;
    for (std::size_t i = 0; i < run.samples.size(); ++i) {
      const RingSample& sample = run.samples[i];
      const double t_s = params.duration_s * i / (drive.size() - 1);
      const double beta = (params.stowed_deg + (params.deployed_deg - params.stowed_deg) * t_s / params.duration_s) *
                          kDegToRad;
      const double r = params.hinge_radius_mm + params.mount_distance_mm * std::cos(beta) -
                       params.mount_height_mm * std::sin(beta);
      const double leg_mm = 2 * (r * std::sin(half_bay) - params.mount_offset_mm * std::cos(half_bay));
      const double leg_mm_s = 2 * std::sin(half_bay) *
                              (-params.mount_distance_mm * std::sin(beta) - params.mount_height_mm * std::cos(beta)) *
                              rate_rad_s;
      EXPECT_NEAR(sample.t_s, t_s, 1e-12);
      for (int k = 0; k < params.ribs; ++k) {
        EXPECT_NEAR(sample.rib_deg[k] * kDegToRad, beta, 1e-9) << c.ribs << " ribs, t " << t_s << ", rib " << k;
        EXPECT_NEAR(sample.slider_mm[k], leg_mm, 1e-8) << c.ribs << " ribs, t " << t_s << ", loop " << k;
        EXPECT_NEAR(sample.slider_mm_s[k], leg_mm_s, 1e-8) << c.ribs << " ribs, t " << t_s << ", loop " << k;
      }
    }
  }
  // docs/seven-bar.md's table, N = 8, stowed: 124.0931 mm at 49.4686 mm/s
  SevenBarParams params;
  const RingRun run = RunSevenBar(BuildSevenBarRing(params), params, LinearDeployment(params, 3));
  ASSERT_TRUE(run.ok());
  EXPECT_NEAR(run.samples[0].slider_mm[0], 124.0931, 1e-4);
  EXPECT_NEAR(run.samples[0].slider_mm_s[0], 49.4686, 1e-4);
}

// a 0.1 deg tilt of one universal-joint axis on loop 3 puts ribs 4 ... 7 out of step
TEST(SevenBarRing, AxisMisalignmentPutsRibsOutOfStep) {
  const SevenBarParams params;
  const std::vector<RibDriveSample> drive = LinearDeployment(params, 33);
  struct Case {
    const char* joint;
    Eigen::Vector3d direction_F;
  };
  // tilt directions in the joint's F frame (its first body's axes): u1 in the rib frame (x along the
  // rib, z = -e_theta), u2 in cross_a's (x = u1, y = n), the slider in the housing's (x = leg)
  const Case cases[] = {{"loop3_u1", Eigen::Vector3d::UnitX()}, {"loop3_u1", Eigen::Vector3d::UnitZ()},
                        {"loop3_u2", Eigen::Vector3d::UnitX()}, {"loop3_u2", Eigen::Vector3d::UnitZ()},
                        {"loop3_slider", Eigen::Vector3d::UnitZ()}, {"loop3_u4", Eigen::Vector3d::UnitY()}};
  for (const Case& c : cases) {
    double out_of_step[2] = {0, 0};
    for (int i = 0; i < 2; ++i) {
      const double amount = 0.1 * (i + 1);
      const ToleranceReport report =
          StudyTolerance(params, {{c.joint, PerturbationKind::kAxisTilt, c.direction_F, amount}}, drive);
      ASSERT_TRUE(report.problems.empty());
      ASSERT_TRUE(report.open_run.ok()) << c.joint;
      // ribs 1 ... 3 come before the perturbed loop and stay in step; 4 ... 7 all lag by the same
      for (int k = 1; k <= 3; ++k) EXPECT_LT(report.max_out_of_step_deg[k], 1e-9) << c.joint;
      for (int k = 5; k < params.ribs; ++k) {
        EXPECT_NEAR(report.max_out_of_step_deg[k], report.max_out_of_step_deg[4], 1e-9);
      }
      out_of_step[i] = report.max_out_of_step_any_deg;
      std::printf("%s tilted %.1f deg about F %s: ribs 4-7 out of step by %.6f deg; closing gap %.6f deg, "
                  "%.6f mm; closed ring: %s, residual %.3g, spread %.6f deg\n",
                  c.joint, amount, c.direction_F.x() != 0 ? "x" : (c.direction_F.y() != 0 ? "y" : "z"),
                  report.max_out_of_step_any_deg, report.max_closing_gap_deg, report.max_closing_gap_mm,
                  ToString(report.closed_status), report.max_closed_residual, report.max_closed_out_of_step_deg);
      EXPECT_NEAR(report.max_closing_gap_deg, report.max_out_of_step_any_deg, 1e-9);
    }
    // a first-order effect: doubling the tilt doubles the lag (within 2 %), and the lag is far
    // above the solver's 1e-9 deg floor
    EXPECT_GT(out_of_step[0], 1e-3) << c.joint;
    EXPECT_NEAR(out_of_step[1] / out_of_step[0], 2.0, 0.04) << c.joint;
  }
}

// Tilting the slider's axis about n (the spiders' common axis) leaves every spider axis where it
// was, so the leg's spin, and with it rib 4, does not move: the design is blind to that error.
TEST(SevenBarRing, SliderTiltAboutTheSpiderAxisKeepsRibsInStep) {
  const SevenBarParams params;
  const ToleranceReport report = StudyTolerance(
      params, {{"loop3_slider", PerturbationKind::kAxisTilt, Eigen::Vector3d::UnitY(), 0.1}}, LinearDeployment(params, 17));
  ASSERT_TRUE(report.open_run.ok());
  EXPECT_LT(report.max_out_of_step_any_deg, 1e-9);
  EXPECT_TRUE(report.closed_run.ok());  // the closed ring still assembles
}

TEST(SevenBarRing, LinkLengthErrorPutsRibsOutOfStep) {
  const SevenBarParams params;
  const std::vector<RibDriveSample> drive = LinearDeployment(params, 33);
  // u1's point moved along the rib (a mount 400.1 mm out) and out of the rib's plane; moving it
  // along u1's own axis (the rib normal) is the same joint line and changes nothing
  const char* names[] = {"x (along the rib)", "z (out of plane)", "y (along u1 itself)"};
  const Eigen::Vector3d directions[] = {Eigen::Vector3d::UnitX(), Eigen::Vector3d::UnitZ(), Eigen::Vector3d::UnitY()};
  double lag[3][2] = {};
  for (int c = 0; c < 3; ++c) {
    for (int i = 0; i < 2; ++i) {
      const double mm = 0.1 * (i + 1);
      const ToleranceReport report =
          StudyTolerance(params, {{"loop3_u1", PerturbationKind::kPointShift, directions[c], mm}}, drive);
      ASSERT_TRUE(report.open_run.ok());
      lag[c][i] = report.max_out_of_step_any_deg;
      std::printf("loop3_u1 mount moved %.1f mm along rib %s: ribs 4-7 out of step by %.6f deg, gap %.6f mm\n", mm,
                  names[c], lag[c][i], report.max_closing_gap_mm);
    }
  }
  for (int c = 0; c < 2; ++c) {
    EXPECT_GT(lag[c][0], 1e-3) << names[c];
    EXPECT_NEAR(lag[c][1] / lag[c][0], 2.0, 0.04) << names[c];
  }
  EXPECT_LT(lag[2][1], 1e-9);
}

TEST(SevenBarRing, NominalOpenRingHasNoClosingGap) {
  const SevenBarParams params;
  const ToleranceReport report = StudyTolerance(params, {}, LinearDeployment(params, 17));
  ASSERT_TRUE(report.open_run.ok());
  ASSERT_TRUE(report.closed_run.ok());
  EXPECT_LT(report.max_out_of_step_any_deg, 1e-9);
  EXPECT_LT(report.max_closing_gap_deg, 1e-9);
  EXPECT_LT(report.max_closing_gap_mm, 1e-9);
  EXPECT_LT(report.max_closed_residual, 1e-9);
}

TEST(SevenBarRing, ZeroAxisIsReportedNamingTheJoint) {
  const SevenBarParams params;
  KinematicModel model = BuildSevenBarRing(params);
  model.mutable_joint(model.FindJoint("loop3_u2")).axis_F = Eigen::Vector3d::Zero();
  const RingRun run = RunSevenBar(model, params, LinearDeployment(params, 3));
  EXPECT_FALSE(run.ok());
  EXPECT_TRUE(Contains(run.problems, "joint 'loop3_u2': axis is zero"));
  EXPECT_TRUE(run.samples.empty());

  const std::vector<std::string> problems = PerturbJoints(
      {{"loop3_u1", PerturbationKind::kAxisTilt, Eigen::Vector3d::Zero(), 0.1}}, &model);
  ASSERT_EQ(problems.size(), 1u);
  EXPECT_EQ(problems[0], "joint 'loop3_u1': perturbation direction is zero");
  EXPECT_EQ(PerturbJoints({{"loop9_u1", PerturbationKind::kAxisTilt, Eigen::Vector3d::UnitX(), 0.1}}, &model)[0],
            "joint 'loop9_u1': no such joint to perturb");
}

TEST(SevenBarRing, ImpossibleStrokeIsReportedNamingTheSlider) {
  SevenBarParams params;
  params.stroke_max_mm = 300;
  const std::vector<std::string> problems = CheckSevenBarParams(params);
  ASSERT_EQ(problems.size(), 1u);
  EXPECT_EQ(problems[0].rfind("joint 'loop0_slider': the leg needs 124.09", 0), 0u) << problems[0];
  EXPECT_NE(problems[0].find("outside the stroke [15, 300] mm"), std::string::npos) << problems[0];
  // the run names each slider and the first instant it leaves the stroke
  const RingRun run = RunSevenBar(BuildSevenBarRing(params), params, LinearDeployment(params, 9));
  EXPECT_FALSE(run.ok());
  EXPECT_TRUE(run.samples.front().stroke_faults.empty());
  EXPECT_TRUE(Contains(run.samples.back().stroke_faults, "joint 'loop7_slider': leg 359.70"));

  SevenBarParams crowded;
  crowded.ribs = 48;
  crowded.mount_offset_mm = 12;  // the two U centres of a loop pass through each other stowed
  EXPECT_TRUE(Contains(CheckSevenBarParams(crowded), "joint 'loop0_slider': the two universal-joint centres meet"));
  SevenBarParams two;
  two.ribs = 2;
  EXPECT_EQ(CheckSevenBarParams(two)[0], "seven-bar ring: needs at least 3 ribs, got 2");
}

}  // namespace
}  // namespace unfurl
