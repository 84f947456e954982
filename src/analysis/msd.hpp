#pragma once
// The loop as a swimmer (docs/model.md, Extensions): the mean-squared displacement of the node
// centroid against lag, and its fit by a persistent random walk in 2D,
//   MSD(tau) = 2 v_p^2 tau_p^2 (tau/tau_p - 1 + e^{-tau/tau_p}),   D_eff = v_p^2 tau_p / 2,
// ballistic (v_p^2 tau^2) below the persistence time tau_p and diffusive (4 D_eff tau) above.

#include <span>
#include <string>
#include <vector>

namespace boidloop {

/// MSD at a set of lags of a track sampled at even intervals dt_sample.
struct MsdCurve {
  std::vector<double> lag;  // t_R
  std::vector<double> msd;  // R^2: the mean over every pair of samples that far apart
  std::vector<int> pairs;   // how many pairs each mean is over
  double dt_sample = 0;     // the spacing of the samples
};

/// The longest lag used, as a fraction of the track's duration: beyond it the mean is over few
/// independent stretches of the track and is too noisy to fit.
inline constexpr double kMsdMaxLagFraction = 0.1;

/// About this many lags, spaced evenly in log(lag) from one sample to the longest: each decade
/// weighs the same in the fit, where every lag would let the long ones (most of them) decide it.
inline constexpr int kMsdLags = 40;

/// The MSD of the track (x[k], y[k]) sampled every dt_sample at distinct whole numbers of samples
/// from 1 to kMsdMaxLagFraction of the track (at least 1). Empty for fewer than 3 samples.
MsdCurve mean_squared_displacement(std::span<const double> x, std::span<const double> y,
                                   double dt_sample);

/// The persistent random walk's MSD at lag tau.
double persistent_walk_msd(double tau, double v_p, double tau_p);

struct PersistenceFit {
  bool ok = false;
  double tau_p = 0;                  // persistence time, t_R
  double v_p = 0;                    // speed, v0
  double d_eff = 0;                  // effective diffusion coefficient v_p^2 tau_p / 2, R^2 / t_R
  double rms_relative_residual = 0;  // weighted
  int n_lags = 0;
  double lag_min = 0, lag_max = 0;  // the lags fitted
  std::string reason;               // why not ok
};

/// Fits (v_p, tau_p) to the curve by least squares on the relative residuals (model - msd) / msd,
/// so that the short lags (of small MSD, which fix v_p) count as well as the long ones (which
/// fix D_eff), each weighted by the number of non-overlapping stretches of its lag in the track
/// (pairs / lag in samples; 1 where the curve has no pair counts): the relative variance of a
/// diffusive MSD grows in proportion to the lag. For a given tau_p the best v_p^2 is linear and has
/// a closed form, so the fit is a one-dimensional search over log tau_p: a scan over four decades
/// either side of the lags, then golden sections in the best interval; no starting guess to get
/// wrong. Not ok when fewer than 5 lags have a positive MSD, or when the best tau_p lies at the end
/// of the scan (a track that is still ballistic, or still diffusive, at every lag has no crossover
/// to locate).
PersistenceFit fit_persistent_walk(const MsdCurve& c);

}  // namespace boidloop
