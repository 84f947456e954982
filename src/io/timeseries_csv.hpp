#pragma once
// timeseries.csv: one row per sample, the observables of analysis/observables.hpp.

#include <string>

#include "analysis/timeseries.hpp"

namespace boidloop::io {

/// The header line (without newline): step,t,mean_speed,polarization,...
std::string timeseries_header();

/// Header and one row per sample, numbers in shortest round-trip form.
std::string timeseries_to_csv(const TimeSeries& ts);

}  // namespace boidloop::io
