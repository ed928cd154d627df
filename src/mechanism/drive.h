// The drive of the six-bar over time: one coordinate at constant rate, the crank angle theta1 (the
// thesis's MATLAB run, theta1 = 2*pi/40 rad/s * t, t in [0, 8] s) or the slider's x (the rope).
#pragma once

#include "mechanism/six_bar.h"

namespace unfurl {

enum class DriveCoordinate { kTheta1, kSliderX };

struct ConstantRateDrive {
  DriveCoordinate coordinate = DriveCoordinate::kTheta1;
  double start = 0;                    // rad for theta1, mm for x
  double rate = 0.15707963267948966;   // rad/s (2*pi/40) or mm/s
  double t_start_s = 0;
  double t_end_s = 8;

  double ValueAt(double t_s) const { return start + rate * (t_s - t_start_s); }
  // fraction 0 is stowed (t_start), 1 deployed (t_end), 0.5 halfway in time
  double TimeAt(double fraction) const { return t_start_s + fraction * (t_end_s - t_start_s); }
};

// The six-bar's positions and rates at time t under the drive.
inline SixBarSolution SolveDriven(const SixBarGeometry& geometry, const ConstantRateDrive& drive,
                                  double t_s) {
  if (drive.coordinate == DriveCoordinate::kTheta1) {
    return SolveSixBarMotion(geometry, drive.ValueAt(t_s), drive.rate, 0.0);
  }
  return SolveSixBarFromSlider(geometry, drive.ValueAt(t_s), drive.rate, 0.0);
}

}  // namespace unfurl
