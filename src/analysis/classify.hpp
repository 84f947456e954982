#pragma once
// The state of a run over a time window (Sec. III): the flock is a gas, circulating or a bullet,
// the boundary a circle, an oval, a sprocket or irregular, and rotating or not. The paper
// classified by eye; the thresholds start from those of the authors' C classifier and are
// calibrated in docs/classification.md, averaged over a window of samples, not read off one frame.
// Every label comes with the numbers behind it, and a window that cannot be judged is
// "unclassified" with a reason.
//
// Rules, on window means (<.>) of the samples. Each flock label has its own rule, none is what is
// left over; a window that fits none of them, or more than one, is unclassified with the reason:
//   flock    gas          <polarization> < gas_polarization and not at the loop and turning
//                         (the circulating rule's first two conditions fail)
//            circulating  |<boid_tangential>| > circulating_tangential, <border_fraction> >
//                         circulating_border (a circulating flock is pressed against the loop; a
//                         gas that drifts round fills the disc) and |<boid_tangential>| >
//                         <polarization> (it turns more than it travels)
//            bullet       <dispersion> < bullet_dispersion and <polarization> > bullet_polarization
//            sloshing     <polarization> > sloshing_polarization, <dispersion> >=
//                         bullet_dispersion and <polarization> >= |<boid_tangential>|: an aligned
//                         flock, not jammed, that travels more than it turns (it sweeps from one
//                         side of the loop to the other)
//   boundary from the window mean a_m = <A_m / A_0> of each mode m >= 2 (amplitudes, so a shape
//            that turns keeps its spectrum), with m* the largest and a_2nd the next largest:
//            circle       a_m* < circle_max
//            oval         m* = 2
//            sprocket     m* >= 3, a_m* >= sprocket_min and a_m* >= sprocket_dominance a_2nd
//            irregular    otherwise
//            rotating     |<node_tangential>| > rotating_tangential
//   unclassified          a boid escaped in some sample, a non-finite number, or a window shorter
//                         than min_duration or with fewer than min_samples samples (flock and
//                         boundary); no flock rule or several (flock only); or another analysis
//                         rejects the run (mark_unclassified).

#include <array>
#include <cstdint>
#include <span>
#include <string>
#include <string_view>
#include <vector>

#include "analysis/boundary_modes.hpp"
#include "analysis/observables.hpp"
#include "core/params.hpp"

namespace boidloop {

/// The flock labels, "unclassified" last.
inline constexpr std::array<std::string_view, 5> kFlockLabels{"gas", "circulating", "bullet",
                                                              "sloshing", "unclassified"};

struct ClassifyThresholds {
  double gas_polarization = 0.3;
  double bullet_dispersion = 0.2;  // v0
  double bullet_polarization = 0.4;
  double sloshing_polarization = 0.5;
  double circulating_tangential = 0.2;  // v0
  double circulating_border = 0.25;     // fraction of boids within border_band of the loop
  double circle_max = 0.02;             // A_m / A_0
  double sprocket_min = 0.07;           // A_m / A_0
  double sprocket_dominance = 1.5;      // A_m* / (second largest A_m)
  double rotating_tangential = 0.03;    // v0
  double min_duration = 5.0;            // t_R
  int min_samples = 10;
};

/// One sample of a run: what the classifier reads.
struct ClassifySample {
  std::int64_t step = 0;
  double t = 0;
  Observables obs;
  BoundaryModes modes;
};

/// The sample of `s` at time t.
ClassifySample make_sample(const State& s, double t, int m_max = 40,
                           const ObserveOptions& opt = {});

/// The thresholds that `p`'s [analysis] keys set.
ClassifyThresholds thresholds_from(const Params& p);

/// The samples with t >= t_last - t_window (samples in increasing t).
std::span<const ClassifySample> window_of(std::span<const ClassifySample> samples,
                                          double t_window = 10.0);

struct Classification {
  std::string flock;     // one of kFlockLabels
  std::string boundary;  // "circle", "oval", "sprocket", "irregular" or "unclassified"
  int sprocket_m = 0;    // m* of a sprocket, else 0
  bool boundary_rotating = false;
  std::string reason;  // why unclassified, with the numbers; empty otherwise

  // The numbers behind the labels.
  double t_start = 0, t_end = 0;
  int n_samples = 0;
  int max_escaped = 0;  // largest number of escaped boids in a sample
  double polarization = 0, dispersion = 0, boid_tangential = 0, angular_momentum = 0;
  double node_tangential = 0, border_fraction = 0;
  int dominant_m = 0;            // m* (0 when no mode m >= 2 is measured)
  double dominant_relative = 0;  // a_m*
  double second_relative = 0;    // a_2nd
  ClassifyThresholds thresholds;
};

Classification classify(std::span<const ClassifySample> window, const ClassifyThresholds& th = {});

/// The flock label of window means alone (c's polarization, dispersion, boid_tangential and
/// border_fraction): sets c.flock, and adds to c.reason why it is unclassified.
void label_flock(Classification& c, const ClassifyThresholds& th);

/// Another analysis rejects the run (e.g. a loop that crosses itself has no inside): flock and
/// boundary become unclassified, `why` is added to the reason, the numbers stay.
void mark_unclassified(Classification& c, std::string_view why);

/// Replaces the boundary's shape label with "unclassified" and adds `why` to the reason (the flock
/// keeps its label): for a run whose loop crossed itself, which has no shape of a boundary.
void unclassify_boundary(Classification& c, const std::string& why);

}  // namespace boidloop
