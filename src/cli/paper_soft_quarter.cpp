#include "cli/paper_soft_quarter.hpp"

#include <cmath>

#include "analysis/loop_corrugation.hpp"
#include "cli/paper_runs.hpp"
#include "io/gsd.hpp"
#include "io/run_files.hpp"

namespace boidloop::cli {

namespace fs = std::filesystem;

namespace {

constexpr int kSoftArcs = kSoftQuarterArcs / 4;  // the arcs of s < 1/4

// The rms over arcs [first, last).
double rms_over(const std::vector<double>& arcs, int first, int last) {
  double sum = 0;
  for (int b = first; b < last; ++b) sum += arcs[b] * arcs[b];
  return std::sqrt(sum / (last - first));
}

// Sums of the late frames of one run, for runs.csv.
struct Late {
  double soft = 0, rest = 0;
  int frames = 0;
};

void add_run(const std::string& loop, const PresetRun& run, CsvTable& kymograph, CsvTable& halves,
             CsvTable& runs) {
  const Params p = io::RunFiles(run.record.dir).read_config();
  const io::GsdReader in(io::RunFiles(run.record.dir).trajectory().string());
  double cx0 = 0, cy0 = 0, cx = 0, cy = 0;
  Late late;
  for (std::int64_t k = 0; k < in.n_frames(); ++k) {
    const State s = in.read_state(k);
    const double t = static_cast<double>(s.step) * p.dt;
    if (k == 0) node_centroid(s, cx0, cy0);
    node_centroid(s, cx, cy);
    const auto arcs = corrugation_by_arc(s, kSoftQuarterArcs, kSoftQuarterHalfWindow);
    for (int b = 0; b < kSoftQuarterArcs; ++b)
      kymograph.add({loop, std::to_string(run.replica), csv_number(t), std::to_string(b),
                     csv_number((b + 0.5) / kSoftQuarterArcs), csv_number(arcs[b])});
    halves.add(halves_row(loop, run.replica, t, arcs, s, cx0, cy0));
    if (t >= 0.5 * p.t_max) {
      late.soft += rms_over(arcs, 0, kSoftArcs);
      late.rest += rms_over(arcs, kSoftArcs, kSoftQuarterArcs);
      ++late.frames;
    }
  }
  const double soft = late.frames > 0 ? late.soft / late.frames : std::nan("");
  const double rest = late.frames > 0 ? late.rest / late.frames : std::nan("");
  runs.add({loop, std::to_string(run.replica), csv_number(soft), csv_number(rest),
            csv_number(soft / rest), csv_number(std::hypot(cx - cx0, cy - cy0)), run.record.flock});
}

}  // namespace

std::vector<std::string> halves_row(const std::string& loop, int replica, double t,
                                    const std::vector<double>& arcs, const State& s,
                                    double start_cx, double start_cy) {
  double cx = 0, cy = 0;
  node_centroid(s, cx, cy);
  return {loop,
          std::to_string(replica),
          csv_number(t),
          csv_number(rms_over(arcs, 0, kSoftArcs)),
          csv_number(rms_over(arcs, kSoftArcs, static_cast<int>(arcs.size()))),
          csv_number(std::hypot(cx - start_cx, cy - start_cy))};
}

void make_soft_quarter(const PaperContext& ctx) {
  CsvTable kymograph({"loop", "replica", "t", "arc", "s_mid", "rms"});
  CsvTable halves({"loop", "replica", "t", "soft_rms", "rest_rms", "centroid_displacement"});
  CsvTable runs({"loop", "replica", "soft_rms_late", "rest_rms_late", "soft_over_rest",
                 "net_displacement", "flock"});
  for (const auto& [loop, preset] : {std::pair<std::string, std::string>{"soft", "soft_quarter"},
                                     {"uniform", "soft_quarter_uniform"}})
    for (const PresetRun& run : run_preset(ctx, preset))
      add_run(loop, run, kymograph, halves, runs);
  const fs::path dir = ctx.figure_dir("soft_quarter");
  fs::create_directories(dir);
  kymograph.write(dir / "kymograph.csv");
  halves.write(dir / "halves.csv");
  runs.write(dir / "runs.csv");
  run_plot_script(ctx.tools, "plot_soft_quarter.py", {dir.string()});
}

}  // namespace boidloop::cli
