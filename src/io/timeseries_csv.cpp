#include "io/timeseries_csv.hpp"

#include <charconv>

namespace boidloop::io {

namespace {
void put(std::string& out, double v) {
  char buf[32];
  out.append(buf, std::to_chars(buf, buf + sizeof buf, v).ptr);
}
}  // namespace

std::vector<SampleColumn> sample_columns(const ClassifySample& s) {
  const Observables& o = s.obs;
  const DominantMode d = dominant_mode(s.modes, 2);
  return {
      {"mean_speed", o.mean_speed},
      {"polarization", o.polarization},
      {"boid_tangential", o.boid_tangential},
      {"node_tangential", o.node_tangential},
      {"angular_momentum", o.angular_momentum},
      {"dispersion", o.dispersion},
      {"perimeter", o.perimeter},
      {"area", o.area},
      {"border_fraction", o.border_fraction},
      {"max_spring_strain", o.max_spring_strain},
      {"escaped", static_cast<double>(o.escaped), true},
      {"band_3_7", band_sum(s.modes, 3, 7)},
      {"band_10_20", band_sum(s.modes, 10, 20)},
      {"dominant_m", static_cast<double>(d.m), true},
      {"dominant_relative", d.relative},
      {"centroid_x", s.modes.cx},
      {"centroid_y", s.modes.cy},
      {"centroid_vx", o.centroid_vx},
      {"centroid_vy", o.centroid_vy},
      {"node_spin", o.node_spin},
      {"loop_crossed", static_cast<double>(o.loop_crossed), true},
  };
}

std::string timeseries_header() {
  std::string header = "step,t";
  for (const SampleColumn& c : sample_columns(ClassifySample{})) {
    header += ',';
    header += c.name;
  }
  return header;
}

std::string timeseries_to_csv(const TimeSeries& ts) {
  std::string out = timeseries_header() + "\n";
  for (const ClassifySample& s : ts.samples()) {
    out += std::to_string(s.step);
    out += ',';
    put(out, s.t);
    for (const SampleColumn& c : sample_columns(s)) {
      out += ',';
      // A count as an integer: shortest form would write 100000 as 1e+05.
      if (c.integer)
        out += std::to_string(static_cast<long long>(c.value));
      else
        put(out, c.value);
    }
    out += '\n';
  }
  return out;
}

}  // namespace boidloop::io
