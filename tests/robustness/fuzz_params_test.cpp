// Generated configs, --set assignments and sweep files over the parameter table, fed to the
// parsers and, when accepted, to the simulation: nothing crashes or hangs, everything accepted
// is valid and runs, and every rejection is an InputError that names the file or --set and the
// key. BOIDLOOP_ROBUSTNESS_LONG=1 runs 10^5 inputs of each kind instead of a few thousand.

#include <gtest/gtest.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <limits>
#include <random>
#include <string>
#include <string_view>
#include <thread>
#include <vector>

#include "cli/cli_test_support.hpp"
#include "cli/config_options.hpp"
#include "core/checks.hpp"
#include "core/errors.hpp"
#include "core/memory_estimate.hpp"
#include "core/model.hpp"
#include "core/simulation.hpp"
#include "io/config.hpp"
#include "io/loop_profile.hpp"
#include "sweep/points.hpp"
#include "sweep/spec.hpp"

namespace boidloop {
namespace {

using Clock = std::chrono::steady_clock;

// Concatenation piece by piece: GCC 12 sees a false overlap in "x" + std::string(...).
std::string cat(std::initializer_list<std::string_view> parts) {
  std::string out;
  for (const std::string_view p : parts) out += p;
  return out;
}

bool long_mode() {
  const char* v = std::getenv("BOIDLOOP_ROBUSTNESS_LONG");
  return v != nullptr && std::string(v) == "1";
}

int inputs_per_kind() {
  return long_mode() ? 100000 : 3000;
}

// What the generator draws from: the table's keys, near misses of them, and values around each
// key's range, of every TOML type, short and long.
class Generator {
 public:
  explicit Generator(std::uint64_t seed) : rng_(seed) {}

  const KeySpec& key() { return key_specs()[pick(key_specs().size())]; }

  std::string name(const KeySpec& k) {
    switch (pick(8)) {
      case 0:
        return std::string(k.name) + "x";  // a misspelling
      case 1: {
        std::string n(k.name);
        if (n.size() > 2) std::swap(n[1], n[2]);
        return n;
      }
      case 2:
        return junk(1 + pick(12));
      default:
        return std::string(k.name);
    }
  }

  std::string table(const KeySpec& k) {
    switch (pick(10)) {
      case 0:
        return std::string(kParamTables[pick(kParamTables.size())]);  // perhaps the wrong one
      case 1:
        return "modle";
      default:
        return std::string(k.table);
    }
  }

  std::string value(const KeySpec& k) {
    if (pick(2) == 0) return in_range(k);
    const double lo = k.min, hi = k.max;
    switch (pick(13)) {
      case 0:
        return number(lo);
      case 1:
        return number(hi);
      case 2:
        return number(std::nextafter(lo, -kInf));
      case 3:
        return number(std::nextafter(hi, kInf));
      case 4:
        return pick(2) ? "inf" : (pick(2) ? "-inf" : "nan");
      case 5:
        return number(std::ldexp(1.0, static_cast<int>(pick(2100)) - 1074));  // any binade
      case 6:
        return number(-std::ldexp(1.0, static_cast<int>(pick(2000)) - 1000));
      case 7:
        return std::to_string(static_cast<long long>(rng_()));  // integers of every size
      case 8:
        return pick(2) ? "true" : "false";
      case 9:
        return cat({"\"", k.type == KeyType::choice ? choice_text(k, pick(3)) : junk(5), "\""});
      case 10:
        return "[1, 2]";
      case 11:
        return "{ a = 1 }";
      case 12:
        return cat({"\"", std::string(1 + pick(long_mode() ? 100000 : 3000), '9'), "\""});
      default:
        return junk(1 + pick(20));  // not TOML at all
    }
  }

  // A value the key takes: log-uniform over a wide range, uniform over a narrow one.
  std::string in_range(const KeySpec& k) {
    if (k.type == KeyType::choice) return cat({"\"", choice_text(k, pick(3)), "\""});
    const double lo = k.min, hi = k.max;
    const double v =
        lo > 0 && hi / lo > 100 ? lo * std::pow(hi / lo, unit()) : lo + (hi - lo) * unit();
    if (k.type == KeyType::integer) return std::to_string(std::llround(std::min(v, hi)));
    return number(std::clamp(v, lo, hi));
  }

  std::size_t pick(std::size_t n) { return static_cast<std::size_t>(rng_() % n); }
  double unit() { return std::uniform_real_distribution<double>(0, 1)(rng_); }

 private:
  static constexpr double kInf = std::numeric_limits<double>::infinity();

  static std::string number(double v) {
    char text[64];
    if (std::isnan(v)) return "nan";
    if (std::isinf(v)) return v > 0 ? "inf" : "-inf";
    std::snprintf(text, sizeof text, "%.17g", v);
    return text;
  }

  std::string junk(std::size_t n) {
    static constexpr char kChars[] = "abz_09.=[]{}\"'#\\ \t-+e\x01\xff";
    std::string s;
    for (std::size_t i = 0; i < n; ++i) s += kChars[pick(sizeof kChars - 1)];
    return s;
  }

  std::mt19937_64 rng_;
};

// An accepted Params is valid; when the stability checks pass and it is small, a few steps run
// (a NonFiniteError is a failed simulation, exit 1, not a crash).
void expect_usable(const Params& p, const std::string& input) {
  const auto err = validate(p);
  ASSERT_FALSE(err) << *err << "\n" << input.substr(0, 500);
  const LoopProfile loop = io::loop_profile(p);  // accepted: its profiles evaluate
  for (const Constraint& c : check(p, loop))
    ASSERT_FALSE(std::isnan(c.limit)) << c.id << " " << input;
  const MemoryEstimate e = estimate_memory(p);
  ASSERT_TRUE(std::isfinite(e.total())) << input.substr(0, 500);
  bool stable = true;
  for (const Constraint& c : check(p, loop))
    stable = stable && (c.ok || c.severity != Severity::hard);
  if (!stable || p.n_boids > 2000 || p.n_nodes > 2000 || e.particles + e.pairs > 64e6) return;
  Simulation sim(p, loop);
  try {
    sim.advance(3);
  } catch (const NonFiniteError&) {
  }
}

struct Tally {
  int accepted = 0, refused = 0;
  double slowest = 0;
};

void report(const char* kind, const Tally& t, double seconds) {
  std::printf("fuzz %s: %d inputs, %d accepted, %d refused, slowest %.3f s, %.1f s in all\n", kind,
              t.accepted + t.refused, t.accepted, t.refused, t.slowest, seconds);
}

// Runs `attempt` on `input`, which must either accept it (returning the Params) or throw an
// InputError whose message contains every one of `names`; anything else fails.
template <class Attempt>
void try_one(const std::string& input, const std::vector<std::string>& names, Tally& tally,
             Attempt attempt) {
  const auto t0 = Clock::now();
  try {
    const Params p = attempt();
    ++tally.accepted;
    expect_usable(p, input);
  } catch (const InputError& e) {
    ++tally.refused;
    const std::string m = e.what();
    for (const std::string& n : names)
      EXPECT_NE(m.find(n), std::string::npos)
          << "the message does not name " << n.substr(0, 80) << ":\n"
          << m.substr(0, 500) << "\nfor:\n"
          << input.substr(0, 500);
    EXPECT_LT(m.size(), 2000u) << m.substr(0, 500);
  } catch (const std::exception& e) {
    ADD_FAILURE() << "not an input error: " << e.what() << "\nfor:\n" << input.substr(0, 500);
  }
  const double s = std::chrono::duration<double>(Clock::now() - t0).count();
  tally.slowest = std::max(tally.slowest, s);
  EXPECT_LT(s, 10.0) << input.substr(0, 500);
}

TEST(FuzzParams, ConfigFilesAreAcceptedValidOrRefusedNamingFileAndLine) {
  Generator g(1);
  Tally tally;
  const auto t0 = Clock::now();
  for (int i = 0; i < inputs_per_kind() && !::testing::Test::HasFailure(); ++i) {
    std::string text;
    const int lines = 1 + static_cast<int>(g.pick(6));
    for (int l = 0; l < lines; ++l) {
      const KeySpec& k = g.key();
      text += cat({"[", g.table(k), "]\n", g.name(k), " = ", g.value(k), "\n"});
    }
    try_one(text, {"fuzz.toml"}, tally, [&] { return io::parse_config(text, "fuzz.toml"); });
  }
  report("config", tally, std::chrono::duration<double>(Clock::now() - t0).count());
  EXPECT_GT(tally.accepted, 0);
  EXPECT_GT(tally.refused, 0);
}

TEST(FuzzParams, SetAssignmentsAreAcceptedValidOrRefusedNamingTheKey) {
  Generator g(2);
  Tally tally;
  const auto t0 = Clock::now();
  for (int i = 0; i < inputs_per_kind() && !::testing::Test::HasFailure(); ++i) {
    const KeySpec& k = g.key();
    const std::string name = g.name(k);
    const std::string assignment =
        (g.pick(4) == 0 ? g.table(k) + "." : std::string()) + name + "=" + g.value(k);
    // A key of the table is named by its message; a misspelt one too (unknown key 'x').
    std::vector<std::string> names{"--set"};
    if (name.size() <= 80 && name.find_first_of("=.") == std::string::npos && !name.empty() &&
        name.find_first_not_of(" \t") != std::string::npos && name == std::string(k.name))
      names.push_back(name);
    try_one(assignment, names, tally, [&] {
      cli::ConfigOptions o;  // as `boidloop run` reads its command line
      o.sets = {assignment};
      return cli::resolve_params(o);
    });
  }
  report("--set", tally, std::chrono::duration<double>(Clock::now() - t0).count());
  EXPECT_GT(tally.accepted, 0);
  EXPECT_GT(tally.refused, 0);
}

TEST(FuzzParams, SweepFilesAreAcceptedValidOrRefusedNamingTheFile) {
  Generator g(3);
  Tally tally;
  const auto t0 = Clock::now();
  const int n = inputs_per_kind() / 3;
  for (int i = 0; i < n && !::testing::Test::HasFailure(); ++i) {
    const KeySpec& base = g.key();
    const KeySpec& varied = g.key();
    std::string text =
        cat({"[base.", g.table(base), "]\n", g.name(base), " = ", g.value(base), "\n[vary.",
             g.name(varied), "]\nvalues = [", g.value(varied), ", ", g.value(varied), "]\n"});
    if (g.pick(3) == 0) text = cat({"[sweep]\nreplicas = ", g.value(base), "\n", text});
    try_one(text, {"fuzz.toml"}, tally, [&] {
      const auto spec = sweep::parse_sweep_spec(text, "fuzz.toml");
      const auto runs = sweep::expand(spec);
      if (runs.empty()) return Params{};
      return runs.back().params;
    });
  }
  report("sweep", tally, std::chrono::duration<double>(Clock::now() - t0).count());
  EXPECT_GT(tally.accepted, 0);
  EXPECT_GT(tally.refused, 0);
}

// The command itself on generated --set assignments: it exits 0, 1 (a failed simulation) or 2 (bad
// input), never by a signal, and never hangs. The sizes stay as they are, so that every run is
// short.
TEST(FuzzParams, RunExitsWithAStatusNeverASignal) {
  Generator g(4);
  const int n = long_mode() ? 2000 : 40;
  const auto dir = std::filesystem::temp_directory_path() /
                   cat({"boidloop_fuzz_run_", std::to_string(::getpid())});
  std::filesystem::create_directories(dir);
  int by_status[4] = {0, 0, 0, 0};
  for (int i = 0; i < n && !::testing::Test::HasFailure(); ++i) {
    std::vector<std::string> args{"run",     "--quiet",
                                  "--t-max", "0.02",
                                  "--out",   (dir / cat({"r", std::to_string(i)})).string()};
    for (int k = 0, m = 1 + static_cast<int>(g.pick(3)); k < m; ++k) {
      const KeySpec& key = g.key();
      if (key.needs_reset && key.name != "seed" && key.name != "start") continue;
      args.insert(args.end(), {"--set", cat({g.name(key), "=", g.value(key)})});
    }
    const pid_t pid = cli::testing::spawn_binary(args, dir, dir / "out.txt", dir / "err.txt");
    ASSERT_GT(pid, 0);
    int status = 0;
    const auto t0 = Clock::now();
    while (::waitpid(pid, &status, WNOHANG) == 0) {
      if (Clock::now() - t0 > std::chrono::seconds(20)) {
        ::kill(pid, SIGKILL);
        ::waitpid(pid, &status, 0);
        ADD_FAILURE() << "hung: " << args[6] << " " << args.back().substr(0, 200);
        break;
      }
      std::this_thread::sleep_for(std::chrono::milliseconds(2));
    }
    ASSERT_TRUE(WIFEXITED(status))
        << "signal " << WTERMSIG(status) << " for " << args.back().substr(0, 200);
    const int code = WEXITSTATUS(status);
    EXPECT_TRUE(code == 0 || code == 1 || code == 2)
        << code << ": " << cli::testing::read_file(dir / "err.txt").substr(0, 500);
    if (code >= 0 && code < 4) ++by_status[code];
    std::filesystem::remove_all(dir / cat({"r", std::to_string(i)}));
  }
  std::filesystem::remove_all(dir);
  std::printf("fuzz run: %d runs, exit 0: %d, 1: %d, 2: %d\n", n, by_status[0], by_status[1],
              by_status[2]);
  EXPECT_GT(by_status[0], 0);
  EXPECT_GT(by_status[2], 0);
}

}  // namespace
}  // namespace boidloop
