#include "io/state_csv.hpp"

#include <array>
#include <cctype>
#include <cerrno>
#include <charconv>
#include <cmath>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <limits>
#include <system_error>

#include "io/text_file.hpp"

namespace boidloop::io {

namespace {

constexpr std::string_view kHeader = "kind,x,y,vx,vy";
constexpr std::array<std::string_view, 5> kColumns{"kind", "x", "y", "vx", "vy"};
constexpr std::size_t kMinBoids = 1;
constexpr std::size_t kMinNodes = 5;

void append_number(std::string& out, double v) {
  std::array<char, 64> buf{};
  const auto r = std::to_chars(buf.data(), buf.data() + buf.size(), v, std::chars_format::general,
                               std::numeric_limits<double>::max_digits10);
  out.append(buf.data(), r.ptr);
}

void append_row(std::string& out, std::string_view kind, double a, double b, double c, double d) {
  out += kind;
  for (const double v : {a, b, c, d}) {
    out += ',';
    append_number(out, v);
  }
  out += '\n';
}

std::string_view trim(std::string_view s) {
  const auto first = s.find_first_not_of(" \t");
  if (first == std::string_view::npos) return {};
  const auto last = s.find_last_not_of(" \t");
  return s.substr(first, last - first + 1);
}

[[noreturn]] void fail(const std::string& source, std::size_t line, const std::string& what) {
  throw FormatError(source + ":" + std::to_string(line) + ": " + what);
}

double parse_number(std::string_view field, const std::string& source, std::size_t line,
                    std::string_view column) {
  const std::string_view text = trim(field);
  std::string_view digits = text;
  // from_chars takes no leading '+'; allow it when a digit or point follows.
  if (digits.size() > 1 && digits[0] == '+' &&
      (std::isdigit(static_cast<unsigned char>(digits[1])) || digits[1] == '.'))
    digits.remove_prefix(1);
  double v = 0;
  const char* end = digits.data() + digits.size();
  const auto r = std::from_chars(digits.data(), end, v, std::chars_format::general);
  const std::string shown = quote_value(text);
  if (text.empty()) fail(source, line, "column " + std::string(column) + " is empty");
  if (r.ec == std::errc::result_out_of_range && r.ptr == end)
    fail(source, line, "column " + std::string(column) + ": " + shown + " is out of range");
  if (r.ec != std::errc() || r.ptr != end)
    fail(source, line, "column " + std::string(column) + ": " + shown + " is not a number");
  if (!std::isfinite(v))
    fail(source, line, "column " + std::string(column) + ": " + shown + " is not finite");
  return v;
}

}  // namespace

std::string state_to_csv(const State& s) {
  std::string out;
  out.reserve(static_cast<std::size_t>(s.n_boids() + s.n_nodes() + 1) * 96);
  out += kHeader;
  out += '\n';
  for (std::size_t i = 0; i < s.x.size(); ++i)
    append_row(out, "boid", s.x[i], s.y[i], s.vx[i], s.vy[i]);
  for (std::size_t i = 0; i < s.nx.size(); ++i)
    append_row(out, "node", s.nx[i], s.ny[i], s.ux[i], s.uy[i]);
  return out;
}

State parse_state_csv(std::string_view text, const std::string& source) {
  // A UTF-8 byte order mark, as some spreadsheet programs write, is not part of the header.
  if (text.substr(0, 3) == "\xEF\xBB\xBF") text.remove_prefix(3);

  State s;
  std::size_t line_no = 0;
  bool seen_header = false;
  bool seen_node = false;
  std::size_t blank_line = 0;  // the first empty line so far; only the end may be empty
  std::size_t pos = 0;
  while (pos < text.size()) {
    auto nl = text.find('\n', pos);
    if (nl == std::string_view::npos) nl = text.size();
    std::string_view line = text.substr(pos, nl - pos);
    pos = nl + 1;
    ++line_no;
    if (!line.empty() && line.back() == '\r') line.remove_suffix(1);

    if (trim(line).empty()) {
      if (blank_line == 0) blank_line = line_no;
      continue;
    }
    if (blank_line != 0) fail(source, blank_line, "empty line");

    if (!seen_header) {
      if (trim(line) != kHeader)
        fail(source, line_no,
             "expected the header '" + std::string(kHeader) + "', found " + quote_value(line));
      seen_header = true;
      continue;
    }

    std::array<std::string_view, kColumns.size()> fields;
    std::size_t count = 0;
    std::size_t start = 0;
    while (true) {
      const auto comma = line.find(',', start);
      const auto field =
          line.substr(start, comma == std::string_view::npos ? line.npos : comma - start);
      if (count < fields.size()) fields[count] = field;
      ++count;
      if (comma == std::string_view::npos) break;
      start = comma + 1;
    }
    if (count != fields.size())
      fail(source, line_no,
           "expected " + std::to_string(fields.size()) + " columns (" + std::string(kHeader) +
               "), found " + std::to_string(count));

    const std::string_view kind = trim(fields[0]);
    const bool is_boid = kind == "boid";
    if (!is_boid && kind != "node")
      fail(source, line_no, "unknown kind " + quote_value(kind) + " (expected boid or node)");
    if (is_boid && seen_node)
      fail(source, line_no, "boid after the first node; the boids must come first");
    seen_node = seen_node || !is_boid;

    std::array<double, 4> v{};
    for (std::size_t c = 0; c < v.size(); ++c)
      v[c] = parse_number(fields[c + 1], source, line_no, kColumns[c + 1]);
    if (is_boid) {
      s.x.push_back(v[0]);
      s.y.push_back(v[1]);
      s.vx.push_back(v[2]);
      s.vy.push_back(v[3]);
    } else {
      s.nx.push_back(v[0]);
      s.ny.push_back(v[1]);
      s.ux.push_back(v[2]);
      s.uy.push_back(v[3]);
    }
  }

  if (!seen_header)
    throw FormatError(source + ":1: missing the header '" + std::string(kHeader) + "'");
  if (s.x.size() < kMinBoids)
    throw FormatError(source + ": " + std::to_string(s.x.size()) + " boids; need at least " +
                      std::to_string(kMinBoids));
  if (s.nx.size() < kMinNodes)
    throw FormatError(source + ": " + std::to_string(s.nx.size()) + " nodes; need at least " +
                      std::to_string(kMinNodes));
  s.step = 0;
  return s;
}

State read_state_csv(const std::string& path) {
  return parse_state_csv(read_text<FormatError>(path, "state file", kStateCsvLimit), path);
}

std::optional<std::string> first_non_finite(const State& s) {
  const struct {
    const std::vector<double>& v;
    const char* kind;
    const char* what;
  } arrays[] = {{s.x, "boid", "x"},   {s.y, "boid", "y"},  {s.vx, "boid", "vx"},
                {s.vy, "boid", "vy"}, {s.nx, "node", "x"}, {s.ny, "node", "y"},
                {s.ux, "node", "vx"}, {s.uy, "node", "vy"}};
  for (const auto& a : arrays)
    for (std::size_t i = 0; i < a.v.size(); ++i)
      if (!std::isfinite(a.v[i])) {
        std::string m = a.kind;
        m += ' ';
        m += std::to_string(i);
        m += " has a non-finite ";
        m += a.what;
        m += " (";
        m += std::to_string(a.v[i]);
        m += ')';
        return m;
      }
  return std::nullopt;
}

}  // namespace boidloop::io
