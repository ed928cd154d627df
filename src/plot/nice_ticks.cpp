// Nice ticks: of the steps m 10^k (m in 1, 2, 5) near the span over the hint, the one whose tick
// count is nearest the hint with the least empty axis; and the number formats of plots and CSV.
#include "plot/nice_ticks.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <limits>

namespace unfurl {

namespace {

// m 10^k, computed so that decimal steps are as exact as doubles allow (0.1, not 1 * 10^-1 rounded)
double StepValue(int mantissa, int exponent) {
  if (exponent >= 0) return mantissa * std::pow(10.0, exponent);
  return mantissa / std::pow(10.0, -exponent);
}

// the i-th multiple of m 10^k: dividing by the exact power of ten avoids 3 * 0.1 = 0.30000000000000004
double Multiple(long long i, int mantissa, int exponent) {
  const double n = static_cast<double>(i) * mantissa;
  if (exponent >= 0) return n * std::pow(10.0, exponent);
  return n / std::pow(10.0, -exponent);
}

}  // namespace

AxisTicks NiceTicks(double lo, double hi, int count_hint, bool fix_lo, bool fix_hi) {
  if (count_hint < 2) count_hint = 2;

  // a range of zero width gets room at its free ends
  if (!(hi > lo)) {
    const double widen = lo != 0 ? 0.1 * std::abs(lo) : 1.0;
    if (!fix_lo && !fix_hi) {
      lo -= widen;
      hi += widen;
    } else if (!fix_hi) {
      hi = lo + widen;
    } else {
      lo = hi - widen;
    }
  }

  const double span = hi - lo;
  const int k0 = static_cast<int>(std::floor(std::log10(span / count_hint)));
  const int mantissas[] = {1, 2, 5};
  constexpr double kSlack = 1e-9;  // in steps: 0.3 / 0.1 = 2.9999999999999996 counts as 3

  double best_cost = std::numeric_limits<double>::infinity();
  int best_m = 1, best_k = k0;
  long long best_i_lo = 0, best_i_hi = 0;
  // candidates in ascending step order, so that a tie keeps the finer step
  for (int k = k0 - 1; k <= k0 + 1; ++k) {
    for (int m : mantissas) {
      const double step = StepValue(m, k);
      const double a = lo / step, b = hi / step;
      const long long i_lo = static_cast<long long>(fix_lo ? std::ceil(a - kSlack) : std::floor(a + kSlack));
      const long long i_hi = static_cast<long long>(fix_hi ? std::floor(b + kSlack) : std::ceil(b - kSlack));
      const long long count = i_hi - i_lo + 1;
      const double axis_lo = fix_lo ? lo : Multiple(i_lo, m, k);
      const double axis_hi = fix_hi ? hi : Multiple(i_hi, m, k);
      // the count's distance from the hint, plus a penalty for axis left empty by the widening
      double cost = std::abs(static_cast<double>(count - count_hint)) +
                    2.0 * (1.0 - span / (axis_hi - axis_lo));
      if (count < 2) cost += 100;
      if (cost < best_cost - 1e-12) {
        best_cost = cost;
        best_m = m;
        best_k = k;
        best_i_lo = i_lo;
        best_i_hi = i_hi;
      }
    }
  }

  AxisTicks ticks;
  ticks.step = StepValue(best_m, best_k);
  ticks.decimals = best_k < 0 ? -best_k : 0;
  ticks.lo = fix_lo ? lo : Multiple(best_i_lo, best_m, best_k);
  ticks.hi = fix_hi ? hi : Multiple(best_i_hi, best_m, best_k);
  for (long long i = best_i_lo; i <= best_i_hi; ++i) {
    double v = Multiple(i, best_m, best_k);
    // a tick within rounding of a fixed end sits on it
    if (v < ticks.lo) v = ticks.lo;
    if (v > ticks.hi) v = ticks.hi;
    ticks.values.push_back(v);
  }
  return ticks;
}

std::string FormatTickLabel(double value, int decimals) {
  char buffer[64];
  std::snprintf(buffer, sizeof buffer, "%.*f", decimals, value);
  std::string s = buffer;
  if (s[0] != '-') return s;
  // "-0.00" is zero
  if (s.find_first_not_of("-0.") == std::string::npos) return s.substr(1);
  return "\u2212" + s.substr(1);
}

std::string FormatShortest(double value) {
  char buffer[64];
  // the fewest significant digits that read back exactly
  int digits = 1;
  for (; digits < 17; ++digits) {
    std::snprintf(buffer, sizeof buffer, "%.*e", digits - 1, value);
    if (std::strtod(buffer, nullptr) == value) break;
  }
  // written positionally where that is short enough, as 1e-20 otherwise
  const int exponent = value == 0 ? 0 : static_cast<int>(std::floor(std::log10(std::abs(value))));
  if (exponent >= -5 && exponent <= 16) {
    std::snprintf(buffer, sizeof buffer, "%.*f", std::max(0, digits - 1 - exponent), value);
    // log10 can be off by one next to a power of ten; the %e form is exact
    if (std::strtod(buffer, nullptr) == value) return buffer;
  }
  std::snprintf(buffer, sizeof buffer, "%.*e", digits - 1, value);
  return buffer;
}

}  // namespace unfurl
