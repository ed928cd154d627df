// Surface accuracy of meshes with known answers: a tessellated paraboloid (shifted, refocused),
// flat gores against the exact integral and the closed forms, the report, and input errors.
#include "reflector/surface_accuracy.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <string>

#include "reflector/flat_gore_accuracy.h"
#include "reflector/gore_surface.h"
#include "reflector/ruze.h"
#include "reflector/synthetic_antenna.h"

namespace unfurl {
namespace {

constexpr double kF = 1600, kR = 1200;

// z = r^2 / (4 F) + z0 about (x0, y0), rim radius R: rings of n_theta vertices at n_r radii and a
// centre fan; every vertex lies on the surface
TriangleMesh ParaboloidMesh(double F, const Eigen::Vector3d& vertex, int n_r, int n_theta) {
  TriangleMesh mesh;
  mesh.name = "paraboloid";
  auto at = [&](double r, double phi) {
    return Eigen::Vector3f(static_cast<float>(vertex.x() + r * std::cos(phi)),
                           static_cast<float>(vertex.y() + r * std::sin(phi)),
                           static_cast<float>(vertex.z() + r * r / (4 * F)));
  };
  mesh.positions_mm.push_back(at(0, 0));
  for (int i = 1; i <= n_r; ++i) {
    for (int k = 0; k < n_theta; ++k) mesh.positions_mm.push_back(at(kR * i / n_r, 2 * kTestPi * k / n_theta));
  }
  auto ring = [&](int i, int k) { return static_cast<std::uint32_t>(1 + (i - 1) * n_theta + (k % n_theta)); };
  for (int k = 0; k < n_theta; ++k) mesh.indices.insert(mesh.indices.end(), {0u, ring(1, k), ring(1, k + 1)});
  for (int i = 1; i < n_r; ++i) {
    for (int k = 0; k < n_theta; ++k) {
      mesh.indices.insert(mesh.indices.end(), {ring(i, k), ring(i + 1, k), ring(i + 1, k + 1)});
      mesh.indices.insert(mesh.indices.end(), {ring(i, k), ring(i + 1, k + 1), ring(i, k + 1)});
    }
  }
  mesh.normals.assign(mesh.positions_mm.size(), Eigen::Vector3f::UnitZ());
  return mesh;
}

// deployed flat gores of the synthetic antenna, edge points `pitch` apart along the ribs; one
// pleat of two segments across, since a taut row is straight whatever its vertex count
TriangleMesh FlatGores(int ribs, double pitch_mm) {
  SyntheticAntenna antenna;
  antenna.ribs = ribs;
  antenna.pitch_mm = pitch_mm;
  GoreSurfaceOptions options;
  options.max_pleat_amplitude_mm = 1e9;
  options.segments_per_pleat = 2;
  return BuildGoreSurface(antenna.Input(0.0), options).mesh;
}

TEST(SurfaceAccuracyTest, ATessellatedParaboloidConvergesToZeroDeviation) {
  const SurfaceAccuracy coarse = MeasureSurfaceAccuracy(ParaboloidMesh(kF, Eigen::Vector3d::Zero(), 20, 128), {});
  const SurfaceAccuracy fine = MeasureSurfaceAccuracy(ParaboloidMesh(kF, Eigen::Vector3d::Zero(), 40, 256), {});
  // facets lie above the surface by O(h^2 / F): halving h divides the rms by 4
  EXPECT_NEAR(coarse.design_rms_mm / fine.design_rms_mm, 4.0, 0.1);
  EXPECT_LT(fine.design_rms_mm, 0.05);  // 30 mm facets: sagitta rms ~ h^2 / (16 F) / 2
  EXPECT_GE(fine.design_min_mm, -1e-4);  // vertices on the surface, facets above it: float rounding only
  EXPECT_LT(fine.best_fit_rms_mm, fine.design_rms_mm);
  EXPECT_NEAR(fine.area_mm2, kTestPi * kR * kR, 1e-3 * kR * kR);  // the inscribed 256-gon
}

TEST(SurfaceAccuracyTest, AnAxialShiftIsAllDesignErrorAndNoBestFitError) {
  const double shift = 0.5;
  const SurfaceAccuracy m = MeasureSurfaceAccuracy(ParaboloidMesh(kF, Eigen::Vector3d(0, 0, shift), 80, 512), {});
  const SurfaceAccuracy unshifted = MeasureSurfaceAccuracy(ParaboloidMesh(kF, Eigen::Vector3d::Zero(), 80, 512), {});
  // the facets' own deviation (~0.005 mm) is what is left beside the shift
  EXPECT_NEAR(m.design_rms_mm, shift, 2 * unshifted.design_rms_mm);
  EXPECT_NEAR(m.design_mean_mm, shift + unshifted.design_mean_mm, 1e-5);
  EXPECT_LT(m.best_fit_rms_mm, unshifted.design_rms_mm);
  EXPECT_NEAR(m.best_fit_rms_mm, unshifted.best_fit_rms_mm, 1e-5);
  EXPECT_NEAR(m.best_fit_vertex_shift_mm.z(), shift + unshifted.best_fit_vertex_shift_mm.z(), 1e-5);
  EXPECT_NEAR(m.best_fit.focal_length_mm, unshifted.best_fit.focal_length_mm, 1e-3);
}

TEST(SurfaceAccuracyTest, TheBestFitFindsAnotherFocalLengthAndALateralShift) {
  const Eigen::Vector3d vertex(3, -2, 1);
  const SurfaceAccuracy m = MeasureSurfaceAccuracy(ParaboloidMesh(1650, vertex, 80, 512), {});
  EXPECT_NEAR(m.best_fit.focal_length_mm, 1650, 0.1);
  EXPECT_NEAR(m.best_fit_vertex_shift_mm.x(), 3, 0.01);
  EXPECT_NEAR(m.best_fit_vertex_shift_mm.y(), -2, 0.01);
  EXPECT_NEAR(m.best_fit_vertex_shift_mm.z(), 1, 0.01);
  EXPECT_LT(m.best_fit_rms_mm, 0.01);
  EXPECT_GT(m.design_rms_mm, 2.0);
  // the fitted paraboloid, as a Paraboloid, sees the vertices on itself, just below it: the fit
  // rises by the 15 mm facets' mean sagitta, 0.006 to 0.010 mm
  for (double dz : AxialDeviationPerVertex(ParaboloidMesh(1650, vertex, 80, 512), m.best_fit)) {
    EXPECT_LT(dz, 1e-3);
    EXPECT_GT(dz, -0.02);
  }
  // a pose for A moves the design with it
  Paraboloid moved;
  moved.focal_length_mm = 1650;
  moved.X_MA = Eigen::Translation3d(vertex) * Eigen::AngleAxisd(0.0, Eigen::Vector3d::UnitZ());
  EXPECT_LT(MeasureSurfaceAccuracy(ParaboloidMesh(1650, vertex, 80, 512), moved).design_rms_mm, 0.01);
}

TEST(SurfaceAccuracyTest, FlatGoresMatchTheExactIntegralAndConvergeWithRibSampling) {
  for (int N : {8, 12, 24, 48}) {
    const FlatGoreAccuracy ideal = IdealFlatGoreAccuracy(kF, 70, kR, N, AreaWeighting::kAperture);
    const double sin2 = std::pow(std::sin(kTestPi / N), 2);
    double previous_excess = 0;
    for (double h : {10.0, 5.0, 2.5}) {
      const SurfaceAccuracy m = MeasureSurfaceAccuracy(FlatGores(N, h), {});
      // facets along the ribs lie above the ideal ruled gore by q = (rho - rho_j)(rho_j+1 - rho) / (4 F);
      // to first order that raises the rms by E[G q] / E[G^2] = 90 h^2 / (288 sin^2 a R^2)
      // (docs/surface-accuracy.md); the float mesh adds ~1e-7 relative
      const double excess = m.design_rms_mm / ideal.design_rms_mm - 1.0;
      const double predicted = 90.0 * h * h / (288.0 * sin2 * kR * kR);
      EXPECT_NEAR(excess, predicted, 0.02 * predicted + 1e-6) << N << " ribs, h " << h;
      if (previous_excess > 0) {
        EXPECT_NEAR(previous_excess / excess, 4.0, 0.1) << N << " ribs, h " << h;
      }
      previous_excess = excess;
      // the fit absorbs the facets' mean rise: the best-fit rms converges faster
      EXPECT_NEAR(m.best_fit_rms_mm / ideal.best_fit_rms_mm, 1.0, 3e-5) << N << " ribs, h " << h;
      EXPECT_NEAR(m.best_fit.focal_length_mm, ideal.best_fit_focal_length_mm, 1e-3 * kF) << N;
      EXPECT_LT(m.best_fit_vertex_shift_mm.head<2>().norm(), 1e-6) << "symmetric: no lateral shift";
    }
    // the small-angle closed forms, with the exact-to-small-angle ratio of the ideal gores
    const SurfaceAccuracy m = MeasureSurfaceAccuracy(FlatGores(N, 2.5), {});
    const double exact_to_small = ideal.design_rms_mm / FlatGoreDesignRmsMm(2 * kR, kF, N);
    EXPECT_NEAR(m.design_rms_mm / FlatGoreDesignRmsMm(2 * kR, kF, N), exact_to_small, 5e-4) << N;
    EXPECT_NEAR(exact_to_small, std::pow(std::sin(kTestPi / N) / (kTestPi / N), 2), 2e-3) << N;
  }
}

TEST(SurfaceAccuracyTest, ButtonPitchFacetsAddTheirOwnTerms) {
  // edge points h apart (the 150 mm buttons of thesis §5.5; 1130 mm of rib in 8 steps of
  // 141.25 mm here): the facet q(rho) = (rho - rho_j)(rho_j+1 - rho) / (4 F) adds to the gore's G,
  // E[G q] = sin^2 a E[rho^2] h^2 / (144 F^2) (twice, with E[rho^2] = (R^2 + r0^2) / 2) and
  // E[q^2] = h^4 / (480 F^2); about the best fit only q's variance h^4 / (2880 F^2) is left
  // (docs/surface-accuracy.md)
  const double h = (kR - 70) / 8, r0 = 70;
  for (int N : {8, 48}) {
    const double sin2 = std::pow(std::sin(kTestPi / N), 2);
    const FlatGoreAccuracy ideal = IdealFlatGoreAccuracy(kF, r0, kR, N, AreaWeighting::kAperture);
    const SurfaceAccuracy m = MeasureSurfaceAccuracy(FlatGores(N, 150), {});
    const double design2 = std::pow(ideal.design_rms_mm, 2) +
                           sin2 * (kR * kR + r0 * r0) * h * h / (144 * kF * kF) + std::pow(h, 4) / (480 * kF * kF);
    const double best_fit2 = std::pow(ideal.best_fit_rms_mm, 2) + std::pow(h, 4) / (2880 * kF * kF);
    EXPECT_NEAR(m.design_rms_mm / std::sqrt(design2), 1.0, 2e-3) << N;
    EXPECT_NEAR(m.best_fit_rms_mm / std::sqrt(best_fit2), 1.0, 2e-3) << N;
  }
}

TEST(SurfaceAccuracyTest, FlatGoresPeakMidwayAcrossTheTipRow) {
  for (int N : {8, 48}) {
    const double a = kTestPi / N;
    const SurfaceAccuracy m = MeasureSurfaceAccuracy(FlatGores(N, 10), {});
    EXPECT_NEAR(m.design_peak_mm, std::pow(std::sin(a), 2) * kR * kR / (4 * kF), 1e-3) << N;
    EXPECT_NEAR(m.design_max_mm, m.design_peak_mm, 1e-12);
    EXPECT_GT(m.design_min_mm, -1e-3);  // the gores never dip below the paraboloid
    EXPECT_NEAR(m.p_M_design_peak.head<2>().norm(), kR * std::cos(a), 1e-2) << N;
  }
}

TEST(SurfaceAccuracyTest, PerVertexDeviationIsZeroOnTheRibsAndTheChordsSagittaBetween) {
  SyntheticAntenna antenna;
  GoreSurfaceOptions options;
  options.max_pleat_amplitude_mm = 1e9;
  options.segments_per_pleat = 2;
  const GoreSurface s = BuildGoreSurface(antenna.Input(0.0), options);
  const std::vector<double> dz = AxialDeviationPerVertex(s.mesh, Paraboloid{});
  ASSERT_EQ(dz.size(), s.mesh.vertex_count());
  const std::vector<double> radii = antenna.Radii();
  const double sin2 = std::pow(std::sin(kTestPi / antenna.ribs), 2);
  for (const GoreInfo& g : s.gores) {
    for (int j = 0; j < g.rows; ++j) {
      const std::size_t row = g.first_vertex + j * g.columns;
      EXPECT_NEAR(dz[row], 0.0, 1e-3);
      EXPECT_NEAR(dz[row + g.columns - 1], 0.0, 1e-3);
      EXPECT_NEAR(dz[row + 1], sin2 * radii[j] * radii[j] / (4 * kF), 1e-3);  // Δz = rho^2 sin^2 a / (4F)
    }
  }
}

TEST(SurfaceAccuracyTest, ApertureRadiusAndWeightingChooseWhatCounts) {
  const TriangleMesh mesh = FlatGores(8, 10);
  SurfaceAccuracyOptions inner;
  inner.aperture_radius_mm = 600;
  const SurfaceAccuracy all = MeasureSurfaceAccuracy(mesh, {});
  const SurfaceAccuracy part = MeasureSurfaceAccuracy(mesh, {}, inner);
  EXPECT_LT(part.triangles, all.triangles);
  EXPECT_LT(part.area_mm2, 0.3 * all.area_mm2);
  EXPECT_LT(part.design_rms_mm, 0.3 * all.design_rms_mm);
  SurfaceAccuracyOptions surface;
  surface.weighting = AreaWeighting::kSurface;
  const SurfaceAccuracy by_surface = MeasureSurfaceAccuracy(mesh, {}, surface);
  const FlatGoreAccuracy ideal = IdealFlatGoreAccuracy(kF, 70, kR, 8, AreaWeighting::kSurface);
  EXPECT_NEAR(by_surface.area_mm2 / ideal.area_mm2, 1.0, 1e-5);
  EXPECT_NEAR(by_surface.design_rms_mm / ideal.design_rms_mm, 1.0, 1e-3);
}

TEST(SurfaceAccuracyTest, TheHalfPathErrorIsTheAxialErrorTimesCosSquaredOfHalfTheFocalAngle) {
  // a uniform axial shift s: eps^2 = s^2 E[1 / (1 + r^2 / 4F^2)^2] over the disc, which is
  // s^2 / (1 + R^2 / 4F^2) exactly (integrate 2 r dr / R^2)
  const double shift = 1.0;
  const SurfaceAccuracy m = MeasureSurfaceAccuracy(ParaboloidMesh(kF, Eigen::Vector3d(0, 0, shift), 80, 512), {});
  EXPECT_NEAR(m.design_path_rms_mm, shift / std::sqrt(1 + kR * kR / (4 * kF * kF)), 0.01);
  EXPECT_NEAR(HalfPathWeight(Paraboloid{}, 2 * kF), 0.5, 1e-15);  // theta = 90 deg at r = 2F
}

TEST(SurfaceAccuracyTest, TheReportCombinesMeasurementClosedFormsAndGain) {
  SurfaceAccuracyReportSettings settings;  // D 2400, N 8, 8.4 GHz, e_a 0.55
  const TriangleMesh mesh = FlatGores(8, 10);
  const SurfaceAccuracyReport r = ReportSurfaceAccuracy(mesh, Paraboloid{}, settings);
  EXPECT_EQ(r.measured.triangles, MeasureSurfaceAccuracy(mesh, {}).triangles);
  EXPECT_EQ(r.closed_form_design_rms_mm, FlatGoreDesignRmsMm(2400, kF, 8));
  EXPECT_EQ(r.closed_form_best_fit_rms_mm, FlatGoreBestFitRmsMm(2400, kF, 8));
  EXPECT_NEAR(r.ideal_gain_dBi, 43.900021, 1e-6);
  EXPECT_EQ(r.ruze_loss_best_fit_dB, RuzeLossDb(r.measured.best_fit_path_rms_mm, 8.4));
  EXPECT_EQ(r.gain_dBi, r.ideal_gain_dBi - r.ruze_loss_best_fit_dB);
  // the measured rms against an independent figure: the ruled gores' exact closed form with the
  // hub cut out (docs/surface-accuracy.md 3.1, no small-angle step),
  //   delta_G^2 = sin^4(a) (R^6 - r0^6) / (90 F^2 (R^2 - r0^2)) = 13.916843^2 mm^2  (a = pi / N),
  // plus what the facets between rows h = 1130 / 113 = 10 mm apart add (3.4),
  //   2 E[G q] = sin^2(a) (R^2 + r0^2) h^2 / (144 F^2),  E[q^2] = h^4 / (480 F^2),
  // so 13.918906 mm. That facet term is first order, good to 2 % of itself (0.002 mm here; test
  // FlatGoresMatchTheExactIntegral... checks it at 2 %) and the float mesh adds ~1e-7 relative:
  // 1e-4 mm covers both, while a hub cut-out left out is off by 0.024 mm (and 9 ribs by 2.8 mm).
  const double a = kTestPi / 8, r0 = 70, h = 10, sin2 = std::sin(a) * std::sin(a);
  const double delta_g2 = sin2 * sin2 * (std::pow(kR, 6) - std::pow(r0, 6)) / (90 * kF * kF * (kR * kR - r0 * r0));
  const double facets = sin2 * (kR * kR + r0 * r0) * h * h / (144 * kF * kF) + std::pow(h, 4) / (480 * kF * kF);
  EXPECT_NEAR(r.measured.design_rms_mm, std::sqrt(delta_g2 + facets), 1e-4);
  // and the small-angle closed form the report quotes, pi^2 D^2 / (4 sqrt(90) N^2 F) (3.1)
  const double small_angle = kTestPi * kTestPi * 2400 * 2400 / (4 * std::sqrt(90.0) * 64 * kF);
  EXPECT_NEAR(r.closed_form_design_rms_mm, small_angle, 1e-9);
  // the text quotes both, to four decimals
  char quoted[160];
  std::snprintf(quoted, sizeof quoted,
                "axial deviation from the design paraboloid: rms %.4f mm (flat gores, small-angle: %.4f)",
                std::sqrt(delta_g2 + facets), small_angle);
  const std::string text = FormatSurfaceAccuracyReport(r);
  EXPECT_NE(text.find(quoted), std::string::npos) << quoted << "\n" << text;
  EXPECT_NE(text.find("ideal 43.90 dBi"), std::string::npos) << text;
  // 5.7 mm at 35.7 mm: far past Ruze's small-error range, and the report says so
  EXPECT_FALSE(r.ruze_in_range);
  EXPECT_NE(text.find("past the small-error range"), std::string::npos) << text;
  EXPECT_EQ(text.find("-0.0000"), std::string::npos) << text;
  settings.frequency_GHz = 0.4;
  EXPECT_TRUE(ReportSurfaceAccuracy(mesh, Paraboloid{}, settings).ruze_in_range);
  EXPECT_EQ(text.back(), '\n');
}

TEST(SurfaceAccuracyTest, BadInputIsAnInputError) {
  const TriangleMesh good = ParaboloidMesh(kF, Eigen::Vector3d::Zero(), 2, 8);
  auto error_of = [](const TriangleMesh& mesh, const Paraboloid& p, const SurfaceAccuracyOptions& o) {
    try {
      MeasureSurfaceAccuracy(mesh, p, o);
    } catch (const InputError& e) {
      return std::string(e.what());
    }
    return std::string("(no error)");
  };
  Paraboloid flat;
  flat.focal_length_mm = 0;
  EXPECT_EQ(error_of(good, flat, {}), "error: surface accuracy: focal length must be a positive number of mm, got 0.000000");
  TriangleMesh bad = good;
  bad.indices.push_back(0);
  EXPECT_EQ(error_of(bad, {}, {}), "error: surface accuracy: paraboloid: 73 indices is not a whole number of triangles");
  bad = good;
  bad.indices[4] = 99;
  EXPECT_EQ(error_of(bad, {}, {}), "error: surface accuracy: paraboloid: index 99 is past the last of 17 vertices");
  SurfaceAccuracyOptions none;
  none.aperture_radius_mm = -1;
  EXPECT_EQ(error_of(good, {}, none), "error: surface accuracy: paraboloid: no triangle with area inside the aperture");
  try {
    AxialDeviationPerVertex(good, flat);
    FAIL();
  } catch (const InputError& e) {
    EXPECT_STREQ(e.what(), "error: axial deviation: focal length must be a positive number of mm, got 0.000000");
  }
  SurfaceAccuracyReportSettings settings;
  settings.ribs = 2;
  try {
    ReportSurfaceAccuracy(good, {}, settings);
    FAIL();
  } catch (const InputError& e) {
    EXPECT_STREQ(e.what(), "error: surface accuracy report: needs D > 0 and at least 3 ribs, got D = 2400.000000 mm, N = 2");
  }
}

}  // namespace
}  // namespace unfurl
