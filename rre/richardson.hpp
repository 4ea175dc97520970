// Repeated Richardson extrapolation (RRE) of a sequence of discretization levels: the triangle
// (triangle.hpp), the noise model (noise.hpp) and the diagnosis of every cell (here). Templated on
// the floating type; throws, never exits.
#pragma once

#include <cmath>
#include <stdexcept>
#include <vector>

#include "noise.hpp"
#include "triangle.hpp"

namespace rre {

namespace detail {

// With exact values: the differences can be asymptotic while the values converge to a wrong
// limit (an error that does not depend on h: a fixed time step, a kernel that discretizes another
// equation). Only the effective order sees that. It departs when |p_E - p_m| exceeds the order
// tolerance plus what noise can do to p_E: with noise n in each error (the noise level of the
// differences there), p_E = log(|E[g-1]| / |E[g]|) / log(h[g-1]/h[g]) moves by up to
// (n[g-1] / |E[g-1]| + n[g] / |E[g]|) / log(h[g-1]/h[g]). Both errors must be above their noise
// level: below it, p_E measures noise.
template <class Real>
bool effective_order_departs(const Triangle<Real>& t, const Settings<Real>& settings, int g, int m, const Real& p_m) {
    using std::abs;
    using std::log;
    const Cell<Real>& cell = t.cells[g][m];
    const Cell<Real>& c1 = t.cells[g - 1][m];
    if (!cell.p_E || !cell.abs_error || !c1.abs_error) return false;
    const Real fine_noise = difference_noise(t, settings, g, m);
    const Real coarse_noise = difference_noise(t, settings, g - 1, m);
    if (!(*cell.abs_error > fine_noise && *c1.abs_error > coarse_noise)) return false;
    const Real noise_slack = (coarse_noise / *c1.abs_error + fine_noise / *cell.abs_error) / log(t.spacing.ratio(g));
    return abs(*cell.p_E - p_m) > settings.order_tolerance + noise_slack;
}

// The order cell (g, m) is judged against: p_m = p0 + m dp with known orders; with apparent
// orders the order the data showed one level coarser, p_U[g-1][m] (NA for the first p_U of a
// column: an order seen once is judged by its successor).
template <class Real>
std::optional<Real> reference_order(const Triangle<Real>& t, const Settings<Real>& settings, int g, int m) {
    if (t.orders == Orders::known) return settings.order(m);
    if (!cell_exists(t, g - 1, m)) return std::nullopt;
    return t.cells[g - 1][m].p_U;
}

// The diagnosis of cell (g, m), with D1 = V[g-1][m] - V[g-2][m] and D2 = V[g][m] - V[g-1][m], the
// first that applies (docs/levels-format.md, "Diagnosis"):
//   roundoff        D1 or D2 is at the noise level (noise.hpp), every zero difference included;
//   oscillating     D1 and D2 differ in sign;
//   divergent       D2 does not shrink against D1, each weighed by the step it spans: an
//                   apparent order <= 0 (differences_grow; |D2| >= |D1| with a constant ratio);
//   non-asymptotic  |p_U - p_ref| > tolerance, or p_U is NA; with exact values also when p_E
//                   departs from p_ref (effective_order_departs). p_ref is reference_order: p_m
//                   with known orders, the coarser cell's p_U with apparent orders (none for the
//                   first p_U of a column, which is then ok);
//   ok              otherwise.
// `undefined` (NA) with a single difference above the noise, or none. A value that is NA (apparent
// orders) repeats the diagnosis of the cell whose order was refused.
template <class Real>
void diagnose(Triangle<Real>& t, const Settings<Real>& settings) {
    using std::abs;
    const int G = static_cast<int>(t.cells.size());
    for (int g = 0; g < G; ++g) {
        for (int m = 0; m < static_cast<int>(t.cells[g].size()); ++m) {
            Cell<Real>& cell = t.cells[g][m];
            if (!cell.value) {
                if (m > 0) cell.diagnosis = t.cells[g][m - 1].diagnosis;
                continue;
            }
            if (!cell_exists(t, g - 1, m) || !t.cells[g - 1][m].value) continue;
            const Cell<Real>& c1 = t.cells[g - 1][m];
            const Real d2 = *cell.value - *c1.value;
            const bool d2_noise = abs(d2) <= difference_noise(t, settings, g, m);
            if (!cell_exists(t, g - 2, m) || !t.cells[g - 2][m].value) {
                if (d2_noise) cell.diagnosis = Diagnosis::roundoff;
                continue;
            }
            const Cell<Real>& c2 = t.cells[g - 2][m];
            const Real d1 = *c1.value - *c2.value;
            const bool d1_noise = abs(d1) <= difference_noise(t, settings, g - 1, m);
            const std::optional<Real> p_ref = reference_order(t, settings, g, m);
            if (d1_noise || d2_noise)
                cell.diagnosis = Diagnosis::roundoff;
            else if (!same_sign(d1, d2))
                cell.diagnosis = Diagnosis::oscillating;
            else if (differences_grow(t, m, g, d1, d2))
                cell.diagnosis = Diagnosis::divergent;
            else if (!cell.p_U || (p_ref && abs(*cell.p_U - *p_ref) > settings.order_tolerance))
                cell.diagnosis = Diagnosis::non_asymptotic;
            else if (p_ref && effective_order_departs(t, settings, g, m, *p_ref))
                cell.diagnosis = Diagnosis::non_asymptotic;
            else
                cell.diagnosis = Diagnosis::ok;
        }
    }
}

}  // namespace detail

// Extrapolates `values` (one per level, coarse to fine) on the levels `spacing` describes and
// diagnoses every cell. `exact` is empty or one exact value per level. The noise level is
// estimated on the known-order triangle of all columns (orders p_m from p0, dp), whatever
// settings.orders and settings.max_m say: it belongs to the data.
// std::invalid_argument on misuse (the program checks its input before it gets here).
template <class Real>
Triangle<Real> extrapolate(const std::vector<Real>& values, const Spacing<Real>& spacing, const Settings<Real>& settings,
                           const std::vector<Real>& exact = {}) {
    const int G = static_cast<int>(values.size());
    if (G == 0) throw std::invalid_argument("rre::extrapolate: no levels");
    if (!exact.empty() && exact.size() != values.size())
        throw std::invalid_argument("rre::extrapolate: exact values do not match the levels");
    if (G > 1 && spacing.constant && !(spacing.q > 1)) throw std::invalid_argument("rre::extrapolate: q must exceed 1");
    if (!spacing.constant && static_cast<int>(spacing.h.size()) != G)
        throw std::invalid_argument("rre::extrapolate: a varying spacing needs one h per level");
    if (!(settings.p0 > 0) || settings.dp < 0)
        throw std::invalid_argument("rre::extrapolate: orders need p0 > 0 and dp >= 0");

    Triangle<Real> t = detail::compute_values(values, spacing, settings, exact);
    const detail::Coefficients<Real> w = detail::coefficients(t);
    detail::set_spreads(t, w);
    if (settings.orders == Orders::known && settings.max_m < 0) {
        t.noise_level = estimate_noise_level(t, w, settings);
    } else {
        Settings<Real> probe = settings;
        probe.orders = Orders::known;
        probe.max_m = -1;
        Triangle<Real> known = detail::compute_values(values, spacing, probe, {}, true);
        const detail::Coefficients<Real> known_w = detail::coefficients(known);
        detail::set_spreads(known, known_w);
        t.noise_level = estimate_noise_level(known, known_w, probe);
    }
    detail::diagnose(t, settings);
    return t;
}

// The same with a constant refinement ratio q (unused with one level).
template <class Real>
Triangle<Real> extrapolate(const std::vector<Real>& values, const Real& q, const Settings<Real>& settings,
                           const std::vector<Real>& exact = {}) {
    Spacing<Real> spacing;
    spacing.constant = true;
    spacing.q = values.size() > 1 ? q : Real(0);
    if (values.size() > 1 && !(q > 1)) throw std::invalid_argument("rre::extrapolate: q must exceed 1");
    return extrapolate(values, spacing, settings, exact);
}

}  // namespace rre
