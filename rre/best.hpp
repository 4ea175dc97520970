// The best estimate of a diagnosed RRE triangle without the exact solution (rre --best), or an
// abstention when no cell can be trusted (docs/levels-format.md, "--best").
//
// Candidates (docs/levels-format.md "--best"), each with U = F_s eps + n, eps = |D2| / (r(p_ref) - 1),
// D2 = V[g][m] - V[g-1][m], r(p) the ratio of a term h^p at levels g-1 and g after the m steps
// (q^p with a constant ratio), p_ref the order the cell is judged against (p_m with known orders,
// the coarser cell's p_U with apparent ones) and n the noise level of the value (noise.hpp):
//  - an ok cell whose coarser neighbour is ok (F_s = 1.25 max(1, (r(p_ref)-1)/(r(p_U)-1)):
//    Roache's factor for a confirmed order, widened as p_U falls below p_ref) or has a single
//    difference (the same with 3, Roache's factor for an order seen once);
//  - a pre-asymptotic cell: non-asymptotic with p_ref/2 <= p_U <= 2 p_ref (within the order
//    tolerance), whose departure |p_U - p_ref| is seen not to grow under refinement (the coarser
//    neighbour is non-asymptotic and departs at least as far; a coarser cell with a single
//    difference shows no trend, and after an ok one a departure is a late term), and whose
//    column extends an ok one (cells (g, m-1) and (g-1, m-1), whose step made V[g][m], both ok:
//    no two unconfirmed columns in a row). F_s = FS(P) max(1, (r(p_ref)-1)/(r(p_U)-1)): Xing and Stern's
//    factor of safety (pre_asymptotic_safety), which grows with the departure of P = p_U/p_ref
//    from 1, on the larger of the Richardson estimates with p_U and with p_ref (Xing and Stern
//    apply it to the one with p_U; an order above the nominal one is not trusted to shrink U).
// A candidate is dropped when a finer value of its column lies further than U (plus that value's
// noise) from it (contradicted_by_finer_levels: the guard against terms that appear late). The
// smallest U wins (ties: the coarser level, then the lower m). Without one: a constant sequence
// (every input difference at the noise level) gives the finest value with U from the noise; two
// or three levels give the two-level estimate of the finest pair, F_s = 3 (labelled: the weaker
// kind); otherwise the estimate abstains, value and uncertainty NA, with a reason.
#pragma once

#include <map>
#include <optional>
#include <string>

#include "richardson.hpp"

namespace rre {

template <class Real>
struct BestEstimate {
    int g = -1, m = -1;  // the chosen cell; -1 when it abstains
    std::optional<Real> value, uncertainty, safety_factor, p_m, p_U, error_estimate, noise;
    bool abstained = true;
    std::string reason;  // why it abstains ("" otherwise)
    // The kind of estimate: "" for one from three differences or more (the cell's diagnosis says
    // the rest), "two-level" for the weaker estimate from the two finest levels alone, "constant"
    // for a sequence whose every difference is noise.
    std::string kind;
};

// Roache's factors of safety (Roache 1998, the GCI): 1.25 for an order confirmed by the data, 3
// otherwise.
template <class Real>
Real confirmed_order_safety() {
    return Real(5) / 4;
}
template <class Real>
Real unconfirmed_order_safety() {
    return Real(3);
}

// The factor of safety of Xing and Stern (2010) for a pre-asymptotic cell, applied to the
// Richardson estimate with the observed order, |D2| / (r(p_U) - 1), as a function of
// P = p_U / p_ref: 2.45 - 0.85 P for 0 < P <= 1 and 16.4 P - 14.8 for P > 1 (1.6 at P = 1). It
// grows with the departure on either side, fastest above (an observed order above the nominal
// one makes the Richardson estimate small).
template <class Real>
Real pre_asymptotic_safety(const Real& P) {
    if (P <= 1) return Real(Real(245) / 100 - Real(85) / 100 * P);
    return Real(Real(164) / 10 * P - Real(148) / 10);
}

// A departure is gross, and the cell abstains, when p_U falls outside
// [p_ref / gross_departure, p_ref gross_departure] by more than the order tolerance: Xing and
// Stern fitted their factor on 0 < P < 2. The tolerance keeps P = 1/2 exactly (an odd term left
// where an even one was removed: h^3 against p_m = 6) off the edge.
template <class Real>
Real gross_departure() {
    return Real(2);
}

// What the label of a weaker estimate means, for the output's note.
inline std::string best_kind_note(const std::string& kind) {
    if (kind == "two-level")
        return "the weaker kind: from the two finest levels alone, order not confirmed, F_s = 3";
    if (kind == "constant") return "every difference between levels is noise: the finest value, U from the noise";
    return "";
}

namespace detail {

// The Richardson estimate of a candidate (g, m) against the order p_ref; NA uncertainty when a
// ratio is undefined. `pre_asymptotic`: the Xing-Stern factor instead of F_0.
template <class Real>
BestEstimate<Real> candidate_estimate(const Triangle<Real>& t, const Settings<Real>& settings, int g, int m,
                                      const Real& p_ref, const Real& base_safety, bool pre_asymptotic) {
    using std::abs;
    using std::max;
    const Cell<Real>& cell = t.cells[g][m];
    const Cell<Real>& coarse = t.cells[g - 1][m];
    BestEstimate<Real> e;
    e.g = g;
    e.m = m;
    e.value = cell.value;
    e.p_U = cell.p_U;
    e.p_m = p_ref;
    const std::optional<Real> r_m = value_ratio(t, m, g, p_ref);
    // The order the factor of safety sees: p_U, or a lower one that a finer ok or non-asymptotic
    // cell of the column shows (an order that falls after the cell: a term appearing late).
    std::optional<Real> p_low = cell.p_U;
    for (int finer = g + 1; p_low && finer < static_cast<int>(t.cells.size()); ++finer) {
        if (!cell_exists(t, finer, m)) continue;
        const Cell<Real>& f = t.cells[finer][m];
        if ((f.diagnosis == Diagnosis::ok || f.diagnosis == Diagnosis::non_asymptotic) && f.p_U && *f.p_U > 0 &&
            *f.p_U < *p_low)
            p_low = f.p_U;
    }
    const std::optional<Real> r_u = p_low ? value_ratio(t, m, g, *p_low) : std::nullopt;
    if (!r_m || !r_u || !(*r_m > 1) || !(*r_u > 1)) return e;
    e.error_estimate = finite_or_na(Real(abs(*cell.value - *coarse.value) / (*r_m - 1)));
    if (pre_asymptotic)
        e.safety_factor = pre_asymptotic_safety(Real(*cell.p_U / p_ref)) * max(Real(1), Real((*r_m - 1) / (*r_u - 1)));
    else
        e.safety_factor = base_safety * max(Real(1), Real((*r_m - 1) / (*r_u - 1)));
    e.noise = value_noise(t, settings, g, m);
    if (e.error_estimate) e.uncertainty = finite_or_na(Real(*e.safety_factor * *e.error_estimate + *e.noise));
    e.abstained = !e.uncertainty;
    return e;
}

// The guard against late terms, from the finer levels of the candidate's column: where the limit
// lies within U of V[g][m] and the column converges monotonically, every finer value V[f][m] lies
// between V[g][m] and the limit. So the candidate is contradicted when
//  - a finer value lies further than U (plus its own noise) from V[g][m], or
//  - an independent estimate of its error exceeds U: the gap |V[f][m] - V[g][m]| plus Richardson's
//    estimate of the error left at level f with the order seen there, |D[f][m]| / (r(p_U[f]) - 1),
//    for every finer cell whose differences are above the noise and of one sign (ok or
//    non-asymptotic). A term that appears late lowers p_U at the finest levels, and with it
//    raises the error they leave.
template <class Real>
bool contradicted_by_finer_levels(const Triangle<Real>& t, const Settings<Real>& settings, const BestEstimate<Real>& e) {
    using std::abs;
    for (int finer = e.g + 1; finer < static_cast<int>(t.cells.size()); ++finer) {
        if (!cell_exists(t, finer, e.m) || !t.cells[finer][e.m].value) continue;
        const Cell<Real>& cell = t.cells[finer][e.m];
        const Real gap = abs(*cell.value - *e.value);
        if (gap > *e.uncertainty + value_noise(t, settings, finer, e.m)) return true;
        if (cell.diagnosis != Diagnosis::ok && cell.diagnosis != Diagnosis::non_asymptotic) continue;
        if (!cell.p_U || !(*cell.p_U > 0) || !t.cells[finer - 1][e.m].value) continue;
        const std::optional<Real> r = value_ratio(t, e.m, finer, *cell.p_U);
        if (!r || !(*r > 1)) continue;
        const Real left = abs(*cell.value - *t.cells[finer - 1][e.m].value) / (*r - 1);
        if (gap + left > *e.uncertainty) return true;
    }
    return false;
}

// p_U departs from p_ref moderately: within the gross limits (gross_departure).
template <class Real>
bool moderate_departure(const Real& p_U, const Real& p_ref, const Real& tolerance) {
    return p_U >= p_ref / gross_departure<Real>() - tolerance && p_U <= p_ref * gross_departure<Real>() + tolerance;
}

}  // namespace detail

template <class Real>
BestEstimate<Real> best_estimate(const Triangle<Real>& t, const Settings<Real>& settings) {
    using std::abs;
    BestEstimate<Real> best;
    std::map<std::string, int> seen;  // diagnoses of the cells with two differences, for the reason
    int contradicted = 0;
    for (int g = 1; g < static_cast<int>(t.cells.size()); ++g) {
        for (int m = 0; m < static_cast<int>(t.cells[g].size()); ++m) {
            const Cell<Real>& cell = t.cells[g][m];
            if (cell.diagnosis != Diagnosis::undefined) ++seen[diagnosis_name(cell.diagnosis)];
            if (!detail::cell_exists(t, g - 1, m) || !cell.value || !cell.p_U) continue;
            const std::optional<Real> p_ref = detail::reference_order(t, settings, g, m);
            if (!p_ref || !(*p_ref > 0)) continue;
            const Cell<Real>& coarse = t.cells[g - 1][m];
            const Diagnosis neighbour = coarse.diagnosis;
            const bool single = neighbour == Diagnosis::undefined && coarse.value;
            Real safety = unconfirmed_order_safety<Real>();
            bool pre_asymptotic = false;
            if (cell.diagnosis == Diagnosis::ok) {
                if (neighbour == Diagnosis::ok)
                    safety = confirmed_order_safety<Real>();
                else if (!single)
                    continue;
            } else if (cell.diagnosis == Diagnosis::non_asymptotic) {
                // Pre-asymptotic: a moderate departure seen to shrink under refinement (the coarser
                // cell departs at least as far). A departure seen once (a coarser cell with a
                // single difference) shows no trend; one that follows an ok cell is a term
                // appearing late, not a cell entering the asymptotic range.
                if (!detail::moderate_departure(*cell.p_U, *p_ref, settings.order_tolerance)) continue;
                const Real departure = abs(*cell.p_U - *p_ref);
                if (neighbour != Diagnosis::non_asymptotic) continue;
                // The column it extends must be confirmed: the step that made V[g][m] removed the
                // order p_{m-1} from V[g][m-1] and V[g-1][m-1], which must both be ok. Two
                // unconfirmed columns in a row compound their departures, and a last level's own
                // round-off, which no difference shows, hides in the second.
                if (m > 0 && (t.cells[g][m - 1].diagnosis != Diagnosis::ok ||
                              !detail::cell_exists(t, g - 1, m - 1) || t.cells[g - 1][m - 1].diagnosis != Diagnosis::ok))
                    continue;
                const std::optional<Real> coarse_ref = detail::reference_order(t, settings, g - 1, m);
                if (!coarse.p_U || !coarse_ref || abs(*coarse.p_U - *coarse_ref) < departure) continue;
                pre_asymptotic = true;
            } else {
                continue;
            }
            const BestEstimate<Real> e = detail::candidate_estimate(t, settings, g, m, *p_ref, safety, pre_asymptotic);
            if (!e.uncertainty) continue;
            if (detail::contradicted_by_finer_levels(t, settings, e)) {
                ++contradicted;
                continue;
            }
            if (!best.uncertainty || *e.uncertainty < *best.uncertainty) best = e;
        }
    }
    if (best.uncertainty) return best;
    const int G = static_cast<int>(t.cells.size());
    // A constant sequence: every difference of the inputs is at the noise level. Its value is the
    // finest, known to its own noise plus the largest change the noise could hide in the last step.
    if (G >= 2) {
        bool all_noise = true;
        for (int g = 1; g < G && all_noise; ++g)
            all_noise = t.cells[g][0].value && t.cells[g - 1][0].value &&
                        abs(*t.cells[g][0].value - *t.cells[g - 1][0].value) <= detail::difference_noise(t, settings, g, 0);
        if (all_noise) {
            BestEstimate<Real> e;
            e.g = G - 1;
            e.m = 0;
            e.value = t.cells[G - 1][0].value;
            e.noise = detail::value_noise(t, settings, G - 1, 0);
            e.uncertainty = finite_or_na(Real(*e.noise + detail::difference_noise(t, settings, G - 1, 0)));
            e.abstained = !e.uncertainty;
            e.kind = "constant";
            if (!e.abstained) return e;
        }
    }
    // Two or three levels without a candidate: the two-level estimate of the finest pair with
    // F_s = 3 (Roache's factor for an order not confirmed), the weaker kind; with three levels only
    // when the cell's two differences do not contradict convergence (oscillating, divergent,
    // noise).
    if (G == 2 || G == 3) {
        const Diagnosis d = t.cells[G - 1][0].diagnosis;
        const bool usable = G == 2 || d == Diagnosis::undefined || d == Diagnosis::non_asymptotic || d == Diagnosis::ok;
        const std::optional<Real> p_ref = detail::reference_order(t, settings, G - 1, 0);
        if (usable && p_ref && *p_ref > 0 && t.cells[G - 1][0].value && t.cells[G - 2][0].value) {
            const Cell<Real>& cell = t.cells[G - 1][0];
            const std::optional<Real> r_m = detail::value_ratio(t, 0, G - 1, *p_ref);
            if (r_m && *r_m > 1 && abs(*cell.value - *t.cells[G - 2][0].value) > detail::difference_noise(t, settings, G - 1, 0)) {
                using std::max;
                BestEstimate<Real> e;
                e.g = G - 1;
                e.m = 0;
                e.value = cell.value;
                e.p_m = p_ref;
                e.p_U = cell.p_U;
                e.error_estimate = finite_or_na(Real(abs(*cell.value - *t.cells[G - 2][0].value) / (*r_m - 1)));
                Real factor = 1;
                if (cell.p_U) {
                    const std::optional<Real> r_u = detail::value_ratio(t, 0, G - 1, *cell.p_U);
                    if (r_u && *r_u > 1) factor = max(Real(1), Real((*r_m - 1) / (*r_u - 1)));
                }
                e.safety_factor = unconfirmed_order_safety<Real>() * factor;
                e.noise = detail::value_noise(t, settings, G - 1, 0);
                if (e.error_estimate)
                    e.uncertainty = finite_or_na(Real(*e.safety_factor * *e.error_estimate + *e.noise));
                e.abstained = !e.uncertainty;
                e.kind = "two-level";
                if (!e.abstained) return e;
            }
        }
    }
    BestEstimate<Real> none;
    if (G < 2) {
        none.reason = "a single level: no difference to estimate an error from";
        return none;
    }
    std::string cells;
    for (const auto& [name, count] : seen) cells += (cells.empty() ? "" : ", ") + std::to_string(count) + " " + name;
    const int ok = seen.count("ok") ? seen.at("ok") : 0;
    if (contradicted > 0)
        none.reason = std::to_string(contradicted) +
                      " candidate cell(s) contradicted by a finer level of their column (cells: " + cells + ")";
    else
        none.reason = ok > 0 ? "no ok cell has a coarser neighbour that is ok or has a single difference (cells: " + cells + ")"
                             : "no cell is ok (cells: " + (cells.empty() ? std::string("none judged") : cells) + ")";
    return none;
}

}  // namespace rre
