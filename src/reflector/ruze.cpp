// Aperture gain and Ruze loss.
#include "reflector/ruze.h"

#include <cmath>
#include <string>

#include "core/error.h"

namespace unfurl {

namespace {
constexpr double kPi = 3.14159265358979323846;
constexpr double kSpeedOfLight_mm_ns = 299.792458;  // mm per ns: lambda_mm = this / f_GHz
}  // namespace

double WavelengthMm(double freq_GHz) {
  if (!(freq_GHz > 0) || !std::isfinite(freq_GHz)) {
    throw InputError("frequency must be a positive number of GHz, got " + std::to_string(freq_GHz));
  }
  return kSpeedOfLight_mm_ns / freq_GHz;
}

double RuzeGainFactor(double eps_mm, double freq_GHz) {
  if (!(eps_mm >= 0) || !std::isfinite(eps_mm)) {
    throw InputError("rms surface error must be a number of mm >= 0, got " + std::to_string(eps_mm));
  }
  const double phase = 4.0 * kPi * eps_mm / WavelengthMm(freq_GHz);
  return std::exp(-phase * phase);
}

double RuzeLossDb(double eps_mm, double freq_GHz) {
  RuzeGainFactor(eps_mm, freq_GHz);  // the checks
  const double phase = 4.0 * kPi * eps_mm / WavelengthMm(freq_GHz);
  return 10.0 * phase * phase / std::log(10.0);
}

double ApertureGainDbi(double D_mm, double efficiency, double freq_GHz) {
  if (!(D_mm > 0) || !std::isfinite(D_mm)) {
    throw InputError("aperture diameter must be a positive number of mm, got " + std::to_string(D_mm));
  }
  if (!(efficiency > 0 && efficiency <= 1)) {
    throw InputError("aperture efficiency must be in (0, 1], got " + std::to_string(efficiency));
  }
  const double lambda = WavelengthMm(freq_GHz);
  const double area = kPi * D_mm * D_mm / 4.0;
  return 10.0 * std::log10(efficiency * 4.0 * kPi * area / (lambda * lambda));
}

}  // namespace unfurl
