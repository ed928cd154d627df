// Dunavant's 6-point rule for a triangle, exact for polynomials of degree 4: the square of a
// quadratic, such as a flat facet's axial deviation from a paraboloid (docs/surface-accuracy.md).
#pragma once

#include <array>

namespace unfurl {

// A point in barycentric coordinates (b0 + b1 + b2 = 1) with its weight; weights sum to 1, so
// the integral over a triangle of area a is a * sum(weight * f(point)).
struct TrianglePoint {
  double b0, b1, b2, weight;
};

// D. A. Dunavant, "High degree efficient symmetrical Gaussian quadrature rules for the triangle",
// Int. J. Numer. Meth. Eng. 21 (1985) 1129-1148, table for degree 4.
inline const std::array<TrianglePoint, 6>& DunavantDegree4() {
  constexpr double a1 = 0.445948490915965, b1 = 1.0 - 2.0 * a1, w1 = 0.223381589678011;
  constexpr double a2 = 0.091576213509771, b2 = 1.0 - 2.0 * a2, w2 = 0.109951743655322;
  static const std::array<TrianglePoint, 6> points = {{{b1, a1, a1, w1},
                                                       {a1, b1, a1, w1},
                                                       {a1, a1, b1, w1},
                                                       {b2, a2, a2, w2},
                                                       {a2, b2, a2, w2},
                                                       {a2, a2, b2, w2}}};
  return points;
}

}  // namespace unfurl
