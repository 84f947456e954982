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
  return "step,t,mean_speed,polarization,boid_tangential,node_tangential,angular_momentum,"
         "dispersion,perimeter,area,border_fraction,max_spring_strain,escaped,band_3_7,"
         "band_10_20,dominant_m,dominant_relative,centroid_x,centroid_y,centroid_vx,centroid_vy,"
         "node_spin,loop_crossed";
}

std::string timeseries_to_csv(const TimeSeries& ts) {
  std::string out = timeseries_header() + "\n";
  for (const ClassifySample& s : ts.samples()) {
    const Observables& o = s.obs;
    const DominantMode d = dominant_mode(s.modes, 2);
    out += std::to_string(s.step);
    for (double v : {s.t, o.mean_speed, o.polarization, o.boid_tangential, o.node_tangential,
                     o.angular_momentum, o.dispersion, o.perimeter, o.area, o.border_fraction,
                     o.max_spring_strain}) {
      out += ',';
      put(out, v);
    }
    out += ',' + std::to_string(o.escaped) + ',';
    put(out, band_sum(s.modes, 3, 7));
    out += ',';
    put(out, band_sum(s.modes, 10, 20));
    out += ',' + std::to_string(d.m) + ',';
    put(out, d.relative);
    for (double v : {s.modes.cx, s.modes.cy, o.centroid_vx, o.centroid_vy, o.node_spin}) {
      out += ',';
      put(out, v);
    }
    out += ',' + std::to_string(o.loop_crossed);
    out += '\n';
  }
  return out;
}

}  // namespace boidloop::io
