// Flat-gore surface accuracy: closed forms and the exact 1-D integral (docs/surface-accuracy.md).
#include "reflector/flat_gore_accuracy.h"

#include <cmath>
#include <string>
#include <vector>

#include "core/error.h"

namespace unfurl {

namespace {

constexpr double kPi = 3.14159265358979323846;

// Gauss-Legendre nodes and weights on [-1, 1] by Newton's method on P_n (Numerical Recipes' gauleg)
struct GaussRule {
  std::vector<double> x, w;
};

GaussRule GaussLegendre(int n) {
  GaussRule rule{std::vector<double>(n), std::vector<double>(n)};
  for (int i = 0; i < (n + 1) / 2; ++i) {
    double z = std::cos(kPi * (i + 0.75) / (n + 0.5));
    double dp = 1;
    for (int iteration = 0; iteration < 100; ++iteration) {
      double p1 = 1, p2 = 0;
      for (int j = 1; j <= n; ++j) {
        const double p3 = p2;
        p2 = p1;
        p1 = ((2.0 * j - 1.0) * z * p2 - (j - 1.0) * p3) / j;
      }
      dp = n * (z * p1 - p2) / (z * z - 1.0);
      const double step = p1 / dp;
      z -= step;
      if (std::abs(step) < 1e-16) break;
    }
    rule.x[i] = -z;
    rule.x[n - 1 - i] = z;
    rule.w[i] = rule.w[n - 1 - i] = 2.0 / ((1.0 - z * z) * dp * dp);
  }
  return rule;
}

// Integrals over one gore's cross-section at bisector coordinate x, |y| <= x tan(alpha), of the
// powers of y the deviation e = E0 + E2 y^2 and the fit functions r^2 = x^2 + y^2 and 1 need.
struct Section {
  double I0, I2, I4;  // integral of y^0, y^2, y^4 dy
};

Section At(double x, double tan_alpha) {
  const double h = x * tan_alpha;
  return {2.0 * h, 2.0 * h * h * h / 3.0, 2.0 * h * h * h * h * h / 5.0};
}

}  // namespace

double FlatGoreDesignRmsMm(double D_mm, double F_mm, int ribs) {
  return kPi * kPi * D_mm * D_mm / (4.0 * std::sqrt(90.0) * ribs * ribs * F_mm);
}

double FlatGoreBestFitRmsMm(double D_mm, double F_mm, int ribs) {
  return kPi * kPi * D_mm * D_mm / (4.0 * std::sqrt(540.0) * ribs * ribs * F_mm);
}

FlatGoreAccuracy IdealFlatGoreAccuracy(double F_mm, double r0_mm, double R_mm, int ribs,
                                       AreaWeighting weighting) {
  if (!(F_mm > 0) || !(r0_mm >= 0) || !(R_mm > r0_mm) || !std::isfinite(F_mm + R_mm) || ribs < 3) {
    throw InputError("flat gores: need F > 0, 0 <= r0 < R and at least 3 ribs, got F = " +
                     std::to_string(F_mm) + ", r0 = " + std::to_string(r0_mm) + ", R = " +
                     std::to_string(R_mm) + ", N = " + std::to_string(ribs));
  }
  // one gore in its own aperture coordinates: x along the bisector, y across; the ruled surface is
  // the parabolic cylinder z = x^2 / (4 F cos^2 alpha), so e = (x^2 tan^2 alpha - y^2) / (4 F)
  const double alpha = kPi / ribs;
  const double tan_alpha = std::tan(alpha), cos2 = std::cos(alpha) * std::cos(alpha);
  const double x0 = r0_mm * std::cos(alpha), x1 = R_mm * std::cos(alpha);
  const double E2 = -1.0 / (4.0 * F_mm);
  const GaussRule rule = GaussLegendre(16);
  constexpr int kPanels = 32;

  // calls f(x, weight dx) at every node of the composite rule
  auto integrate = [&](auto&& f) {
    const double panel = (x1 - x0) / kPanels;
    for (int p = 0; p < kPanels; ++p) {
      for (std::size_t q = 0; q < rule.x.size(); ++q) {
        const double x = x0 + panel * (p + 0.5 * (rule.x[q] + 1.0));
        double w = 0.5 * panel * rule.w[q];
        if (weighting == AreaWeighting::kSurface) {
          const double slope = x / (2.0 * F_mm * cos2);
          w *= std::sqrt(1.0 + slope * slope);
        }
        f(x, w);
      }
    }
  };

  // moments for the least-squares fit e ~ A r^2 + C
  double m00 = 0, m01 = 0, m11 = 0, rhs0 = 0, rhs1 = 0, e1 = 0, e2 = 0;
  integrate([&](double x, double w) {
    const Section s = At(x, tan_alpha);
    const double x2 = x * x, E0 = x2 * tan_alpha * tan_alpha / (4.0 * F_mm);
    m00 += w * s.I0;
    m01 += w * (x2 * s.I0 + s.I2);
    m11 += w * (x2 * x2 * s.I0 + 2.0 * x2 * s.I2 + s.I4);
    rhs0 += w * (E0 * s.I0 + E2 * s.I2);
    rhs1 += w * (E0 * x2 * s.I0 + (E0 + E2 * x2) * s.I2 + E2 * s.I4);
    e1 += w * (E0 * s.I0 + E2 * s.I2);
    e2 += w * (E0 * E0 * s.I0 + 2.0 * E0 * E2 * s.I2 + E2 * E2 * s.I4);
  });
  const double det = m11 * m00 - m01 * m01;
  const double A = (rhs1 * m00 - m01 * rhs0) / det;
  const double C = (m11 * rhs0 - m01 * rhs1) / det;

  // the residual e - A r^2 - C = P(x) + Q y^2, integrated directly (no cancellation)
  double residual2 = 0;
  integrate([&](double x, double w) {
    const Section s = At(x, tan_alpha);
    const double x2 = x * x;
    const double P = x2 * tan_alpha * tan_alpha / (4.0 * F_mm) - A * x2 - C, Q = E2 - A;
    residual2 += w * (P * P * s.I0 + 2.0 * P * Q * s.I2 + Q * Q * s.I4);
  });

  FlatGoreAccuracy out;
  out.area_mm2 = ribs * m00;
  out.design_mean_mm = e1 / m00;
  out.design_rms_mm = std::sqrt(e2 / m00);
  out.best_fit_rms_mm = std::sqrt(residual2 / m00);
  out.best_fit_focal_length_mm = 1.0 / (4.0 * (1.0 / (4.0 * F_mm) + A));
  out.best_fit_vertex_shift_mm = C;
  return out;
}

}  // namespace unfurl
