#include "sweep/run_sweep.hpp"

#include <sched.h>

#include <chrono>
#include <cmath>
#include <condition_variable>
#include <cstdio>
#include <deque>
#include <filesystem>
#include <functional>
#include <map>
#include <memory>
#include <mutex>
#include <thread>

#include "core/errors.hpp"
#include "core/params_toml.hpp"
#include "io/atomic_file.hpp"
#include "io/config.hpp"
#include "io/input_limits.hpp"
#include "io/run_files.hpp"
#include "io/staged_dir.hpp"
#include "io/text_file.hpp"
#include "sweep/comm.hpp"
#include "sweep/point_stats.hpp"
#include "sweep/points.hpp"
#include "sweep/refine.hpp"
#include "sweep/results.hpp"
#include "sweep/results_file.hpp"
#include "sweep/run_dir.hpp"
#include "sweep/sweep_lock.hpp"
#include "sweep/work_queue.hpp"

namespace boidloop::sweep {

namespace fs = std::filesystem;

namespace {

constexpr int kTagRow = 1;      // to rank 0: a finished run's row, as JSON text
constexpr int kTagDone = 2;     // to rank 0: this rank has sent its last row
constexpr int kTagRequest = 3;  // to rank 0: a worker here is free
constexpr int kTagWork = 4;     // from rank 0: the index of a run to do, or -1 for none left

// A file the sweep wrote (sweep.json, a run's summary.json), at most `limit` bytes.
std::string read_all(const fs::path& path, std::uint64_t limit) {
  return io::read_text(path.string(), "sweep file", limit);
}

// FNV-1a: a fingerprint of each run's config, so that --resume can tell a changed sweep.
std::uint64_t fingerprint(const std::string& text) {
  std::uint64_t h = 14695981039346656037ULL;
  for (const char c : text) {
    h ^= static_cast<unsigned char>(c);
    h *= 1099511628211ULL;
  }
  return h;
}

// sweep.json: what each run directory is to hold.
std::string plan_text(const SweepSpec& spec, const std::vector<RunPoint>& runs) {
  nlohmann::ordered_json plan;
  plan["name"] = spec.name;
  plan["runs"] = nlohmann::ordered_json::array();
  for (const auto& r : runs) {
    char hash[17];
    std::snprintf(hash, sizeof hash, "%016llx",
                  static_cast<unsigned long long>(fingerprint(params_toml(r.params))));
    plan["runs"].push_back({{"point", r.index},
                            {"replica", r.replica},
                            {"dir", r.dir_name},
                            {"seed", r.params.seed},
                            {"config", hash}});
  }
  return plan.dump(1) + "\n";
}

// Whether two plans are of one sweep: the same name, and the runs of one begin the other's (a
// refined sweep's plan grows by a round at a time).
bool same_sweep(const std::string& a, const std::string& b) {
  const auto ja = nlohmann::json::parse(a, nullptr, false);
  const auto jb = nlohmann::json::parse(b, nullptr, false);
  if (ja.is_discarded() || jb.is_discarded() || !ja.is_object() || !jb.is_object()) return false;
  if (ja.value("name", nlohmann::json()) != jb.value("name", nlohmann::json())) return false;
  const auto ra = ja.value("runs", nlohmann::json::array());
  const auto rb = jb.value("runs", nlohmann::json::array());
  if (!ra.is_array() || !rb.is_array()) return false;
  for (std::size_t i = 0; i < std::min(ra.size(), rb.size()); ++i)
    if (ra[i] != rb[i]) return false;
  return true;
}

bool non_empty_dir(const fs::path& dir) {
  std::error_code ec;
  return fs::is_directory(dir, ec) && fs::directory_iterator(dir, ec) != fs::directory_iterator();
}

// True when `dir` holds anything but the sweep's lock (just taken, so always there).
bool holds_other_files(const fs::path& dir) {
  std::error_code ec;
  for (const auto& entry : fs::directory_iterator(dir, ec))
    if (entry.path().filename() != io::SweepFiles::kLock) return true;
  return false;
}

// Removes the staging directories of run `name` that killed workers left in `out`: by their
// name they are this sweep's (its sweep.json lists the run), and hold no finished run.
void remove_staging_of(const fs::path& out, const std::string& name) {
  std::error_code ec;
  std::vector<fs::path> stale;
  for (const auto& entry : fs::directory_iterator(out, ec))
    if (io::is_staging_of(entry.path().filename().string(), name)) stale.push_back(entry.path());
  for (const fs::path& p : stale) fs::remove_all(p, ec);
}

// What rank 0 found in the output directory.
struct Prepared {
  std::vector<int> pending;  // indices into the runs still to do
  int done_before = 0;
  std::unique_ptr<SweepLock> lock;  // held until the sweep ends
};

// Rank 0: checks and creates the output directory, recovers the rows of finished runs that the
// tables lack, and removes the staging directories of unfinished runs.
Prepared prepare(const SweepSpec& spec, const std::vector<RunPoint>& runs, const SweepOptions& o,
                 std::unique_ptr<ResultsFile>& csv, std::unique_ptr<ResultsFile>& jsonl) {
  const fs::path out = o.out;
  if (non_empty_dir(out) && !o.resume)
    throw io::ConfigError("--out " + o.out +
                          ": the directory is not empty; use --resume to continue the sweep "
                          "there, or give a new --out");
  std::error_code ec;
  if (fs::exists(out, ec) && !fs::is_directory(out, ec))
    throw io::ConfigError("--out " + o.out + ": exists and is not a directory");
  fs::create_directories(out, ec);
  if (ec) throw EnvironmentError("--out " + o.out + ": cannot create: " + ec.message());
  auto lock = std::make_unique<SweepLock>(out);
  if (o.resume && !fs::exists(io::SweepFiles(out).plan(), ec) && holds_other_files(out))
    throw io::ConfigError("--out " + o.out + ": holds no " + std::string(io::SweepFiles::kPlan) +
                          ", so it is not a sweep's directory; --resume continues only a sweep "
                          "that boidloop started there");

  const std::string plan = plan_text(spec, runs);
  const fs::path plan_path = io::SweepFiles(out).plan();
  const std::string old_plan =
      fs::exists(plan_path, ec) ? read_all(plan_path, io::kTableLimit) : std::string();
  if (!old_plan.empty() && !same_sweep(old_plan, plan))
    throw io::ConfigError("--out " + o.out +
                          ": it holds a different sweep (its sweep.json "
                          "differs from the runs of " +
                          spec.source + "); --resume continues only the same sweep");
  // A plan that a refinement has already extended stays: its rounds come back the same.
  if (old_plan.size() < plan.size() || old_plan.empty()) io::write_file_atomic(plan_path, plan);
  fs::remove(io::temporary_name(io::SweepFiles(out).results_csv()), ec);
  fs::remove(io::temporary_name(io::SweepFiles(out).results_jsonl()), ec);
  csv = std::make_unique<ResultsFile>(io::SweepFiles(out).results_csv(), ResultsFile::Kind::csv,
                                      csv_header(spec));
  jsonl = std::make_unique<ResultsFile>(io::SweepFiles(out).results_jsonl(),
                                        ResultsFile::Kind::jsonl, "");

  Prepared p;
  p.lock = std::move(lock);
  for (int i = 0; i < static_cast<int>(runs.size()); ++i) {
    const RunPoint& r = runs[i];
    const fs::path dir = out / r.dir_name;
    if (run_dir_complete(dir)) {
      const auto summary = nlohmann::json::parse(
          read_all(io::RunFiles(dir).summary(), io::kTextLimit), nullptr, false);
      if (!summary.is_discarded()) {
        const RunKey key{r.index, r.replica};
        const ResultRow row = result_row(spec, r, summary);
        if (!csv->has(key)) csv->append(row);
        if (!jsonl->has(key)) jsonl->append(row);
        ++p.done_before;
        continue;
      }
    }
    if (fs::exists(fs::symlink_status(dir, ec)))
      throw io::ConfigError("--out " + o.out + ": " + r.dir_name + " holds no finished run (no " +
                            std::string(io::RunFiles::kSummary) +
                            "), and a run of this sweep appears there only when complete, so it "
                            "is not this sweep's: move it away, then --resume again");
    remove_staging_of(out, r.dir_name);  // a killed run's: it starts again from nothing
    p.pending.push_back(i);
  }
  return p;
}

// Rows that worker threads have finished, for the thread that writes or sends them.
struct Outbox {
  std::mutex mutex;
  std::condition_variable ready;
  std::deque<ResultRow> rows;
  int workers_left = 0;
};

void work(const SweepSpec& spec, const std::vector<RunPoint>& runs, WorkQueue& queue,
          const SweepOptions& o, Outbox& box) {
  while (const std::optional<int> i = queue.take()) {
    const RunPoint& r = runs[*i];
    const fs::path dir = fs::path(o.out) / r.dir_name;
    ResultRow row;
    try {
      RunDirOptions ro;
      ro.threads = o.threads_per_run;
      row = result_row(spec, r, run_in_dir(dir, r.params, std::nullopt, ro).summary);
    } catch (const std::exception& e) {
      row = failed_row(spec, r, e.what());
    }
    const std::lock_guard lock(box.mutex);
    box.rows.push_back(std::move(row));
    box.ready.notify_one();
  }
  const std::lock_guard lock(box.mutex);
  --box.workers_left;
  box.ready.notify_one();
}

// The cores this process may use: those it is bound to (taskset, a batch system's cgroup,
// mpirun's binding), or, when it is bound to none in particular, its share of the machine's.
int default_jobs(const Comm& comm, int threads_per_run) {
  const int machine = std::max(1, static_cast<int>(std::thread::hardware_concurrency()));
  int cores = machine / comm.local_size();
  cpu_set_t set;
  if (sched_getaffinity(0, sizeof set, &set) == 0 && CPU_COUNT(&set) < machine)
    cores = CPU_COUNT(&set);
  return std::max(1, cores / std::max(1, threads_per_run));
}

// The rows of a finished run arrive in one thread per process, which waits for them or for a
// message: each ending of a loop below takes what is there and does what it says.
struct Loop {
  std::deque<ResultRow> rows;
  bool workers_done = false;
};

Loop wait_for_rows(Outbox& box, bool mpi) {
  Loop l;
  std::unique_lock lock(box.mutex);
  box.ready.wait_for(lock, std::chrono::milliseconds(mpi ? 5 : 500),
                     [&] { return !box.rows.empty() || box.workers_left == 0; });
  l.rows.swap(box.rows);
  l.workers_done = box.workers_left == 0;
  return l;
}

// Rank 0: writes every row (its own and those sent to it), hands out the runs other ranks ask
// for, and returns once its workers and every other rank are done.
int serve(const Comm& comm, WorkQueue& queue, Outbox& box,
          const std::function<void(const ResultRow&)>& record) {
  int ranks_done = 0;
  for (;;) {
    const Loop l = wait_for_rows(box, comm.size() > 1);
    for (const auto& row : l.rows) record(row);
    while (auto m = comm.poll()) {
      if (m->tag == kTagRow) {
        record(ResultRow::parse(m->text));
      } else if (m->tag == kTagRequest) {
        const std::optional<int> i = queue.try_take();
        comm.send(m->source, kTagWork, std::to_string(i ? *i : -1));
      } else if (m->tag == kTagDone) {
        ++ranks_done;
      }
    }
    if (l.workers_done && ranks_done == comm.size() - 1) return ranks_done;
  }
}

// Another rank: asks rank 0 for a run whenever a worker would otherwise wait, sends each row to
// rank 0, and says when it is done (after its last row: messages between two ranks keep order).
void follow(const Comm& comm, WorkQueue& queue, Outbox& box) {
  int asked = 0;  // requests without an answer yet
  bool no_more = false;
  for (;;) {
    const Loop l = wait_for_rows(box, true);
    for (const auto& row : l.rows) comm.send(0, kTagRow, row.dump());
    while (auto m = comm.poll()) {
      if (m->tag != kTagWork) continue;
      --asked;
      const int i = std::stoi(m->text);
      if (i >= 0) {
        queue.push(i);
      } else if (!no_more) {
        no_more = true;
        queue.close();
      }
    }
    while (!no_more && static_cast<int>(queue.size()) + asked < queue.waiting()) {
      comm.send(0, kTagRequest, "");
      ++asked;
    }
    if (l.workers_done && asked == 0) {
      comm.send(0, kTagDone, "");
      return;
    }
  }
}

// One round of a sweep: `runs` (the grid, then each round of refinement on top), with the final
// table's rows on rank 0.
struct Round {
  SweepReport report;
  std::vector<ResultRow> rows;
};

Round run_round(const SweepSpec& spec, const std::vector<RunPoint>& runs, const SweepOptions& o) {
  const auto t0 = std::chrono::steady_clock::now();
  const Comm& comm = Comm::world();

  std::unique_ptr<ResultsFile> csv, jsonl;
  Prepared prep;
  // What went wrong on rank 0, for every rank to report as the same kind of error: its first
  // character says which ('e' the environment, 'i' the input), the rest is the message.
  std::string error, todo_text;
  if (comm.rank() == 0) {
    try {
      prep = prepare(spec, runs, o, csv, jsonl);
    } catch (const EnvironmentError& e) {
      error = std::string("e") + e.what();
    } catch (const std::exception& e) {
      error = std::string("i") + e.what();
    }
    todo_text = std::to_string(prep.pending.size());
  }
  comm.broadcast(error);
  if (!error.empty() && error[0] == 'e') throw EnvironmentError(error.substr(1));
  if (!error.empty()) throw io::ConfigError(error.substr(1));
  comm.broadcast(todo_text);
  const int todo = std::stoi(todo_text);

  // Rank 0 holds every run still to do; other ranks get them one at a time as their workers free
  // up, so that a rank with long runs does not hold up the others.
  WorkQueue queue;
  if (comm.rank() == 0) {
    for (const int i : prep.pending) queue.push(i);
    queue.close();
  }
  int jobs = o.jobs > 0 ? o.jobs : default_jobs(comm, o.threads_per_run);
  jobs = std::max(1, std::min(jobs, todo));

  if (comm.rank() == 0 && o.progress) o.progress(0, todo);
  Outbox box;
  box.workers_left = jobs;
  std::vector<std::thread> workers;
  for (int j = 0; j < jobs; ++j)
    workers.emplace_back(work, std::cref(spec), std::cref(runs), std::ref(queue), std::cref(o),
                         std::ref(box));

  int ran = 0;
  auto record = [&](const ResultRow& row) {
    csv->append(row);
    jsonl->append(row);
    ++ran;
    if (!o.quiet && row["status"] != io::to_string(io::RunStatus::completed))
      std::fprintf(stderr, "\nboidloop: run %s failed: %s\n", row["dir"].get<std::string>().c_str(),
                   row["message"].get<std::string>().c_str());
    if (o.progress) o.progress(ran, todo);
  };
  try {
    if (comm.rank() == 0)
      serve(comm, queue, box, record);
    else
      follow(comm, queue, box);
  } catch (const std::exception& e) {
    // A table that cannot be written: the runs under way finish (their directories are kept for
    // --resume) and no new one starts.
    queue.cancel();
    for (auto& w : workers) w.join();
    if (comm.size() > 1) comm.abort(std::string("rank 0: ") + e.what());
    throw;
  }
  for (auto& w : workers) w.join();

  Round round;
  SweepReport& report = round.report;
  report.total = static_cast<int>(runs.size());
  report.ranks = comm.size();
  std::string counts = "0 0";
  if (comm.rank() == 0) {
    std::vector<RunKey> order;
    for (const auto& r : runs) order.emplace_back(r.index, r.replica);
    std::vector<ResultRow>& rows = round.rows;
    rows = jsonl->last_rows(order);
    add_point_columns(rows);
    csv->finish_rows(rows);
    jsonl->finish_rows(rows);
    int failed = 0;
    for (const auto& line : jsonl->lines())
      if (nlohmann::json::parse(line).value("status", "") !=
          io::to_string(io::RunStatus::completed))
        ++failed;
    counts = std::to_string(failed) + " " + std::to_string(prep.done_before);
  }
  comm.broadcast(counts);
  report.failed = std::stoi(counts);
  report.done_before = std::stoi(counts.substr(counts.find(' ') + 1));
  report.ran = static_cast<int>(comm.sum(comm.rank() == 0 ? ran : 0));
  report.wall_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  return round;
}

double round_to_integer(double v) {
  return std::round(v);
}

// Rank 0: the values of the points that the next round of refinement adds, from the majority
// labels of the rows.
std::vector<std::vector<double>> next_round(const SweepSpec& spec,
                                            const std::vector<RunPoint>& runs,
                                            const std::vector<ResultRow>& rows) {
  std::map<int, std::string> majority;
  for (const ResultRow& row : rows)
    if (row["majority"].is_string()) majority[row["point"].get<int>()] = row["majority"];
  std::vector<LabelledPoint> points;
  for (const RunPoint& r : runs) {
    if (r.replica != 0) continue;
    LabelledPoint p;
    for (const auto& [key, value] : r.varied) p.values.push_back(value);
    p.majority = majority[r.index];
    points.push_back(std::move(p));
  }
  int axis = 0;
  while (spec.vary[axis].key != spec.refine.key) ++axis;
  const bool integer = find_key(spec.refine.key)->type == KeyType::integer;
  return refine_round(points, axis, spec.refine.until_factor, integer ? round_to_integer : nullptr);
}

}  // namespace

SweepReport run_sweep(const SweepSpec& spec, const SweepOptions& o) {
  const auto t0 = std::chrono::steady_clock::now();
  const Comm& comm = Comm::world();
  std::vector<RunPoint> runs = expand(spec);
  SweepReport total;
  std::size_t before = 0;  // runs of the earlier rounds
  for (int round = 0;; ++round) {
    SweepOptions ro = o;
    ro.resume = o.resume || round > 0;
    const Round r = run_round(spec, runs, ro);
    // Runs of earlier rounds count as done before a later one; only those of an earlier call do.
    total.done_before += r.report.done_before - static_cast<int>(before);
    total.ran += r.report.ran;
    total.failed = r.report.failed;
    total.ranks = r.report.ranks;
    total.total = static_cast<int>(runs.size());
    if (!spec.refine.on()) break;
    std::string text;
    if (comm.rank() == 0) text = nlohmann::json(next_round(spec, runs, r.rows)).dump();
    comm.broadcast(text);
    const auto values = nlohmann::json::parse(text).get<std::vector<std::vector<double>>>();
    if (values.empty()) break;
    before = runs.size();
    const std::vector<RunPoint> more = expand_more(spec, runs.back().index + 1, values);
    runs.insert(runs.end(), more.begin(), more.end());
  }
  total.wall_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  total.runs = std::move(runs);
  return total;
}

}  // namespace boidloop::sweep
