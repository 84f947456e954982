#include "cli/paper_record.hpp"

#include <cmath>
#include <stdexcept>
#include <system_error>

#include "cli/paper_table.hpp"
#include "core/errors.hpp"
#include "io/run_files.hpp"
#include "io/state_csv.hpp"
#include "io/text_file.hpp"

namespace boidloop::cli {

namespace fs = std::filesystem;

namespace {

nlohmann::json read_json(const fs::path& path) {
  std::error_code ec;
  if (!fs::exists(path, ec))
    throw InputError(path.string() + ": cannot open (is the run finished?)");
  const std::string text = io::read_text(path.string(), "summary file", io::kTextLimit);
  nlohmann::json j = nlohmann::json::parse(text, nullptr, false);
  if (j.is_discarded() || !j.is_object()) throw InputError(path.string() + ": not a JSON object");
  return j;
}

// j[a][b]..., or a message naming the file and the path of keys.
const nlohmann::json& at(const nlohmann::json& j, std::initializer_list<const char*> keys,
                         const fs::path& file) {
  const nlohmann::json* cur = &j;
  std::string where;
  for (const char* k : keys) {
    where += where.empty() ? k : std::string(".") + k;
    if (!cur->is_object() || !cur->contains(k)) throw InputError(file.string() + ": no " + where);
    cur = &(*cur)[k];
  }
  return *cur;
}

// summary.json writes an undefined number (no fit, no window) as null.
double number_or_nan(const nlohmann::json& j, const char* key) {
  const auto it = j.find(key);
  return it != j.end() && it->is_number() ? it->get<double>() : std::nan("");
}

GrowthRecord growth_of(const nlohmann::json& g) {
  GrowthRecord r;
  r.growth = g.value("growth", false);
  r.gamma = number_or_nan(g, "gamma_tR");
  r.gamma_err = number_or_nan(g, "gamma_err");
  r.t_start = number_or_nan(g, "t_start");
  r.t_end = number_or_nan(g, "t_end");
  r.reason = g.value("reason", std::string());
  return r;
}

}  // namespace

double RunRecord::param(const std::string& key) const {
  const auto it = params.find(key);
  if (it == params.end() || !it->is_number())
    throw InputError(io::RunFiles(dir).summary().string() + ": no number params." + key);
  return it->get<double>();
}

RunRecord read_run_record(const fs::path& dir) {
  const io::RunFiles files(dir);
  const fs::path file = files.summary();
  const nlohmann::json j = read_json(file);
  RunRecord r;
  r.dir = dir;
  r.status = at(j, {"status"}, file).get<std::string>();
  if (r.status != io::to_string(io::RunStatus::completed))
    throw InputError(file.string() + ": the run " + r.status + ": " +
                     j.value("message", std::string("(no message)")));
  r.params = at(j, {"params"}, file);
  const nlohmann::json& c = at(j, {"analysis", "classification"}, file);
  r.flock = at(j, {"analysis", "classification", "flock"}, file).get<std::string>();
  r.boundary = at(j, {"analysis", "classification", "boundary"}, file).get<std::string>();
  r.sprocket_m = c.value("sprocket_m", 0);
  r.rotating = c.value("boundary_rotating", false);
  r.numbers = c.value("numbers", nlohmann::json::object());
  const nlohmann::json& a = at(j, {"analysis"}, file);
  r.dominant_m = at(j, {"analysis", "dominant_mode", "m"}, file).get<int>();
  r.dominant_relative = number_or_nan(a["dominant_mode"], "relative");
  r.band_3_7 = number_or_nan(a, "band_3_7");
  r.band_10_20 = number_or_nan(a, "band_10_20");
  r.growth_3_7 = growth_of(at(j, {"analysis", "growth_3_7"}, file));
  r.growth_10_20 = growth_of(at(j, {"analysis", "growth_10_20"}, file));
  r.locomotion = a.value("locomotion", nlohmann::json::object());
  r.curvature = dominant_curvature_mode(files.read_final_state());
  return r;
}

BandSeries read_band_series(const fs::path& dir) {
  const auto cols =
      read_csv_columns(io::RunFiles(dir).timeseries(), {"t", "band_3_7", "band_10_20"});
  return {cols[0], cols[1], cols[2]};
}

}  // namespace boidloop::cli
