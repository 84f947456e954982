#pragma once
// The corrugation of the loop as a wave along it: the Fourier series of the nodes' turning
// angles against node index. A corrugation of index k (k bumps round the loop) of radial size a
// turns the loop by about a k^2 per unit length, so short corrugations stand out here, whereas
// the shape modes A_m of boundary_modes() are dominated by the loop's overall oval or triangle
// (docs/classification.md, "Calibration"). Fig. 1(a) and 1(c) of the paper compare exactly these
// corrugation wavelengths.

#include "core/state.hpp"

namespace boidloop {

struct CurvatureMode {
  int k = 0;            // dominant index k >= k_min of the turning-angle series (0: no nodes)
  double contrast = 0;  // its amplitude over the mean turning angle 2 pi / N_nodes
};

/// The dominant corrugation index k in [k_min, min(k_max, N_nodes/2)] of the node polygon of
/// `s`. contrast > 1 means that one mode makes the loop locally concave; below about 0.5 the
/// loop is smooth and k is noise (docs/classification.md).
CurvatureMode dominant_curvature_mode(const State& s, int k_min = 2, int k_max = 40);

}  // namespace boidloop
