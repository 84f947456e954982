#include "io/summary.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <string>

#include "analysis/timeseries.hpp"
#include "core/simulation.hpp"

namespace boidloop::io {
namespace {

constexpr double kNan = std::numeric_limits<double>::quiet_NaN();

TEST(Summary, DerivedValuesAreTheModelsAndAppendixA2A7) {
  Params p;
  p.n_nodes = 80;
  const Model m = derive(p);
  const nlohmann::json d = derived_json(p);
  EXPECT_EQ(d["m_boid"].get<double>(), m.m_boid);
  EXPECT_EQ(d["m_node"].get<double>(), m.m_node);
  EXPECT_EQ(d["delta_s"].get<double>(), m.delta_s);
  EXPECT_EQ(d["k_s"].get<double>(), m.k_s);
  EXPECT_EQ(d["tension_T"].get<double>(), tension(p));
  EXPECT_EQ(d["compression_speed_v_c"].get<double>(), compression_speed(p));
  EXPECT_EQ(d["steps"].get<std::int64_t>(), steps_for(p.t_max, p.dt));
  // Eq. (A7): T = M_boids v0^2 / (2 pi R) = 1 / (2 pi) in the paper's units.
  EXPECT_DOUBLE_EQ(d["tension_T"].get<double>(), 1 / (2 * std::acos(-1.0)));
}

TEST(Summary, ConstraintsCarryTheirVerdicts) {
  Params p;
  p.k_spring = 1e9;  // far past the springs' stability limit
  const nlohmann::json list = constraints_json(p);
  ASSERT_EQ(list.size(), check(p).size());
  bool a_failure = false;
  for (const auto& c : list) {
    const std::string verdict = c["verdict"];
    EXPECT_TRUE(verdict == "ok" || verdict == "warn" || verdict == "fail") << verdict;
    if (verdict == "fail") {
      EXPECT_EQ(c["severity"], "hard") << c.dump();
      a_failure = true;
    }
    if (verdict == "warn") {
      EXPECT_EQ(c["severity"], "soft") << c.dump();
    }
  }
  EXPECT_TRUE(a_failure) << list.dump();
}

// JSON has no NaN: an observable that is undefined (no boids, say) is written as null.
TEST(Summary, UndefinedNumbersAreNull) {
  Observables o;
  o.polarization = kNan;
  o.dispersion = std::numeric_limits<double>::infinity();
  o.mean_speed = 0.5;
  const nlohmann::json j = observables_json(o);
  EXPECT_TRUE(j["polarization"].is_null());
  EXPECT_TRUE(j["dispersion"].is_null());
  EXPECT_EQ(j["mean_speed"].get<double>(), 0.5);
}

TEST(Summary, HoldsTheRunItsParametersAndItsAnalysis) {
  Params p;
  p.n_boids = 40;
  p.n_nodes = 40;
  p.seed = 9;
  Simulation sim(p);
  TimeSeries ts;
  ts.record(sim.state(), p.dt);
  sim.advance(5);
  ts.record(sim.state(), p.dt);
  RunInfo run;
  run.status = RunStatus::failed;
  run.message = "boid 3: vx = nan";
  run.steps = 5;
  run.t = 5 * p.dt;
  run.wall_seconds = 2;
  run.threads = 2;
  const nlohmann::json s =
      summary_json(p, run, observe(sim.state()), sim.profile(), analyze_run(p, ts.samples()));
  EXPECT_EQ(s["status"], to_string(RunStatus::failed));
  EXPECT_EQ(s["message"], run.message);
  EXPECT_EQ(s["seed"], 9);
  EXPECT_EQ(s["threads"], 2);
  EXPECT_EQ(s["init"], "appendix_a1");
  EXPECT_EQ(s["params"], params_json(p));
  EXPECT_EQ(s["steps_per_second"].get<double>(), 2.5);
  EXPECT_EQ(s["final"]["mean_speed"].get<double>(), observe(sim.state()).mean_speed);
  for (const std::string_view phase : kPhaseNames)
    EXPECT_TRUE(s["profile_seconds"].contains(std::string(phase))) << phase;
  for (const char* key : {"window", "averages", "classification", "dominant_mode", "growth_3_7",
                          "growth_10_20", "linear_theory"})
    EXPECT_TRUE(s["analysis"].contains(key)) << key;
}

TEST(Summary, AnalysisKeepsTheClassifiersThresholds) {
  Params p;
  p.circle_max = 0.0123;
  RunAnalysis a;
  a.classification.thresholds = thresholds_from(p);
  const nlohmann::json j = analysis_json(a);
  EXPECT_EQ(j["classification"]["thresholds"]["circle_max"].get<double>(), 0.0123);
}

TEST(Summary, ClassificationAloneIsTheAnalysisOne) {
  RunAnalysis a;
  a.classification.flock = "bullet";
  a.classification.polarization = 0.93;
  a.classification.thresholds = thresholds_from(Params{});
  const nlohmann::json c = classification_json(a.classification);
  EXPECT_EQ(c, analysis_json(a)["classification"]);
  EXPECT_EQ(c["flock"], "bullet");
  EXPECT_EQ(c["numbers"]["polarization"].get<double>(), 0.93);
}

}  // namespace
}  // namespace boidloop::io
