// `boidloop sweep` as a user sees it: the table it writes, a bad sweep file named by key and line,
// a sweep killed by SIGKILL at random moments and resumed, and two MPI ranks under mpirun.

#include "cli/sweep_command.hpp"

#include <gtest/gtest.h>
#include <signal.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <cstdlib>
#include <filesystem>
#include <map>
#include <random>
#include <set>
#include <sstream>
#include <string>
#include <thread>
#include <vector>

#include "cli/cli_test_support.hpp"

namespace boidloop::cli {
namespace {

namespace fs = std::filesystem;
using testing::CliResult;
using testing::CliTest;
using testing::contains;
using testing::read_file;

// Six tiny runs: three points times two replicas, 40 steps of 20 boids each.
const char* kSpec =
    "[sweep]\nname = \"tiny\"\nreplicas = 2\nseed = 3\n"
    "[base.model]\nn_boids = 20\nn_nodes = 60\n[base.run]\nt_max = 0.2\n"
    "[vary.alpha_bend]\nfirst = 1e-3\nfactor = 10\ncount = 3\n";

// Four points times four replicas: sixteen runs, long enough a sweep to be killed in many places.
const char* kKillSpec =
    "[sweep]\nname = \"tiny\"\nreplicas = 6\nseed = 3\n"
    "[base.model]\nn_boids = 20\nn_nodes = 60\n[base.run]\nt_max = 0.2\n"
    "[vary.alpha_bend]\nfirst = 1e-4\nfactor = 10\ncount = 4\n";
constexpr int kKillRuns = 24;

// Refined along t_max: a window shorter than 5 t_R is unclassified, a longer one is not, so the
// rounds bisect [1, 16] down to [4.97, 5.19]: 4, 8, 5.66, 4.76, 5.19, 4.97, one point (two runs)
// a round.
const char* kRefineSpec =
    "[sweep]\nname = \"refined\"\nseed = 3\nreplicas = 2\n"
    "refine = { key = \"t_max\", until_factor = 1.05 }\n"
    "[base.model]\nn_boids = 40\n[vary.t_max]\nvalues = [1, 16]\n";
constexpr int kRefineRuns = 16;

// The lines of a table without the wall_s column, the one value that differs between equal runs.
std::vector<std::string> rows_without_wall(const std::string& csv) {
  std::istringstream in(csv);
  std::string line;
  std::vector<std::string> rows;
  while (std::getline(in, line)) rows.push_back(line.substr(0, line.rfind(',')));
  return rows;
}

// Which run directories of `out` hold a summary.json, with its text.
std::map<std::string, std::string> finished_runs(const fs::path& out) {
  std::map<std::string, std::string> done;
  std::error_code ec;
  for (const auto& e : fs::directory_iterator(out, ec))
    if (e.is_directory() && fs::is_regular_file(e.path() / "summary.json"))
      done[e.path().filename().string()] = read_file(e.path() / "summary.json");
  return done;
}

std::string which(const std::string& program) {
  const char* path = std::getenv("PATH");
  std::istringstream dirs(path ? path : "");
  std::string dir;
  while (std::getline(dirs, dir, ':'))
    if (!dir.empty() && ::access((fs::path(dir) / program).c_str(), X_OK) == 0)
      return (fs::path(dir) / program).string();
  return "";
}

class SweepCommand : public CliTest {
 protected:
  fs::path out(const std::string& name = "out") const { return path(name); }
  CliResult sweep(std::vector<std::string> args) const {
    args.insert(args.begin(), "sweep");
    return run(args);
  }
  void kill_and_resume(const char* text, int runs, int min_mid_sweep);
};

TEST_F(SweepCommand, WritesOneRowPerRun) {
  write("tiny.toml", kSpec);
  const CliResult r = sweep({"tiny.toml", "--out", "out", "--jobs", "2"});
  ASSERT_TRUE(r.exited) << r;
  ASSERT_EQ(r.exit_code, 0) << r;
  EXPECT_TRUE(contains(r.err, "sweep tiny: 6 runs (0 done before, 6 now)")) << r;
  const auto rows = rows_without_wall(read("out/results.csv"));
  ASSERT_EQ(rows.size(), 7u);
  EXPECT_EQ(rows[0].rfind("point,replica,dir,seed,alpha_bend,status,", 0), 0u) << rows[0];
  EXPECT_EQ(rows[6].rfind("2,1,p0002-r1,", 0), 0u) << rows[6];
  EXPECT_EQ(finished_runs(out()).size(), 6u);
}

TEST_F(SweepCommand, EachRunIsTheRunOfItsConfig) {
  write("tiny.toml", kSpec);
  ASSERT_EQ(sweep({"tiny.toml", "--out", "out", "--quiet"}).exit_code, 0);
  // `boidloop run` of a run directory's config.toml repeats that run bit for bit.
  const CliResult again = run({"run", "out/p0002-r1/config.toml", "--out", "again", "--quiet"});
  ASSERT_EQ(again.exit_code, 0) << again;
  EXPECT_EQ(read("again/final_state.csv"), read("out/p0002-r1/final_state.csv"));
  const auto a = read_json("again/summary.json"), b = read_json("out/p0002-r1/summary.json");
  EXPECT_EQ(a["params"], b["params"]);
  EXPECT_EQ(a["analysis"], b["analysis"]);
  EXPECT_DOUBLE_EQ(b["params"]["alpha_bend"].get<double>(), 1e-1);
}

TEST_F(SweepCommand, AVariedProfileIsEachRunsProfileAndAColumnOfResults) {
  write("profiles.toml",
        "[sweep]\nname = \"profiles\"\nseed = 3\n"
        "[base.model]\nn_boids = 20\nn_nodes = 6\n[base.run]\nt_max = 0.2\n"
        "[vary.alpha_bend_profile]\nvalues = [\"1\", [1, 0.1, 1, 1, 1, 1]]\n");
  const CliResult r = sweep({"profiles.toml", "--out", "out", "--quiet"});
  ASSERT_EQ(r.exit_code, 0) << r;
  // The list holds commas, so its cell is quoted.
  const std::string results = read("out/results.csv");
  EXPECT_TRUE(contains(results, ",\"1, 0.1, 1, 1, 1, 1\",")) << results;
  EXPECT_EQ(read_json("out/p0001-r0/summary.json")["params"]["alpha_bend_profile"],
            "1, 0.1, 1, 1, 1, 1");
  // Its config.toml repeats the run: the same profile, the same bits.
  const CliResult again = run({"run", "out/p0001-r0/config.toml", "--out", "again", "--quiet"});
  ASSERT_EQ(again.exit_code, 0) << again;
  EXPECT_EQ(read("again/final_state.csv"), read("out/p0001-r0/final_state.csv"));
  EXPECT_NE(read("out/p0000-r0/final_state.csv"), read("out/p0001-r0/final_state.csv"));
}

TEST_F(SweepCommand, ProgressLinesWhenNotATerminal) {
  write("tiny.toml", kSpec);
  const CliResult r = sweep({"tiny.toml", "--out", "out", "--jobs", "1"});
  ASSERT_EQ(r.exit_code, 0) << r;
  EXPECT_TRUE(contains(r.err, "6/6 runs")) << r;
  EXPECT_TRUE(contains(r.err, "left")) << r;
}

TEST(SweepProgressLine, DoneRateAndTimeLeft) {
  EXPECT_EQ(sweep_progress_line(0, 6, 0.0), "0/6 runs  0.0s elapsed  0 runs/min  ? left");
  EXPECT_EQ(sweep_progress_line(3, 6, 12.0), "3/6 runs  12.0s elapsed  15 runs/min  12.0s left");
  EXPECT_EQ(sweep_progress_line(1, 55, 600.0),
            "1/55 runs  10m00s elapsed  0.1 runs/min  9h00m left");
  EXPECT_EQ(sweep_progress_line(6, 6, 1.5), "6/6 runs  1.5s elapsed  240 runs/min  0.0s left");
}

// ---- Acceptance: a bad sweep file gives a clear error naming the key ----

TEST_F(SweepCommand, BadSweepFileNamesTheKey) {
  struct Case {
    const char* text;
    std::vector<const char*> needles;
  };
  const std::vector<Case> cases{
      {"[vary.alpha_bnd]\nvalues = [1e-3]\n",
       {"bad.toml:1", "unknown key 'alpha_bnd'", "did you mean 'alpha_bend'"}},
      {"[base.model]\nmass_ratio = -1\n", {"bad.toml:2", "mass_ratio = -1"}},
      {"[sweep]\nreplicas = 1.5\n", {"bad.toml:2", "[sweep] replicas = 1.5", "integer"}},
      {"[vary.d_align]\nlog = { min = 0.01, max = 1, cont = 3 }\n",
       {"bad.toml:2", "unknown key 'cont'", "'count'"}},
      {"[derived]\nd_repel = \"0.1 * sqrt(n_boid / 400)\"\n",
       {"bad.toml:2", "[derived] d_repel", "unknown key 'n_boid'", "'n_boids'"}},
      {"[vary.dt]\nvalues = [0.005, 0.3]\n", {"bad.toml:1", "point 1 (dt = 0.3)", "stability"}},
  };
  for (const auto& c : cases) {
    write("bad.toml", c.text);
    const CliResult r = sweep({"bad.toml", "--out", "out"});
    EXPECT_TRUE(r.exited) << r;
    EXPECT_EQ(r.exit_code, 2) << c.text << r;
    EXPECT_TRUE(contains(r.err, "boidloop: error: ")) << r;
    for (const char* n : c.needles) EXPECT_TRUE(contains(r.err, n)) << "lacks " << n << "\n" << r;
    EXPECT_FALSE(fs::exists(out())) << "a bad sweep file made " << out();
  }
}

TEST_F(SweepCommand, MissingFileAndNonEmptyOut) {
  CliResult r = sweep({"absent.toml", "--out", "out"});
  EXPECT_EQ(r.exit_code, 2) << r;
  EXPECT_TRUE(contains(r.err, "cannot read 'absent.toml'")) << r;
  write("tiny.toml", kSpec);
  write("out/notes.txt", "mine");
  r = sweep({"tiny.toml", "--out", "out"});
  EXPECT_EQ(r.exit_code, 2) << r;
  EXPECT_TRUE(contains(r.err, "--out out: the directory is not empty; use --resume")) << r;
  EXPECT_EQ(read("out/notes.txt"), "mine");
}

// ---- Acceptance: killed by SIGKILL at random moments, resumed, nothing lost or doubled ----

// Starts the binary with `args` in `cwd` and returns its pid (output to /dev/null).
pid_t spawn(const std::vector<std::string>& args, const fs::path& cwd) {
  std::vector<std::string> storage{testing::boidloop_exe()};
  storage.insert(storage.end(), args.begin(), args.end());
  std::vector<char*> argv;
  for (auto& s : storage) argv.push_back(s.data());
  argv.push_back(nullptr);
  posix_spawn_file_actions_t actions;
  posix_spawn_file_actions_init(&actions);
  posix_spawn_file_actions_addopen(&actions, STDOUT_FILENO, "/dev/null", O_WRONLY, 0);
  posix_spawn_file_actions_addopen(&actions, STDERR_FILENO, "/dev/null", O_WRONLY, 0);
  posix_spawn_file_actions_addchdir_np(&actions, cwd.c_str());
  pid_t pid = -1;
  const int rc = posix_spawn(&pid, argv[0], &actions, nullptr, argv.data(), environ);
  posix_spawn_file_actions_destroy(&actions);
  return rc == 0 ? pid : -1;
}

// Runs the sweep `text` of `runs` runs once whole, then in eight tries each killed by SIGKILL
// at a random moment and resumed, and compares the two; at least `min_mid_sweep` kills must fall
// between the first and the last run.
void SweepCommand::kill_and_resume(const char* text, int runs, int min_mid_sweep) {
  write("tiny.toml", text);
  const std::size_t all = static_cast<std::size_t>(runs);
  const std::vector<std::string> args{"sweep",  "tiny.toml", "--out",    "killed",
                                      "--jobs", "2",         "--resume", "--quiet"};
  // The uninterrupted sweep: the table to reach, and how long a sweep takes.
  const auto t0 = std::chrono::steady_clock::now();
  const CliResult whole = run({"sweep", "tiny.toml", "--out", "whole", "--jobs", "2", "--quiet"});
  ASSERT_EQ(whole.exit_code, 0) << whole;
  const double span = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();

  const unsigned seed = std::random_device{}();
  SCOPED_TRACE("kill moments from seed " + std::to_string(seed));
  std::mt19937 rng(seed);
  // Eight tries, each killed at a random moment: the first while it starts (maybe inside its
  // first runs), six once it has finished one more run than the last try left, plus a random
  // part of one run's time (inside a run's files, between a summary and its row, between runs)
  // but before the run after it ends, so that a try moves the sweep on by about one run whatever
  // the machine's load does to the time of a run, and the last once every run has its summary
  // (while it writes the final tables, or after).
  const double per_run = span / runs;  // two at once: about half a run's time
  std::uniform_real_distribution<double> extra(0.0, per_run);
  const auto wait_for = [&](std::size_t target) {
    const auto until = std::chrono::steady_clock::now() + std::chrono::seconds(20);
    while (finished_runs(out("killed")).size() < target && std::chrono::steady_clock::now() < until)
      std::this_thread::sleep_for(std::chrono::milliseconds(1));
  };
  int kills = 0, killed_mid_sweep = 0;
  std::map<std::string, std::string> finished;  // run directory -> its summary when first seen
  for (int attempt = 0; attempt < 8; ++attempt) {
    const pid_t pid = spawn(args, dir());
    ASSERT_GT(pid, 0);
    const std::size_t done = finished.size();
    const std::size_t target = attempt == 0   ? 0
                               : attempt == 7 ? all
                                              : std::min<std::size_t>(done + 1, all - 1);
    wait_for(target);
    const auto kill_at = std::chrono::steady_clock::now() +
                         std::chrono::duration<double>(extra(rng) / (attempt == 7 ? 4 : 1));
    while (std::chrono::steady_clock::now() < kill_at &&
           (attempt == 7 || finished_runs(out("killed")).size() <= target))
      std::this_thread::sleep_for(std::chrono::milliseconds(1));
    ::kill(pid, SIGKILL);
    int status = 0;
    ASSERT_EQ(::waitpid(pid, &status, 0), pid);
    const bool was_killed = WIFSIGNALED(status) && WTERMSIG(status) == SIGKILL;
    kills += was_killed;
    // A finished run stays finished: its summary is never written again.
    for (const auto& [name, text] : finished_runs(out("killed"))) {
      const auto [it, fresh] = finished.emplace(name, text);
      EXPECT_EQ(it->second, text) << name << " was run again after it had finished";
    }
    killed_mid_sweep += was_killed && finished.size() > done && finished.size() < all;
  }
  EXPECT_GE(kills, 5) << "the sweep ended before it could be killed 5 times";
  EXPECT_GE(killed_mid_sweep, min_mid_sweep)
      << "too few kills fell between the first and the last run";

  const CliResult last = run(args);
  ASSERT_EQ(last.exit_code, 0) << last;
  for (const auto& [name, text] : finished_runs(out("killed"))) {
    if (finished.count(name) != 0) {
      EXPECT_EQ(finished.at(name), text) << name << " was run again";
    }
  }
  // Every run exactly once, in order, with the uninterrupted sweep's values.
  EXPECT_EQ(rows_without_wall(read("killed/results.csv")),
            rows_without_wall(read("whole/results.csv")));
  const std::string jsonl = read("killed/results.jsonl");
  std::set<std::pair<int, int>> keys;
  std::istringstream lines(jsonl);
  std::string line;
  int n = 0;
  while (std::getline(lines, line)) {
    const auto j = nlohmann::json::parse(line);
    keys.emplace(j["point"].get<int>(), j["replica"].get<int>());
    ++n;
  }
  EXPECT_EQ(n, runs);
  EXPECT_EQ(keys.size(), all);
  EXPECT_EQ(finished_runs(out("killed")).size(), all);
  for (const auto& name : testing::partial_outputs(out("killed")))
    EXPECT_FALSE(name.ends_with(".tmp")) << name << " left behind";
}

TEST_F(SweepCommand, KilledAtRandomMomentsAndResumedLosesAndDoublesNothing) {
  kill_and_resume(kKillSpec, kKillRuns, 4);
}

TEST_F(SweepCommand, ARefinedSweepKilledAndResumedLosesAndDoublesNothing) {
  // Its runs end two at a time, a round after the other: seven moments between the first and
  // the last.
  kill_and_resume(kRefineSpec, kRefineRuns, 3);
}

// ---- Acceptance: two MPI ranks give the single-process table ----

class MpiSweep : public SweepCommand {
 protected:
  // `mpirun -np 2 boidloop ARGS` in dir(); returns mpirun's exit status and its output.
  std::pair<int, std::string> mpirun(const std::string& args) const {
    // Containers often forbid the cross-process copies OpenMPI would use for large messages.
    const std::string cmd = "cd '" + dir().string() +
                            "' && OMPI_MCA_btl_vader_single_copy_mechanism=none '" +
                            which("mpirun") + "' --allow-run-as-root --oversubscribe -np 2 '" +
                            testing::boidloop_exe() + "' " + args + " > .capture/mpi.out 2>&1";
    const int rc = std::system(cmd.c_str());
    return {rc, read_file(dir() / ".capture" / "mpi.out")};
  }
};

#ifdef BOIDLOOP_HAVE_MPI
#define BOIDLOOP_NEED_MPIRUN() \
  if (which("mpirun").empty()) GTEST_SKIP() << "no mpirun on PATH"
#else
#define BOIDLOOP_NEED_MPIRUN() GTEST_SKIP() << "built without MPI"
#endif

TEST_F(MpiSweep, TwoRanksGiveTheSingleProcessTable) {
  BOIDLOOP_NEED_MPIRUN();
  write("tiny.toml", kSpec);
  const CliResult one = run({"sweep", "tiny.toml", "--out", "one", "--jobs", "1", "--quiet"});
  ASSERT_EQ(one.exit_code, 0) << one;
  const auto [rc, log] = mpirun("sweep tiny.toml --out two --jobs 1");
  ASSERT_EQ(rc, 0) << log;
  // One sweep on two ranks (not two sweeps of one rank each), reported once, by rank 0.
  EXPECT_TRUE(contains(log, "sweep tiny: 6 runs (0 done before, 6 now)")) << log;
  EXPECT_TRUE(contains(log, " on 2 ranks -> two")) << log;
  EXPECT_EQ(log.find("sweep tiny:"), log.rfind("sweep tiny:")) << log;
  EXPECT_EQ(rows_without_wall(read("two/results.csv")), rows_without_wall(read("one/results.csv")));
  EXPECT_EQ(finished_runs(out("two")).size(), 6u);

  // Resumed on two ranks with fewer runs left than workers: the same table again.
  fs::remove_all(out("two") / "p0001-r1");
  fs::rename(out("two") / "p0002-r0", out("two") / "p0002-r0.staging-4242");  // killed
  fs::remove(out("two") / "p0002-r0.staging-4242" / "summary.json");
  const auto [rc2, log2] = mpirun("sweep tiny.toml --out two --jobs 2 --resume");
  ASSERT_EQ(rc2, 0) << log2;
  EXPECT_TRUE(contains(log2, "sweep tiny: 6 runs (4 done before, 2 now)")) << log2;
  EXPECT_EQ(rows_without_wall(read("two/results.csv")), rows_without_wall(read("one/results.csv")));
}

TEST_F(MpiSweep, BadSweepFileIsReportedOnce) {
  BOIDLOOP_NEED_MPIRUN();
  write("bad.toml", "[vary.alpha_bnd]\nvalues = [1e-3]\n");
  const auto [rc, log] = mpirun("sweep bad.toml --out out");
  EXPECT_NE(rc, 0) << log;
  EXPECT_TRUE(contains(log, "bad.toml:1: unknown key 'alpha_bnd' in [vary]")) << log;
  EXPECT_EQ(log.find("unknown key"), log.rfind("unknown key")) << log;
  EXPECT_FALSE(fs::exists(out()));
}

}  // namespace
}  // namespace boidloop::cli
