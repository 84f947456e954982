#include "cli/render_montage.hpp"

#include <algorithm>
#include <filesystem>
#include <nlohmann/json.hpp>
#include <stdexcept>
#include <string>
#include <system_error>
#include <utility>
#include <vector>

#include "cli/render_input.hpp"
#include "cli/render_output.hpp"
#include "core/params.hpp"
#include "io/config.hpp"
#include "io/file_name.hpp"
#include "io/run_files.hpp"
#include "render/montage.hpp"

namespace boidloop::cli {

namespace fs = std::filesystem;

namespace {

constexpr int kPanelSize = 240;

// The value of parameter `key` for the run behind `s`: a number or a word.
nlohmann::json param_value(const RenderInput& s, const std::string& key) {
  if (auto j = read_summary(s.run_dir)) {
    const auto params = j->find("params");
    if (params != j->end() && params->is_object()) {
      const auto v = params->find(key);
      if (v != params->end() && !v->is_null()) return *v;
      const std::string near = io::suggest_key(key);
      throw std::invalid_argument(s.arg + ": --value-key '" + key + "' is not a parameter in " +
                                  io::RunFiles(s.run_dir).summary().string() +
                                  (near.empty() ? "" : "; did you mean '" + near + "'?"));
    }
  }
  std::error_code ec;
  const fs::path config = io::RunFiles(s.run_dir).config();
  if (!fs::is_regular_file(config, ec))
    throw std::invalid_argument(s.arg + ": --value-key " + key + ": no " +
                                std::string(io::RunFiles::kSummary) + " or " +
                                std::string(io::RunFiles::kConfig) + " in " + s.run_dir.string());
  const KeySpec* spec = find_key(key);
  if (!spec) {
    const std::string near = io::suggest_key(key);
    throw std::invalid_argument("--value-key '" + key + "' is not a parameter" +
                                (near.empty() ? "" : "; did you mean '" + near + "'?"));
  }
  const Params p = io::load_config(config.string());
  if (spec->type == KeyType::choice) return get_text(p, key);
  if (spec->type == KeyType::integer) return static_cast<long long>(get_number(p, key));
  return get_number(p, key);
}

std::string value_text(const nlohmann::json& v) {
  if (v.is_number_integer()) return v.dump();
  if (v.is_number()) return render::format_value(v.get<double>());
  if (v.is_string()) return v.get<std::string>();
  return v.dump();
}

struct Entry {
  render::MontagePanel panel;
  nlohmann::json key_value;
};

// A panel's caption when no parameter is shown: the run directory's name, or the file's.
std::string display_name(const RenderInput& s) {
  const std::string file = s.file.filename().string();
  if (file == io::RunFiles::kTrajectory || file == io::RunFiles::kFinalState) {
    const fs::path dir = fs::absolute(s.run_dir).lexically_normal();
    const fs::path name = dir.has_filename() ? dir.filename() : dir.parent_path().filename();
    if (!name.empty()) return name.string();
  }
  return s.file.stem().string();
}

// The panels of one row, each showing the value of `key` (none when empty) or the run's name.
std::vector<render::MontagePanel> montage_panels(const RenderOptions& o,
                                                 const std::vector<std::string>& args,
                                                 const std::string& key) {
  if (o.sort && key.empty())
    throw std::invalid_argument(
        "--sort: give --value-key, or --row titles that are parameters, to sort by");
  std::vector<Entry> entries;
  for (const auto& arg : args) {
    const RenderInput src = find_render_input(arg);
    Entry e;
    e.panel.state = read_picture(src, o.frame).state;
    if (!key.empty()) {
      e.key_value = param_value(src, key);
      e.panel.value = value_text(e.key_value);
    } else {
      e.panel.value = display_name(src);
    }
    if (o.no_label) e.panel.value.clear();
    entries.push_back(std::move(e));
  }
  if (o.sort)
    std::stable_sort(entries.begin(), entries.end(), [](const Entry& a, const Entry& b) {
      const auto& x = a.key_value;
      const auto& y = b.key_value;
      if (x.is_number() && y.is_number()) return x.get<double>() < y.get<double>();
      if (x.is_number() != y.is_number()) return x.is_number();
      return x.dump() < y.dump();
    });
  std::vector<render::MontagePanel> panels;
  for (auto& e : entries) panels.push_back(std::move(e.panel));
  return panels;
}

}  // namespace

int render_montage(const RenderOptions& o) {
  const fs::path out = o.montage;
  const std::string ext = io::lower_extension(out);
  if (ext != ".png" && ext != ".svg")
    throw std::invalid_argument("--montage " + o.montage + ": unknown extension '" + ext +
                                "'; use .png or .svg");
  std::vector<render::MontageRow> rows;
  if (!o.rows.empty()) {
    if (!o.inputs.empty())
      throw std::invalid_argument("render: INPUTs outside --row (" + o.inputs[0] +
                                  "); put every INPUT in a --row, or use no --row");
    for (const auto& r : o.rows) {
      if (r.size() < 2) throw std::invalid_argument("--row needs a title and at least one INPUT");
      const std::string key =
          !o.value_key.empty() ? o.value_key : (find_key(r[0]) ? r[0] : std::string());
      rows.push_back({r[0], montage_panels(o, {r.begin() + 1, r.end()}, key)});
    }
  } else {
    if (o.inputs.empty())
      throw std::invalid_argument("--montage " + o.montage + ": no INPUTs to draw");
    std::vector<render::MontagePanel> panels = montage_panels(o, o.inputs, o.value_key);
    const std::size_t per_row = o.columns > 0 ? static_cast<std::size_t>(o.columns) : panels.size();
    for (std::size_t i = 0; i < panels.size(); i += per_row) {
      render::MontageRow row;
      if (i == 0) row.title = o.title.empty() ? o.value_key : o.title;
      const std::size_t end = std::min(panels.size(), i + per_row);
      for (std::size_t k = i; k < end; ++k) row.panels.push_back(std::move(panels[k]));
      rows.push_back(std::move(row));
    }
  }
  render::MontageStyle style;
  style.panel_size = o.size.value_or(kPanelSize);
  style.view_half_width = o.view;
  style.springs = o.springs;
  make_parent_directory(out);
  if (ext == ".svg")
    render::write_montage_svg(rows, style, out.string());
  else
    render::write_montage_png(rows, style, out.string());
  const render::MontageLayout layout(rows, style);
  say(o, "wrote " + out.string() + " (" + std::to_string(layout.rows()) + " x " +
             std::to_string(layout.columns()) + " panels, " + std::to_string(layout.width()) + "x" +
             std::to_string(layout.height()) + " px)");
  return 0;
}

}  // namespace boidloop::cli
