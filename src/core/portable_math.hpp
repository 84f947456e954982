#pragma once
// Transcendentals with the same bits on every platform (native, WebAssembly): built from the four
// IEEE 754 operations and floor only, which are exact by the standard, never from the platform's
// libm. core/ is compiled with -ffp-contract=off so that no compiler fuses a multiply and an add.

namespace boidloop::pmath {

/// e^x, within 2 ulp of the true value for every finite x (Cody-Waite reduction, degree-13 Taylor).
double exp(double x);

/// sin x and cos x for |x| <= 1e6, within 2 ulp (reduction by pi/2 in three parts, Taylor).
void sincos(double x, double& s, double& c);

}  // namespace boidloop::pmath
