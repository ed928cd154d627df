// Surface accuracy of a triangle mesh against the design paraboloid: exact quadrature, best fit,
// exact extremes, and the report with closed forms and gain (docs/surface-accuracy.md).
#include "reflector/surface_accuracy.h"

#include <Eigen/Dense>
#include <Eigen/QR>
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <vector>

#include "core/error.h"
#include "reflector/flat_gore_accuracy.h"
#include "reflector/ruze.h"
#include "reflector/triangle_quadrature.h"

namespace unfurl {

namespace {

// q(l1, l2) = c0 + c1 l1 + c2 l2 + c11 l1^2 + c12 l1 l2 + c22 l2^2 on the triangle
// P0 + l1 (P1 - P0) + l2 (P2 - P0), l1, l2 >= 0, l1 + l2 <= 1
struct Quadratic {
  double c0, c1, c2, c11, c12, c22;
  double operator()(double l1, double l2) const {
    return c0 + c1 * l1 + c2 * l2 + c11 * l1 * l1 + c12 * l1 * l2 + c22 * l2 * l2;
  }
};

// z - (a r^2 + bx x + by y + c) over a triangle in A: quadratic, since the triangle is flat
Quadratic ResidualOnTriangle(const Eigen::Vector3d& P0, const Eigen::Vector3d& P1,
                             const Eigen::Vector3d& P2, const Eigen::Vector4d& fit) {
  const double a = fit[0], bx = fit[1], by = fit[2], c = fit[3];
  const Eigen::Vector3d e1 = P1 - P0, e2 = P2 - P0;
  const Eigen::Vector2d q0 = P0.head<2>(), f1 = e1.head<2>(), f2 = e2.head<2>();
  return {P0.z() - a * q0.squaredNorm() - bx * P0.x() - by * P0.y() - c,
          e1.z() - 2 * a * q0.dot(f1) - bx * e1.x() - by * e1.y(),
          e2.z() - 2 * a * q0.dot(f2) - bx * e2.x() - by * e2.y(),
          -a * f1.squaredNorm(),
          -2 * a * f1.dot(f2),
          -a * f2.squaredNorm()};
}

struct Extremes {
  double min = std::numeric_limits<double>::infinity();
  double max = -std::numeric_limits<double>::infinity();
  Eigen::Vector2d at_min = Eigen::Vector2d::Zero(), at_max = Eigen::Vector2d::Zero();
  void Consider(const Quadratic& q, const Eigen::Vector2d& l) {
    const double v = q(l.x(), l.y());
    if (v < min) min = v, at_min = l;
    if (v > max) max = v, at_max = l;
  }
};

// the exact min and max of a quadratic over the triangle: at a corner, at an edge's stationary
// point, or at the interior stationary point
Extremes OnTriangle(const Quadratic& q) {
  Extremes e;
  const Eigen::Vector2d corners[3] = {{0, 0}, {1, 0}, {0, 1}};
  for (int i = 0; i < 3; ++i) {
    const Eigen::Vector2d& A = corners[i];
    const Eigen::Vector2d& B = corners[(i + 1) % 3];
    e.Consider(q, A);
    const double g0 = q(A.x(), A.y()), g1 = q(B.x(), B.y());
    const Eigen::Vector2d M = 0.5 * (A + B);
    const double gamma = 2.0 * (g0 + g1 - 2.0 * q(M.x(), M.y()));
    const double beta = g1 - g0 - gamma;
    if (gamma != 0) {
      const double s = -beta / (2.0 * gamma);
      if (s > 0 && s < 1) e.Consider(q, A + s * (B - A));
    }
  }
  Eigen::Matrix2d H;
  H << 2 * q.c11, q.c12, q.c12, 2 * q.c22;
  const double det = H.determinant();
  if (std::abs(det) > 1e-300) {
    const Eigen::Vector2d l = H.inverse() * Eigen::Vector2d(-q.c1, -q.c2);
    if (l.x() > 0 && l.y() > 0 && l.x() + l.y() < 1) e.Consider(q, l);
  }
  return e;
}

struct UsedTriangle {
  Eigen::Vector3d P0, P1, P2;  // in A
  double weight;               // its area or projected area
};

// value with `decimals` places; what rounds to zero prints without a minus sign
std::string Fixed(double value, int decimals) {
  if (std::abs(value) < 0.5 * std::pow(10.0, -decimals)) value = 0;
  char buffer[64];
  std::snprintf(buffer, sizeof(buffer), "%.*f", decimals, value);
  return buffer;
}

}  // namespace

SurfaceAccuracy MeasureSurfaceAccuracy(const TriangleMesh& mesh, const Paraboloid& design,
                                       const SurfaceAccuracyOptions& options) {
  CheckParaboloid(design, "surface accuracy");
  const std::size_t vertices = mesh.vertex_count();
  if (mesh.indices.size() % 3 != 0) {
    throw InputError("surface accuracy: " + mesh.name + ": " + std::to_string(mesh.indices.size()) +
                     " indices is not a whole number of triangles");
  }
  for (std::uint32_t index : mesh.indices) {
    if (index >= vertices) {
      throw InputError("surface accuracy: " + mesh.name + ": index " + std::to_string(index) +
                       " is past the last of " + std::to_string(vertices) + " vertices");
    }
  }
  const Eigen::Isometry3d X_AM = design.X_MA.inverse();
  std::vector<Eigen::Vector3d> p_AV;
  p_AV.reserve(vertices);
  double scale = 1;  // the fit's radius scale, for a well-conditioned system
  for (const Eigen::Vector3f& p_MV : mesh.positions_mm) {
    if (!p_MV.allFinite()) throw InputError("surface accuracy: " + mesh.name + ": a vertex is not finite");
    p_AV.push_back(X_AM * p_MV.cast<double>());
    scale = std::max(scale, p_AV.back().head<2>().norm());
  }
  const double F = design.focal_length_mm;
  const double kappa = 1.0 / (4.0 * F);
  const Eigen::Vector4d design_fit(kappa, 0, 0, 0);

  // pass 1: mean, rms, path rms and extremes about the design; the normal equations of the fit
  SurfaceAccuracy out;
  std::vector<UsedTriangle> used;
  double sum_w = 0, sum_dz = 0, sum_dz2 = 0, sum_path2 = 0;
  Eigen::Matrix4d normal = Eigen::Matrix4d::Zero();
  Eigen::Vector4d rhs = Eigen::Vector4d::Zero();
  Extremes design_extremes;
  Eigen::Vector3d p_A_min = Eigen::Vector3d::Zero(), p_A_max = Eigen::Vector3d::Zero();
  for (std::size_t t = 0; t < mesh.triangle_count(); ++t) {
    const Eigen::Vector3d& P0 = p_AV[mesh.indices[3 * t]];
    const Eigen::Vector3d& P1 = p_AV[mesh.indices[3 * t + 1]];
    const Eigen::Vector3d& P2 = p_AV[mesh.indices[3 * t + 2]];
    if (((P0 + P1 + P2) / 3.0).head<2>().norm() > options.aperture_radius_mm) continue;
    const Eigen::Vector3d cross = (P1 - P0).cross(P2 - P0);
    const double w = 0.5 * (options.weighting == AreaWeighting::kAperture ? std::abs(cross.z())
                                                                           : cross.norm());
    if (!(w > 0)) continue;
    used.push_back({P0, P1, P2, w});
    for (const TrianglePoint& q : DunavantDegree4()) {
      const Eigen::Vector3d p = q.b0 * P0 + q.b1 * P1 + q.b2 * P2;
      const double r2 = p.head<2>().squaredNorm();
      const double dz = p.z() - kappa * r2;
      const double path = dz * HalfPathWeight(design, std::sqrt(r2));
      const double wq = w * q.weight;
      sum_w += wq;
      sum_dz += wq * dz;
      sum_dz2 += wq * dz * dz;
      sum_path2 += wq * path * path;
      const Eigen::Vector4d phi(r2 / (scale * scale), p.x() / scale, p.y() / scale, 1.0);
      normal += wq * phi * phi.transpose();
      rhs += wq * p.z() * phi;
    }
    const Extremes e = OnTriangle(ResidualOnTriangle(P0, P1, P2, design_fit));
    const auto at = [&](const Eigen::Vector2d& l) { return P0 + l.x() * (P1 - P0) + l.y() * (P2 - P0); };
    if (e.min < design_extremes.min) design_extremes.min = e.min, p_A_min = at(e.at_min);
    if (e.max > design_extremes.max) design_extremes.max = e.max, p_A_max = at(e.at_max);
  }
  if (used.empty()) {
    throw InputError("surface accuracy: " + mesh.name + ": no triangle with area inside the aperture");
  }
  out.triangles = static_cast<int>(used.size());
  out.area_mm2 = sum_w;
  out.design_mean_mm = sum_dz / sum_w;
  out.design_rms_mm = std::sqrt(sum_dz2 / sum_w);
  out.design_path_rms_mm = std::sqrt(sum_path2 / sum_w);
  out.design_min_mm = design_extremes.min;
  out.design_max_mm = design_extremes.max;
  const bool max_is_peak = design_extremes.max >= -design_extremes.min;
  out.design_peak_mm = max_is_peak ? design_extremes.max : -design_extremes.min;
  out.p_M_design_peak = design.X_MA * (max_is_peak ? p_A_max : p_A_min);

  // the fit z ~ a r^2 + bx x + by y + c: paraboloids whose axis is parallel to the design's, with
  // focal length 1 / (4 a) and vertex (-bx / 2a, -by / 2a, c - a (x0^2 + y0^2)); minimum-norm
  // least squares, so a mesh too thin to fix every parameter still gets an answer
  const Eigen::Vector4d scaled = normal.completeOrthogonalDecomposition().solve(rhs);
  const Eigen::Vector4d fit(scaled[0] / (scale * scale), scaled[1] / scale, scaled[2] / scale, scaled[3]);
  out.best_fit = design;
  if (fit[0] > 0) {
    const double x0 = -fit[1] / (2 * fit[0]), y0 = -fit[2] / (2 * fit[0]);
    out.best_fit_vertex_shift_mm = Eigen::Vector3d(x0, y0, fit[3] - fit[0] * (x0 * x0 + y0 * y0));
    out.best_fit.focal_length_mm = 1.0 / (4.0 * fit[0]);
    out.best_fit.X_MA = design.X_MA * Eigen::Translation3d(out.best_fit_vertex_shift_mm);
  } else {
    out.best_fit.focal_length_mm = std::numeric_limits<double>::infinity();
  }

  // pass 2: about the best fit
  double sum_res2 = 0, sum_res_path2 = 0;
  for (const UsedTriangle& tri : used) {
    for (const TrianglePoint& q : DunavantDegree4()) {
      const Eigen::Vector3d p = q.b0 * tri.P0 + q.b1 * tri.P1 + q.b2 * tri.P2;
      const double r2 = p.head<2>().squaredNorm();
      const double res = p.z() - fit[0] * r2 - fit[1] * p.x() - fit[2] * p.y() - fit[3];
      const double path = res * HalfPathWeight(design, std::sqrt(r2));
      sum_res2 += tri.weight * q.weight * res * res;
      sum_res_path2 += tri.weight * q.weight * path * path;
    }
    const Extremes e = OnTriangle(ResidualOnTriangle(tri.P0, tri.P1, tri.P2, fit));
    out.best_fit_peak_mm = std::max({out.best_fit_peak_mm, e.max, -e.min});
  }
  out.best_fit_rms_mm = std::sqrt(sum_res2 / sum_w);
  out.best_fit_path_rms_mm = std::sqrt(sum_res_path2 / sum_w);
  return out;
}

SurfaceAccuracyReport ReportSurfaceAccuracy(const TriangleMesh& mesh, const Paraboloid& design,
                                            const SurfaceAccuracyReportSettings& settings) {
  if (!(settings.aperture_diameter_mm > 0) || settings.ribs < 3) {
    throw InputError("surface accuracy report: needs D > 0 and at least 3 ribs, got D = " +
                     std::to_string(settings.aperture_diameter_mm) + " mm, N = " +
                     std::to_string(settings.ribs));
  }
  SurfaceAccuracyReport r;
  r.measured = MeasureSurfaceAccuracy(mesh, design, settings.measure);
  r.aperture_diameter_mm = settings.aperture_diameter_mm;
  r.focal_length_mm = design.focal_length_mm;
  r.ribs = settings.ribs;
  r.closed_form_design_rms_mm = FlatGoreDesignRmsMm(r.aperture_diameter_mm, r.focal_length_mm, r.ribs);
  r.closed_form_best_fit_rms_mm = FlatGoreBestFitRmsMm(r.aperture_diameter_mm, r.focal_length_mm, r.ribs);
  r.frequency_GHz = settings.frequency_GHz;
  r.wavelength_mm = WavelengthMm(settings.frequency_GHz);
  r.aperture_efficiency = settings.aperture_efficiency;
  r.ideal_gain_dBi = ApertureGainDbi(r.aperture_diameter_mm, r.aperture_efficiency, r.frequency_GHz);
  r.ruze_loss_design_dB = RuzeLossDb(r.measured.design_path_rms_mm, r.frequency_GHz);
  r.ruze_loss_best_fit_dB = RuzeLossDb(r.measured.best_fit_path_rms_mm, r.frequency_GHz);
  r.gain_dBi = r.ideal_gain_dBi - r.ruze_loss_best_fit_dB;
  r.ruze_in_range = r.measured.best_fit_path_rms_mm <= r.wavelength_mm / 10;
  return r;
}

std::string FormatSurfaceAccuracyReport(const SurfaceAccuracyReport& r) {
  const SurfaceAccuracy& m = r.measured;
  const Eigen::Vector3d& v = m.best_fit_vertex_shift_mm;
  std::string s;
  s += "  reflector: " + std::to_string(m.triangles) + " triangles, area " + Fixed(m.area_mm2 / 1e6, 4) +
       " m^2; D = " + Fixed(r.aperture_diameter_mm, 1) + " mm, F = " + Fixed(r.focal_length_mm, 1) +
       " mm, N = " + std::to_string(r.ribs) + "\n";
  s += "  axial deviation from the design paraboloid: rms " + Fixed(m.design_rms_mm, 4) +
       " mm (flat gores, small-angle: " + Fixed(r.closed_form_design_rms_mm, 4) + "), mean " +
       Fixed(m.design_mean_mm, 4) + " mm, peak " + Fixed(m.design_peak_mm, 4) + " mm\n";
  s += "  about the best fit (F = " + Fixed(m.best_fit.focal_length_mm, 3) + " mm, vertex shift " +
       Fixed(v.x(), 4) + " " + Fixed(v.y(), 4) + " " + Fixed(v.z(), 4) + " mm): rms " +
       Fixed(m.best_fit_rms_mm, 4) + " mm (small-angle: " + Fixed(r.closed_form_best_fit_rms_mm, 4) +
       "), peak " + Fixed(m.best_fit_peak_mm, 4) + " mm\n";
  s += "  half-path rms: " + Fixed(m.design_path_rms_mm, 4) + " mm, best fit " +
       Fixed(m.best_fit_path_rms_mm, 4) + " mm\n";
  s += "  gain at " + Fixed(r.frequency_GHz, 3) + " GHz (lambda " + Fixed(r.wavelength_mm, 3) +
       " mm, e_a " + Fixed(r.aperture_efficiency, 2) + "): ideal " + Fixed(r.ideal_gain_dBi, 2) +
       " dBi, Ruze loss " + Fixed(r.ruze_loss_best_fit_dB, 3) + " dB refocused (" +
       Fixed(r.ruze_loss_design_dB, 3) + " dB at the design focus), " + Fixed(r.gain_dBi, 2) + " dBi" +
       (r.ruze_in_range ? "" : " (eps > lambda / 10: past the small-error range of Ruze's equation)") + "\n";
  return s;
}

}  // namespace unfurl
