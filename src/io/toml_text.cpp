#include "io/toml_text.hpp"

#include "core/params.hpp"
#include "core/params_toml.hpp"

#include <algorithm>
#include <sstream>

namespace boidloop::io {

std::string show_real(double v) {
  return toml_real(v);
}

std::string show_value(const toml::node& n) {
  if (const auto* v = n.as_floating_point()) return show_real(v->get());
  if (const auto* v = n.as_integer()) return std::to_string(v->get());
  if (const auto* v = n.as_string()) return clip_text(toml_string(v->get()));
  if (const auto* v = n.as_boolean()) return v->get() ? "true" : "false";
  if (n.is_table()) return "{...}";
  std::ostringstream os;
  n.visit([&os](const auto& x) { os << x; });
  std::string s = os.str();
  std::replace(s.begin(), s.end(), '\n', ' ');
  return clip_text(s);
}

}  // namespace boidloop::io
