#include "mechanism/drive.h"

#include <gtest/gtest.h>

#include <cmath>

namespace unfurl {
namespace {

struct Case {
  DriveProfile profile;
  const char* name;
};
const Case kCases[] = {{DriveProfile::kConstant, "constant"},
                       {DriveProfile::kTrapezoid, "trapezoid"},
                       {DriveProfile::kSCurve, "s_curve"},
                       {DriveProfile::kStepper, "stepper"}};

TEST(DriveProfileTest, EveryProfileRunsFromZeroToOneMonotonically) {
  for (const Case& c : kCases) {
    EXPECT_NEAR(EvaluateProfile(c.profile, 0.25, 8, 0.0).u, 0.0, 1e-15) << c.name;
    EXPECT_NEAR(EvaluateProfile(c.profile, 0.25, 8, 1.0).u, 1.0, 1e-12) << c.name;
    double last = 0;
    for (int i = 1; i <= 4000; ++i) {
      const double u = EvaluateProfile(c.profile, 0.25, 8, i / 4000.0).u;
      EXPECT_GE(u, last - 1e-15) << c.name << " at " << i;
      last = u;
    }
  }
}

TEST(DriveProfileTest, RatesAreTheDerivativesOfTravel) {
  const double h = 1e-6;
  for (const Case& c : kCases) {
    for (int i = 1; i < 200; ++i) {
      const double tau = (i + 0.37) / 200.0;  // off the pieces' joins
      const ProfilePoint p = EvaluateProfile(c.profile, 0.3, 7, tau);
      const ProfilePoint lo = EvaluateProfile(c.profile, 0.3, 7, tau - h);
      const ProfilePoint hi = EvaluateProfile(c.profile, 0.3, 7, tau + h);
      EXPECT_NEAR(p.du, (hi.u - lo.u) / (2 * h), 1e-6 * std::max(1.0, std::abs(p.du))) << c.name << " tau " << tau;
      EXPECT_NEAR(p.d2u, (hi.du - lo.du) / (2 * h), 1e-4 * std::max(1.0, std::abs(p.d2u))) << c.name << " tau " << tau;
    }
  }
}

TEST(DriveProfileTest, TrapezoidCruisesFasterThanTheMeanAndTheSCurveHasNoAccelerationStep) {
  const double a = 0.25;
  // cruise speed 1/(1 - a): the mean speed 1 is reached with a quarter of the time spent speeding up
  EXPECT_NEAR(EvaluateProfile(DriveProfile::kTrapezoid, a, 0, 0.5).du, 1 / (1 - a), 1e-12);
  EXPECT_NEAR(EvaluateProfile(DriveProfile::kSCurve, a, 0, 0.5).du, 1 / (1 - a), 1e-12);
  // at rest at both ends
  EXPECT_NEAR(EvaluateProfile(DriveProfile::kTrapezoid, a, 0, 0.0).du, 0, 1e-12);
  EXPECT_NEAR(EvaluateProfile(DriveProfile::kSCurve, a, 0, 1.0).du, 0, 1e-12);
  // the trapezoid's acceleration jumps where cruising starts; the S-curve's goes smoothly to 0
  EXPECT_GT(EvaluateProfile(DriveProfile::kTrapezoid, a, 0, a - 1e-9).d2u, 1.0);
  EXPECT_NEAR(EvaluateProfile(DriveProfile::kSCurve, a, 0, a - 1e-9).d2u, 0.0, 1e-6);
  EXPECT_NEAR(EvaluateProfile(DriveProfile::kSCurve, a, 0, 1e-9).d2u, 0.0, 1e-6);
  // half the travel at half the time (both are symmetric)
  EXPECT_NEAR(EvaluateProfile(DriveProfile::kSCurve, a, 0, 0.5).u, 0.5, 1e-12);
}

TEST(DriveProfileTest, StepperDwellsOverTheSecondHalfOfEachStep) {
  const int n = 10;
  for (int k = 0; k < n; ++k) {
    const ProfilePoint dwell = EvaluateProfile(DriveProfile::kStepper, 0, n, (k + 0.75) / n);
    EXPECT_NEAR(dwell.u, (k + 1.0) / n, 1e-12) << k;
    EXPECT_EQ(dwell.du, 0.0);
    // mid-move: half a step on, at twice the mean speed of the step's moving half
    const ProfilePoint move = EvaluateProfile(DriveProfile::kStepper, 0, n, (k + 0.25) / n);
    EXPECT_NEAR(move.u, (k + 0.5) / n, 1e-12) << k;
    EXPECT_NEAR(move.du, 4.0, 1e-9) << k;
  }
}

TEST(DriveMotionTest, HoldsKeepTheEndsAndStretchTheTimeline) {
  DriveMotion d;
  d.start = 1.0;
  d.rate = 0.5;
  d.t_start_s = 2;
  d.t_end_s = 6;
  d.hold_stowed_s = 1;
  d.hold_deployed_s = 3;
  d.profile = DriveProfile::kSCurve;
  EXPECT_DOUBLE_EQ(d.TimeAt(0.0), 1.0);
  EXPECT_DOUBLE_EQ(d.TimeAt(1.0), 9.0);
  EXPECT_DOUBLE_EQ(d.ValueAt(1.5), 1.0);
  EXPECT_EQ(d.At(1.5).rate, 0.0);
  EXPECT_DOUBLE_EQ(d.ValueAt(8.0), 3.0);  // 1 + 0.5 * 4
  EXPECT_NEAR(d.ValueAt(4.0), 2.0, 1e-12);
  // the S-curve's cruise is faster than the mean rate, in the coordinate's units
  EXPECT_NEAR(d.At(4.0).rate, 0.5 / 0.75, 1e-12);
  // a constant drive is the thesis's line
  DriveMotion c;
  EXPECT_NEAR(c.ValueAt(3.0), 3.0 * 0.15707963267948966, 1e-15);
  EXPECT_NEAR(c.At(3.0).rate, 0.15707963267948966, 1e-15);
}

}  // namespace
}  // namespace unfurl
