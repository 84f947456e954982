#include "io/timeseries_csv.hpp"

#include <charconv>

namespace boidloop::io {

namespace {
void put(std::string& out, double v) {
  char buf[32];
  out.append(buf, std::to_chars(buf, buf + sizeof buf, v).ptr);
}
}  // namespace

std::string timeseries_header() {
  return "step,t,mean_speed,polarization,boid_tangential,node_tangential,perimeter,area,escaped";
}

std::string timeseries_to_csv(const TimeSeries& ts) {
  std::string out = timeseries_header() + "\n";
  for (const Sample& s : ts.samples()) {
    out += std::to_string(s.step);
    for (double v : {s.t, s.obs.mean_speed, s.obs.polarization, s.obs.boid_tangential,
                     s.obs.node_tangential, s.obs.perimeter, s.obs.area}) {
      out += ',';
      put(out, v);
    }
    out += ',' + std::to_string(s.obs.escaped) + '\n';
  }
  return out;
}

}  // namespace boidloop::io
