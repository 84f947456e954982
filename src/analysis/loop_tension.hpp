#pragma once
// The tension the loop's springs carry, measured: the mean over the springs of Eq. (18)'s
// k_s (L_i - Delta s), L_i the length of spring i -> i+1. Eq. (A7) estimates it as
// M_boids v0^2 / (2 pi R) (core/model.hpp, tension()).

#include "core/model.hpp"
#include "core/state.hpp"

namespace boidloop {

/// Mean k_s (L_i - Delta s) over the springs of `s` (0 without nodes).
double spring_tension(const Model& m, const State& s);

}  // namespace boidloop
