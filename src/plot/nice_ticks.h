// "Nice" axis ticks (steps of 1, 2 or 5 times a power of ten) and how numbers are written on
// axes and in CSV, so that a label reads 0.3 and never 0.30000000000000004.
#pragma once

#include <string>
#include <vector>

namespace unfurl {

// An axis's range and its ticks, in data units.
struct AxisTicks {
  double lo = 0, hi = 1;       // the axis's range: the data's, widened to whole steps unless fixed
  double step = 0.1;           // 1, 2 or 5 times 10^k
  int decimals = 1;            // digits after the point that every label of this step needs
  std::vector<double> values;  // ascending, each within [lo, hi]
};

// Ticks for data spanning [lo, hi] (finite, lo <= hi), about `count_hint` of them (>= 2).
// An end that is fixed stays where it is and the ticks fall inside it; an end that is not is
// widened to the next whole step. A range of zero width is widened first (by 10 % of |lo|, or by 1
// at zero) at whichever ends are free. Both ends fixed requires lo < hi.
AxisTicks NiceTicks(double lo, double hi, int count_hint, bool fix_lo = false, bool fix_hi = false);

// A tick label with `decimals` digits after the point and a typographic minus (U+2212); never
// "-0". UTF-8.
std::string FormatTickLabel(double value, int decimals);

// The shortest decimal (printf %g, 1 to 17 significant digits) that reads back as exactly `value`,
// ASCII, for CSV: 0.1 + 0.2 gives "0.30000000000000004", 0.3 gives "0.3". Finite values only.
std::string FormatShortest(double value);

}  // namespace unfurl
