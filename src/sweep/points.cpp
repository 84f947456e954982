#include "sweep/points.hpp"

#include <algorithm>
#include <cmath>
#include <sstream>

#include "core/model.hpp"
#include "core/rng.hpp"
#include "io/config.hpp"
#include "io/loop_profile.hpp"

namespace boidloop::sweep {

namespace {

// "sweep" in ASCII: the stream of derived seeds, apart from every stream the model draws from.
constexpr std::uint64_t kSeedStream = 0x7377656570ULL;
constexpr std::uint64_t kSeedMask = (std::uint64_t{1} << 53) - 1;  // seeds are exact doubles

std::string number_text(const Params& p, const std::string& key) {
  return get_text(p, key);
}

// "point 3 (alpha_bend = 0.0017, d_align = 0.1)"
std::string describe(const RunPoint& r) {
  std::string s = "point " + std::to_string(r.index);
  if (!r.varied.empty()) {
    s += " (";
    for (std::size_t i = 0; i < r.varied.size(); ++i)
      s += (i ? ", " : "") + r.varied[i].first + " = " + number_text(r.params, r.varied[i].first);
    s += ")";
  }
  return s;
}

std::string at(const SweepSpec& spec, std::uint32_t line) {
  return line == 0 ? spec.source : spec.source + ":" + std::to_string(line);
}

// The line that set `key`: its [vary] or [derived] entry, its [base.*] entry, or none.
std::uint32_t line_of(const SweepSpec& spec, std::string_view key) {
  for (const auto& v : spec.vary)
    if (v.key == key) return v.line;
  for (const auto& d : spec.derived)
    if (d.key == key) return d.line;
  const auto it = spec.base_lines.find(std::string(key));
  return it == spec.base_lines.end() ? 0 : it->second;
}

void set_varied(Params& p, const VariedKey& v, double value) {
  // Each value was checked against the key's range (a choice: its spellings) when read.
  const KeySpec& spec = *find_key(v.key);
  if (spec.type == KeyType::text)
    spec.set_string(p, v.texts.at(static_cast<std::size_t>(value)));
  else
    spec.set(p, value);
}

void apply_derived(const SweepSpec& spec, RunPoint& r) {
  for (const auto& d : spec.derived) {
    double v =
        d.expression.evaluate([&r](std::string_view name) { return get_number(r.params, name); });
    if (find_key(d.key)->type == KeyType::integer) v = std::round(v);
    if (auto err = set_number(r.params, d.key, v))
      throw io::ConfigError(at(spec, d.line) + ": [derived] " + d.key + " = \"" + d.text +
                            "\" at " + describe(r) + ": " + *err);
    r.derived.emplace_back(d.key, v);
  }
}

void check_point(const SweepSpec& spec, const RunPoint& r) {
  if (auto err = validate(r.params)) {
    // validate() names the offending key first.
    const std::string key = err->substr(0, err->find(' '));
    throw io::ConfigError(at(spec, line_of(spec, key)) + ": at " + describe(r) + ": " + *err);
  }
  LoopProfile loop;
  try {
    loop = io::loop_profile(r.params);
  } catch (const io::ConfigError& e) {
    const std::string err = e.what();
    throw io::ConfigError(at(spec, line_of(spec, err.substr(0, err.find(' ')))) + ": at " +
                          describe(r) + ": " + err);
  }
  for (const auto& c : check(r.params, loop)) {
    if (c.ok || c.severity != Severity::hard || spec.allow_unstable) continue;
    std::ostringstream os;
    os << at(spec, line_of(spec, "dt")) << ": at " << describe(r) << ": dt = " << r.params.dt
       << " breaks the stability limit (" << c.description << ": " << c.value << " should be "
       << (c.upper ? "<" : ">=") << " " << c.limit << "); use dt < "
       << max_stable_dt(r.params, loop) << ", or allow_unstable = true in [sweep] to run it anyway";
    throw io::ConfigError(os.str());
  }
}

// "p0003-r0": zero-padded so that names sort in run order.
std::string padded(int value, int largest, std::size_t min_width) {
  const std::size_t width = std::max(min_width, std::to_string(largest).size());
  const std::string digits = std::to_string(value);
  std::string s(width - std::min(width, digits.size()), '0');
  s += digits;
  return s;
}

// The grid's `points` set the width, so that a refined point's name has it too (up to 10^4).
std::string dir_name(int point, int points, int replica, int replicas) {
  std::string name = "p";
  name += padded(point, points - 1, 4);
  name += "-r";
  name += padded(replica, replicas - 1, 1);
  return name;
}

}  // namespace

std::uint64_t derived_seed(std::uint64_t base, int point, int replica) {
  const std::uint64_t counter =
      (static_cast<std::uint64_t>(point) << 32) | static_cast<std::uint32_t>(replica);
  return rng::bits(base, kSeedStream, counter) & kSeedMask;
}

int runs_per_point(const SweepSpec& spec) {
  return spec.replicas * static_cast<int>(std::max<std::size_t>(1, spec.starts.size()));
}

int point_count(const SweepSpec& spec) {
  if (spec.vary.empty()) return 1;
  if (spec.combine == Combine::zip) return static_cast<int>(spec.vary.front().values.size());
  std::size_t n = 1;
  for (const auto& v : spec.vary) n *= v.values.size();
  return static_cast<int>(n);
}

namespace {

// The runs of one point, its values of the [vary] keys given.
void append_point(const SweepSpec& spec, int point, int width, const std::vector<double>& values,
                  std::vector<RunPoint>& runs) {
  RunPoint base;
  base.index = point;
  base.params = spec.base;
  if (!spec.trajectories)
    base.params.gsd_every = 0;
  else if (base.params.gsd_every == 0)
    base.params.gsd_every = Params{}.gsd_every;
  for (std::size_t k = 0; k < spec.vary.size(); ++k) {
    set_varied(base.params, spec.vary[k], values[k]);
    base.varied.emplace_back(spec.vary[k].key, values[k]);
  }
  apply_derived(spec, base);
  const int per_point = runs_per_point(spec);
  for (int replica = 0; replica < per_point; ++replica) {
    RunPoint r = base;
    r.replica = replica;
    r.dir_name = dir_name(point, width, replica, per_point);
    r.params.seed = derived_seed(spec.seed, point, replica);
    // Replicas 0 .. K-1 from the first start, K .. 2K-1 from the second, ...
    if (!spec.starts.empty())
      find_key("start")->set(r.params, spec.starts[replica / spec.replicas]);
    if (replica % spec.replicas == 0) check_point(spec, r);
    runs.push_back(std::move(r));
  }
}

}  // namespace

std::vector<RunPoint> expand(const SweepSpec& spec) {
  const int points = point_count(spec);
  std::vector<RunPoint> runs;
  runs.reserve(static_cast<std::size_t>(points) * runs_per_point(spec));
  for (int point = 0; point < points; ++point) {
    // Mixed radix with the last key fastest, or the same position in every list.
    int rest = point;
    std::vector<double> values(spec.vary.size());
    for (std::size_t k = spec.vary.size(); k-- > 0;) {
      const int n = static_cast<int>(spec.vary[k].values.size());
      const int pick = spec.combine == Combine::zip ? point : rest % n;
      values[k] = spec.vary[k].values[pick];
      if (spec.combine == Combine::product) rest /= n;
    }
    append_point(spec, point, points, values, runs);
  }
  return runs;
}

std::vector<RunPoint> expand_more(const SweepSpec& spec, int first,
                                  const std::vector<std::vector<double>>& values) {
  std::vector<RunPoint> runs;
  for (std::size_t i = 0; i < values.size(); ++i)
    append_point(spec, first + static_cast<int>(i), point_count(spec), values[i], runs);
  return runs;
}

}  // namespace boidloop::sweep
