#include "io/toml_text.hpp"

#include "core/params.hpp"
#include "core/params_toml.hpp"

#include <algorithm>
#include <array>
#include <charconv>
#include <cstdio>
#include <sstream>

namespace boidloop::io {

std::string show_real(double v) {
  return toml_real(v);
}

std::string toml_quoted(std::string_view s) {
  std::string out = "\"";
  for (const char c : s) {
    const auto u = static_cast<unsigned char>(c);
    if (c == '"' || c == '\\') {
      out += '\\';
      out += c;
    } else if (u < 0x20 || u == 0x7f) {
      std::array<char, 8> buf{};
      std::snprintf(buf.data(), buf.size(), "\\u%04x", u);
      out += buf.data();
    } else {
      out += c;
    }
  }
  return out + "\"";
}

std::string show_value(const toml::node& n) {
  if (const auto* v = n.as_floating_point()) return show_real(v->get());
  if (const auto* v = n.as_integer()) return std::to_string(v->get());
  if (const auto* v = n.as_string()) return clip_text(toml_quoted(v->get()));
  if (const auto* v = n.as_boolean()) return v->get() ? "true" : "false";
  if (n.is_table()) return "{...}";
  std::ostringstream os;
  n.visit([&os](const auto& x) { os << x; });
  std::string s = os.str();
  std::replace(s.begin(), s.end(), '\n', ' ');
  return clip_text(s);
}

}  // namespace boidloop::io
