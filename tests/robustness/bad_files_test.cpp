// Damaged input files, generated from the good files of a small run, given to the commands that
// read them: a config (`run CONFIG`), a run's final_state.csv (`run --init`), a trajectory
// (`run --init X.gsd` and `render`), a checkpoint (`run --restart`) and a run directory
// (`analyze`). Each is cut short at every line end (for binary files, every field or chunk
// boundary) and at random bytes, has single bits flipped at random, is made larger than its limit
// (a sparse file, no disk), and is replaced by /dev/zero, /dev/null, a FIFO and a directory.
//
// Every case must end within 10 s by exit(), with status 2 or 3 and a message naming the file,
// unless the damaged file is still a valid input of its kind, as the library's own reader says in
// this process (a flipped digit, a config cut at a line end): then the command may also succeed
// (0) or run into a non-finite simulation (1). A checkpoint's checksum catches every flip, and a
// cut is always detected in a checkpoint, a run's final_state.csv and a trajectory: those must be
// refused. BOIDLOOP_ROBUSTNESS_LONG=1 runs many more cases (every byte offset of the small files,
// thousands of flips); BOIDLOOP_ROBUSTNESS_SEED=N draws other random offsets and flips. Each test
// prints how many cases it ran and how long they took.

#include <gtest/gtest.h>
#include <signal.h>
#include <sys/stat.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <functional>
#include <optional>
#include <random>
#include <set>
#include <string>
#include <string_view>
#include <thread>
#include <vector>

#include "cli/cli_test_support.hpp"
#include "cli/render_input.hpp"
#include "core/params.hpp"
#include "io/checkpoint.hpp"
#include "io/config.hpp"
#include "io/gsd.hpp"
#include "io/input_limits.hpp"
#include "io/run_files.hpp"

namespace boidloop::cli {
namespace {

namespace fs = std::filesystem;
using testing::CliTest;
using testing::contains;
using testing::read_file;
using Clock = std::chrono::steady_clock;

constexpr auto kTimeLimit = std::chrono::seconds(10);
constexpr std::size_t kParallel = 2;      // children at a time
constexpr int kMaxReportedFailures = 20;  // then the rest only counted

bool long_mode() {
  const char* v = std::getenv("BOIDLOOP_ROBUSTNESS_LONG");
  return v != nullptr && std::string_view(v) == "1";
}

// The good run every case starts from: small, three frames, every file of a run.
const std::vector<std::string> kGoodRun{"run",   "--quiet",        "--seed", "7",
                                        "--set", "n_boids=20",     "--set",  "n_nodes=30",
                                        "--set", "t_max=0.01",     "--set",  "gsd_every=1",
                                        "--set", "sample_every=1", "--out",  "good"};

// Short runs for the commands under test.
const std::vector<std::string> kShortRun{"--set", "t_max=0.01", "--quiet"};

enum class Damage { cut, flip, special };

std::string_view name_of(Damage d) {
  return d == Damage::cut ? "cut" : d == Damage::flip ? "flip" : "special";
}

// One damaged input and the command that reads it.
struct Case {
  std::string what;  // e.g. "cut at byte 120"
  Damage damage = Damage::cut;
  std::function<void()> prepare;  // writes the case's files
  std::vector<std::string> args;  // the command, run in the test's directory
  std::string file;               // the damaged file as the command names it
  // True when the damaged input is still a valid one (in this process, from the absolute paths
  // of the case's directory and file); none: never.
  std::function<bool()> valid;
  bool must_be_refused = false;  // the damage is always detectable
  std::vector<fs::path> cleanup;
};

struct Tally {
  int cases = 0, refused = 0, valid = 0, failures = 0;
  int by_damage[3] = {0, 0, 0};
};

bool still_valid(const Case& c) {
  if (!c.valid) return false;
  try {
    return c.valid();
  } catch (const std::exception&) {
    return false;
  }
}

std::string args_text(const std::vector<std::string>& args) {
  std::string out = "boidloop";
  for (const auto& a : args) out += " " + a;
  return out;
}

// The boundaries of every chunk and of the header of the good trajectory (defined below).
std::vector<std::size_t> gsd_boundaries(const std::string& file);

class BadFiles : public CliTest {
 protected:
  void SetUp() override {
    CliTest::SetUp();
    const testing::CliResult r = run(kGoodRun);
    ASSERT_TRUE(r.exited && r.exit_code == 0) << r;
    fs::create_directories(path("out"));
    const char* seed = std::getenv("BOIDLOOP_ROBUSTNESS_SEED");
    seed_ = seed != nullptr ? std::strtoull(seed, nullptr, 10) : 20261216;
    rng_.seed(seed_);
  }

  std::string good(std::string_view name) const { return read_file(path("good") / name); }

  // A new case directory "cK" and the output directory "out/oK" of case K.
  std::string next_dir() {
    const std::string d = "c" + std::to_string(next_++);
    return d;
  }
  static std::string out_of(const std::string& case_dir) {
    std::string o = "out/o";
    o += case_dir.substr(1);
    return o;
  }

  // Where to cut `bytes`: every line end (text) or every given boundary, plus random offsets;
  // every offset in long mode when the file is small.
  std::vector<std::size_t> cut_offsets(const std::string& bytes, bool text,
                                       std::vector<std::size_t> boundaries = {}) {
    std::set<std::size_t> at;
    if (text) {
      for (std::size_t i = 0; i < bytes.size(); ++i)
        if (bytes[i] == '\n') at.insert(i + 1);
    }
    for (const std::size_t b : boundaries)
      if (b < bytes.size()) at.insert(b);
    at.insert(0);
    at.erase(bytes.size());
    if (long_mode() && bytes.size() <= 20000) {
      for (std::size_t i = 0; i < bytes.size(); ++i) at.insert(i);
    } else {
      const int n = long_mode() ? 1000 : 12;
      std::uniform_int_distribution<std::size_t> any(1, bytes.size() - 1);
      for (int i = 0; i < n; ++i) at.insert(any(rng_));
    }
    return {at.begin(), at.end()};
  }

  // Random (byte, bit) pairs.
  std::vector<std::pair<std::size_t, int>> flips(std::size_t size, int n) {
    if (long_mode()) n *= 15;
    std::uniform_int_distribution<std::size_t> byte(0, size - 1);
    std::uniform_int_distribution<int> bit(0, 7);
    std::vector<std::pair<std::size_t, int>> out;
    for (int i = 0; i < n; ++i) out.emplace_back(byte(rng_), bit(rng_));
    return out;
  }

  // The damages of one file: its cuts, its flips and the special files, each as a case that puts
  // the damaged file at `target` (relative to the test's directory; `make_dir` writes the rest of
  // the case's directory first) and runs `args_for(case directory)`.
  struct FileKind {
    std::string good_bytes;
    bool text = false;
    std::vector<std::size_t> boundaries;
    int n_flips = 0;
    std::uint64_t limit = 0;
    std::string target_name;  // the damaged file's name in its case directory
    std::function<void(const std::string& dir)> make_dir;
    std::function<std::vector<std::string>(const std::string& dir, const std::string& file)> args;
    std::function<bool(const std::string& dir, const std::string& file)> valid;  // absolute paths
    bool cuts_refused = false, flips_refused = false;
  };

  // The good run's trajectory, cut at its chunk and frame boundaries and flipped.
  FileKind trajectory_kind() {
    FileKind k;
    k.good_bytes = good("trajectory.gsd");
    k.boundaries = gsd_boundaries(path("good/trajectory.gsd").string());
    k.n_flips = 70;
    k.limit = io::kGsdLimit;
    k.target_name = "trajectory.gsd";
    return k;
  }

  void add_cases(std::vector<Case>& cases, const FileKind& k) {
    const auto add = [&](std::string what, Damage damage, auto&& write_target) {
      const std::string d = next_dir();
      const std::string target = d + "/" + k.target_name;
      Case c;
      c.what = std::move(what);
      c.damage = damage;
      c.prepare = [this, d, target, write_target, make_dir = k.make_dir]() {
        fs::create_directories(path(d));
        if (make_dir) make_dir(d);
        write_target(path(target));
      };
      c.args = k.args(d, target);
      c.file = target;
      if (damage != Damage::special && k.valid)
        c.valid = [valid = k.valid, d = path(d).string(), target = path(target).string()]() {
          return valid(d, target);  // in this process, whose directory is not the test's
        };
      c.must_be_refused = damage == Damage::special || (damage == Damage::cut && k.cuts_refused) ||
                          (damage == Damage::flip && k.flips_refused);
      c.cleanup = {path(d), path(out_of(d))};
      cases.push_back(std::move(c));
    };
    const std::string& bytes = k.good_bytes;
    for (const std::size_t n : cut_offsets(bytes, k.text, k.boundaries))
      add("cut at byte " + std::to_string(n) + " of " + std::to_string(bytes.size()), Damage::cut,
          [bytes, n](const fs::path& p) { testing::write_file(p, bytes.substr(0, n)); });
    for (const auto& [at, bit] : flips(bytes.size(), k.n_flips))
      add("bit " + std::to_string(bit) + " of byte " + std::to_string(at) + " flipped",
          Damage::flip, [bytes, at = at, bit = bit](const fs::path& p) {
            std::string b = bytes;
            b[at] = static_cast<char>(b[at] ^ (1 << bit));
            testing::write_file(p, b);
          });
    add("larger than its limit of " + std::to_string(k.limit) + " bytes (sparse)", Damage::special,
        [bytes, limit = k.limit](const fs::path& p) {
          testing::write_file(p, bytes);
          fs::resize_file(p, limit + 1);
        });
    for (const char* dev : {"/dev/zero", "/dev/null"})
      add(std::string("a link to ") + dev, Damage::special,
          [dev](const fs::path& p) { fs::create_symlink(dev, p); });
    add("a FIFO", Damage::special,
        [](const fs::path& p) { ASSERT_EQ(::mkfifo(p.c_str(), 0600), 0) << p; });
    add("a directory", Damage::special, [](const fs::path& p) { fs::create_directory(p); });
  }

  // The devices themselves as the argument (no case directory of their own).
  void add_device_cases(
      std::vector<Case>& cases,
      const std::function<std::vector<std::string>(const std::string& dev, const std::string& out)>&
          args) {
    for (const char* dev : {"/dev/zero", "/dev/null"}) {
      const std::string d = next_dir();
      Case c;
      c.what = std::string(dev) + " itself";
      c.damage = Damage::special;
      c.prepare = [] {};
      c.args = args(dev, out_of(d));
      c.file = dev;
      c.must_be_refused = true;
      c.cleanup = {path(out_of(d))};
      cases.push_back(std::move(c));
    }
  }

  // Runs every case, kParallel at a time, and checks each as it ends.
  Tally run_cases(const std::string& kind, std::vector<Case>& cases) {
    struct Running {
      std::size_t index;
      pid_t pid;
      Clock::time_point start;
      fs::path out, err;
    };
    Tally t;
    std::vector<Running> running;
    std::size_t next = 0;
    const auto t0 = Clock::now();
    int slot_counter = 0;
    while (next < cases.size() || !running.empty()) {
      while (running.size() < kParallel && next < cases.size()) {
        Case& c = cases[next];
        c.prepare();
        const int slot = slot_counter++;
        const fs::path out = path(".capture/out" + std::to_string(slot));
        const fs::path err = path(".capture/err" + std::to_string(slot));
        const pid_t pid = testing::spawn_binary(c.args, dir(), out, err);
        if (pid < 0) return t;
        running.push_back({next, pid, Clock::now(), out, err});
        ++next;
      }
      bool ended_one = false;
      for (auto it = running.begin(); it != running.end();) {
        int status = 0;
        const pid_t w = ::waitpid(it->pid, &status, WNOHANG);
        const bool late = w == 0 && Clock::now() - it->start > kTimeLimit;
        if (w == 0 && !late) {
          ++it;
          continue;
        }
        if (late) {
          ::kill(it->pid, SIGKILL);
          while (::waitpid(it->pid, &status, 0) < 0 && errno == EINTR) {
          }
        }
        check(kind, cases[it->index], late, status, read_file(it->err), t);
        std::error_code ec;
        for (const fs::path& p : cases[it->index].cleanup) fs::remove_all(p, ec);
        fs::remove(it->out, ec);
        fs::remove(it->err, ec);
        it = running.erase(it);
        ended_one = true;
      }
      if (!ended_one) std::this_thread::sleep_for(std::chrono::milliseconds(1));
    }
    const double seconds = std::chrono::duration<double>(Clock::now() - t0).count();
    std::printf(
        "bad files, %s: %d cases (%d cuts, %d flips, %d special files), %d refused, %d still "
        "valid, %d failed, in %.1f s (seed %llu%s)\n",
        kind.c_str(), t.cases, t.by_damage[0], t.by_damage[1], t.by_damage[2], t.refused, t.valid,
        t.failures, seconds, static_cast<unsigned long long>(seed_),
        long_mode() ? ", long mode" : "");
    std::fflush(stdout);
    return t;
  }

  void check(const std::string& kind, const Case& c, bool late, int status, const std::string& err,
             Tally& t) {
    ++t.cases;
    ++t.by_damage[static_cast<int>(c.damage)];
    std::string wrong;
    const bool valid = !late && WIFEXITED(status) && still_valid(c);
    if (late) {
      wrong = "still running after 10 s (killed)";
    } else if (!WIFEXITED(status)) {
      wrong = "ended by signal " + std::to_string(WTERMSIG(status));
    } else {
      const int code = WEXITSTATUS(status);
      if (valid) {
        ++t.valid;
        if (c.must_be_refused)
          wrong = "the damage went unnoticed: the file reads back as a valid one";
        else if (code != 0 && code != 1 && code != 2)
          wrong = "exit status " + std::to_string(code) + " for a file that is still valid";
        else if (code == 2 && !contains(err, "error"))
          wrong = "exit status 2 without an error message";
      } else {
        ++t.refused;
        if (code != 2 && code != 3)
          wrong = "exit status " + std::to_string(code) + ", not 2 or 3";
        else if (!contains(err, c.file))
          wrong = "the message does not name " + c.file;
      }
    }
    if (wrong.empty()) return;
    ++t.failures;
    if (t.failures <= kMaxReportedFailures)
      ADD_FAILURE() << kind << ", " << name_of(c.damage) << ": " << c.what << ": " << wrong
                    << "\n  " << args_text(c.args) << "\n  stderr: " << err.substr(0, 1000);
  }

  std::uint64_t seed_ = 0;
  std::mt19937_64 rng_;
  int next_ = 0;
};

// ---- The checks of a damaged input in this process ----

bool valid_config(const std::string& file) {
  Params p = io::load_config(file);
  io::apply_override(p, "t_max=0.01");
  return !validate(p).has_value();
}

bool valid_trajectory(const std::string& file) {
  const io::GsdReader r(file);
  r.read_frame(-1);
  return true;
}

bool valid_run_dir(const std::string& dir) {
  const io::RunFiles files(dir);
  if (!valid_config(files.config().string())) return false;
  const io::GsdReader r(files.trajectory().string());
  r.check_complete();
  for (std::int64_t k = 0; k < r.n_frames(); ++k) r.read_frame(k);
  return true;
}

// The boundaries of every chunk and of the header of the good trajectory.
std::vector<std::size_t> gsd_boundaries(const std::string& file) {
  std::vector<std::size_t> out{8, 16, 24, 32, 40, 48, 112, 176, 256};
  const io::GsdFileReader r(file);
  for (std::int64_t f = 0; f < r.n_frames(); ++f)
    for (const io::GsdChunkInfo* c : r.chunks(f)) {
      out.push_back(static_cast<std::size_t>(c->location));
      out.push_back(static_cast<std::size_t>(c->location + c->bytes()));
    }
  return out;
}

// The boundaries of the fields of the good checkpoint (checkpoint.hpp has the layout).
std::vector<std::size_t> checkpoint_boundaries(const std::string& bytes, int n_boids, int n_nodes) {
  std::vector<std::size_t> out{8, 12, 16, 24, 32, 40};
  std::size_t toml = 0;
  for (int i = 7; i >= 0; --i) toml = toml << 8 | static_cast<unsigned char>(bytes[32 + i]);
  std::size_t at = 40 + toml;
  out.push_back(at);                                                        // step
  for (const std::size_t field : {8u, 8u, 8u}) out.push_back(at += field);  // counts
  for (int a = 0; a < 4; ++a) out.push_back(at += 8 * static_cast<std::size_t>(n_boids));
  for (int a = 0; a < 4; ++a) out.push_back(at += 8 * static_cast<std::size_t>(n_nodes));
  out.push_back(at + 8);
  out.push_back(at + 16);  // the samples
  return out;
}

std::vector<std::string> with(std::vector<std::string> head, const std::vector<std::string>& tail) {
  head.insert(head.end(), tail.begin(), tail.end());
  return head;
}

TEST_F(BadFiles, Configs) {
  std::vector<Case> cases;
  FileKind k;
  k.good_bytes = good("config.toml");
  k.text = true;
  k.n_flips = 100;
  k.limit = io::kTextLimit;
  k.target_name = "config.toml";
  k.args = [](const std::string& d, const std::string& file) {
    return with({"run", file}, with(kShortRun, {"--out", out_of(d)}));
  };
  k.valid = [](const std::string&, const std::string& file) { return valid_config(file); };
  add_cases(cases, k);
  add_device_cases(cases, [](const std::string& dev, const std::string& out) {
    return with({"run", dev}, with(kShortRun, {"--out", out}));
  });
  const Tally t = run_cases("config (run CONFIG)", cases);
  // Most flips land in the comments, which a config may hold anything in.
  EXPECT_GT(t.refused, 40);
}

TEST_F(BadFiles, StateCsvs) {
  std::vector<Case> cases;
  const std::string config = good("config.toml");
  FileKind k;
  k.good_bytes = good("final_state.csv");
  k.text = true;
  k.n_flips = 120;
  k.limit = io::kStateCsvLimit;
  k.target_name = "final_state.csv";
  k.make_dir = [this, config](const std::string& d) {
    testing::write_file(path(d) / "config.toml", config);
  };
  k.args = [](const std::string& d, const std::string& file) {
    return with({"run", "--init", file}, with(kShortRun, {"--out", out_of(d)}));
  };
  k.valid = [](const std::string&, const std::string& file) {
    io::read_state_file(file);
    return true;
  };
  k.cuts_refused = true;  // beside its config.toml, a cut final_state.csv is always detected
  add_cases(cases, k);
  add_device_cases(cases, [](const std::string& dev, const std::string& out) {
    return with({"run", "--init", dev}, with(kShortRun, {"--out", out}));
  });
  const Tally t = run_cases("state CSV (run --init DIR/final_state.csv)", cases);
  EXPECT_GT(t.refused, 50);
}

TEST_F(BadFiles, TrajectoriesForRunInit) {
  std::vector<Case> cases;
  FileKind k = trajectory_kind();
  k.args = [](const std::string& d, const std::string& file) {
    return with({"run", "--init", file}, with(kShortRun, {"--out", out_of(d)}));
  };
  k.valid = [](const std::string&, const std::string& file) { return valid_trajectory(file); };
  k.cuts_refused = true;  // the last frame of a cut trajectory is lost
  add_cases(cases, k);
  const Tally t = run_cases("trajectory (run --init X.gsd)", cases);
  EXPECT_GT(t.refused, 30);
}

TEST_F(BadFiles, TrajectoriesForRender) {
  std::vector<Case> cases;
  FileKind k = trajectory_kind();
  k.args = [](const std::string& d, const std::string& file) {
    return std::vector<std::string>{"render", file, "--out", d + "/picture.png"};
  };
  k.valid = [](const std::string&, const std::string& file) {
    read_picture(find_render_input(file), std::nullopt);
    return true;
  };
  k.cuts_refused = true;
  add_cases(cases, k);
  const Tally t = run_cases("trajectory (render X.gsd)", cases);
  EXPECT_GT(t.refused, 30);
}

TEST_F(BadFiles, Checkpoints) {
  std::vector<Case> cases;
  FileKind k;
  k.good_bytes = good("checkpoint.bin");
  k.boundaries = checkpoint_boundaries(k.good_bytes, 20, 30);
  k.n_flips = 150;
  k.limit = io::kCheckpointLimit;
  k.target_name = "checkpoint.bin";
  k.args = [](const std::string& d, const std::string& file) {
    return std::vector<std::string>{"run", "--restart", file, "--quiet", "--out", out_of(d)};
  };
  k.valid = [](const std::string&, const std::string& file) {
    io::read_checkpoint(file);
    return true;
  };
  k.cuts_refused = k.flips_refused = true;  // the size in the header, the checksum
  add_cases(cases, k);
  add_device_cases(cases, [](const std::string& dev, const std::string& out) {
    return std::vector<std::string>{"run", "--restart", dev, "--quiet", "--out", out};
  });
  const Tally t = run_cases("checkpoint (run --restart)", cases);
  EXPECT_EQ(t.valid, 0);
}

TEST_F(BadFiles, RunDirectoriesForAnalyze) {
  std::vector<Case> cases;
  const std::string config = good("config.toml"), trajectory = good("trajectory.gsd");
  const auto args = [](const std::string& d, const std::string&) {
    return std::vector<std::string>{"analyze", d};
  };
  const auto valid = [](const std::string& d, const std::string&) { return valid_run_dir(d); };
  FileKind c;  // its config.toml damaged
  c.good_bytes = config;
  c.text = true;
  c.n_flips = 60;
  c.limit = io::kTextLimit;
  c.target_name = "config.toml";
  c.make_dir = [this, trajectory](const std::string& d) {
    testing::write_file(path(d) / "trajectory.gsd", trajectory);
  };
  c.args = args;
  c.valid = valid;
  add_cases(cases, c);
  FileKind g = trajectory_kind();  // its trajectory.gsd damaged
  g.n_flips = 60;
  g.make_dir = [this, config](const std::string& d) {
    testing::write_file(path(d) / "config.toml", config);
  };
  g.args = args;
  g.valid = valid;
  g.cuts_refused = true;  // analyze reads every frame: a cut file is refused
  add_cases(cases, g);
  const Tally t = run_cases("run directory (analyze)", cases);
  EXPECT_GT(t.refused, 50);
}

}  // namespace
}  // namespace boidloop::cli
