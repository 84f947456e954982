#include "sweep/run_sweep.hpp"

#include <atomic>
#include <chrono>
#include <condition_variable>
#include <cstdio>
#include <deque>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <memory>
#include <mutex>
#include <thread>

#include "io/atomic_file.hpp"
#include "io/config.hpp"
#include "sweep/comm.hpp"
#include "sweep/points.hpp"
#include "sweep/results.hpp"
#include "sweep/results_file.hpp"
#include "sweep/run_dir.hpp"

namespace boidloop::sweep {

namespace fs = std::filesystem;

namespace {

constexpr int kTagRow = 1;   // a finished run's row, as JSON text
constexpr int kTagDone = 2;  // a rank has finished its runs

std::string read_all(const fs::path& path) {
  std::ifstream in(path, std::ios::binary);
  return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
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
                  static_cast<unsigned long long>(fingerprint(io::to_toml(r.params))));
    plan["runs"].push_back({{"point", r.index},
                            {"replica", r.replica},
                            {"dir", r.dir_name},
                            {"seed", r.params.seed},
                            {"config", hash}});
  }
  return plan.dump(1) + "\n";
}

bool non_empty_dir(const fs::path& dir) {
  std::error_code ec;
  return fs::is_directory(dir, ec) && fs::directory_iterator(dir, ec) != fs::directory_iterator();
}

// What rank 0 found in the output directory.
struct Prepared {
  std::vector<int> pending;  // indices into the runs still to do
  int done_before = 0;
};

// Rank 0: checks and creates the output directory, recovers the rows of finished runs that the
// tables lack, and removes unfinished run directories.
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
  if (ec) throw io::ConfigError("--out " + o.out + ": cannot create: " + ec.message());

  const std::string plan = plan_text(spec, runs);
  const fs::path plan_path = out / "sweep.json";
  if (fs::exists(plan_path, ec) && read_all(plan_path) != plan)
    throw io::ConfigError("--out " + o.out +
                          ": it holds a different sweep (its sweep.json "
                          "differs from the runs of " +
                          spec.source + "); --resume continues only the same sweep");
  io::write_file_atomic(plan_path, plan);
  fs::remove(io::temporary_name(out / "results.csv"), ec);
  fs::remove(io::temporary_name(out / "results.jsonl"), ec);
  csv =
      std::make_unique<ResultsFile>(out / "results.csv", ResultsFile::Kind::csv, csv_header(spec));
  jsonl = std::make_unique<ResultsFile>(out / "results.jsonl", ResultsFile::Kind::jsonl, "");

  Prepared p;
  for (int i = 0; i < static_cast<int>(runs.size()); ++i) {
    const RunPoint& r = runs[i];
    const fs::path dir = out / r.dir_name;
    if (run_dir_complete(dir)) {
      const auto summary = nlohmann::json::parse(read_all(dir / "summary.json"), nullptr, false);
      if (!summary.is_discarded()) {
        const RunKey key{r.index, r.replica};
        const ResultRow row = result_row(spec, r, summary);
        if (!csv->has(key)) csv->append(row);
        if (!jsonl->has(key)) jsonl->append(row);
        ++p.done_before;
        continue;
      }
    }
    fs::remove_all(dir, ec);  // unfinished: it starts again from nothing
    p.pending.push_back(i);
  }
  return p;
}

std::string join(const std::vector<int>& v) {
  std::string s;
  for (const int x : v) s += std::to_string(x) + " ";
  return s;
}

std::vector<int> split(const std::string& s) {
  std::vector<int> v;
  std::size_t pos = 0;
  while (pos < s.size()) {
    const auto end = s.find(' ', pos);
    v.push_back(std::stoi(s.substr(pos, end - pos)));
    pos = end + 1;
  }
  return v;
}

// Rows that worker threads have finished, for the thread that writes or sends them.
struct Outbox {
  std::mutex mutex;
  std::condition_variable ready;
  std::deque<ResultRow> rows;
  int workers_left = 0;
};

void work(const SweepSpec& spec, const std::vector<RunPoint>& runs, const std::vector<int>& mine,
          std::atomic<std::size_t>& next, const SweepOptions& o, Outbox& box) {
  for (std::size_t k = next++; k < mine.size(); k = next++) {
    const RunPoint& r = runs[mine[k]];
    const fs::path dir = fs::path(o.out) / r.dir_name;
    ResultRow row;
    try {
      fs::create_directories(dir);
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

}  // namespace

SweepReport run_sweep(const SweepSpec& spec, const SweepOptions& o) {
  const auto t0 = std::chrono::steady_clock::now();
  const Comm& comm = Comm::world();
  const std::vector<RunPoint> runs = expand(spec);

  std::unique_ptr<ResultsFile> csv, jsonl;
  Prepared prep;
  std::string error, pending_text;
  if (comm.rank() == 0) {
    try {
      prep = prepare(spec, runs, o, csv, jsonl);
    } catch (const std::exception& e) {
      error = e.what();
    }
    pending_text = join(prep.pending);
  }
  comm.broadcast(error);
  if (!error.empty()) throw io::ConfigError(error);
  comm.broadcast(pending_text);
  const std::vector<int> pending = split(pending_text);

  // Rank r takes every size-th run still to do.
  std::vector<int> mine;
  for (std::size_t k = comm.rank(); k < pending.size(); k += comm.size())
    mine.push_back(pending[k]);
  int jobs = o.jobs;
  if (jobs <= 0) {
    const int cores = static_cast<int>(std::thread::hardware_concurrency());
    jobs = std::max(1, cores / comm.local_size() / std::max(1, o.threads_per_run));
  }
  jobs = std::min<int>(jobs, static_cast<int>(mine.size()));

  if (comm.rank() == 0 && o.progress) o.progress(0, static_cast<int>(pending.size()));
  Outbox box;
  box.workers_left = jobs;
  std::atomic<std::size_t> next{0};
  std::vector<std::thread> workers;
  for (int j = 0; j < jobs; ++j)
    workers.emplace_back(work, std::cref(spec), std::cref(runs), std::cref(mine), std::ref(next),
                         std::cref(o), std::ref(box));

  int ran = 0, ranks_done = 0;
  const int todo = static_cast<int>(pending.size());
  auto record = [&](const ResultRow& row) {
    csv->append(row);
    jsonl->append(row);
    ++ran;
    if (!o.quiet && row["status"] != "completed")
      std::fprintf(stderr, "\nboidloop: run %s failed: %s\n", row["dir"].get<std::string>().c_str(),
                   row["message"].get<std::string>().c_str());
    if (o.progress) o.progress(ran, todo);
  };
  for (;;) {
    std::deque<ResultRow> got;
    bool finished = false;
    {
      std::unique_lock lock(box.mutex);
      box.ready.wait_for(lock, std::chrono::milliseconds(comm.size() > 1 ? 20 : 500),
                         [&] { return !box.rows.empty() || box.workers_left == 0; });
      got.swap(box.rows);
      finished = box.workers_left == 0;
    }
    for (const auto& row : got) {
      if (comm.rank() == 0)
        record(row);
      else
        comm.send_to_root(kTagRow, row.dump());
    }
    if (comm.rank() == 0) {
      while (auto m = comm.poll()) {
        if (m->first == kTagRow)
          record(ResultRow::parse(m->second));
        else if (m->first == kTagDone)
          ++ranks_done;
      }
    }
    if (!finished) continue;
    if (comm.rank() != 0) {
      comm.send_to_root(kTagDone, "");
      break;
    }
    if (ranks_done == comm.size() - 1) break;
  }
  for (auto& w : workers) w.join();

  SweepReport report;
  report.total = static_cast<int>(runs.size());
  report.ranks = comm.size();
  report.done_before = prep.done_before;
  std::string failed_text = "0";
  if (comm.rank() == 0) {
    std::vector<RunKey> order;
    for (const auto& r : runs) order.emplace_back(r.index, r.replica);
    csv->finish(order);
    jsonl->finish(order);
    int failed = 0;
    for (const auto& line : jsonl->lines())
      if (nlohmann::json::parse(line).value("status", "") != "completed") ++failed;
    failed_text = std::to_string(failed) + " " + std::to_string(prep.done_before);
  }
  comm.broadcast(failed_text);
  report.failed = std::stoi(failed_text);
  report.done_before = std::stoi(failed_text.substr(failed_text.find(' ') + 1));
  report.ran = static_cast<int>(comm.sum(comm.rank() == 0 ? ran : 0));
  report.wall_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  return report;
}

}  // namespace boidloop::sweep
