#pragma once
// The observables a trajectory frame logs (log/<name> in trajectory.gsd): every column of
// timeseries.csv after step and t, under the same name and with the same value, then the complex
// boundary modes of modes.csv as modes/loop_rotation, modes/re_M and modes/im_M (M = 1..m_max).

#include "analysis/classify.hpp"
#include "analysis/mode_series.hpp"
#include "io/gsd.hpp"

namespace boidloop::io {

/// The log of the frame whose time-series sample is `s` and whose modes are `modes`.
GsdLog frame_log(const ClassifySample& s, const ModeSample& modes);

/// frame_log(s, modes) for the next frame of `gsd`: once the file has a frame, kept to the names
/// of its first one, so that a trajectory continued from frames written with fewer observables
/// goes on with those. `boidloop run`, a sweep's runs and the Python module's Simulation.run
/// write their frames through this one function.
GsdLog frame_log(const ClassifySample& s, const ModeSample& modes, const GsdWriter& gsd);

}  // namespace boidloop::io
