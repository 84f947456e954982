#pragma once
// Sec. III C measured mode by mode in one run: for each boundary mode m, its growth rate, the
// frequencies of its two travelling parts relative to the loop's own rotation and the phase
// velocity of the stronger one, the swim pressure's in-phase and lagging response (beta_m,
// delta_m), and what the linear theory predicts with the measured tension, beta_m and delta_m:
// the discrete loop's solver (loop_stability.hpp) and Eq. (30).
//
// The window. The mode's growth window (mode_growth) when it has one, else the whole run. The
// frequencies are taken over the window; the loop's mean rotation Omega over it shifts a pattern
// that turns with the loop to omega + m Omega (mode_series_test), so omega - m Omega is the wave's
// frequency on the loop. The pressure response averages the trajectory frames in the window,
// whose states give both w_m and p_m.

#include <vector>

#include "analysis/loop_stability.hpp"
#include "analysis/mode_series.hpp"
#include "analysis/mode_waves.hpp"
#include "analysis/pressure_response.hpp"
#include "core/params.hpp"

namespace boidloop {

/// What one trajectory frame gives: its displacement and pressure modes and spring tension.
struct FrameModes {
  double t = 0;
  ModeVector w, p;
  double tension = 0;
};

/// The modes and tension of the state `s` (all pairs for the pressure: O(N_boids N_nodes)).
FrameModes frame_modes(const Model& model, const State& s, double t, int m_max = 40);

struct ModeMeasurement {
  int m = 0;
  GrowthFit growth;
  double t0 = 0, t1 = 0;      // the window
  double rotation = 0;        // Omega, the loop's mean angular velocity in the window
  ModeWave wave;              // frequencies relative to the loop (omega - m Omega)
  double omega = 0;           // the stronger part's frequency
  double phase_velocity = 0;  // omega R / m: > 0 counter-clockwise
  double along_flow = 0;      // phase_velocity times the flow's direction: > 0 with the boids
  PressureResponse response;  // beta_m, delta_m with the measured tension
  double delta_eq28 = 0;      // delta_m sign(v0 - along_flow): Eq. (28)'s delta_lag
  int frames = 0;             // trajectory frames in the window
  theory::Root solver;        // the bending root travelling as the wave does
  double gamma_eq30 = 0;      // Eq. (30) with the measured T, beta_m, delta_m
};

struct RunModes {
  double tension = 0;                  // mean spring tension over the frames
  double radius = 1;                   // mean c_0 over the samples
  std::vector<ModeMeasurement> modes;  // m = m_lo..m_hi
};

/// Every mode m_lo..m_hi of one run. flow_sign: the boids' direction of circulation (+1 counter-
/// clockwise, -1, or 0 when they do not circulate, then taken as +1).
RunModes measure_modes(const Params& p, const ModeSeries& series,
                       const std::vector<FrameModes>& frames, int flow_sign, int m_lo = 2,
                       int m_hi = 40);

}  // namespace boidloop
