#include "io/trajectory_log.hpp"

#include <string>

namespace boidloop::io {

GsdLog trajectory_log(const Observables& o, const ModeSample& modes, bool with_modes) {
  GsdLog log = {{"mean_speed", o.mean_speed},
                {"polarization", o.polarization},
                {"boid_tangential", o.boid_tangential},
                {"node_tangential", o.node_tangential},
                {"perimeter", o.perimeter},
                {"area", o.area},
                {"escaped", static_cast<double>(o.escaped)}};
  if (!with_modes) return log;
  log.emplace_back(std::string(kTrajectoryModeLogFirst), modes.rotation);
  for (std::size_t m = 1; m < modes.c.size(); ++m) {
    // Built piecewise: GCC 12 warns falsely (-Wrestrict) on "literal" + std::string.
    const std::string n = std::to_string(m);
    std::string re = "modes/re_", im = "modes/im_";
    re += n;
    im += n;
    log.emplace_back(re, modes.c[m].real());
    log.emplace_back(im, modes.c[m].imag());
  }
  return log;
}

}  // namespace boidloop::io
