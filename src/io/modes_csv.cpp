#include "io/modes_csv.hpp"

#include <charconv>

namespace boidloop::io {

namespace {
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

}  // namespace boidloop::io
