#pragma once
// The exponential growth rate of a boundary band sum, y(t) = ln(sum A_m / R) (Fig. 4, Sec. III C;
// the paper reads gamma t_R ~ 0.2 off the slope of the red line of Fig. 4), found without
// hand-picking the window.
//
// Method.
//  1. Series longer than max_points are first averaged in blocks of consecutive samples.
//  2. y is smoothed by a running mean of 2 smooth_half_width + 1 samples; the smoothed copy
//     chooses the window, the unsmoothed data give gamma and its error.
//  3. Every window [t_i, t_j] of at least min_duration is fitted by least squares. A window is a
//     growth window when
//       - its rise b (t_j - t_i) >= min_rise (in e-folds; b the slope),
//       - R^2 >= min_r2, and
//       - its slope is steady: the slope of each third of the window differs from b by at most
//         max(max_slope_change |b|, z sigma), sigma the standard error of that third's slope from
//         its unsmoothed residuals. This keeps the window out of the bends where the growth starts
//         and saturates (an S-shaped curve passes a test of two halves, not of three thirds).
//  4. Of the growth windows, the straightest, the one with the largest R^2, is chosen. R^2 =
//     1 - SSR/SST grows with the window while y stays on a line (the rise grows, the noise does
//     not) and falls once the window reaches a bend, so the window is as long as the noise allows
//     and no longer. gamma is the slope of the unsmoothed data in it and gamma_err the standard
//     error of that slope from the residuals (a white-noise estimate: correlated fluctuations make
//     the true error larger).
//  5. No growth window at all is reported as growth = false with a reason; a flat or decaying
//     series has none.
// At a bend the local slope of ln A falls smoothly, so any straight-line window underestimates
// the peak rate a little: for a logistic e^{gamma t} / (1 + A0 (e^{gamma t} - 1) / A_sat) with
// A_sat / A0 = 1000 and noise 0.05 the estimate is about 2% low.

#include <span>
#include <string>

namespace boidloop {

struct GrowthFitOptions {
  double min_duration = 3.0;       // shortest window / t_R
  double min_rise = 1.0;           // smallest rise gamma (t_end - t_start): one e-fold
  double min_r2 = 0.9;             // smallest R^2 of the line through the window
  double max_slope_change = 0.05;  // allowed relative difference of a third's slope from b
  double z = 2.0;                  // ... or this many standard errors of the third's slope
  int smooth_half_width = 2;       // running mean over 5 samples
  int max_points = 2000;           // longer series are block-averaged down to at most this
};

struct GrowthFit {
  bool growth = false;
  double gamma = 0;      // growth rate * t_R, the slope of y in the window
  double gamma_err = 0;  // its standard error
  double t_start = 0, t_end = 0;
  std::string reason;  // why there is no growth; empty when there is
  double rise = 0;     // gamma (t_end - t_start)
  double r2 = 0;       // R^2 of the line through the window (smoothed data)
  int n_points = 0;    // samples in the window (after block averaging)
};

/// The growth window and rate of y(t). t must increase strictly; t and y have the same length.
GrowthFit fit_growth(std::span<const double> t, std::span<const double> y,
                     const GrowthFitOptions& opt = {});

}  // namespace boidloop
