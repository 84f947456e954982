#include "io/frame_log.hpp"

#include <algorithm>

#include "io/timeseries_csv.hpp"

namespace boidloop::io {

GsdLog frame_log(const ClassifySample& s, const ModeSample& modes) {
  GsdLog log;
  for (const SampleColumn& c : sample_columns(s)) log.emplace_back(std::string(c.name), c.value);
  log.emplace_back("modes/loop_rotation", modes.rotation);
  for (std::size_t m = 1; m < modes.c.size(); ++m) {
    // Built piecewise: GCC 12 warns falsely (-Wrestrict) on "literal" + std::string.
    std::string re = "modes/re_", im = "modes/im_";
    re += std::to_string(m);
    im += std::to_string(m);
    log.emplace_back(std::move(re), modes.c[m].real());
    log.emplace_back(std::move(im), modes.c[m].imag());
  }
  return log;
}

GsdLog frame_log(const ClassifySample& s, const ModeSample& modes, const GsdWriter& gsd) {
  GsdLog log = frame_log(s, modes);
  if (gsd.n_frames() == 0) return log;
  const std::vector<std::string>& names = gsd.log_names();
  std::erase_if(log, [&](const auto& e) {
    return std::find(names.begin(), names.end(), e.first) == names.end();
  });
  return log;
}

}  // namespace boidloop::io
