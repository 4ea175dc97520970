#include "discrete_solutions.hpp"

#include <string>

#include "errors.hpp"
#include "levels_file.hpp"

namespace reference {

HeatCase parse_case(const std::string& text) {
    if (const auto which = sph::parse_heat_case(text)) return *which;
    throw levels::UsageError("--case '" + text + "': expected I, II or III");
}

DiscreteLevel discrete_level(HeatCase which, long Np) {
    if (Np < 2 || Np % 2 != 0) throw levels::UsageError("Np = " + std::to_string(Np) + " must be even and >= 2");
    DiscreteLevel level;
    level.Np = Np;
    const BigFloat one(1), two(2), four(4);
    const BigFloat h = one / BigFloat(Np);
    const BigFloat half = one / two;
    const BigFloat pi = BigFloat::pi();
    level.h = h;
    switch (which) {
        case HeatCase::I: {
            // psi'' = e^x, psi(0) = 1, psi(1) = e. The stencil maps e^x to (4 sinh^2(h/2)/h^2) e^x
            // and annihilates linear functions: psi_i = C e^{x_i} + (1 - C)(1 + (e - 1) x_i) with
            // C = h^2 / (4 sinh^2(h/2)). The trapezoid rule of e^x with step h is
            // (e - 1)(h/2) coth(h/2) and integrates the linear part exactly, (1 + e)/2.
            const BigFloat e = exp(one);
            const BigFloat s = sinh(h / two);
            const BigFloat C = h * h / (four * s * s);
            level.psi_mid = C * exp(half) + (one - C) * (one + e) / two;
            level.psi_mean = C * (e - one) * (h / two) * cosh(h / two) / s + (one - C) * (one + e) / two;
            level.exact_mid = exp(half);
            level.exact_mean = e - one;
            break;
        }
        case HeatCase::II: {
            // psi'' = -pi^2 sin(pi x), zero walls. The stencil maps sin(pi x) to
            // -(4 sin^2(pi h/2)/h^2) sin(pi x): psi_i = C sin(pi x_i), C = (pi h/2)^2 / sin^2(pi h/2).
            // sum_{i=1}^{Np-1} sin(pi i h) = cot(pi h/2), so the trapezoid rule is C h cot(pi h/2).
            const BigFloat a = pi * h / two;
            const BigFloat s = sin(a);
            const BigFloat C = a * a / (s * s);
            level.psi_mid = C;
            level.psi_mean = C * h * cos(a) / s;
            level.exact_mid = one;
            level.exact_mean = two / pi;
            break;
        }
        case HeatCase::III: {
            // psi_t = psi_xx, psi(x, 0) = sin(pi x), Crank-Nicolson (Eq. 17) with dt = h, Np steps
            // to t = 1. sin(pi x_i) is an eigenvector of the stencil with eigenvalue
            // -mu, mu = 4 sin^2(pi h/2)/h^2, so each step multiplies it by
            // g = (1 - mu dt/2)/(1 + mu dt/2): psi_i = g^Np sin(pi x_i), and the trapezoid rule is
            // g^Np h cot(pi h/2) as in case II.
            const BigFloat a = pi * h / two;
            const BigFloat s = sin(a);
            const BigFloat mu = four * s * s / (h * h);
            const BigFloat g = (one - mu * h / two) / (one + mu * h / two);
            const BigFloat amplitude = pow(g, static_cast<unsigned long>(Np));
            level.psi_mid = amplitude;
            level.psi_mean = amplitude * h * cos(a) / s;
            level.exact_mid = exp(-(pi * pi));
            level.exact_mean = two / pi * exp(-(pi * pi));
            break;
        }
    }
    return level;
}

std::string canonical_command(HeatCase which, int first, int last) {
    return std::string("reference --case ") + sph::heat_case_name(which) + " --levels " + std::to_string(first) + ":" +
           std::to_string(last);
}

std::string levels_text(HeatCase which, int first, int last) {
    if (first < 1 || last > 20 || first > last)
        throw levels::UsageError("--levels " + std::to_string(first) + ":" + std::to_string(last) +
                                 ": need 1 <= A <= B <= 20 (N_p = 2^A ... 2^B)");
    levels::LevelsWriter writer(canonical_command(which, first, last) + "; type mpfr" +
                                    std::to_string(working_bits) + "; digits " + std::to_string(written_digits),
                                {"Np", "h", "psi_mid", "psi_mean", "exact_mid", "exact_mean"});
    writer.comment(std::string("Exact discrete solution of the SPH system of case ") + sph::heat_case_name(which) +
                   " (3-point stencil, h = dx = 1/Np) in closed form, " + std::to_string(working_bits) +
                   "-bit MPFR, " + std::to_string(written_digits) + " significant digits (reference/README.md)");
    for (int g = first; g <= last; ++g) {
        const DiscreteLevel level = discrete_level(which, 1L << g);
        writer.row({std::to_string(level.Np), level.h.text(), level.psi_mid.text(), level.psi_mean.text(),
                    level.exact_mid.text(), level.exact_mean.text()});
    }
    return writer.text();
}

}  // namespace reference
