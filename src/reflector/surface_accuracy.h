// Surface accuracy of a reflector mesh: rms, peak and best fit of its axial deviation from the
// design paraboloid, integrated exactly over each flat triangle, and what it costs in gain
// (docs/surface-accuracy.md).
#pragma once

#include <Eigen/Core>
#include <limits>
#include <string>

#include "core/mesh.h"
#include "reflector/paraboloid.h"

namespace unfurl {

struct SurfaceAccuracyOptions {
  AreaWeighting weighting = AreaWeighting::kAperture;
  // triangles whose centroid lies farther than this from the axis are left out; the default takes
  // the whole mesh, whose rim (the ribs' tips) is then the aperture's edge
  double aperture_radius_mm = std::numeric_limits<double>::infinity();
};

// Deviations are axial (along A's z, positive toward the focus), in mm. "path" values are the rms
// of the half-path-length error Δz cos^2(theta / 2) (HalfPathWeight), Ruze's epsilon.
struct SurfaceAccuracy {
  int triangles = 0;            // triangles counted (inside the aperture, non-zero weight)
  double area_mm2 = 0;          // their total weight: aperture (projected) or surface area
  double design_mean_mm = 0;
  double design_rms_mm = 0;
  double design_min_mm = 0, design_max_mm = 0;  // exact extremes of Δz over the triangles
  double design_peak_mm = 0;                    // max |Δz|
  Eigen::Vector3d p_M_design_peak = Eigen::Vector3d::Zero();  // where it is, in M
  double design_path_rms_mm = 0;
  // the best-fit paraboloid with its axis parallel to the design's: least squares over focal
  // length, vertex axial shift and vertex lateral shift (no tilt; a lateral shift absorbs a tilt's
  // first-order term), fitted to Δz with the same weighting
  Paraboloid best_fit;
  Eigen::Vector3d best_fit_vertex_shift_mm = Eigen::Vector3d::Zero();  // its vertex in A
  double best_fit_rms_mm = 0;
  double best_fit_peak_mm = 0;
  double best_fit_path_rms_mm = 0;
};

// Measures `mesh` (positions in M) against `design`. Δz is quadratic over a flat triangle, so Δz^2
// is quartic and Dunavant's degree-4 rule integrates rms, mean and the fit exactly; the path
// weight is rational and integrated by the same rule (relative error O(h^2 / F^2), negligible).
// Throws InputError for a bad paraboloid, indices out of range or not a multiple of 3, non-finite
// positions, or a mesh with no weight inside the aperture.
SurfaceAccuracy MeasureSurfaceAccuracy(const TriangleMesh& mesh, const Paraboloid& design,
                                       const SurfaceAccuracyOptions& options = {});

struct SurfaceAccuracyReportSettings {
  double aperture_diameter_mm = 2400;  // D (assets/thesis_parts.h: rim radius 1200 mm)
  int ribs = 8;                        // N, for the closed forms
  // the thesis gives eq. (1.1) but no frequency and no efficiency (§1.4 says only "over 200 MHz"):
  // ours, X band (the deep-space downlink at 8.4 GHz) and a typical prime-focus e_a
  double frequency_GHz = 8.4;
  double aperture_efficiency = 0.55;
  SurfaceAccuracyOptions measure;
};

// What `unfurl check` prints about the reflector.
struct SurfaceAccuracyReport {
  SurfaceAccuracy measured;
  double aperture_diameter_mm = 0;
  double focal_length_mm = 0;
  int ribs = 0;
  double closed_form_design_rms_mm = 0;    // FlatGoreDesignRmsMm, small-angle
  double closed_form_best_fit_rms_mm = 0;  // FlatGoreBestFitRmsMm, small-angle
  double frequency_GHz = 0;
  double wavelength_mm = 0;
  double aperture_efficiency = 0;
  double ideal_gain_dBi = 0;            // thesis eq. (1.1)
  double ruze_loss_design_dB = 0;       // feed at the design focus: eps = design_path_rms
  double ruze_loss_best_fit_dB = 0;     // feed refocused: eps = best_fit_path_rms
  double gain_dBi = 0;                  // ideal - best-fit loss
  // Ruze's exp(-(4 pi eps / lambda)^2) is the coherent gain of small random errors; past about
  // eps = lambda / 10 (a 6.9 dB loss) it understates the gain, which no longer follows it
  bool ruze_in_range = true;
};

// Measures and evaluates. Throws InputError as MeasureSurfaceAccuracy does, and for D <= 0,
// N < 3, f <= 0 or e_a outside (0, 1].
SurfaceAccuracyReport ReportSurfaceAccuracy(const TriangleMesh& mesh, const Paraboloid& design,
                                            const SurfaceAccuracyReportSettings& settings = {});

// The report as lines of "name: value unit", one a line, ending in a newline.
std::string FormatSurfaceAccuracyReport(const SurfaceAccuracyReport& report);

}  // namespace unfurl
