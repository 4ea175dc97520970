// The grid convergence index by the three-grid procedure of Celik, Ghia, Roache, Freitas,
// Coleman and Raad, "Procedure for Estimation and Reporting of Uncertainty Due to Discretization
// in CFD Applications", J. Fluids Eng. 130 (2008) 078001 (rre --gci). Grid 1 is the
// finest. Refinement ratios need not be equal. Every step is guarded: an undefined quantity is
// NA, never nan, and bad data never make it throw or loop.
#pragma once

#include <cmath>
#include <optional>
#include <string>

#include "richardson.hpp"

namespace rre {

template <class Real>
struct GciReport {
    Real h1 = 0, h2 = 0, h3 = 0, phi1 = 0, phi2 = 0, phi3 = 0, r21 = 0, r32 = 0;
    Real eps21 = 0, eps32 = 0;  // phi2 - phi1, phi3 - phi2
    // monotone (0 < R < R_0), oscillatory (R < 0), divergent (R >= R_0; R_0 = ln r21 / ln r32, 1 with equal ratios), zero-difference
    std::string convergence;
    std::optional<Real> ratio_R;  // R = eps21 / eps32
    std::optional<Real> p;        // apparent order
    int iterations = 0;
    std::optional<Real> phi_ext21, phi_ext32, e_a21, e_ext21, gci_fine21, gci_fine32, gci_fine21_absolute,
        asymptotic_ratio, u_num;
    std::string note;  // why p is NA, if it is
};

// u_num = GCI / 1.15: the GCI (F_s = 1.25) read as a 95% expanded uncertainty with coverage
// factor 1.15, the ASME V&V 20-2009 convention as we understand it (not checked against the text).
template <class Real>
Real gci_coverage_factor() {
    return Real(115) / 100;
}

namespace detail {

// q(p) = ln((r21^p - s)/(r32^p - s)) (Celik, step 3), NA outside its domain.
template <class Real>
std::optional<Real> celik_q(const Real& p, const Real& r21, const Real& r32, const Real& s) {
    using std::log;
    using std::pow;
    const Real a = Real(pow(r21, p)) - s;
    const Real b = Real(pow(r32, p)) - s;
    if (!(a > 0) || !(b > 0)) return std::nullopt;
    return finite_or_na(Real(log(a) - log(b)));
}

}  // namespace detail

// h1 < h2 < h3 (grid 1 finest) and the solutions on them.
template <class Real>
GciReport<Real> celik_gci(const Real& h1, const Real& h2, const Real& h3, const Real& phi1, const Real& phi2,
                          const Real& phi3) {
    using std::abs;
    using std::log;
    using std::max;
    using std::pow;
    GciReport<Real> r;
    r.h1 = h1;
    r.h2 = h2;
    r.h3 = h3;
    r.phi1 = phi1;
    r.phi2 = phi2;
    r.phi3 = phi3;
    r.r21 = h2 / h1;
    r.r32 = h3 / h2;
    r.eps21 = phi2 - phi1;
    r.eps32 = phi3 - phi2;
    if (r.eps21 == 0 || r.eps32 == 0) {  // a zero difference is never trusted
        r.convergence = "zero-difference";
        r.note = "a difference between grids is zero: no order can be estimated";
        return r;
    }
    r.ratio_R = finite_or_na(Real(r.eps21 / r.eps32));
    // The sign of eps32/eps21 from the signs, not from a quotient that could underflow.
    const bool same = (r.eps21 > 0) == (r.eps32 > 0);
    const Real s = same ? Real(1) : Real(-1);
    const Real log_ratio = log(abs(r.eps32)) - log(abs(r.eps21));  // ln|eps32/eps21|, overflow-free
    // Converging differences of a term h^p, p > 0, have eps32/eps21 = r21^p (r32^p - 1)/(r21^p - 1),
    // which falls to ln r32 / ln r21 as p -> 0: each difference weighed by the step it spans
    // (eps/(r^p - 1), not eps itself). They are divergent when |eps32/eps21| does not exceed that
    // limit; with equal ratios the limit is 1 and the test is Celik's |eps21| < |eps32|.
    const Real log_threshold = r.r21 == r.r32 ? Real(0) : Real(log(Real(log(r.r32) / log(r.r21))));
    if (!same)
        r.convergence = "oscillatory";
    else if (log_ratio > log_threshold)
        r.convergence = "monotone";
    else {
        // Celik's |.| would turn a growing error into a positive order: refuse instead.
        r.convergence = "divergent";
        r.note = "the differences grow under refinement: no order, no GCI";
        return r;
    }
    // p = |ln|eps32/eps21| + q(p)| / ln r21 (Celik, step 3), by fixed-point iteration; with equal
    // ratios q = 0 and the first step is exact. Relaxed by 1/2 after 100 plain steps.
    const Real ln_r21 = log(r.r21);
    Real p = abs(log_ratio) / ln_r21;
    const Real tolerance = 64 * std::numeric_limits<Real>::epsilon();
    bool converged = false;
    for (int k = 1; k <= 2000 && !converged; ++k) {
        const std::optional<Real> q = detail::celik_q(p, r.r21, r.r32, s);
        if (!q) {
            r.note = "the iteration for p left the domain of q(p) (r^p - s <= 0)";
            return r;
        }
        const Real next = abs(log_ratio + *q) / ln_r21;
        const Real updated = k <= 100 ? next : (p + next) / 2;
        r.iterations = k;
        converged = abs(updated - p) <= tolerance * max(Real(1), abs(updated));
        p = updated;
        if (!finite_or_na(p)) {
            r.note = "the iteration for p overflowed";
            return r;
        }
    }
    if (!converged) {
        r.note = "the iteration for p did not converge in 2000 steps";
        return r;
    }
    if (!(p > 0)) {
        r.note = "p is zero: the solutions do not change with the grid";
        return r;
    }
    r.p = p;
    const Real r21p = pow(r.r21, p);
    const Real r32p = pow(r.r32, p);
    r.phi_ext21 = finite_or_na(Real((r21p * phi1 - phi2) / (r21p - 1)));  // step 4
    r.phi_ext32 = finite_or_na(Real((r32p * phi2 - phi3) / (r32p - 1)));
    r.gci_fine21_absolute = finite_or_na(Real(Real(5) / 4 * abs(r.eps21) / (r21p - 1)));
    if (r.gci_fine21_absolute) r.u_num = *r.gci_fine21_absolute / gci_coverage_factor<Real>();
    if (phi1 != 0) {
        r.e_a21 = finite_or_na(Real(abs(r.eps21 / phi1)));  // step 5
        if (r.e_a21) r.gci_fine21 = finite_or_na(Real(Real(5) / 4 * *r.e_a21 / (r21p - 1)));  // step 5, F_s = 1.25
    }
    if (r.phi_ext21 && *r.phi_ext21 != 0) r.e_ext21 = finite_or_na(Real(abs((*r.phi_ext21 - phi1) / *r.phi_ext21)));
    if (phi2 != 0) {
        const Real e_a32 = abs(r.eps32 / phi2);
        r.gci_fine32 = finite_or_na(Real(Real(5) / 4 * e_a32 / (r32p - 1)));
    }
    // Roache's asymptotic-range check: GCI_32 = r21^p GCI_21 in the asymptotic range, so
    // GCI_32 / (r21^p GCI_21) is close to 1.
    if (r.gci_fine21 && r.gci_fine32 && *r.gci_fine21 > 0)
        r.asymptotic_ratio = finite_or_na(Real(*r.gci_fine32 / (r21p * *r.gci_fine21)));
    return r;
}

}  // namespace rre
