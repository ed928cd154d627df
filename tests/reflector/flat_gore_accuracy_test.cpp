// Flat-gore closed forms: the thesis antenna's numbers, the exact integral against its analytic
// limits (docs/surface-accuracy.md), and the input error.
#include "reflector/flat_gore_accuracy.h"

#include <gtest/gtest.h>

#include <cmath>

#include "core/error.h"

namespace unfurl {
namespace {

constexpr double kPi = 3.14159265358979323846;
constexpr double kF = 1600, kR = 1200;

TEST(FlatGoreAccuracyTest, SmallAngleClosedFormsForTheThesisAntenna) {
  // D = 2400, F = 1600: pi^2 D^2 / (4 sqrt(90) N^2 F), and / sqrt(6) about the best fit
  EXPECT_NEAR(FlatGoreDesignRmsMm(2400, kF, 8), 14.629889, 1e-6);
  EXPECT_NEAR(FlatGoreBestFitRmsMm(2400, kF, 8), 5.972627, 1e-6);
  EXPECT_NEAR(FlatGoreDesignRmsMm(2400, kF, 48), 0.406386, 1e-6);
  EXPECT_NEAR(FlatGoreBestFitRmsMm(2400, kF, 48), 0.165906, 1e-6);
  EXPECT_NEAR(FlatGoreDesignRmsMm(2400, kF, 8) / FlatGoreBestFitRmsMm(2400, kF, 8), std::sqrt(6.0), 1e-12);
}

TEST(FlatGoreAccuracyTest, ExactDesignValuesDifferFromSmallAngleBySinSquared) {
  // aperture-weighted, Δz = (rho^2 sin^2 a - y^2) / (4 F) holds exactly, so the only small-angle step is
  // sin a ~ a: rms_exact = rms_small (sin a / a)^2, and the mean is sin^2 a (R^2 + r0^2) / (12 F)
  for (int N : {3, 8, 12, 24, 48}) {
    const double a = kPi / N, ratio = std::pow(std::sin(a) / a, 2);
    const FlatGoreAccuracy exact = IdealFlatGoreAccuracy(kF, 0, kR, N, AreaWeighting::kAperture);
    EXPECT_NEAR(exact.design_rms_mm / (FlatGoreDesignRmsMm(2 * kR, kF, N) * ratio), 1.0, 1e-13) << N;
    EXPECT_NEAR(exact.design_mean_mm, std::pow(std::sin(a), 2) * kR * kR / (12 * kF), 1e-12) << N;
    EXPECT_NEAR(exact.area_mm2, N * kR * kR * std::sin(a) * std::cos(a), 1e-6 * kR * kR) << N;
  }
  // a hub cut-out at r0: ms = sin^4 a (R^6 - r0^6) / (90 F^2 (R^2 - r0^2))
  const double a = kPi / 8, r0 = 70;
  const FlatGoreAccuracy hub = IdealFlatGoreAccuracy(kF, r0, kR, 8, AreaWeighting::kAperture);
  const double ms = std::pow(std::sin(a), 4) * (std::pow(kR, 6) - std::pow(r0, 6)) /
                    (90 * kF * kF * (kR * kR - r0 * r0));
  EXPECT_NEAR(hub.design_rms_mm / std::sqrt(ms), 1.0, 1e-13);
  EXPECT_NEAR(hub.design_mean_mm, std::pow(std::sin(a), 2) * (kR * kR + r0 * r0) / (12 * kF), 1e-12);
}

TEST(FlatGoreAccuracyTest, BestFitTendsToTheDesignValueOverRootSix) {
  // the small-angle best fit: a focal length change absorbs each radius's mean deviation, leaving
  // the variance across the gore, 4/45 of (rho^2 sin^2 a / 4F)^2 against 8/15 about the design.
  // Exactly, the fitted r^2 = x^2 + y^2 also bends each section by A y^2, A ~ tan^2 a / (6 F):
  // the residual's curvature across grows by 4 F A = 2/3 tan^2 a, so the ratio to delta / sqrt(6)
  // is 1 + 2/3 a^2 to leading order
  for (int N : {8, 12, 24, 48, 96}) {
    const double a = kPi / N;
    const FlatGoreAccuracy exact = IdealFlatGoreAccuracy(kF, 0, kR, N, AreaWeighting::kAperture);
    const double off = exact.best_fit_rms_mm / exact.design_rms_mm * std::sqrt(6.0) - 1.0;
    EXPECT_NEAR(off / (a * a), 2.0 / 3.0, 0.005) << N;
    // the fitted focal length is shorter by about 2/3 tan^2 a; the vertex rises by O(a^4)
    const double t2 = std::pow(std::tan(a), 2);
    EXPECT_NEAR(exact.best_fit_focal_length_mm / (kF / (1 + 2 * t2 / 3)), 1.0, 2.0 * t2 * t2) << N;
    EXPECT_GT(exact.best_fit_vertex_shift_mm, 0.4 * exact.design_rms_mm * a * a) << N;
    EXPECT_LT(exact.best_fit_vertex_shift_mm, 0.55 * exact.design_rms_mm * a * a) << N;
  }
}

TEST(FlatGoreAccuracyTest, SurfaceWeightingCountsTheSteeperRimMore) {
  const FlatGoreAccuracy aperture = IdealFlatGoreAccuracy(kF, 70, kR, 8, AreaWeighting::kAperture);
  const FlatGoreAccuracy surface = IdealFlatGoreAccuracy(kF, 70, kR, 8, AreaWeighting::kSurface);
  EXPECT_GT(surface.area_mm2, aperture.area_mm2);
  EXPECT_GT(surface.design_rms_mm, aperture.design_rms_mm);
  EXPECT_LT(surface.design_rms_mm, 1.1 * aperture.design_rms_mm);
}

TEST(FlatGoreAccuracyTest, BadArgumentsAreAnInputError) {
  try {
    IdealFlatGoreAccuracy(kF, 70, kR, 2, AreaWeighting::kAperture);
    FAIL();
  } catch (const InputError& e) {
    EXPECT_STREQ(e.what(),
                 "error: flat gores: need F > 0, 0 <= r0 < R and at least 3 ribs, got F = 1600.000000, "
                 "r0 = 70.000000, R = 1200.000000, N = 2");
  }
}

}  // namespace
}  // namespace unfurl
