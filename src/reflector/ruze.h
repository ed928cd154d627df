// Gain of a reflector antenna and its loss to surface error: thesis eq. (1.1) and Ruze's equation
// (J. Ruze, "Antenna tolerance theory - a review", Proc. IEEE 54 (1966) 633-640).
#pragma once

namespace unfurl {

// lambda = c / f in mm for a frequency in GHz (c = 299 792 458 m/s). Throws InputError unless
// f > 0.
double WavelengthMm(double freq_GHz);

// Ruze's gain factor exp(-(4 pi eps / lambda)^2), eps the rms half-path-length error (mm).
// Throws InputError unless eps >= 0 and f > 0.
double RuzeGainFactor(double eps_mm, double freq_GHz);

// The same as a loss in dB, >= 0: -10 log10(RuzeGainFactor). eps = lambda / 16 gives 2.68 dB.
double RuzeLossDb(double eps_mm, double freq_GHz);

// G = e_a 4 pi A / lambda^2 (thesis eq. 1.1) in dBi, with A = pi D^2 / 4 the aperture's projected
// area (the thesis calls A "surface area"; the formula's A is the aperture's). Throws InputError
// unless D > 0, 0 < e_a <= 1 and f > 0.
double ApertureGainDbi(double D_mm, double efficiency, double freq_GHz);

}  // namespace unfurl
