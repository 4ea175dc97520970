// The exact-arithmetic reference: the discrete solution of the paper's SPH system for cases I, II
// and III in closed form, evaluated in 420-bit MPFR and written with 100 significant digits as a
// levels file (docs/levels-format.md). It is derived from the formulas alone, independently of
// the solver: nothing here assembles or solves a system.
//
// With h = dx both kernels' Brookshaw sums reduce to the 3-point stencil
// (psi_{i-1} - 2 psi_i + psi_{i+1}) / h^2 (both have dW/dr = -1/(2h^2) at r = h and 0 at r = 2h),
// whose action on exponentials and sines is known exactly; reference/README.md derives each formula.
#pragma once

#include <string>

#include "big_float.hpp"
#include "solver/names.hpp"

namespace reference {

// The paper's cases, named as everywhere (solver/names.hpp).
using sph::HeatCase;

// "I", "II", "III" -> the case; throws levels::UsageError for anything else.
HeatCase parse_case(const std::string& text);

struct DiscreteLevel {
    long Np = 0;          // intervals; h = 1/Np, Np + 1 particles
    BigFloat h;
    BigFloat psi_mid;     // the discrete solution at x = 1/2 (case III: at t = 1)
    BigFloat psi_mean;    // the composite trapezoid rule over the particle values
    BigFloat exact_mid;   // the analytical Psi(1/2)
    BigFloat exact_mean;  // the analytical mean
};

// One level, Np even (x = 1/2 is a particle) and >= 2.
DiscreteLevel discrete_level(HeatCase which, long Np);

// Levels N_p = 2^first ... 2^last as the text of a levels file, columns
// Np h psi_mid psi_mean exact_mid exact_mean. Throws levels::UsageError for levels outside
// 1 <= first <= last <= 20.
std::string levels_text(HeatCase which, int first, int last);

// "reference --case I --levels 3:16": the provenance of levels_text.
std::string canonical_command(HeatCase which, int first, int last);

}  // namespace reference
