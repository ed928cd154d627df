// The drive of a mechanism over time: theta1(t) at constant rate, as the thesis's MATLAB run
// (theta1 = 2*pi/40 rad/s * t, t in [0, 8] s), and the map from deployment fraction to time.
#pragma once

namespace unfurl {

struct ConstantRateDrive {
  double theta1_start_rad = 0;
  double rate_rad_s = 0.15707963267948966;  // 2*pi/40
  double t_start_s = 0;
  double t_end_s = 8;

  double Theta1At(double t_s) const { return theta1_start_rad + rate_rad_s * (t_s - t_start_s); }
  // fraction 0 is stowed (t_start), 1 deployed (t_end), 0.5 halfway in time
  double TimeAt(double fraction) const { return t_start_s + fraction * (t_end_s - t_start_s); }
};

}  // namespace unfurl
