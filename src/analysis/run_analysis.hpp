#pragma once
// What the samples of a run say: time averages over the window, the classification, the
// boundary's dominant mode, the growth rates of the Fig. 4 band sums, and what the linear theory
// of Sec. III C predicts for the run's parameters.

#include <limits>
#include <span>

#include "analysis/classify.hpp"
#include "analysis/growth_fit.hpp"
#include "analysis/msd.hpp"

namespace boidloop {

/// Means over the window of every observable and of the Fig. 4 band sums.
struct WindowMeans {
  double t_start = 0, t_end = 0;
  int n_samples = 0;
  Observables obs;        // each field the window mean (escaped, loop_crossed: the largest)
  double band_3_7 = 0;    // <sum_{m=3..7} A_m / R>
  double band_10_20 = 0;  // <sum_{m=10..20} A_m / R>
};

struct LinearTheory {
  double k_crit_R = 0;  // Eq. (25), beta_swim = 0
  double lambda_crit_over_R = 0;
  double lambda_crit_eq27 = 0;  // Eq. (27)
  double m_crit = 0;            // the mode number of lambda_crit on the loop: k_crit R
  // delta_lag that Eq. (31) needs for each measured growth rate (NaN without growth).
  double delta_lag_3_7 = 0, delta_lag_10_20 = 0;
};

/// The loop as a swimmer, over every sample of the run (docs/model.md, Extensions).
struct Locomotion {
  double mean_centroid_speed = 0;  // <|U|>, U the centroid's velocity (mean node velocity), v0
  double displacement_x = 0, displacement_y = 0;  // centroid, last sample minus first, R
  double net_displacement = 0;                    // |displacement|
  double rotation_rate = 0;  // <node_spin>: mean angular velocity of the nodes about it, 1/t_R
  MsdCurve msd;              // of the centroid
  PersistenceFit fit;        // of msd
};

struct RunAnalysis {
  WindowMeans means;
  Classification classification;
  DominantMode dominant;   // of the window-mean spectrum, m >= 2
  GrowthFit growth_3_7;    // of ln(sum_{m=3..7} A_m/R) over the whole run, Fig. 4(a)
  GrowthFit growth_10_20;  // Fig. 4(b)
  LinearTheory theory;
  // t of the first sample whose loop crossed itself; NaN: none.
  double loop_crossed_at = std::numeric_limits<double>::quiet_NaN();
  Locomotion locomotion;
};

/// The analysis of `samples` (increasing t) with the [analysis] keys of `p`.
RunAnalysis analyze_run(const Params& p, std::span<const ClassifySample> samples);

}  // namespace boidloop
