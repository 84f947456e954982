#pragma once
// A power law y = c x^b through points whose y is known to within a bracket (a transition of
// state located between two runs): a weighted straight line through (ln x, ln y) with its 95 %
// interval of the exponent b.
//
// Each point's ln y is the middle of its bracket [ln lo, ln hi] and its standard uncertainty
// (ln hi - ln lo)/sqrt(12), that of a value anywhere in the bracket with equal chance. The line
// is the weighted least-squares fit; b's standard error is sqrt((X^T W X)^-1)_bb, multiplied by
// sqrt(chi^2 / (n - 2)) when the points scatter more than their brackets say (chi^2 / (n - 2) >
// 1), so that the interval covers both. The 95 % interval is b -/+ t_{0.975, n-2} times it.

#include <span>
#include <string>

namespace boidloop {

struct PowerLawFit {
  bool ok = false;
  std::string reason;  // why there is no fit (fewer than 3 points, a value <= 0)
  int n = 0;
  double exponent = 0, exponent_err = 0;    // b and its standard error
  double exponent_lo = 0, exponent_hi = 0;  // its 95 % interval
  double prefactor = 0;                     // c
  double chi2 = 0;                          // of the weighted fit, n - 2 degrees of freedom
};

/// The 0.975 quantile of Student's t with `dof` >= 1 degrees of freedom (to 3 decimals up to 30,
/// then a Cornish-Fisher expansion, within 1e-4).
double student_t_975(int dof);

/// Fits y = c x^b to x_i > 0 and y_i in [y_lo_i, y_hi_i] (0 < lo <= hi; lo = hi is an exact
/// value, given the smallest uncertainty of the others, or 1e-3 in ln when all are exact).
PowerLawFit fit_power_law(std::span<const double> x, std::span<const double> y_lo,
                          std::span<const double> y_hi);

}  // namespace boidloop
