// The deviation colour scale (colormap.h).
#include "animate/colormap.h"

#include <algorithm>
#include <cmath>

#include "animate/materials.h"

namespace unfurl {

Eigen::Vector3d ViridisSrgb(double t) {
  const double x = std::isfinite(t) ? std::clamp(t, 0.0, 1.0) * (kViridisSrgb.size() - 1) : 0.0;
  const std::size_t i = std::min(static_cast<std::size_t>(x), kViridisSrgb.size() - 2);
  const double w = x - static_cast<double>(i);
  Eigen::Vector3d c;
  for (int k = 0; k < 3; ++k) c[k] = (1 - w) * kViridisSrgb[i][static_cast<std::size_t>(k)] + w * kViridisSrgb[i + 1][static_cast<std::size_t>(k)];
  return c;
}

Eigen::Vector3f DeviationColor(double t) { return SrgbToLinear(ViridisSrgb(t)); }

}  // namespace unfurl
