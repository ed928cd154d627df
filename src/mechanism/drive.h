// The drive of the six-bar over time: one coordinate, the crank angle theta1 (the thesis's MATLAB
// run, theta1 = 2*pi/40 rad/s * t, t in [0, 8] s) or the slider's x (the rope), moved from its
// start to its end over [t_start_s, t_end_s] along a motion profile, with holds before and after.
#pragma once

#include "mechanism/six_bar.h"

namespace unfurl {

enum class DriveCoordinate { kTheta1, kSliderX };

// How the coordinate goes from start to end (README, [drive] profile):
//   kConstant   at the mean rate throughout (the thesis's run), a step in speed at both ends;
//   kTrapezoid  constant acceleration for accel_fraction of the move, cruise, the same to rest;
//   kSCurve     the same shape with cycloidal (sine-ramped) acceleration: no step in acceleration;
//   kStepper    `steps` equal steps, each a cycloidal move over the first half of its period and a
//               dwell over the second, as a stepper motor driven by a pulse train moves.
enum class DriveProfile { kConstant, kTrapezoid, kSCurve, kStepper };

// A normalised profile: travel u in [0, 1] over normalised time tau in [0, 1], and its first two
// derivatives with respect to tau. Monotone, u(0) = 0, u(1) = 1.
struct ProfilePoint {
  double u = 0, du = 0, d2u = 0;
};
ProfilePoint EvaluateProfile(DriveProfile profile, double accel_fraction, int steps, double tau);

struct DriveMotion {
  DriveCoordinate coordinate = DriveCoordinate::kTheta1;
  double start = 0;                    // rad for theta1, mm for x, at t_start_s
  double rate = 0.15707963267948966;   // the mean rate over the move: rad/s (2*pi/40) or mm/s
  double t_start_s = 0;
  double t_end_s = 8;
  DriveProfile profile = DriveProfile::kConstant;
  double accel_fraction = 0.25;  // trapezoid and S-curve: share of the move spent speeding up
  int steps = 40;                // stepper
  double hold_stowed_s = 0;      // the timeline starts this long before t_start_s ...
  double hold_deployed_s = 0;    // ... and ends this long after t_end_s

  double travel() const { return rate * (t_end_s - t_start_s); }
  double timeline_start_s() const { return t_start_s - hold_stowed_s; }
  double timeline_end_s() const { return t_end_s + hold_deployed_s; }

  struct State {
    double value = 0, rate = 0, accel = 0;
  };
  // the coordinate at t (held at its start before t_start_s and at its end after t_end_s)
  State At(double t_s) const {
    const double duration = t_end_s - t_start_s;
    if (!(duration > 0)) return {start, 0, 0};
    const double tau = (t_s - t_start_s) / duration;
    if (tau <= 0) return {start, 0, 0};
    if (tau >= 1) return {start + travel(), 0, 0};
    const ProfilePoint p = EvaluateProfile(profile, accel_fraction, steps, tau);
    return {start + travel() * p.u, travel() * p.du / duration, travel() * p.d2u / (duration * duration)};
  }
  double ValueAt(double t_s) const { return At(t_s).value; }
  // fraction 0 is the timeline's start (stowed), 1 its end (deployed), 0.5 halfway in time
  double TimeAt(double fraction) const {
    return timeline_start_s() + fraction * (timeline_end_s() - timeline_start_s());
  }
};

// The six-bar's positions, rates and accelerations at time t under the drive.
inline SixBarSolution SolveDriven(const SixBarGeometry& geometry, const DriveMotion& drive, double t_s) {
  const DriveMotion::State s = drive.At(t_s);
  if (drive.coordinate == DriveCoordinate::kTheta1) return SolveSixBarMotion(geometry, s.value, s.rate, s.accel);
  return SolveSixBarFromSlider(geometry, s.value, s.rate, s.accel);
}

}  // namespace unfurl
