#include "io/config.hpp"

#include <algorithm>
#include <array>
#include <cctype>
#include <cerrno>
#include <charconv>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <limits>
#include <map>
#include <optional>
#include <sstream>
#include <vector>

#include <toml++/toml.h>

#include "io/config_value.hpp"
#include "io/loop_profile.hpp"
#include "io/suggest.hpp"
#include "io/text_file.hpp"
#include "io/toml_text.hpp"

namespace boidloop::io {

namespace {

constexpr auto& kTables = kParamTables;

// The table named `name`, as a view into kTables, or an empty view.
std::string_view table_named(std::string_view name) {
  for (const std::string_view t : kTables)
    if (t == name) return t;
  return {};
}

std::string str(std::string_view s) {
  return std::string(s);
}

std::string_view trim(std::string_view s) {
  const auto first = s.find_first_not_of(" \t\r\n");
  if (first == std::string_view::npos) return {};
  const auto last = s.find_last_not_of(" \t\r\n");
  return s.substr(first, last - first + 1);
}

std::string suggest_table(std::string_view name) {
  return closest_name(name, kTables);
}

// "; did you mean 'x'?" or "", noting the table of the suggestion when it is not `table`.
std::string did_you_mean(std::string_view name, std::string_view table) {
  const std::string s = suggest_key(name);
  if (s.empty()) return "";
  std::string out = "; did you mean '" + s + "'";
  const KeySpec* spec = find_key(s);
  if (!table.empty() && spec != nullptr && spec->table != table)
    out += " (in [" + str(spec->table) + "])";
  return out + "?";
}

// What a key accepts, after "expected".
std::string expected(const KeySpec& spec) {
  switch (spec.type) {
    case KeyType::integer:
      return describe_range(spec);
    case KeyType::real:
      return "a number " + describe_range(spec);
    case KeyType::choice:
      return "a string, " + describe_range(spec);
    case KeyType::text:
      return "a string (" + describe_range(spec) + ") or an array of numbers";
  }
  return describe_range(spec);
}

std::string where(const std::string& source, std::uint32_t line) {
  if (line == 0) return source;
  return source + ":" + std::to_string(line);
}

std::string where(const std::string& source, const toml::source_position& pos) {
  if (pos.line == 0) return source;
  std::string s = where(source, pos.line);
  if (pos.column != 0) s += ":" + std::to_string(pos.column);
  return s;
}

bool is_bare_word(std::string_view s) {
  if (s.empty() || !(std::isalpha(static_cast<unsigned char>(s[0])) || s[0] == '_')) return false;
  return std::all_of(s.begin(), s.end(), [](char c) {
    return std::isalnum(static_cast<unsigned char>(c)) || c == '_' || c == '-';
  });
}

// One key = value of the file, with the table it was found in ("" at top level).
struct Entry {
  std::string_view table;
  const toml::key* key;
  const toml::node* node;
};

bool before(const Entry& a, const Entry& b) {
  const auto& pa = a.key->source().begin;
  const auto& pb = b.key->source().begin;
  if (pa.line != pb.line) return pa.line < pb.line;
  return pa.column < pb.column;
}

[[noreturn]] void top_level_error(const Entry& e, const std::string& at) {
  const std::string key = str(e.key->str());
  if (!table_named(key).empty())
    throw ConfigError(at + ": '" + key + "' must be a table, written [" + key + "]");
  if (e.node->is_table() || e.node->is_array_of_tables()) {
    std::string msg = at + ": unknown table [" + clip_text(key) + "]";
    const std::string s = suggest_table(key);
    msg += s.empty() ? "; the tables are [model], [run] and [analysis]"
                     : "; did you mean [" + s + "]?";
    throw ConfigError(msg);
  }
  if (const KeySpec* spec = find_key(key))
    throw ConfigError(at + ": key '" + key + "' belongs in [" + str(spec->table) +
                      "], not at top level");
  throw ConfigError(at + ": unknown key '" + clip_text(key) + "' at top level" +
                    did_you_mean(key, ""));
}

}  // namespace

std::optional<std::string> assign_value(Params& p, const KeySpec& spec, const toml::node& node) {
  const std::string shown = show_value(node);
  const std::string wrong_type =
      str(spec.name) + " = " + shown + ": wrong type, expected " + expected(spec);
  switch (spec.type) {
    case KeyType::integer: {
      const auto* v = node.as_integer();
      if (v == nullptr) return wrong_type;
      // Integers up to 2^53 in magnitude are exact doubles; larger ones are outside every range.
      constexpr std::int64_t kExact = std::int64_t{1} << 53;
      const std::int64_t x = v->get();
      if (x > kExact || x < -kExact) return range_error(spec, shown);
      if (set_number(p, spec.name, static_cast<double>(x))) return range_error(spec, shown);
      return std::nullopt;
    }
    case KeyType::real: {
      double x = 0;
      if (const auto* f = node.as_floating_point())
        x = f->get();
      else if (const auto* i = node.as_integer())
        x = static_cast<double>(i->get());
      else
        return wrong_type;
      if (set_number(p, spec.name, x)) return range_error(spec, shown);
      return std::nullopt;
    }
    case KeyType::choice: {
      const auto* s = node.as_string();
      if (s == nullptr) return wrong_type;
      if (set_choice(p, spec.name, s->get())) return range_error(spec, shown);
      return std::nullopt;
    }
    case KeyType::text: {
      std::string text;
      if (const auto* s = node.as_string()) {
        text = s->get();
      } else if (const auto* a = node.as_array()) {
        // One factor per node: the list a profile key spells with commas.
        std::vector<double> factors;
        for (const toml::node& x : *a) {
          if (const auto* f = x.as_floating_point())
            factors.push_back(f->get());
          else if (const auto* i = x.as_integer())
            factors.push_back(static_cast<double>(i->get()));
          else
            return wrong_type;
        }
        if (factors.empty()) return range_error(spec, shown);
        text = profile_list_text(factors);
      } else {
        return wrong_type;
      }
      if (set_text(p, spec.name, text)) return range_error(spec, shown);
      return std::nullopt;
    }
  }
  return wrong_type;
}

std::string suggest_key(std::string_view name) {
  return closest_name(name, key_specs(), [](const KeySpec& s) { return s.name; });
}

Params parse_config(std::string_view text, const std::string& source) {
  toml::table root;
  try {
    root = toml::parse(text, std::string_view(source));
  } catch (const toml::parse_error& e) {
    throw ConfigError(where(source, e.source().begin) +
                      ": malformed TOML: " + str(e.description()));
  }

  std::vector<Entry> entries;
  for (auto&& [k, v] : root) {
    const toml::table* t = v.as_table();
    if (const std::string_view table = table_named(k.str()); t != nullptr && !table.empty()) {
      for (auto&& [k2, v2] : *t) entries.push_back({table, &k2, &v2});
    } else {
      entries.push_back({"", &k, &v});
    }
  }
  // Report the first problem in the file, not the first in key order.
  std::stable_sort(entries.begin(), entries.end(), before);

  Params p;
  std::map<std::string, std::uint32_t, std::less<>> line_of;
  for (const Entry& e : entries) {
    const std::string key = str(e.key->str());
    const std::uint32_t line = e.key->source().begin.line;
    const std::string at = where(source, line);
    if (e.table.empty()) top_level_error(e, at);

    const KeySpec* spec = find_key(key);
    if (spec == nullptr)
      throw ConfigError(at + ": unknown key '" + clip_text(key) + "' in [" + str(e.table) + "]" +
                        did_you_mean(key, e.table));
    if (spec->table != e.table)
      throw ConfigError(at + ": key '" + key + "' belongs in [" + str(spec->table) + "], not [" +
                        str(e.table) + "]");
    if (auto err = assign_value(p, *spec, *e.node)) {
      const std::uint32_t value_line = e.node->source().begin.line;
      throw ConfigError(where(source, value_line != 0 ? value_line : line) + ": " + *err);
    }
    line_of[key] = line;
  }

  const auto fail_at_key = [&](const std::string& err) {
    // Both messages name the offending key first.
    const std::string_view key = std::string_view(err).substr(0, err.find(' '));
    const auto it = line_of.find(key);
    throw ConfigError(where(source, it != line_of.end() ? it->second : 0) + ": " + err);
  };
  if (auto err = validate(p)) fail_at_key(*err);
  try {
    loop_profile(p);  // a profile's factors depend on n_nodes: checked once all keys are read
  } catch (const ConfigError& e) {
    fail_at_key(e.what());
  }
  return p;
}

Params load_config(const std::string& path) {
  return parse_config(read_text<ConfigError>(path, "config file"), path);
}

void apply_override(Params& p, std::string_view assignment) {
  const std::string head = "--set " + clip_text(assignment) + ": ";
  const auto eq = assignment.find('=');
  if (eq == std::string_view::npos) throw ConfigError(head + "expected key=value");
  std::string_view name = trim(assignment.substr(0, eq));
  const std::string_view text = trim(assignment.substr(eq + 1));
  if (name.empty() || text.empty()) throw ConfigError(head + "expected key=value");

  std::string_view table;
  if (const auto dot = name.find('.'); dot != std::string_view::npos) {
    table = name.substr(0, dot);
    name = name.substr(dot + 1);
    if (table.empty() || name.empty()) throw ConfigError(head + "expected key=value");
    if (table_named(table).empty()) {
      const std::string s = suggest_table(table);
      throw ConfigError(
          head + "unknown table '" + clip_text(table) + "'" +
          (s.empty() ? "; the tables are model, run and analysis" : "; did you mean '" + s + "'?"));
    }
  }
  const KeySpec* spec = find_key(name);
  if (spec == nullptr)
    throw ConfigError(head + "unknown key '" + clip_text(name) + "'" + did_you_mean(name, table));
  if (!table.empty() && spec->table != table)
    throw ConfigError(head + "key '" + str(name) + "' belongs in [" + str(spec->table) +
                      "], not [" + str(table) + "]");

  std::optional<std::string> err;
  const bool toml_text = text.front() == '"' || text.front() == '\'' || text.front() == '[';
  if (spec->type == KeyType::choice && is_bare_word(text)) {
    err = assign_value(p, *spec, toml::value<std::string>(str(text)));
  } else if (spec->type == KeyType::text && !toml_text) {
    // An expression as it stands: --set 'alpha_bend_profile=1 - 0.9*(s < 0.25)'.
    err = assign_value(p, *spec, toml::value<std::string>(str(text)));
  } else {
    toml::table doc;
    try {
      doc = toml::parse("v = " + str(text));
    } catch (const toml::parse_error&) {
      throw ConfigError(head + "'" + clip_text(text) + "' is not a TOML value; expected " +
                        expected(*spec));
    }
    const toml::node* value = doc.get("v");
    if (doc.size() != 1 || value == nullptr)
      throw ConfigError(head + "expected a single value after '='");
    err = assign_value(p, *spec, *value);
  }
  // The message names the key and the value itself.
  if (err) throw ConfigError("--set: " + *err);
}

}  // namespace boidloop::io
