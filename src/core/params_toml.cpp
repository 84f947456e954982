#include "core/params_toml.hpp"

#include <algorithm>
#include <vector>

#include "core/number_text.hpp"

namespace boidloop {

std::string toml_real(double v) {
  std::string s = shortest_text(v);
  if (s.find_first_of(".eEni") == std::string::npos) s += ".0";
  return s;
}

std::string toml_string(std::string_view text) {
  static constexpr char kHex[] = "0123456789abcdef";
  std::string out(1, '"');
  for (const char c : text) {
    const auto u = static_cast<unsigned char>(c);
    if (c == '"' || c == '\\') {
      out += '\\';
      out += c;
    } else if (u < 0x20 || u == 0x7f) {
      out += "\\u00";
      out += kHex[u >> 4];
      out += kHex[u & 15];
    } else {
      out += c;
    }
  }
  out += '"';
  return out;
}

namespace {

// The value of one key as TOML spells it. Choice spellings are plain words, so quoting them needs
// no escapes.
std::string toml_value(const Params& p, const KeySpec& spec) {
  switch (spec.type) {
    case KeyType::integer:
      return get_text(p, spec);
    case KeyType::real:
      return toml_real(spec.get(p));
    case KeyType::choice:
    case KeyType::text:
      return toml_string(get_text(p, spec));
  }
  return {};
}

constexpr std::size_t kAlignedWidth = 48;

std::string comment(const KeySpec& spec) {
  const std::string symbol = symbol_with_unit(spec);
  const std::string meaning = meaning_with_equation(spec);
  return symbol.empty() ? meaning : symbol + ": " + meaning;
}

}  // namespace

std::string params_toml(const Params& p) {
  std::vector<std::string> assignments;
  std::size_t width = 0;
  for (const KeySpec& spec : key_specs()) {
    assignments.push_back(std::string(spec.name) + " = " + toml_value(p, spec));
    // A long value (a profile's list) is not padded to: its comment follows it.
    if (assignments.back().size() <= kAlignedWidth)
      width = std::max(width, assignments.back().size());
  }
  std::string out =
      "# boidloop parameters in the paper's dimensionless units (R = v0 = M_boids = 1, t_R = 1)\n";
  for (const std::string_view table : kParamTables) {
    out += "\n[" + std::string(table) + "]\n";
    for (std::size_t i = 0; i < key_specs().size(); ++i) {
      const KeySpec& spec = key_specs()[i];
      if (spec.table != table) continue;
      out += assignments[i];
      out.append(assignments[i].size() <= width ? width + 2 - assignments[i].size() : 2, ' ');
      out += "# " + comment(spec) + "\n";
    }
  }
  return out;
}

}  // namespace boidloop
