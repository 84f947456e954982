#pragma once
// summary.json: what a run was (parameters, derived values, constraint verdicts, linear theory)
// and what it gave (final observables, speed).

#include <nlohmann/json.hpp>
#include <string>

#include "analysis/observables.hpp"
#include "analysis/run_analysis.hpp"
#include "core/model.hpp"
#include "core/profile.hpp"
#include "io/params_json.hpp"
#include "io/run_files.hpp"

namespace boidloop::io {

struct RunInfo {
  RunStatus status = RunStatus::completed;
  std::string message;     // why it failed
  std::int64_t steps = 0;  // steps taken
  double t = 0;            // time reached, t_R
  double wall_seconds = 0;
  int threads = 1;
  std::string init;  // the --init file, or "" for Appendix A1
};

/// Derived quantities of Model and Appendix A2/A7, and the linear-theory numbers of Eqs. (25)-(27).
nlohmann::json derived_json(const Params& p);

/// Each constraint with value, limit, severity and verdict ("ok", "warn" or "fail").
nlohmann::json constraints_json(const Params& p);

nlohmann::json observables_json(const Observables& o);

/// The state labels with the window means ("numbers") and the thresholds behind them: the
/// "classification" of analysis_json.
nlohmann::json classification_json(const Classification& c);

/// Window means, classification with its numbers and thresholds, dominant mode, growth fits and
/// linear theory.
nlohmann::json analysis_json(const RunAnalysis& a);

/// The whole summary.
nlohmann::json summary_json(const Params& p, const RunInfo& run, const Observables& final_obs,
                            const Profile& profile, const RunAnalysis& analysis);

}  // namespace boidloop::io
