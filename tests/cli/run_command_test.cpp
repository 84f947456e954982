// `boidloop run` as a user sees it: the exit code, the messages for bad input, and the files a
// run leaves in its output directory.

#include "cli/run_command.hpp"

#include <gtest/gtest.h>
#include <sys/stat.h>
#include <unistd.h>

#include <chrono>
#include <cmath>
#include <cstdint>
#include <filesystem>
#include <iterator>
#include <limits>
#include <nlohmann/json.hpp>
#include <numbers>
#include <string>
#include <vector>

#include "cli/cli_test_support.hpp"
#include "io/checkpoint.hpp"
#include "io/dir_lock.hpp"
#include "io/gsd.hpp"
#include "io/run_files.hpp"
#include "io/state_csv.hpp"

namespace boidloop::cli {
namespace {

namespace fs = std::filesystem;
using testing::CliResult;
using testing::CliTest;
using testing::contains;
using testing::count_rows;
using testing::expect_bad_input;
using testing::expect_completed_run;
using testing::kOutputFiles;
using testing::partial_outputs;

// Ten steps of the default model: fast enough for every test here.
const std::vector<std::string> kShort{"--set", "t_max=0.05"};

class RunCommand : public CliTest {
 protected:
  fs::path out() const { return path("out"); }

  // `boidloop run ARGS... --out out` plus the short duration.
  CliResult run_short(std::vector<std::string> args) const {
    std::vector<std::string> all{"run"};
    all.insert(all.end(), args.begin(), args.end());
    all.insert(all.end(), kShort.begin(), kShort.end());
    all.insert(all.end(), {"--out", out().string()});
    return run(all);
  }

  // Writes a config file and runs it.
  CliResult run_config(const std::string& text) const {
    write("bad.toml", text);
    return run_short({"bad.toml"});
  }

  // A minimal valid state: `boids` boids near the centre and `nodes` nodes on the unit circle.
  std::string state_csv(int boids, int nodes) const {
    std::string s = "kind,x,y,vx,vy\n";
    for (int i = 0; i < boids; ++i) s += "boid," + std::to_string(0.1 * i) + ",0.05,0,0.5\n";
    for (int k = 0; k < nodes; ++k) {
      const double a = 2 * std::numbers::pi * k / nodes;
      s += "node," + std::to_string(std::cos(a)) + "," + std::to_string(std::sin(a)) + ",0,0\n";
    }
    return s;
  }
};

// ---- Bad input: a config file ----

TEST_F(RunCommand, RejectsUnknownKeyInConfigFile) {
  const auto r = run_config("[model]\nfrobnication = 1\n");
  expect_bad_input(r, {"bad.toml:2", "unknown key", "frobnication"}, out());
}

TEST_F(RunCommand, RejectsUnknownTable) {
  const auto r = run_config("[modle]\nn_boids = 10\n");
  expect_bad_input(r, {"bad.toml", "unknown table", "[modle]", "did you mean [model]"}, out());
}

TEST_F(RunCommand, RejectsMisspeltKeyWithSuggestion) {
  const auto r = run_config("[model]\nd_alig = 0.3\n");
  expect_bad_input(r, {"bad.toml:2", "d_alig", "did you mean 'd_align'"}, out());
}

TEST_F(RunCommand, SuggestsKeyWithSwappedLetters) {
  const auto r = run_config("[model]\nk_sprnig = 100\n");
  expect_bad_input(r, {"bad.toml:2", "k_sprnig", "did you mean 'k_spring'"}, out());
}

TEST_F(RunCommand, SuggestionNamesTheTableOfTheKey) {
  const auto r = run_config("[model]\nt_mx = 1\n");
  expect_bad_input(r, {"bad.toml:2", "t_mx", "did you mean 't_max' (in [run])"}, out());
}

TEST_F(RunCommand, RejectsStringForInteger) {
  const auto r = run_config("[model]\nn_boids = \"many\"\n");
  expect_bad_input(r, {"bad.toml:2", "n_boids", "\"many\"", "wrong type"}, out());
}

TEST_F(RunCommand, RejectsRealForInteger) {
  const auto r = run_config("[model]\nn_boids = 3.5\n");
  expect_bad_input(r, {"bad.toml:2", "n_boids", "3.5", "wrong type"}, out());
}

TEST_F(RunCommand, RejectsStringForReal) {
  const auto r = run_config("[model]\nd_align = \"wide\"\n");
  expect_bad_input(r, {"bad.toml:2", "d_align", "\"wide\"", "wrong type"}, out());
}

TEST_F(RunCommand, RejectsUnknownChoice) {
  const auto r = run_config("[run]\nstart = \"spinning\"\n");
  expect_bad_input(r, {"bad.toml:2", "start", "spinning", "rotating|still"}, out());
}

TEST_F(RunCommand, RejectsNegativeSize) {
  const auto r = run_config("[model]\nn_boids = -5\n");
  expect_bad_input(r, {"bad.toml:2", "n_boids", "-5"}, out());
}

TEST_F(RunCommand, RejectsZeroSize) {
  const auto r = run_config("[model]\nd_repel = 0\n");
  expect_bad_input(r, {"bad.toml:2", "d_repel = 0", "in [1e-06, 10]"}, out());
}

TEST_F(RunCommand, RejectsFourNodes) {
  const auto r = run_config("[model]\nn_nodes = 4\n");
  expect_bad_input(r, {"bad.toml:2", "n_nodes = 4", "[5, "}, out());
}

TEST_F(RunCommand, RejectsDtAboveStabilityLimit) {
  const auto r = run_config("[run]\ndt = 0.01\n");
  expect_bad_input(r, {"dt = 0.01", "stability limit", "--allow-unstable"}, out());
  // One message listing every broken limit, not one block per limit.
  EXPECT_EQ(r.err.find("use dt <"), r.err.rfind("use dt <")) << r.err;
  EXPECT_NE(r.err.find("stab-springs"), std::string::npos) << r.err;
}

TEST_F(RunCommand, RejectsDtAboveStabilityLimitFromSet) {
  const auto r = run_short({"--set", "dt=0.01"});
  expect_bad_input(r, {"dt = 0.01", "stability limit"}, out());
}

TEST_F(RunCommand, RejectsNonexistentConfigFile) {
  const auto r = run_short({"no_such_config.toml"});
  expect_bad_input(r, {"cannot read", "no_such_config.toml"}, out());
}

TEST_F(RunCommand, RejectsDirectoryAsConfigFile) {
  fs::create_directories(path("conf.d"));
  const auto r = run_short({"conf.d"});
  expect_bad_input(r, {"conf.d", "directory"}, out());
}

TEST_F(RunCommand, RejectsMalformedTomlWithFileAndLine) {
  const auto r = run_config("[model]\nn_boids = 10\nd_align = = 3\n");
  expect_bad_input(r, {"bad.toml:3", "malformed TOML"}, out());
}

TEST_F(RunCommand, RejectsUnterminatedTableHeader) {
  const auto r = run_config("[model\nn_boids = 10\n");
  expect_bad_input(r, {"bad.toml:1", "malformed TOML"}, out());
}

TEST_F(RunCommand, RejectsKeyInTheWrongTable) {
  const auto r = run_config("[model]\nn_boids = 10\ndt = 0.001\n");
  expect_bad_input(r, {"bad.toml:3", "'dt'", "belongs in [run]", "not [model]"}, out());
}

TEST_F(RunCommand, RejectsKeyAtTopLevel) {
  const auto r = run_config("n_boids = 10\n");
  expect_bad_input(r, {"bad.toml:1", "'n_boids'", "belongs in [model]"}, out());
}

TEST_F(RunCommand, RejectsCrossKeyRuleInFile) {
  const auto r = run_config("[run]\ninner_radius = 0.95\n");
  expect_bad_input(r, {"bad.toml:2", "inner_radius = 0.95", "init_radius"}, out());
}

// ---- Bad input: --set ----

TEST_F(RunCommand, RejectsSetWithoutEquals) {
  const auto r = run_short({"--set", "n_boids"});
  expect_bad_input(r, {"--set n_boids", "key=value"}, out());
}

TEST_F(RunCommand, RejectsSetWithEmptyValue) {
  const auto r = run_short({"--set", "n_boids="});
  expect_bad_input(r, {"--set n_boids=", "key=value"}, out());
}

TEST_F(RunCommand, RejectsSetUnknownKey) {
  const auto r = run_short({"--set", "zorblat=1"});
  expect_bad_input(r, {"zorblat", "unknown key"}, out());
}

TEST_F(RunCommand, RejectsSetMisspeltKeyWithSuggestion) {
  const auto r = run_short({"--set", "alpha_alin=1"});
  expect_bad_input(r, {"alpha_alin", "did you mean 'alpha_align'"}, out());
}

TEST_F(RunCommand, RejectsSetBadValue) {
  const auto r = run_short({"--set", "n_boids=abc"});
  expect_bad_input(r, {"n_boids", "abc"}, out());
}

TEST_F(RunCommand, RejectsSetOutOfRange) {
  const auto r = run_short({"--set", "d_align=-1"});
  expect_bad_input(r, {"d_align", "-1", "in [1e-06, 1000]"}, out());
}

TEST_F(RunCommand, RejectsSetUnknownTable) {
  const auto r = run_short({"--set", "modl.n_boids=10"});
  expect_bad_input(r, {"modl", "did you mean 'model'"}, out());
}

TEST_F(RunCommand, RejectsSetKeyInTheWrongTable) {
  const auto r = run_short({"--set", "model.dt=0.001"});
  expect_bad_input(r, {"dt", "belongs in [run]"}, out());
}

TEST_F(RunCommand, RejectsSetCrossKeyRule) {
  const auto r = run_short({"--set", "inner_radius=0.95"});
  expect_bad_input(r, {"inner_radius = 0.95", "init_radius"}, out());
}

// ---- Bad input: --init ----

TEST_F(RunCommand, RejectsNonexistentInitFile) {
  const auto r = run_short({"--init", "missing_state.csv"});
  expect_bad_input(r, {"cannot read", "missing_state.csv"}, out());
}

TEST_F(RunCommand, RejectsDirectoryAsInitFile) {
  fs::create_directories(path("states"));
  const auto r = run_short({"--init", "states"});
  expect_bad_input(r, {"states", "directory"}, out());
}

TEST_F(RunCommand, RejectsInitWithWrongHeader) {
  write("init.csv", "x,y,vx,vy\n0,0,0,0\n");
  const auto r = run_short({"--init", "init.csv"});
  expect_bad_input(r, {"init.csv:1", "header", "kind,x,y,vx,vy"}, out());
}

TEST_F(RunCommand, RejectsInitWithNonNumberAndNamesTheLine) {
  std::string text = state_csv(2, 6);
  text += "node,0.5,oops,0,0\n";  // line 10: header, 2 boids, 6 nodes, then this one
  write("init.csv", text);
  const auto r = run_short({"--init", "init.csv"});
  expect_bad_input(r, {"init.csv:10", "'oops'", "not a number"}, out());
}

TEST_F(RunCommand, RejectsInitWithTooFewNodes) {
  write("init.csv", state_csv(3, 4));
  const auto r = run_short({"--init", "init.csv"});
  expect_bad_input(r, {"init.csv", "4 nodes", "at least 5"}, out());
}

TEST_F(RunCommand, RejectsInitWithoutBoids) {
  write("init.csv", state_csv(0, 8));
  const auto r = run_short({"--init", "init.csv"});
  expect_bad_input(r, {"init.csv", "0 boids"}, out());
}

// ---- Bad input: options ----

TEST_F(RunCommand, RejectsNegativeThreads) {
  const auto r = run_short({"--threads", "-1"});
  expect_bad_input(r, {"--threads", "-1"}, out());
}

TEST_F(RunCommand, RejectsNonNumericThreads) {
  const auto r = run_short({"--threads", "many"});
  expect_bad_input(r, {"--threads", "many"}, out());
}

TEST_F(RunCommand, RejectsNonNumericSeed) {
  const auto r = run_short({"--seed", "abc"});
  expect_bad_input(r, {"--seed", "abc"}, out());
}

TEST_F(RunCommand, RejectsSeedOutOfRange) {
  const auto r = run_short({"--seed", "9007199254740993"});
  expect_bad_input(r, {"seed", "9007199254740993"}, out());
}

TEST_F(RunCommand, RejectsUnknownOption) {
  const auto r = run_short({"--frobnicate"});
  expect_bad_input(r, {"--frobnicate"}, out());
}

TEST_F(RunCommand, RejectsOutDirThatIsAFile) {
  write("out", "not a directory\n");
  const auto r = run_short({});
  EXPECT_TRUE(r.exited) << r;
  EXPECT_EQ(r.exit_code, 2) << r;  // the argument: --out names a file
  EXPECT_TRUE(contains(r.err, "exists and is not a directory")) << r;
  EXPECT_TRUE(contains(r.err, out().string())) << r;
  EXPECT_EQ(read("out"), "not a directory\n");
}

TEST_F(RunCommand, BadInputLeavesAnExistingOutDirUntouched) {
  fs::create_directories(out());
  write("out/notes.txt", "keep me\n");
  const auto r = run_config("[model]\nn_boids = -5\n");
  expect_bad_input(r, {"n_boids", "-5"}, out());
  EXPECT_EQ(read("out/notes.txt"), "keep me\n");
  std::size_t entries = 0;
  for (const auto& e : fs::directory_iterator(out())) entries += e.exists() ? 1 : 0;
  EXPECT_EQ(entries, 1u);
}

// ---- An output directory is a transaction ----

// Refused as bad input (exit 2), with every `needle` in the message.
void expect_refused(const CliResult& r, std::initializer_list<std::string_view> needles) {
  EXPECT_TRUE(r.exited) << r;
  EXPECT_EQ(r.exit_code, 2) << r;
  for (const auto needle : needles)
    EXPECT_TRUE(contains(r.err, needle)) << "stderr lacks \"" << needle << "\"\n" << r;
}

TEST_F(RunCommand, AnExistingRunIsRefusedWithoutOverwrite) {
  expect_completed_run(run_short({"--quiet"}), out());
  const std::string summary = read("out/summary.json");
  const auto r = run_short({"--quiet", "--seed", "2"});
  expect_refused(r, {"--out", "holds files already", "--overwrite"});
  EXPECT_EQ(read("out/summary.json"), summary);
  EXPECT_FALSE(fs::exists(path(".out.lock")));  // the lock goes with its run
}

// A rerun with gsd_every = 0 once kept the old trajectory beside the new summary.
TEST_F(RunCommand, OverwriteReplacesTheRunWhole) {
  expect_completed_run(run_short({"--quiet", "--set", "gsd_every=5"}), out());
  ASSERT_TRUE(fs::exists(out() / "trajectory.gsd"));
  const auto r = run_short({"--quiet", "--seed", "2", "--set", "gsd_every=0", "--overwrite"});
  EXPECT_EQ(r.exit_code, 0) << r;
  EXPECT_FALSE(fs::exists(out() / "trajectory.gsd"));
  EXPECT_EQ(read_json("out/summary.json")["seed"], 2);
  for (const auto& e : fs::directory_iterator(path(".")))
    EXPECT_FALSE(contains(e.path().filename().string(), ".staging-")) << e.path();
}

TEST_F(RunCommand, OverwriteReplacesOnlyARunDirectory) {
  fs::create_directories(out());
  write("out/notes.txt", "keep me\n");
  const auto r = run_short({"--quiet", "--overwrite"});
  expect_refused(r, {"holds notes.txt, which is not a file of a run"});
  EXPECT_EQ(read("out/notes.txt"), "keep me\n");
}

// `ln -s victim DIR/trajectory.gsd` once made the run write into the victim.
TEST_F(RunCommand, ALinkPlantedInTheOutIsNeverFollowed) {
  expect_completed_run(run_short({"--quiet"}), out());
  write("victim", "precious\n");
  for (const char* name : {"trajectory.gsd", "final_state.csv.tmp"}) {
    fs::remove(out() / name);
    fs::create_symlink(path("victim"), out() / name);
    const auto r = run_short({"--quiet", "--overwrite", "--set", "gsd_every=5"});
    expect_refused(r, {"which is not a file of a run"});
    EXPECT_EQ(read("victim"), "precious\n") << name;
    fs::remove(out() / name);
  }
}

TEST_F(RunCommand, ASecondRunOnOneOutIsRefusedWithTheFirstsProcessId) {
  const io::DirLock first(io::RunFiles::lock_beside(out()), "--out out", "run", true);
  const auto r = run_short({"--quiet"});
  expect_bad_input(r, {"another run (process " + std::to_string(::getpid()) + ")"}, out());
  EXPECT_FALSE(fs::exists(out()));
}

// An --out that cannot be written is found before the first step, not after the whole run
// (this one would take hours).
TEST_F(RunCommand, AnUnwritableOutIsFoundBeforeTheFirstStep) {
  write("file", "x\n");
  const auto r = run({"run", "--quiet", "--set", "t_max=100000", "--set", "gsd_every=0", "--out",
                      path("file/sub").string()});
  EXPECT_TRUE(r.exited) << r;
  EXPECT_EQ(r.exit_code, 3) << r;
  EXPECT_TRUE(contains(r.err, path("file").string())) << r;
}

TEST_F(RunCommand, RestartMayReplaceItsOwnDirectory) {
  const fs::path whole = path("whole");
  expect_completed_run(run({"run", "--set", "t_max=10", "--quiet", "--out", whole.string()}),
                       whole);
  expect_completed_run(run({"run", "--set", "t_max=5", "--quiet", "--out", out().string()}), out());
  const auto r = run({"run", "--restart", (out() / "checkpoint.bin").string(), "--t-max", "10",
                      "--quiet", "--out", out().string()});
  expect_completed_run(r, out());
  EXPECT_EQ(read("out/checkpoint.bin"), testing::read_file(whole / "checkpoint.bin"));
  // Into another run's directory it needs --overwrite like any run.
  const auto again = run({"run", "--restart", (out() / "checkpoint.bin").string(), "--t-max", "10",
                          "--quiet", "--out", whole.string()});
  expect_refused(again, {"holds files already"});
}

// ---- Warnings ----

// Every default run printed the A10 warning, and only --quiet, which hides the progress too,
// silenced it.
TEST_F(RunCommand, NoWarnSilencesOneWarningAndRefusesAnUnknownOne) {
  const auto loud = run({"run", "--set", "t_max=0.05", "--out", path("loud").string()});
  EXPECT_TRUE(contains(loud.err, "A10:")) << loud;
  const auto r =
      run({"run", "--set", "t_max=0.05", "--no-warn", "A10", "--out", path("quiet_a10").string()});
  EXPECT_EQ(r.exit_code, 0) << r;
  EXPECT_FALSE(contains(r.err, "warning")) << r;
  EXPECT_TRUE(contains(r.err, "steps in")) << r;  // the report stays
  const auto bad = run_short({"--no-warn", "A11"});
  expect_bad_input(bad, {"--no-warn A11", "did you mean A10?"}, out());
}

// A warning's line: "  A8: ...".
std::string indented(const std::string& id) {
  std::string line = "  ";
  line += id;
  line += ':';
  return line;
}

// Several at once, as a comma list or the option repeated; a name that is no warning is refused
// with the list of those there are.
TEST_F(RunCommand, NoWarnTakesAListAndNamesTheWarningsThereAre) {
  // A loop of soft springs breaks A8 (springs far from rest) beside Table I's A10.
  const auto soft = [&](std::vector<std::string> no_warn, const std::string& name) {
    std::vector<std::string> args = {"run", "--set", "t_max=0.05", "--set", "k_spring=1"};
    args.insert(args.end(), no_warn.begin(), no_warn.end());
    args.insert(args.end(), {"--out", path(name).string()});
    const auto r = run(args);
    EXPECT_EQ(r.exit_code, 0) << r;
    return r.err;
  };
  const std::string loud = soft({}, "loud");
  EXPECT_TRUE(contains(loud, indented("A8")) && contains(loud, indented("A10"))) << loud;
  const std::string one = soft({"--no-warn", "A10"}, "one");
  EXPECT_TRUE(contains(one, indented("A8"))) << one;
  EXPECT_FALSE(contains(one, "A10")) << one;
  EXPECT_FALSE(contains(soft({"--no-warn", "A10,A8"}, "comma"), "warning"));
  EXPECT_FALSE(contains(soft({"--no-warn", "A8", "--no-warn", "A10"}, "repeated"), "warning"));

  const auto unknown = run_short({"--no-warn", "A10,bogus"});
  expect_bad_input(unknown,
                   {"--no-warn bogus", "not a warning", "the warnings are A3, A5, A6, A8, A9, A10"},
                   out());
  EXPECT_FALSE(contains(unknown.err, "did you mean")) << unknown;
}

// On a terminal, --no-warn keeps the progress bar that --quiet hides (run under script(1), which
// gives the run a pseudo-terminal).
TEST_F(RunCommand, NoWarnKeepsTheProgressBarOnATerminal) {
  if (std::system("command -v script > /dev/null 2>&1") != 0) GTEST_SKIP() << "no script(1)";
  const auto on_terminal = [&](const std::string& options, const std::string& name) {
    std::string cmd = "cd '";
    cmd += dir().string();
    cmd += "' && script -qec \"'";
    cmd += testing::boidloop_exe();
    cmd += "' run --set t_max=0.5 " + options + " --out " + name;
    cmd += "\" /dev/null < /dev/null > " + name + ".txt 2>&1";
    EXPECT_EQ(std::system(cmd.c_str()), 0) << cmd;
    return read(name + ".txt");
  };
  const std::string loud = on_terminal("", "loud");
  EXPECT_TRUE(contains(loud, "A10:")) << loud;
  EXPECT_TRUE(contains(loud, "100%")) << loud;
  const std::string no_warn = on_terminal("--no-warn A10", "no_warn");
  EXPECT_FALSE(contains(no_warn, "warning")) << no_warn;
  EXPECT_TRUE(contains(no_warn, "100%")) << no_warn;  // the progress bar, to the end
  const std::string quiet = on_terminal("--quiet", "quiet");
  EXPECT_FALSE(contains(quiet, "warning")) << quiet;
  EXPECT_FALSE(contains(quiet, "100%")) << quiet;
}

// ---- Runs that work ----

TEST_F(RunCommand, ShortRunWritesAllFiles) {
  const auto r = run_short({"--quiet"});
  expect_completed_run(r, out());
  for (const char* f : kOutputFiles) EXPECT_GT(fs::file_size(out() / f), 0u) << f;
  EXPECT_EQ(partial_outputs(out()).size(), kOutputFiles.size());

  const auto summary = read_json("out/summary.json");
  EXPECT_EQ(summary.at("status"), "completed");
  EXPECT_EQ(summary.at("message"), "");
  EXPECT_EQ(summary.at("steps"), 10);
  EXPECT_EQ(summary.at("seed"), 1);
  EXPECT_EQ(summary.at("init"), "appendix_a1");
  EXPECT_DOUBLE_EQ(summary.at("t").get<double>(), 0.05);
  EXPECT_EQ(summary.at("params").at("n_boids"), 400);
  EXPECT_EQ(summary.at("params").at("n_nodes"), 150);
  EXPECT_DOUBLE_EQ(summary.at("params").at("t_max").get<double>(), 0.05);
  EXPECT_TRUE(summary.at("constraints").is_array());
  EXPECT_TRUE(summary.at("final").is_object());

  const std::string state = read("out/final_state.csv");
  EXPECT_TRUE(state.starts_with("kind,x,y,vx,vy\n"));
  EXPECT_EQ(count_rows(state, "boid"), 400);
  EXPECT_EQ(count_rows(state, "node"), 150);

  EXPECT_TRUE(read("out/timeseries.csv").starts_with("step,"));
  EXPECT_TRUE(contains(read("out/config.toml"), "t_max = 0.05"));
  EXPECT_TRUE(read("out/final.png").starts_with("\x89PNG\r\n\x1a\n"));
}

TEST_F(RunCommand, SeedOptionReachesTheSummary) {
  const auto r = run_short({"--quiet", "--seed", "7"});
  expect_completed_run(r, out());
  const auto summary = read_json("out/summary.json");
  EXPECT_EQ(summary.at("seed"), 7);
  EXPECT_EQ(summary.at("params").at("seed"), 7);
}

TEST_F(RunCommand, ConfigFileAndSetReachTheSummary) {
  write("my.toml", "[model]\nd_align = 0.3\n[run]\nstart = \"still\"\n");
  const auto r = run_short({"my.toml", "--set", "u_repel=0.2", "--quiet"});
  expect_completed_run(r, out());
  const auto params = read_json("out/summary.json").at("params");
  EXPECT_DOUBLE_EQ(params.at("d_align").get<double>(), 0.3);
  EXPECT_DOUBLE_EQ(params.at("u_repel").get<double>(), 0.2);
  EXPECT_EQ(params.at("start"), "still");
}

TEST_F(RunCommand, WrittenConfigReproducesTheRun) {
  const auto first = run_short({"--quiet", "--seed", "3", "--set", "d_align=0.25"});
  expect_completed_run(first, out());
  const fs::path again = path("again");
  const auto second =
      run({"run", (out() / "config.toml").string(), "--quiet", "--out", again.string()});
  expect_completed_run(second, again);
  EXPECT_EQ(testing::read_file(again / "final_state.csv"), read("out/final_state.csv"));
  EXPECT_EQ(testing::read_file(again / "config.toml"), read("out/config.toml"));
}

TEST_F(RunCommand, ZeroDurationWritesTheStart) {
  const auto r = run({"run", "--set", "t_max=0", "--quiet", "--out", out().string()});
  expect_completed_run(r, out());
  const auto summary = read_json("out/summary.json");
  EXPECT_EQ(summary.at("steps"), 0);
  EXPECT_EQ(summary.at("status"), "completed");
}

TEST_F(RunCommand, CreatesNestedOutDir) {
  const fs::path nested = path("a/b/c");
  const auto r = run({"run", "--set", "t_max=0.05", "--quiet", "--out", "a/b/c"});
  expect_completed_run(r, nested);
}

TEST_F(RunCommand, QuietRunPrintsNothing) {
  const auto r = run_short({"--quiet"});
  expect_completed_run(r, out());
  EXPECT_EQ(r.err, "");
  EXPECT_EQ(r.out, "");
}

TEST_F(RunCommand, LoudRunReportsStepsAndOutDir) {
  const auto r = run_short({});
  expect_completed_run(r, out());
  EXPECT_TRUE(contains(r.err, "10 steps")) << r;
  EXPECT_TRUE(contains(r.err, out().string())) << r;
}

TEST_F(RunCommand, ExplicitEulerIsRefusedByDefault) {
  const auto r = run_short({"--set", "integrator=explicit_euler"});
  expect_bad_input(r, {"stability limit", "explicit Euler", "--allow-unstable"}, out());
}

TEST_F(RunCommand, ExplicitEulerRunsWithAllowUnstable) {
  const auto r = run_short({"--set", "integrator=explicit_euler", "--allow-unstable", "--quiet"});
  EXPECT_TRUE(r.exited) << r;
  EXPECT_TRUE(r.exit_code == 0 || r.exit_code == 1) << r;
  for (const char* f : kOutputFiles) EXPECT_TRUE(fs::is_regular_file(out() / f)) << f;
  const auto summary = read_json("out/summary.json");
  EXPECT_EQ(summary.at("status"), r.exit_code == 0 ? "completed" : "failed");
  EXPECT_EQ(summary.at("params").at("integrator"), "explicit_euler");
}

TEST_F(RunCommand, BlowUpExitsOneAndKeepsTheLastFiniteState) {
  // Explicit Euler at 4000 times its stability limit: the boundary blows up within seconds.
  const auto r = run({"run", "--set", "integrator=explicit_euler", "--set", "t_max=5",
                      "--allow-unstable", "--quiet", "--out", out().string()});
  EXPECT_TRUE(r.exited) << r;
  ASSERT_TRUE(r.exit_code == 0 || r.exit_code == 1) << r;
  for (const char* f : kOutputFiles) EXPECT_TRUE(fs::is_regular_file(out() / f)) << f;
  const auto summary = read_json("out/summary.json");
  if (r.exit_code == 1) {
    EXPECT_EQ(summary.at("status"), "failed");
    EXPECT_NE(summary.at("message"), "");
    EXPECT_LT(summary.at("steps").get<long long>(), 1000);
    EXPECT_TRUE(contains(r.err, "non-finite")) << r;
    EXPECT_TRUE(contains(r.err, "final_state.csv")) << r;
  } else {
    EXPECT_EQ(summary.at("status"), "completed");
  }
  // Whatever happened, final_state.csv is a readable, finite state.
  const State s = io::read_state_csv((out() / "final_state.csv").string());
  EXPECT_EQ(s.n_boids(), 400);
  EXPECT_EQ(s.n_nodes(), 150);
}

TEST_F(RunCommand, InitFromFinalStateRuns) {
  const auto first = run_short({"--quiet"});
  expect_completed_run(first, out());
  const fs::path init = out() / "final_state.csv";
  const fs::path next = path("next");
  const auto second = run(
      {"run", "--init", init.string(), "--set", "t_max=0.05", "--quiet", "--out", next.string()});
  expect_completed_run(second, next);
  const auto summary = nlohmann::json::parse(testing::read_file(next / "summary.json"));
  const std::string state = read("out/final_state.csv");
  EXPECT_EQ(summary.at("params").at("n_boids"), count_rows(state, "boid"));
  EXPECT_EQ(summary.at("params").at("n_nodes"), count_rows(state, "node"));
  EXPECT_EQ(summary.at("init"), init.string());
  EXPECT_EQ(summary.at("steps"), 10);
}

// Run 2000 steps; or 1000, then restart from the checkpoint for 1000 more: the same bits.
TEST_F(RunCommand, RestartFromCheckpointContinuesBitForBit) {
  const fs::path whole = path("whole"), half = path("half"), rest = path("rest");
  expect_completed_run(run({"run", "--set", "t_max=10", "--quiet", "--out", whole.string()}),
                       whole);
  expect_completed_run(run({"run", "--set", "t_max=5", "--quiet", "--out", half.string()}), half);
  const auto r = run({"run", "--restart", (half / "checkpoint.bin").string(), "--t-max", "10",
                      "--quiet", "--out", rest.string()});
  expect_completed_run(r, rest);
  EXPECT_EQ(testing::read_file(rest / "final_state.csv"),
            testing::read_file(whole / "final_state.csv"));
  EXPECT_EQ(testing::read_file(rest / "checkpoint.bin"),
            testing::read_file(whole / "checkpoint.bin"));
  // The continuation's time series is the uninterrupted run's, from step 0.
  EXPECT_EQ(testing::read_file(rest / "timeseries.csv"),
            testing::read_file(whole / "timeseries.csv"));
}

// The same with every extension on (docs/model.md, Extensions): the noise of a step is drawn by
// (seed, step, initial index), and the checkpoint keeps the step count, so the continuation draws
// what the uninterrupted run drew.
TEST_F(RunCommand, RestartWithTheExtensionsOnContinuesBitForBit) {
  const std::vector<std::string> extensions{
      "--set",  "noise_rot=0.5",  "--set", "reverse_rate=0.2", "--set", "align_mode=nematic",
      "--set",  "alpha_cohere=1", "--set", "d_cohere=0.3",     "--set", "d_self_repel=0.05",
      "--quiet"};
  const auto with = [&](std::vector<std::string> args) {
    args.insert(args.end(), extensions.begin(), extensions.end());
    return args;
  };
  const fs::path whole = path("whole"), half = path("half"), rest = path("rest");
  expect_completed_run(run(with({"run", "--set", "t_max=4", "--out", whole.string()})), whole);
  expect_completed_run(run(with({"run", "--set", "t_max=2", "--out", half.string()})), half);
  const auto r = run({"run", "--restart", (half / "checkpoint.bin").string(), "--t-max", "4",
                      "--quiet", "--out", rest.string()});
  expect_completed_run(r, rest);
  EXPECT_EQ(testing::read_file(rest / "final_state.csv"),
            testing::read_file(whole / "final_state.csv"));
  EXPECT_EQ(testing::read_file(rest / "timeseries.csv"),
            testing::read_file(whole / "timeseries.csv"));
  const auto summary = nlohmann::json::parse(testing::read_file(rest / "summary.json"));
  EXPECT_EQ(summary.at("params").at("align_mode"), "nematic");
  EXPECT_EQ(summary.at("params").at("noise_rot"), 0.5);
  EXPECT_EQ(summary.at("params").at("d_self_repel"), 0.05);
  EXPECT_GT(summary.at("profile_seconds").at("self_repel_forces"), 0.0);
  // The loop's motion of the samples before the restart came back from the checkpoint.
  EXPECT_EQ(summary.at("analysis").at("locomotion"),
            nlohmann::json::parse(testing::read_file(whole / "summary.json"))
                .at("analysis")
                .at("locomotion"));
}

// Stopped at a step on neither the sampling nor the frame grid (once an extra row of
// timeseries.csv), and continued twice: the files are those of the run that did not stop.
TEST_F(RunCommand, RestartGivesTheFilesOfTheRunThatDidNotStop) {
  const std::vector<std::string> small{"--set", "n_boids=100", "--set", "n_nodes=80", "--quiet"};
  const auto run_to = [&](const std::string& t_max, const fs::path& dir) {
    std::vector<std::string> a{"run", "--set", "t_max=" + t_max, "--out", dir.string()};
    a.insert(a.end(), small.begin(), small.end());
    return run(a);
  };
  const fs::path whole = path("whole"), part = path("part");
  ASSERT_EQ(run_to("3", whole).exit_code, 0);
  ASSERT_EQ(run_to("1.237", part).exit_code, 0);  // step 1237
  for (const char* t : {"2.051", "3"}) {
    const auto r = run({"run", "--restart", (part / "checkpoint.bin").string(), "--t-max", t,
                        "--quiet", "--out", part.string()});
    ASSERT_EQ(r.exit_code, 0) << r;
  }
  for (const char* f :
       {"timeseries.csv", "modes.csv", "trajectory.gsd", "final_state.csv", "checkpoint.bin"})
    EXPECT_EQ(testing::read_file(part / f), testing::read_file(whole / f)) << f;
  const auto a = read_json("whole/summary.json"), b = read_json("part/summary.json");
  EXPECT_EQ(a["analysis"], b["analysis"]);
  EXPECT_EQ(a["final"], b["final"]);
}

// A checkpoint moved away from its run continues, its trajectory starting where it starts.
TEST_F(RunCommand, RestartWithoutItsTrajectoryStartsOneThere) {
  ASSERT_EQ(run({"run", "--set", "t_max=1.25", "--quiet", "--out", out().string()}).exit_code, 0);
  fs::copy_file(out() / "checkpoint.bin", path("moved.bin"));
  const auto r = run({"run", "--restart", path("moved.bin").string(), "--t-max", "2", "--quiet",
                      "--out", path("rest").string()});
  ASSERT_EQ(r.exit_code, 0) << r;
  const auto steps = read_json("out/summary.json")["steps"].get<std::int64_t>();
  EXPECT_EQ(io::GsdReader(path("rest/trajectory.gsd").string()).read_state(0).step, steps);
}

// A trajectory frame holds the exact doubles: starting from frame 10 (step 1000) and running
// 1000 steps gives the state of the uninterrupted run.
TEST_F(RunCommand, InitFromTrajectoryFrameContinuesBitForBit) {
  const fs::path whole = path("whole"), rest = path("rest");
  expect_completed_run(run({"run", "--set", "t_max=10", "--quiet", "--out", whole.string()}),
                       whole);
  const auto r = run({"run", "--init", (whole / "trajectory.gsd").string() + ":10", "--set",
                      "t_max=5", "--quiet", "--out", rest.string()});
  expect_completed_run(r, rest);
  EXPECT_EQ(testing::read_file(rest / "final_state.csv"),
            testing::read_file(whole / "final_state.csv"));
}

TEST_F(RunCommand, RestartRefusesOverridesAndAnEarlierEnd) {
  expect_completed_run(run_short({"--quiet"}), out());
  const std::string ckpt = (out() / "checkpoint.bin").string();
  expect_bad_input(run({"run", "--restart", ckpt, "--set", "d_align=0.5", "--out", "o2"}),
                   {"--restart", "checkpoint"}, path("o2"));
  expect_bad_input(run({"run", "--restart", ckpt, "--t-max", "0.01", "--out", "o3"}),
                   {"--t-max", "t_max = 0.01"}, path("o3"));
}

TEST_F(RunCommand, RejectsTruncatedCorruptAndWrongKindCheckpoints) {
  expect_completed_run(run_short({"--quiet"}), out());
  const std::string bytes = read("out/checkpoint.bin");
  write("truncated.bin", bytes.substr(0, bytes.size() / 2));
  std::string corrupt = bytes;
  corrupt[corrupt.size() - 9] ^= 0x40;
  write("corrupt.bin", corrupt);
  write("wrong.bin", read("out/final_state.csv"));
  for (const char* f : {"truncated.bin", "corrupt.bin", "wrong.bin"}) {
    const auto r = run({"run", "--restart", f, "--out", "bad"});
    expect_bad_input(r, {f}, path("bad"));
  }
}

TEST_F(RunCommand, RejectsTruncatedAndWrongKindTrajectories) {
  expect_completed_run(run_short({"--quiet"}), out());
  write("cut.gsd", read("out/trajectory.gsd").substr(0, 200));
  write("png.gsd", read("out/final.png"));
  for (const char* f : {"cut.gsd", "png.gsd", "out/trajectory.gsd:99"}) {
    const auto r = run({"run", "--init", f, "--out", "bad"});
    expect_bad_input(r, {std::string(f).substr(0, std::string(f).find(':'))}, path("bad"));
  }
}

// /dev/zero, a FIFO or a device as a config, --init or --restart was read until memory ran out
// (or blocked on the FIFO): each is refused at once as bad input, naming it.
TEST_F(RunCommand, RefusesFilesThatAreNotRegularAtOnce) {
  ASSERT_EQ(::mkfifo(path("fifo").c_str(), 0600), 0);
  fs::create_directories(path("dir.toml"));
  for (const std::string file : {"/dev/zero", "/dev/null", "fifo", "dir.toml"}) {
    for (const std::vector<std::string>& args :
         {std::vector<std::string>{file}, {"--init", file}, {"--restart", file}}) {
      const auto t0 = std::chrono::steady_clock::now();
      const CliResult r = args.front() == "--restart"
                              ? run({"run", args[0], args[1], "--out", out().string()})
                              : run_short(args);
      expect_bad_input(r, {file}, out());
      EXPECT_TRUE(contains(r.err, "it is a ")) << r;
      EXPECT_LT(std::chrono::steady_clock::now() - t0, std::chrono::seconds(5)) << file;
    }
  }
}

// A config (sparse, so no disk) over the 16 MiB of a text file is refused by its size alone.
TEST_F(RunCommand, RefusesAConfigOverItsLimit) {
  write("huge.toml", "[model]\nn_boids = 10\n");
  fs::resize_file(path("huge.toml"), std::uintmax_t{20} << 30);
  const auto r = run_short({"huge.toml"});
  expect_bad_input(r, {"huge.toml", "21474836480 bytes (20.0 GiB)", "more than the 16 MiB"}, out());
}

// A run's final_state.csv cut at a line end started a run with fewer nodes: beside its
// config.toml it must hold that config's counts.
TEST_F(RunCommand, RefusesARunsFinalStateCutShort) {
  expect_completed_run(run_short({"--quiet"}), out());
  const std::string whole = read("out/final_state.csv");
  write("out/final_state.csv", whole.substr(0, whole.rfind('\n', whole.size() - 2) + 1));
  const auto r = run({"run", "--init", "out/final_state.csv", "--set", "t_max=0.05", "--quiet",
                      "--out", path("next").string()});
  expect_bad_input(r,
                   {"out/final_state.csv: 400 boids and 149 nodes", "n_boids = 400",
                    "n_nodes = 150", "cut short or is not this run's"},
                   path("next"));
  write("out/final_state.csv", whole.substr(0, whole.size() - 4));
  const auto mid = run({"run", "--init", "out/final_state.csv", "--set", "t_max=0.05", "--quiet",
                        "--out", path("next").string()});
  expect_bad_input(mid, {"out/final_state.csv", "cut short"}, path("next"));
}

// "x.gsd:abc" was read as a CSV file of that name.
TEST_F(RunCommand, RefusesAFrameThatIsNotANumber) {
  expect_completed_run(run_short({"--quiet"}), out());
  for (const std::string frame : {"abc", "1.5", "+1", "x1"}) {
    const auto r = run_short({"--init", "out/trajectory.gsd:" + frame});
    expect_bad_input(r, {"out/trajectory.gsd: frame '" + frame + "' is not a frame number"},
                     out() / "none");
  }
  const auto far = run({"run", "--init", "out/trajectory.gsd:7", "--out", "o2"});
  expect_bad_input(far, {"out/trajectory.gsd: frame 7 is out of range"}, path("o2"));
}

// A crafted checkpoint (its checksum made to match) at step 2^63 was refused only by the GSD
// writer, as "GSD frame: negative step"; its fields are checked as a checkpoint's.
TEST_F(RunCommand, RefusesACheckpointWithAStepOutOfRange) {
  expect_completed_run(run_short({"--quiet"}), out());
  const io::Checkpoint c = io::read_checkpoint((out() / "checkpoint.bin").string());
  State s = c.state;
  s.step = std::numeric_limits<std::int64_t>::min();  // 2^63 as written
  write("crafted.bin", io::checkpoint_bytes(c.params, s, c.samples));
  const auto r = run({"run", "--restart", "crafted.bin", "--t-max", "1e9", "--out", "o"});
  expect_bad_input(r, {"crafted.bin", "corrupt checkpoint: step 9223372036854775808"}, path("o"));
  EXPECT_FALSE(contains(r.err, "GSD")) << r;
}

TEST_F(RunCommand, InitFileSetsTheParticleCounts) {
  write("small.csv", state_csv(3, 7));
  const auto r = run_short({"--init", "small.csv", "--set", "n_boids=50", "--quiet"});
  expect_completed_run(r, out());
  const auto summary = read_json("out/summary.json");
  EXPECT_EQ(summary.at("params").at("n_boids"), 3);
  EXPECT_EQ(summary.at("params").at("n_nodes"), 7);
  const std::string state = read("out/final_state.csv");
  EXPECT_EQ(count_rows(state, "boid"), 3);
  EXPECT_EQ(count_rows(state, "node"), 7);
}

TEST_F(RunCommand, ThreadCountDoesNotChangeTheResult) {
  const fs::path one = path("one"), two = path("two");
  const auto a = run({"run", "--set", "t_max=0.5", "--seed", "11", "--threads", "1", "--quiet",
                      "--out", one.string()});
  const auto b = run({"run", "--set", "t_max=0.5", "--seed", "11", "--threads", "2", "--quiet",
                      "--out", two.string()});
  expect_completed_run(a, one);
  expect_completed_run(b, two);
  const std::string sa = testing::read_file(one / "final_state.csv");
  ASSERT_FALSE(sa.empty());
  EXPECT_TRUE(sa == testing::read_file(two / "final_state.csv"))
      << "final_state.csv differs between --threads 1 and --threads 2";
  EXPECT_EQ(nlohmann::json::parse(testing::read_file(two / "summary.json")).at("threads"), 2);
}

TEST_F(RunCommand, DifferentSeedsGiveDifferentStates) {
  const fs::path a = path("a"), b = path("b");
  expect_completed_run(
      run({"run", "--set", "t_max=0.05", "--seed", "1", "--quiet", "--out", a.string()}), a);
  expect_completed_run(
      run({"run", "--set", "t_max=0.05", "--seed", "2", "--quiet", "--out", b.string()}), b);
  EXPECT_NE(testing::read_file(a / "final_state.csv"), testing::read_file(b / "final_state.csv"));
}

TEST_F(RunCommand, NoPartialFilesAfterARun) {
  expect_completed_run(run_short({"--quiet"}), out());
  for (const auto& name : partial_outputs(out())) EXPECT_FALSE(name.ends_with(".tmp")) << name;
}

TEST_F(RunCommand, HelpMentionsSetAndExitsZero) {
  const auto r = run({"run", "--help"});
  EXPECT_TRUE(r.exited) << r;
  EXPECT_EQ(r.exit_code, 0) << r;
  EXPECT_TRUE(contains(r.out, "--set")) << r;
  EXPECT_TRUE(contains(r.out, "--init")) << r;
  EXPECT_TRUE(contains(r.out, "--allow-unstable")) << r;
  EXPECT_EQ(partial_outputs(dir()), std::vector<std::string>{});
}

// ---- The registration, without a process ----

TEST(RunCommandOptions, ParsesEveryOption) {
  CLI::App app;
  RunOptions o;
  add_run_command(app, o);
  const char* argv[] = {
      "boidloop", "run",     "c.toml",          "--set", "d_align=0.5", "--set", "start=still",
      "--seed",   "9",       "--out",           "dir",   "--init",      "s.csv", "--threads",
      "3",        "--quiet", "--allow-unstable"};
  app.parse(static_cast<int>(std::size(argv)), argv);
  EXPECT_EQ(o.config.config, "c.toml");
  EXPECT_EQ(o.config.sets, (std::vector<std::string>{"d_align=0.5", "start=still"}));
  ASSERT_TRUE(o.config.seed.has_value());
  EXPECT_EQ(*o.config.seed, "9");
  EXPECT_EQ(o.out, "dir");
  EXPECT_EQ(o.init, "s.csv");
  EXPECT_EQ(o.threads, 3);
  EXPECT_TRUE(o.quiet);
  EXPECT_TRUE(o.allow_unstable);
}

TEST(RunCommandOptions, DefaultsWhenNothingIsGiven) {
  CLI::App app;
  RunOptions o;
  add_run_command(app, o);
  const char* argv[] = {"boidloop", "run"};
  app.parse(2, argv);
  EXPECT_EQ(o.config.config, "");
  EXPECT_TRUE(o.config.sets.empty());
  EXPECT_FALSE(o.config.seed.has_value());
  EXPECT_EQ(o.out, "");
  EXPECT_EQ(o.init, "");
  EXPECT_EQ(o.threads, 0);
  EXPECT_FALSE(o.quiet);
  EXPECT_FALSE(o.allow_unstable);
}

TEST(RunCommandOptions, ThreadsOutOfRangeIsAParseError) {
  CLI::App app;
  RunOptions o;
  add_run_command(app, o);
  const char* argv[] = {"boidloop", "run", "--threads", "-1"};
  EXPECT_THROW(app.parse(4, argv), CLI::ParseError);
}

}  // namespace
}  // namespace boidloop::cli
