#include "io/modes_csv.hpp"

#include <algorithm>
#include <charconv>
#include <sstream>

#include "io/input_limits.hpp"
#include "io/state_csv.hpp"
#include "io/text_file.hpp"

namespace boidloop::io {

namespace {
// The number that all of `cell` spells; FormatError naming `where` otherwise.
double cell_number(std::string_view cell, const std::string& where) {
  double v = 0;
  const auto r = std::from_chars(cell.data(), cell.data() + cell.size(), v);
  if (r.ec != std::errc() || r.ptr != cell.data() + cell.size())
    throw FormatError(where + ": " + quote_value(cell) + " is not a number");
  return v;
}

void put(std::string& out, double v) {
  char buf[32];
  out += ',';
  out.append(buf, std::to_chars(buf, buf + sizeof buf, v).ptr);
}
}  // namespace

std::string modes_header(int m_max) {
  std::string h = "step,t,loop_rotation";
  for (int m = 1; m <= m_max; ++m) {
    const std::string n = std::to_string(m);
    h += ",re_";
    h += n;
    h += ",im_";
    h += n;
  }
  return h;
}

std::string modes_to_csv(const ModeSeries& ms) {
  std::string out = modes_header(ms.m_max()) + "\n";
  for (const ModeSample& s : ms.samples()) {
    out += std::to_string(s.step);
    put(out, s.t);
    put(out, s.rotation);
    for (int m = 1; m <= ms.m_max(); ++m) {
      const std::complex<double> c =
          static_cast<std::size_t>(m) < s.c.size() ? s.c[m] : std::complex<double>(0);
      put(out, c.real());
      put(out, c.imag());
    }
    out += '\n';
  }
  return out;
}

ModeSeries read_modes_csv(const std::string& path) {
  std::istringstream in(read_text(path, "modes table", kTableLimit));
  std::string line;
  std::getline(in, line);
  const int m_max = static_cast<int>(std::count(line.begin(), line.end(), ',') - 2) / 2;
  if (m_max < 0 || line != modes_header(m_max))
    throw FormatError(path + ":1: not a modes.csv header: " + quote_value(line));
  ModeSeries ms(m_max);
  for (int line_no = 2; std::getline(in, line); ++line_no) {
    const std::string where = path + ":" + std::to_string(line_no);
    std::vector<double> v;
    std::size_t start = 0;
    for (std::size_t comma; (comma = line.find(',', start)) != std::string::npos; start = comma + 1)
      v.push_back(cell_number(std::string_view(line).substr(start, comma - start), where));
    v.push_back(cell_number(std::string_view(line).substr(start), where));
    if (v.size() != 3 + 2 * static_cast<std::size_t>(m_max))
      throw FormatError(where + ": " + std::to_string(v.size()) + " cells, the header has " +
                        std::to_string(3 + 2 * m_max));
    ModeVector c(static_cast<std::size_t>(m_max) + 1, 1.0);
    for (int m = 1; m <= m_max; ++m) c[m] = {v[1 + 2 * m], v[2 + 2 * m]};
    ms.append({static_cast<std::int64_t>(v[0]), v[1], v[2], std::move(c)});
  }
  return ms;
}

}  // namespace boidloop::io
