// Tests of the cross-check's own double-precision discretization against the closed forms of
// the discrete systems (independent of both the solver and GSL's solves):
//   - the Brookshaw sum with either kernel is the 3-point stencil (1, -2, 1)/h^2
//     (docs/paper-notes.md);
//   - case II: sin(pi x_i) is an eigenvector of the stencil with eigenvalue
//     -4 sin^2(pi h/2)/h^2, so psi_i = (pi h / (2 sin(pi h/2)))^2 sin(pi x_i);
//   - case I: the stencil maps e^{x_i} to (4 sinh^2(h/2)/h^2) e^{x_i} and annihilates linear
//     functions, so psi_i = k e^{x_i} + (1 - k)(1 + (e - 1) x_i) with k = (h/2)^2 / sinh^2(h/2);
//   - case III: Crank-Nicolson multiplies the sin mode by g = (1 - dt mu/2)/(1 + dt mu/2) per
//     step, mu = 4 sin^2(pi h/2)/h^2, so psi_i = g^{N_p} sin(pi x_i) at t = 1.
// The closed forms are evaluated in long double with the C library, not with GSL.
#include <catch2/catch.hpp>

#include <cmath>
#include <limits>

#include "sph_double.hpp"

using crosscheck::Case;
using crosscheck::Kernel;

namespace {
const long double pi = 3.141592653589793238462643383279502884L;

long double closed_form(Case c, int np, int i) {
    const long double h = 1.0L / np, x = i * h;
    if (c == Case::I) {
        const long double s = std::sinh(h / 2);
        const long double k = (h / 2) * (h / 2) / (s * s);  // e^x / (4 sinh^2(h/2)/h^2)
        const long double e = std::exp(1.0L);
        // psi = k e^x + a + b x with psi(0) = 1, psi(1) = e: a = 1 - k, b = (e - 1)(1 - k)
        return k * std::exp(x) + (1 - k) + (e - 1) * (1 - k) * x;
    }
    const long double s = std::sin(pi * h / 2);
    if (c == Case::II) return (pi * h / 2) * (pi * h / 2) / (s * s) * std::sin(pi * x);
    const long double mu = 4 * s * s / (h * h), dt = h;
    const long double g = (1 - dt * mu / 2) / (1 + dt * mu / 2);
    return std::pow(g, static_cast<long double>(np)) * std::sin(pi * x);
}
}  // namespace

TEST_CASE("crosscheck: both kernels' Brookshaw sums are the 3-point stencil", "[crosscheck]") {
    for (Kernel k : {Kernel::cubic, Kernel::quartic}) {
        for (int np : {8, 64, 1024}) {
            const auto a = crosscheck::brookshaw_matrix(k, np);
            const double h2 = 1.0 / (static_cast<double>(np) * np);
            for (int i = 1; i < np; ++i) {
                CHECK(a.below[i] * h2 == 1.0);  // exact: the kernel weights are dyadic here
                CHECK(a.above[i] * h2 == 1.0);
                CHECK(a.diag[i] * h2 == -2.0);
            }
        }
    }
}

TEST_CASE("crosscheck: the kernels' derivatives at r = h and 2h are -1/(2h^2) and 0", "[crosscheck]") {
    // dW/dr = -1/(2h^2) at r = h and 0 at r = 2h, for both splines (Eq. 20, 22).
    for (Kernel k : {Kernel::cubic, Kernel::quartic}) {
        CHECK(crosscheck::kernel_derivative(k, 0.25, 0.25) == -0.5 / (0.25 * 0.25));
        CHECK(crosscheck::kernel_derivative(k, 0.5, 0.25) == 0.0);
        CHECK(crosscheck::kernel_derivative(k, 0.75, 0.25) == 0.0);
    }
}

TEST_CASE("crosscheck: the double solves match the closed forms of the discrete systems", "[crosscheck]") {
    // Tolerances. Refined solves: a few ulp. Plain solves (one GSL elimination per system): the
    // forward-error bound of a backward-stable solve, cond(A) eps with cond(A) = 4 N_p^2 / pi^2 for
    // the steady stencil, and 2 N_p eps (cond of I - dt/2 A is about 2 N_p + 1) for case III.
    // Case III is measured against max |psi(x, 0)| = 1 (see crosscheck.cpp for why).
    const double eps = std::numeric_limits<double>::epsilon();
    for (Case c : {Case::I, Case::II, Case::III}) {
        for (int np : {8, 32, 256, 4096}) {
            for (bool refine : {false, true}) {
                const auto psi = crosscheck::solve_field(c, Kernel::cubic, np, refine);
                long double worst = 0, scale = c == Case::III ? 1 : 0;
                for (int i = 0; i <= np; ++i) {
                    const long double exact = closed_form(c, np, i);
                    worst = std::max(worst, std::fabs(psi[i] - exact));
                    if (c != Case::III) scale = std::max(scale, std::fabs(exact));
                }
                const double n = np;
                const double tolerance = refine ? 1e-15 : c == Case::III ? 2 * n * eps : 4 * n * n / (M_PI * M_PI) * eps;
                INFO("case " << sph::heat_case_name(c) << " N_p = " << np << " refine " << refine << " relative "
                              << double(worst / scale) << " tolerance " << tolerance);
                CHECK(worst / scale < tolerance);
            }
        }
    }
}

TEST_CASE("crosscheck: the GSL analytical values are the paper's closed forms", "[crosscheck]") {
    // Sec. 2.1: Psi_mean = e - 1, 2/pi, (2/pi) e^{-pi^2}; Psi(1/2) = e^{1/2}, 1, e^{-pi^2}.
    const long double e = std::exp(1.0L);
    CHECK(std::fabs(crosscheck::exact_mean(Case::I) - (e - 1)) < 1e-15L);
    CHECK(std::fabs(crosscheck::exact_mean(Case::II) - 2 / pi) < 1e-15L);
    CHECK(std::fabs(crosscheck::exact_mean(Case::III) - 2 / pi * std::exp(-pi * pi)) < 1e-19L);
    CHECK(std::fabs(crosscheck::exact_mid(Case::I) - std::exp(0.5L)) < 1e-15L);
    CHECK(crosscheck::exact_mid(Case::II) == 1.0);
    CHECK(std::fabs(crosscheck::exact_mid(Case::III) - std::exp(-pi * pi)) < 1e-19L);
}

TEST_CASE("crosscheck: gsl_interp_eval_integ on a linear interpolant is the composite trapezoid rule", "[crosscheck]") {
    // Values chosen so that every partial sum is exact in binary: the rule must be exact too.
    const std::vector<double> x = {0, 0.25, 0.5, 0.75, 1}, y = {1, 2, 4, 2, 1};
    // h/2 (y0 + 2 y1 + 2 y2 + 2 y3 + y4) = 0.125 * (1 + 4 + 8 + 4 + 1) = 2.25
    CHECK(crosscheck::trapezoid_gsl(x, y) == 2.25);
}
