// Ruze loss and aperture gain against hand-computed values, and their input errors.
#include "reflector/ruze.h"

#include <gtest/gtest.h>

#include <cmath>
#include <string>

#include "core/error.h"

namespace unfurl {
namespace {

constexpr double kPi = 3.14159265358979323846;

TEST(RuzeTest, WavelengthIsTheSpeedOfLightOverTheFrequency) {
  EXPECT_NEAR(WavelengthMm(1.0), 299.792458, 1e-12);
  EXPECT_NEAR(WavelengthMm(8.4), 35.689578333, 1e-8);
}

TEST(RuzeTest, LossAtASixteenthOfAWavelength) {
  // eps = lambda / 16: (4 pi / 16)^2 = pi^2 / 16 = 0.61685 nepers of power, gain factor 0.53964,
  // 10 log10(e) pi^2 / 16 = 2.6789 dB
  const double lambda = WavelengthMm(8.4);
  EXPECT_NEAR(RuzeGainFactor(lambda / 16, 8.4), std::exp(-kPi * kPi / 16), 1e-15);
  EXPECT_NEAR(RuzeGainFactor(lambda / 16, 8.4), 0.539641, 1e-6);
  EXPECT_NEAR(RuzeLossDb(lambda / 16, 8.4), 2.678947, 1e-6);
  // lambda / 50 (a common mesh specification): (4 pi / 50)^2 10 log10(e) = 0.2743 dB
  EXPECT_NEAR(RuzeLossDb(lambda / 50, 8.4), 0.274324, 1e-6);
  EXPECT_EQ(RuzeLossDb(0, 8.4), 0.0);
  // the loss scales as (eps f)^2
  EXPECT_NEAR(RuzeLossDb(1.0, 16.8) / RuzeLossDb(1.0, 8.4), 4.0, 1e-12);
}

TEST(RuzeTest, ApertureGainOfTheThesisDish) {
  // G = e_a (pi D / lambda)^2: D = 2400 mm at 8.4 GHz, lambda = 35.690 mm, pi D / lambda = 211.26,
  // squared 44 631, times 0.55 = 24 547, 43.900 dBi
  EXPECT_NEAR(ApertureGainDbi(2400, 0.55, 8.4), 43.900021, 1e-6);
  EXPECT_NEAR(ApertureGainDbi(2400, 1.0, 8.4) - ApertureGainDbi(2400, 0.5, 8.4), 10 * std::log10(2.0), 1e-12);
  EXPECT_NEAR(ApertureGainDbi(4800, 0.55, 8.4) - ApertureGainDbi(2400, 0.55, 8.4), 20 * std::log10(2.0), 1e-12);
}

std::string ErrorOf(double (*f)(double, double, double), double a, double b, double c) {
  try {
    f(a, b, c);
  } catch (const InputError& e) {
    return e.what();
  }
  return "(no error)";
}

TEST(RuzeTest, BadArgumentsAreInputErrors) {
  EXPECT_THROW(WavelengthMm(0), InputError);
  try {
    RuzeLossDb(-1, 8.4);
    FAIL();
  } catch (const InputError& e) {
    EXPECT_STREQ(e.what(), "error: rms surface error must be a number of mm >= 0, got -1.000000");
  }
  try {
    RuzeGainFactor(1, -2);
    FAIL();
  } catch (const InputError& e) {
    EXPECT_STREQ(e.what(), "error: frequency must be a positive number of GHz, got -2.000000");
  }
  EXPECT_EQ(ErrorOf(ApertureGainDbi, 0, 0.5, 8.4), "error: aperture diameter must be a positive number of mm, got 0.000000");
  EXPECT_EQ(ErrorOf(ApertureGainDbi, 2400, 1.5, 8.4), "error: aperture efficiency must be in (0, 1], got 1.500000");
}

}  // namespace
}  // namespace unfurl
