// Dunavant's degree-4 rule: exact for every monomial up to degree 4, not for degree 5.
#include "reflector/triangle_quadrature.h"

#include <gtest/gtest.h>

#include <cmath>

namespace unfurl {
namespace {

double Factorial(int n) { return n <= 1 ? 1.0 : n * Factorial(n - 1); }

// the rule's integral of x^p y^q over the triangle (0,0), (1,0), (0,1), of area 1/2
double RuleIntegral(int p, int q) {
  double sum = 0;
  for (const TrianglePoint& t : DunavantDegree4()) sum += t.weight * std::pow(t.b1, p) * std::pow(t.b2, q);
  return 0.5 * sum;
}

TEST(TriangleQuadratureTest, ExactUpToDegreeFour) {
  double weights = 0;
  for (const TrianglePoint& t : DunavantDegree4()) {
    weights += t.weight;
    EXPECT_NEAR(t.b0 + t.b1 + t.b2, 1.0, 1e-15);
  }
  EXPECT_NEAR(weights, 1.0, 1e-14);
  for (int p = 0; p <= 4; ++p) {
    for (int q = 0; p + q <= 4; ++q) {
      const double exact = Factorial(p) * Factorial(q) / Factorial(p + q + 2);  // x^p y^q over T
      EXPECT_NEAR(RuleIntegral(p, q) / exact, 1.0, 1e-13) << "x^" << p << " y^" << q;
    }
  }
  EXPECT_GT(std::abs(RuleIntegral(5, 0) / (Factorial(5) / Factorial(7)) - 1.0), 1e-4);
}

}  // namespace
}  // namespace unfurl
