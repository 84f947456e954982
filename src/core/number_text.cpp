#include "core/number_text.hpp"

#include <cctype>
#include <charconv>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstdlib>

namespace boidloop {

namespace {

// The P significant digits of `mantissa` (an integer in [10^(P-1), 10^P)) times 10^exponent as
// %e text, or "" when mantissa has left that range.
std::string e_text(std::uint64_t mantissa, int precision, int exponent) {
  const std::string d = std::to_string(mantissa);
  if (static_cast<int>(d.size()) != precision) return "";
  return d.substr(0, 1) + "." + d.substr(1) + "e" + std::to_string(exponent);
}

// The significant digits of v > 0 (no sign, no point) and the decimal exponent of the first one,
// from the fewest digits that read back as v. At each count the correctly rounded digits are
// tried first, then their neighbours one unit away in the last place: next to a power of two the
// gap below v is half the gap above, so a neighbour may read back where the nearest does not.
void shortest_digits(double v, std::string& digits, int& exponent) {
  char buf[40];
  for (int precision = 1; precision <= 17; ++precision) {
    std::snprintf(buf, sizeof buf, "%.*e", precision - 1, v);
    const std::string text(buf);  // d[.ddd]e[+-]XX
    const auto e = text.find('e');
    digits.clear();
    for (std::size_t i = 0; i < e; ++i)
      if (text[i] != '.') digits += text[i];
    exponent = std::atoi(text.c_str() + e + 1);
    if (std::strtod(buf, nullptr) == v) return;
    const std::uint64_t m = std::stoull(digits);
    for (const std::uint64_t candidate : {m + 1, m - 1}) {
      const std::string t = e_text(candidate, precision, exponent);
      if (!t.empty() && std::strtod(t.c_str(), nullptr) == v) {
        digits = std::to_string(candidate);
        return;
      }
    }
  }
}

std::string scientific(const std::string& digits, int exponent) {
  // Appends only: GCC 12 warns falsely (-Wrestrict) on "." + std::string here.
  std::string s(1, digits[0]);
  if (digits.size() > 1) {
    s += '.';
    s.append(digits, 1, std::string::npos);
  }
  const int a = std::abs(exponent);
  s += exponent < 0 ? "e-" : "e+";
  if (a < 10) s += '0';
  s += std::to_string(a);
  return s;
}

// An integer is spelled with all its exact digits, as %.0f does, not with the shortest digits
// padded by zeros (to_chars' fixed form is printf's).
std::string fixed(double v, const std::string& digits, int exponent) {
  const int n = static_cast<int>(digits.size());
  if (exponent < 0) return "0." + std::string(-exponent - 1, '0') + digits;
  if (exponent + 1 >= n) {
    char buf[320];
    std::snprintf(buf, sizeof buf, "%.0f", v);
    return buf;
  }
  return digits.substr(0, exponent + 1) + "." + digits.substr(exponent + 1);
}

}  // namespace

std::string shortest_text_portable(double v) {
  if (std::isnan(v)) return std::signbit(v) ? "-nan" : "nan";
  const std::string sign = std::signbit(v) ? "-" : "";
  if (std::isinf(v)) return sign + "inf";
  if (v == 0) return sign + "0";
  std::string digits;
  int exponent = 0;
  shortest_digits(std::fabs(v), digits, exponent);
  const std::string f = fixed(std::fabs(v), digits, exponent), s = scientific(digits, exponent);
  return sign + (f.size() <= s.size() ? f : s);
}

std::string shortest_text(double v) {
#if defined(__cpp_lib_to_chars)
  char buf[32];
  const auto res = std::to_chars(buf, buf + sizeof buf, v);
  return std::string(buf, res.ptr);
#else
  return shortest_text_portable(v);
#endif
}

}  // namespace boidloop

namespace boidloop {

std::size_t read_number(std::string_view text, double& value) {
#if defined(__cpp_lib_to_chars)
  const auto [end, ec] = std::from_chars(text.data(), text.data() + text.size(), value);
  return ec == std::errc() ? static_cast<std::size_t>(end - text.data()) : 0;
#else
  // strtod also takes leading spaces, '+' and hexadecimal, which from_chars refuses: the number
  // is only the characters a decimal may hold, read from a terminated copy.
  std::size_t n = 0;
  while (n < text.size() && (std::isalnum(static_cast<unsigned char>(text[n])) || text[n] == '.' ||
                             text[n] == '-' || text[n] == '+'))
    ++n;
  if (n == 0 || text[0] == '+' || text.substr(0, n).find_first_of("xX") != std::string_view::npos)
    return 0;
  const std::string copy(text.substr(0, n));
  char* end = nullptr;
  value = std::strtod(copy.c_str(), &end);
  return static_cast<std::size_t>(end - copy.c_str());
#endif
}

}  // namespace boidloop
