#pragma once
// The observables a run logs with each trajectory frame (log/<name> of io/gsd.hpp): one function,
// so that `boidloop run`, a sweep's runs and the Python module's Simulation.run write the same
// bytes for the same run.

#include <string_view>

#include "analysis/mode_series.hpp"
#include "analysis/observables.hpp"
#include "io/gsd.hpp"

namespace boidloop::io {

/// The first log name of the boundary modes: a trajectory whose first frame lacks it was written
/// before the modes were logged, and its continuation leaves them out too.
inline constexpr std::string_view kTrajectoryModeLogFirst = "modes/loop_rotation";

/// The log of one frame: the observables of `o` by their timeseries.csv names, then (when
/// `with_modes`) the loop's rotation and the complex modes c_1..c_m_max of `modes` as
/// modes/re_M and modes/im_M.
GsdLog trajectory_log(const Observables& o, const ModeSample& modes, bool with_modes = true);

}  // namespace boidloop::io
