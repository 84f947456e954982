#pragma once
// Sweep files: TOML with a [sweep] table (name, replicas, starts, seed, trajectories, combine,
// base, allow_unstable), a
// base config in [base.model], [base.run] and [base.analysis], one [vary.KEY] table per varied key
// and a [derived] table of expressions (docs/sweeps.md). Every error names the file, line, key
// and value.

#include <cstdint>
#include <map>
#include <string>
#include <string_view>
#include <vector>

#include "core/params.hpp"
#include "io/expression.hpp"
#include "sweep/refine.hpp"

namespace boidloop::sweep {

/// One [vary.KEY] table: the values of KEY in order (a choice key's values are the indices of its
/// choices, as get_number() gives them; a text key's, the indices of `texts`).
struct VariedKey {
  std::string key;
  std::vector<double> values;
  std::uint32_t line = 0;          // of the [vary.KEY] header
  std::vector<std::string> texts;  // a text key's values (profiles), in order
};

/// One [derived] entry: KEY = "expression over the point's keys".
struct DerivedKey {
  std::string key;
  std::string text;
  io::Expression expression;
  std::uint32_t line = 0;
};

enum class Combine { product, zip };

struct SweepSpec {
  std::string source;  // the sweep file, as named in messages
  std::string name;    // [sweep] name, or the file's stem
  int replicas = 1;
  /// [sweep] starts: the initial conditions every point runs from (indices of the `start` key's
  /// choices), each with `replicas` runs; empty: the base's start alone.
  std::vector<int> starts;
  RefineSpec refine;  // [sweep] refine: bisect along one varied key after the grid
  std::uint32_t refine_line = 0;
  std::uint64_t seed = 1;       // base of every run's derived seed (derived_seed)
  bool trajectories = false;    // trajectory.gsd in each run directory
  bool allow_unstable = false;  // run points whose dt breaks a hard stability limit
  Combine combine = Combine::product;
  Params base;                                      // the base config with [base.*] applied
  std::map<std::string, std::uint32_t> base_lines;  // line of each [base.*] key
  std::vector<VariedKey> vary;                      // in file order; the first varies slowest
  std::vector<DerivedKey> derived;                  // in file order
};

/// Reads and checks a sweep file. Throws io::ConfigError naming file:line, key and value.
SweepSpec read_sweep_spec(const std::string& path);

/// Same from text; `source` names the file in messages and `base` paths are relative to its
/// directory.
SweepSpec parse_sweep_spec(std::string_view text, const std::string& source);

}  // namespace boidloop::sweep
