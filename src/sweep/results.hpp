#pragma once
// A sweep's results rows: one per run, taken from the run's summary.json, as a CSV line of
// results.csv and a JSON line of results.jsonl.

#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "sweep/points.hpp"
#include "sweep/spec.hpp"

namespace boidloop::sweep {

/// Column name -> value, in column order; null where a value is undefined.
using ResultRow = nlohmann::ordered_json;

/// The columns: point, replica, dir, seed, the varied and derived keys, status, message, the
/// classification and its numbers, the window averages, dominant mode, growth fits, steps, t and
/// wall_s.
std::vector<std::string> result_columns(const SweepSpec& spec);

/// The row of a finished run (completed or failed) from its summary.json.
ResultRow result_row(const SweepSpec& spec, const RunPoint& r, const nlohmann::json& summary);

/// The row of a run that ended without a summary (e.g. a file could not be written).
ResultRow failed_row(const SweepSpec& spec, const RunPoint& r, const std::string& message);

/// The CSV header line, ending in '\n'.
std::string csv_header(const SweepSpec& spec);

/// The row as one CSV line ending in '\n' (quoted where a value holds , or "; a
/// line break in a message becomes a space).
std::string csv_line(const ResultRow& row);

/// The row as one line of JSON ending in '\n'.
std::string jsonl_line(const ResultRow& row);

}  // namespace boidloop::sweep
