#pragma once
// modes.csv: one row per sample, the complex boundary modes c_m (analysis/mode_series.hpp) as
// step,t,loop_rotation,re_1,im_1,...,re_M,im_M. Beside timeseries.csv, on the same samples.

#include <string>

#include "analysis/mode_series.hpp"

namespace boidloop::io {

/// The header line (without newline) for modes 1..m_max.
std::string modes_header(int m_max);

/// Header and one row per sample, numbers in shortest round-trip form.
std::string modes_to_csv(const ModeSeries& ms);

/// The modes.csv at `path` (at most kTableLimit bytes), m_max from its header; c_0, which the file
/// does not hold, is 1 (R). FormatError naming the file and line when the header is not
/// modes_header() or a cell is not a number.
ModeSeries read_modes_csv(const std::string& path);

}  // namespace boidloop::io
