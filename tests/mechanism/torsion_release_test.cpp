// The torsion-spring release (thesis ch. 5) against closed forms: the spring's figures (§5.2),
// energy without a rope, the quasi-static rope balance, the latch, uneven ropes, stepper stairs,
// and every bad input's message.
#include "mechanism/torsion_release.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <set>
#include <string>

namespace unfurl {
namespace {

constexpr double kPi = 3.14159265358979323846;
constexpr double kDeg = kPi / 180.0;

TEST(TorsionSpring, ThesisSpringFigures) {
  const TorsionSpring spring;  // §5.2: d 2, D 27.5, N 4, arms 45, E 200 GPa
  const SpringFigures figures = TorsionSpringRate(spring);
  EXPECT_DOUBLE_EQ(figures.spring_index, 13.75);
  // N_a = 4 + 90 / (3 pi 27.5) = 4.34725
  EXPECT_NEAR(figures.active_turns, 4 + 90 / (3 * kPi * 27.5), 1e-12);
  EXPECT_NEAR(figures.active_turns, 4.34725, 1e-5);
  // k = 200e3 * 16 / (64 * 27.5 * 4.34725) = 418.24 N mm/rad = 7.300 N mm/deg
  EXPECT_NEAR(figures.rate_Nmm_rad, 418.238, 1e-3);
  // K_i = (4 * 13.75^2 - 13.75 - 1) / (4 * 13.75 * 12.75) = 741.5 / 701.25
  EXPECT_NEAR(figures.wahl_factor, 741.5 / 701.25, 1e-12);
  // without the arms: 3.2e6 / (64 * 27.5 * 4) = 454.55
  TorsionSpring body_only = spring;
  body_only.arm_correction = false;
  EXPECT_NEAR(TorsionSpringRate(body_only).rate_Nmm_rad, 3.2e6 / 7040, 1e-9);
  // stowed: wound 125 deg from free (free at -35, stowed at 90): M = 912.45 N mm, 1228.5 MPa
  const double stowed_Nmm = figures.rate_Nmm_rad * 125 * kDeg;
  EXPECT_NEAR(stowed_Nmm, 912.45, 0.01);
  EXPECT_NEAR(TorsionSpringStressMPa(spring, stowed_Nmm), 1228.5, 0.1);
  // deployed: 35 deg of wind-up hold the thesis's m g R = 0.214 * 9.81 * 120.4 = 252.76 N mm
  EXPECT_GT(figures.rate_Nmm_rad * 35 * kDeg, 0.214 * 9.81 * 120.4);
}

TEST(TorsionSpring, PayOutProfiles) {
  MotorProfile motor;
  motor.start_s = 1;
  motor.total_mm = 100;
  motor.speed_mm_s = 20;
  motor.accel_mm_s2 = 40;
  motor.kind = PayOutKind::kConstant;
  EXPECT_EQ(PayOutMm(motor, 0.5), 0);
  EXPECT_DOUBLE_EQ(PayOutMm(motor, 3), 40);
  EXPECT_DOUBLE_EQ(PayOutRateMm_s(motor, 3), 20);
  EXPECT_DOUBLE_EQ(PayOutMm(motor, 10), 100);
  // trapezoid: 0.5 s to 20 mm/s (5 mm), cruise 4.5 s (90 mm), 0.5 s down (5 mm)
  motor.kind = PayOutKind::kTrapezoid;
  EXPECT_DOUBLE_EQ(PayOutMm(motor, 1.25), 0.5 * 40 * 0.25 * 0.25);
  EXPECT_DOUBLE_EQ(PayOutMm(motor, 3.5), 5 + 20 * 2);
  EXPECT_NEAR(PayOutMm(motor, 6.25), 100 - 0.5 * 40 * 0.25 * 0.25, 1e-12);
  EXPECT_NEAR(PayOutRateMm_s(motor, 6.25), 10, 1e-12);
  EXPECT_DOUBLE_EQ(PayOutMm(motor, 7), 100);
  // stepper: 30 mm drum * 1.8 deg = 0.94248 mm a pulse, pulse k at 1 + k / 20 s
  motor.kind = PayOutKind::kStepper;
  const double step_mm = 30 * 1.8 * kDeg;
  EXPECT_EQ(PayOutMm(motor, 0.99), 0);
  EXPECT_DOUBLE_EQ(PayOutMm(motor, 1.0), step_mm);
  EXPECT_DOUBLE_EQ(PayOutMm(motor, 1.049), step_mm);
  EXPECT_DOUBLE_EQ(PayOutMm(motor, 1.05), 2 * step_mm);
  EXPECT_EQ(PayOutRateMm_s(motor, 1.02), 0);
  EXPECT_DOUBLE_EQ(PayOutMm(motor, 100), std::ceil(100 / step_mm) * step_mm);  // 107 steps
}

// with no rope, no damping and no gravity the spring's energy turns into the rib's motion
TEST(TorsionRelease, EnergyConservedWithoutRopeUntilLatch) {
  ReleaseFixture fixture = TwoRibFixture();
  fixture.rope.present = false;
  fixture.gravity_on = false;
  fixture.settings.t_end_s = 1;
  fixture.settings.sample_dt_s = 0.001;
  const ReleaseResult result = SimulateRelease(fixture);
  ASSERT_TRUE(result.ok()) << result.message;
  const double e0 = result.samples.front().ribs[0].energy_Nmm;
  // 1/2 k (125 deg)^2 = 995.3 N mm
  EXPECT_NEAR(e0, 0.5 * 418.238 * std::pow(125 * kDeg, 2), 0.01);
  double worst = 0;
  int before_latch = 0;
  for (const ReleaseSample& sample : result.samples) {
    if (sample.ribs[0].latched) break;
    worst = std::max(worst, std::abs(sample.ribs[0].energy_Nmm - e0) / e0);
    ++before_latch;
  }
  // rel_tol 1e-8 per step over ~100 steps: the energy holds to 1e-7
  EXPECT_GT(before_latch, 20);
  EXPECT_LT(worst, 1e-7);
  // the free swing reaches the latch at the closed-form time of a harmonic oscillator:
  // theta - theta_f = A cos(w t), A = 125 deg, latch at 35 deg: t = acos(35/125) / w
  const double k = TorsionSpringRate(fixture.ribs[0].spring).rate_Nmm_rad;
  const double w = std::sqrt(1000 * k / fixture.ribs[0].body.inertia_kgmm2);
  const double t_latch = std::acos(35.0 / 125.0) / w;
  ASSERT_EQ(result.events.size(), 4u);  // two releases, two latches
  EXPECT_EQ(result.events[2].kind, ReleaseEventKind::kLatch);
  EXPECT_NEAR(result.events[2].t_s, t_latch, 1e-8);
  EXPECT_EQ(result.samples.back().ribs[0].rate_deg_s, 0);
  EXPECT_EQ(result.samples.back().ribs[0].angle_deg, 0);
}

// a slow pay-out: the rib follows the rope and T * arm balances the spring and gravity
TEST(TorsionRelease, SlowPayOutIsQuasiStatic) {
  ReleaseFixture fixture = TwoRibFixture();
  fixture.motor.kind = PayOutKind::kConstant;
  fixture.motor.speed_mm_s = 2;
  fixture.settings.t_end_s = 160;
  fixture.settings.sample_dt_s = 0.5;
  const ReleaseResult result = SimulateRelease(fixture);
  ASSERT_TRUE(result.ok()) << result.message;
  int compared = 0;
  double worst = 0;
  for (const ReleaseSample& sample : result.samples) {
    // after the release transient has decayed (10 % damping at 21 Hz: ~1 s), until the latch
    if (sample.t_s < 2 || sample.ribs[0].latched) continue;
    const RibSample& rib = sample.ribs[0];
    const double theta = rib.angle_deg * kDeg;
    const double arm_mm = std::abs(RopeLengthSlopeMm_rad(fixture.rope, theta));
    // opening sense: the spring opens, gravity (bench, axis up) opens too: -tau_g
    const double static_Nmm =
        rib.spring_Nmm - GravityTorqueNmm(fixture, fixture.ribs[0], theta);
    worst = std::max(worst, std::abs(rib.rope_N * arm_mm - static_Nmm) / static_Nmm);
    ++compared;
  }
  EXPECT_GT(compared, 200);
  // what is left is I theta'' and the rope's damping, both of order 1e-5 here
  EXPECT_LT(worst, 1e-3);
}

double MinTension(const ReleaseResult& result) {
  double lowest = 0;
  for (const ReleaseSample& sample : result.samples) {
    for (const RibSample& rib : sample.ribs) lowest = std::min(lowest, rib.rope_N);
  }
  return lowest;
}

void ExpectAllLatched(const ReleaseFixture& fixture, const ReleaseResult& result) {
  const ReleaseSample& last = result.samples.back();
  ASSERT_EQ(last.ribs.size(), fixture.ribs.size());
  for (std::size_t i = 0; i < last.ribs.size(); ++i) {
    EXPECT_TRUE(last.ribs[i].latched) << i;
    EXPECT_EQ(last.ribs[i].angle_deg, fixture.ribs[i].deployed_deg) << i;
    EXPECT_EQ(last.ribs[i].rate_deg_s, 0) << i;
  }
  int latches = 0;
  for (const ReleaseEvent& event : result.events) {
    if (event.kind == ReleaseEventKind::kLatch) ++latches;
  }
  EXPECT_EQ(latches, static_cast<int>(fixture.ribs.size()));
}

TEST(TorsionRelease, EveryProfileLatchesEveryRibAndNeverPushes) {
  for (PayOutKind kind : {PayOutKind::kConstant, PayOutKind::kTrapezoid, PayOutKind::kStepper}) {
    ReleaseFixture fixture = TwoRibFixture();
    fixture.motor.kind = kind;
    fixture.ribs[1].rope_offset_mm = 1;
    const ReleaseResult result = SimulateRelease(fixture);
    ASSERT_TRUE(result.ok()) << result.message;
    EXPECT_EQ(MinTension(result), 0);  // slack at t = 0 and after the latch, never negative
    ExpectAllLatched(fixture, result);
    // events in time order
    for (std::size_t e = 1; e < result.events.size(); ++e) {
      EXPECT_LE(result.events[e - 1].t_s, result.events[e].t_s);
    }
  }
}

TEST(TorsionRelease, FortyEightRibsInOrbitLatch) {
  const ReleaseFixture fixture = Antenna48();
  const ReleaseResult result = SimulateRelease(fixture);
  ASSERT_TRUE(result.ok()) << result.message;
  EXPECT_EQ(MinTension(result), 0);
  ExpectAllLatched(fixture, result);
}

TEST(TorsionRelease, TiltedBenchOpensBothRibs) {
  // the fixture on its side: gravity along -x, so it resists rib 0 at stowed by m g R (§5.2's
  // case) and helps rib 1; the default spring (255.5 N mm at deployed) still opens both
  ReleaseFixture fixture = TwoRibFixture();
  fixture.g_W_m_s2 = Eigen::Vector3d(-9.81, 0, 0);
  EXPECT_NEAR(GravityTorqueNmm(fixture, fixture.ribs[0], 90 * kDeg), 0.214 * 9.81 * 120.4, 1e-9);
  const ReleaseResult result = SimulateRelease(fixture);
  ASSERT_TRUE(result.ok()) << result.message;
  ExpectAllLatched(fixture, result);
}

// two ribs whose ropes differ by 1 mm: the longer rope snaps taut later and harder
TEST(TorsionRelease, OneMillimetreOfRopeShowsInTheTension) {
  ReleaseFixture fixture = TwoRibFixture();
  fixture.motor.kind = PayOutKind::kConstant;
  fixture.ribs[1].rope_offset_mm = 1;
  const ReleaseResult result = SimulateRelease(fixture);
  ASSERT_TRUE(result.ok()) << result.message;
  double taut_s[2] = {-1, -1};
  for (const ReleaseEvent& event : result.events) {
    if (event.kind == ReleaseEventKind::kTaut && taut_s[event.rib] < 0) {
      taut_s[event.rib] = event.t_s;
    }
  }
  // rib 0's rope is exactly taut at stowed and takes up with the first motion; rib 1 falls
  // through 1 mm of slack first: 1 mm / 153.6 mm arm = 0.373 deg, about 7 ms
  EXPECT_LT(taut_s[0], 0.002);
  EXPECT_GT(taut_s[1] - taut_s[0], 0.005);
  // the snap: a load suddenly applied peaks at twice the static 5.94 N; the slack rib's
  // additional fall raises its peak by (sqrt(1 + 2 delta / x_s) - 1) ~ 20 %, less damping
  const double static_N = 912.45 / 153.644;
  EXPECT_GT(result.peak_rope_N[0], 1.5 * static_N);
  EXPECT_GT(result.peak_rope_N[1], 1.1 * result.peak_rope_N[0]);
  RecordProperty("peak_rope0_N", std::to_string(result.peak_rope_N[0]));
  RecordProperty("peak_rope1_N", std::to_string(result.peak_rope_N[1]));
  // once the transients have died away both carry the same quasi-static tension, to 1 %, and
  // rib 1 lags by the 1 mm of rope over its arm there (0.29 deg at 53.6 deg)
  const ReleaseSample& mid = result.samples[static_cast<std::size_t>(6.0 / 0.01)];
  EXPECT_NEAR(mid.ribs[1].rope_N, mid.ribs[0].rope_N, 0.01 * mid.ribs[0].rope_N);
  const double arm_mm =
      std::abs(RopeLengthSlopeMm_rad(fixture.rope, mid.ribs[0].angle_deg * kDeg));
  EXPECT_NEAR(mid.ribs[0].angle_deg - mid.ribs[1].angle_deg, 1.0 / arm_mm / kDeg, 0.01);
}

TEST(TorsionRelease, StepperPaysOutInStairs) {
  ReleaseFixture fixture = TwoRibFixture();
  fixture.motor.kind = PayOutKind::kStepper;
  fixture.settings.sample_dt_s = 0.005;  // ten samples a pulse at 20 Hz
  const ReleaseResult result = SimulateRelease(fixture);
  ASSERT_TRUE(result.ok()) << result.message;
  const double step_mm = 30 * 1.8 * kDeg;
  int flats = 0, steps = 0;
  for (std::size_t k = 1; k < result.samples.size(); ++k) {
    const double jump =
        result.samples[k].ribs[0].rope_free_mm - result.samples[k - 1].ribs[0].rope_free_mm;
    // the unstretched rope grows only by whole steps of drum radius * 1.8 deg
    const double whole = std::round(jump / step_mm);
    EXPECT_NEAR(jump, whole * step_mm, 1e-9) << k;
    if (whole == 0) ++flats;
    if (whole == 1) ++steps;
  }
  // 340 steps (320 mm), nine flat samples between each pair
  EXPECT_EQ(steps, static_cast<int>(std::ceil(320 / step_mm)) - 1);
  EXPECT_GT(flats, 8 * steps);
  std::set<double> levels;
  for (const ReleaseSample& sample : result.samples) levels.insert(sample.payout_mm);
  EXPECT_EQ(levels.size(), static_cast<std::size_t>(steps + 1));
}

// ---- bad input, each with its message

TEST(TorsionRelease, NonPositiveMassAndRate) {
  ReleaseFixture fixture = TwoRibFixture();
  fixture.ribs[1].body.mass_kg = -0.2;
  ReleaseResult result = SimulateRelease(fixture);
  EXPECT_EQ(result.status, ReleaseStatus::kBadParameter);
  EXPECT_EQ(result.message, "ribs[1].body.mass_kg must be positive, got -0.2");
  fixture = TwoRibFixture();
  fixture.ribs[0].spring.wire_diameter_mm = 0;
  EXPECT_EQ(SimulateRelease(fixture).message, "ribs[0].spring.wire_diameter_mm must be positive, got 0");
  fixture = TwoRibFixture();
  fixture.ribs[0].spring.youngs_modulus_MPa = 0;
  EXPECT_EQ(SimulateRelease(fixture).message, "ribs[0].spring.youngs_modulus_MPa must be positive, got 0");
  fixture = TwoRibFixture();
  fixture.motor.pulse_hz = 0;
  EXPECT_EQ(SimulateRelease(fixture).message, "motor.pulse_hz must be positive, got 0");
  fixture = TwoRibFixture();
  fixture.ribs[0].deployed_deg = 90;
  EXPECT_EQ(SimulateRelease(fixture).message, "ribs[0].stowed_deg and deployed_deg must differ, got 90 and 90");
}

TEST(TorsionRelease, SpringThatCannotHoldTheRib) {
  // the thesis's "3 deg twist" as the stowed wind-up (spring relaxed at 87 deg), the fixture on
  // its side so that gravity resists rib 0 at stowed with the full m g R = 252.76 N mm (§5.2)
  ReleaseFixture fixture = TwoRibFixture();
  fixture.g_W_m_s2 = Eigen::Vector3d(-9.81, 0, 0);
  fixture.ribs[0].spring.free_angle_deg = 87;
  const ReleaseResult result = SimulateRelease(fixture);
  // 7.2996 N mm/deg * 3 deg = 21.9 N mm
  EXPECT_EQ(result.status, ReleaseStatus::kSpringCannotOpen);
  EXPECT_EQ(result.message,
            "ribs[0]: the spring cannot open the rib: at 90.0 deg (stowed) it gives 21.9 N mm but "
            "gravity and hinge friction resist with 252.8 N mm; wind it up further "
            "(ribs[0].spring.free_angle_deg = 87)");
  // relaxed at deployed: nothing left there to hold the rib against the latch in orbit
  fixture = TwoRibFixture();
  fixture.gravity_on = false;
  fixture.ribs[1].spring.free_angle_deg = 0;
  EXPECT_EQ(SimulateRelease(fixture).message,
            "ribs[1]: the spring cannot open the rib: at 0.0 deg (deployed) it gives 0.0 N mm but "
            "gravity and hinge friction resist with 0.0 N mm; wind it up further "
            "(ribs[1].spring.free_angle_deg = 0)");
}

TEST(TorsionRelease, MotorThatNeverReleasesEnough) {
  ReleaseFixture fixture = TwoRibFixture();
  fixture.motor.kind = PayOutKind::kConstant;
  fixture.motor.speed_mm_s = 5;
  // 100 mm, but the rope must go from 78.10 to 360.69 mm less its 1.86 mm stretch at deployed
  // (508.3 N mm / 138.6 mm arm = 3.67 N over EA / 760.7 mm = 1.97 N/mm)
  fixture.settings.t_end_s = 20;
  const ReleaseResult result = SimulateRelease(fixture);
  EXPECT_EQ(result.status, ReleaseStatus::kMotorNeverReleases);
  EXPECT_EQ(result.message,
            "motor: by settings.t_end_s = 20 s it pays out 100.0 mm of rope, but ribs[0] needs "
            "280.7 mm to reach its deployed angle (motor.total_mm = 320, motor.speed_mm_s or "
            "motor.pulse_hz)");
}

TEST(TorsionRelease, RopeShorterThanStowedGeometry) {
  ReleaseFixture fixture = TwoRibFixture();
  fixture.ribs[1].rope_offset_mm = -60;
  const ReleaseResult result = SimulateRelease(fixture);
  EXPECT_EQ(result.status, ReleaseStatus::kRopeTooShort);
  // stepper: the first pulse at t = 0 already pays 0.94 mm; 59.06 mm * 1500 N / 419.0 mm
  EXPECT_EQ(result.message,
            "ribs[1].rope_offset_mm = -60: the rope is 59.1 mm shorter than the stowed geometry "
            "(78.1 mm to the pulley); at t = 0 it would pull 211.4 N, beyond "
            "rope.breaking_load_N = 150");
  // 10 mm short is only a preload: 10 mm * 1500 / 468 = 32 N
  fixture.ribs[1].rope_offset_mm = -10;
  EXPECT_TRUE(SimulateRelease(fixture).ok());
}

TEST(TorsionRelease, StepThatDoesNotConverge) {
  ReleaseFixture fixture = TwoRibFixture();
  fixture.settings.rel_tol = 1e-16;
  fixture.settings.abs_tol = 1e-30;
  fixture.settings.min_step_s = 1e-4;
  const ReleaseResult result = SimulateRelease(fixture);
  EXPECT_EQ(result.status, ReleaseStatus::kStepDidNotConverge);
  // where it gives up depends on the integrator's history; the rest of the text does not
  EXPECT_EQ(result.message.rfind("at t = ", 0), 0u) << result.message;
  EXPECT_NE(result.message.find(" s the step fell below settings.min_step_s = 0.0001 s without "
                                "meeting settings.rel_tol = 1e-16 (settings.abs_tol = 1e-30)"),
            std::string::npos)
      << result.message;
}

TEST(TorsionRelease, RibThatDoesNotLatchInTime) {
  ReleaseFixture fixture = TwoRibFixture();
  fixture.ribs[0].damping_Nmm_s_rad = 1e5;  // treacle: 1e5 N mm s/rad against ~900 N mm
  const ReleaseResult result = SimulateRelease(fixture);
  EXPECT_EQ(result.status, ReleaseStatus::kNotDeployed);
  EXPECT_EQ(result.message.rfind("ribs[0] had not latched by settings.t_end_s = 30 s: it stopped at ",
                                 0),
            0u)
      << result.message;
}

}  // namespace
}  // namespace unfurl
