// The drive's motion profiles (drive.h), normalised to unit travel over unit time.
#include "mechanism/drive.h"

#include <algorithm>
#include <cmath>

namespace unfurl {

namespace {

constexpr double kTwoPi = 6.283185307179586;

// accelerating from rest over tau in [0, a] to the cruise speed v, ending with u = v a / 2:
// constant acceleration (trapezoid) or a cycloidal one, v/a (1 - cos(2 pi tau / a)) (S-curve)
ProfilePoint SpeedUp(bool cycloidal, double a, double v, double tau) {
  if (!cycloidal) return {v * tau * tau / (2 * a), v * tau / a, v / a};
  const double w = kTwoPi / a;
  return {v * (tau * tau / (2 * a) + (std::cos(w * tau) - 1) / (a * w * w)), v * (tau / a - std::sin(w * tau) / (a * w)),
          v / a * (1 - std::cos(w * tau))};
}

}  // namespace

ProfilePoint EvaluateProfile(DriveProfile profile, double accel_fraction, int steps, double tau) {
  tau = std::clamp(tau, 0.0, 1.0);
  switch (profile) {
    case DriveProfile::kConstant:
      return {tau, 1, 0};
    case DriveProfile::kTrapezoid:
    case DriveProfile::kSCurve: {
      const bool cycloidal = profile == DriveProfile::kSCurve;
      const double a = std::clamp(accel_fraction, 1e-6, 0.5);
      const double v = 1 / (1 - a);  // the cruise speed that covers unit travel
      if (tau < a) return SpeedUp(cycloidal, a, v, tau);
      if (tau > 1 - a) {
        // the speed-up mirrored in time and travel
        const ProfilePoint m = SpeedUp(cycloidal, a, v, 1 - tau);
        return {1 - m.u, m.du, -m.d2u};
      }
      return {v * (tau - a / 2), v, 0};
    }
    case DriveProfile::kStepper: {
      const int n = std::max(steps, 1);
      // step k runs over its period's first half, then dwells
      const double period = 1.0 / n;
      const int k = std::min(static_cast<int>(tau / period), n - 1);
      const double move = 0.5 * period;
      const double sigma = std::min((tau - k * period) / move, 1.0);
      const bool moving = sigma < 1.0;
      const double u = (k + sigma - std::sin(kTwoPi * sigma) / kTwoPi) / n;
      const double du = moving ? (1 - std::cos(kTwoPi * sigma)) / (n * move) : 0.0;
      const double d2u = moving ? kTwoPi * std::sin(kTwoPi * sigma) / (n * move * move) : 0.0;
      return {u, du, d2u};
    }
  }
  return {tau, 1, 0};
}

}  // namespace unfurl
