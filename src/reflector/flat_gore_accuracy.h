// Surface accuracy of ideal flat (ruled) gores between N parabolic ribs: the small-angle closed
// forms and their exact values by a 1-D integral (derivations: docs/surface-accuracy.md).
#pragma once

#include "reflector/paraboloid.h"

namespace unfurl {

// delta = pi^2 D^2 / (4 sqrt(90) N^2 F): aperture-weighted rms of the axial deviation of flat gores
// from the paraboloid, small-angle (sin(pi / N) ~ pi / N), ribs from the axis to the rim at D / 2.
double FlatGoreDesignRmsMm(double D_mm, double F_mm, int ribs);

// delta_bf = pi^2 D^2 / (4 sqrt(540) N^2 F) = delta / sqrt(6): the same about the best-fit
// paraboloid (a focal length change absorbs the mean deviation at each radius; small-angle).
double FlatGoreBestFitRmsMm(double D_mm, double F_mm, int ribs);

struct FlatGoreAccuracy {
  double area_mm2 = 0;        // of all N gores, weighted as asked
  double design_mean_mm = 0;  // mean axial deviation (the gores lie toward the focus)
  double design_rms_mm = 0;
  double best_fit_rms_mm = 0;
  double best_fit_focal_length_mm = 0;
  double best_fit_vertex_shift_mm = 0;  // along the axis; no lateral shift by symmetry
};

// Exact values for the continuous ruled gores (straight lines between points of equal radius)
// between N >= 3 ribs whose edges lie on z = r^2 / (4 F) from rib radius r0 to R, no small-angle
// approximation: the inner integral across a gore is done in closed form, the outer one along the
// gore by composite Gauss-Legendre (exact for kAperture, whose integrand is a polynomial). The
// best fit is over focal length and vertex shift (a lateral shift is zero by symmetry). Throws
// InputError unless F > 0, 0 <= r0 < R and N >= 3.
FlatGoreAccuracy IdealFlatGoreAccuracy(double F_mm, double r0_mm, double R_mm, int ribs,
                                       AreaWeighting weighting);

}  // namespace unfurl
