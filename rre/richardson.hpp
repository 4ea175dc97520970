// Repeated Richardson extrapolation (RRE) on a sequence of discretization levels, with the
// a-posteriori quantities of the paper (da Silva et al. 2022, sections 3.1-3.2) and a diagnosis
// of every cell. Templated on the floating type; throws, never exits.
//
// Numbering (the paper's, 0-based): levels g = 0 .. G-1 from coarse to fine, h strictly
// decreasing, constant refinement ratio q = h_{g-1}/h_g > 1. V[g][m] is the value after m
// extrapolations at level g:
//   known orders    (Eq. 33-34): V[g][m] = V[g][m-1] + (V[g][m-1] - V[g-1][m-1]) / (q^{p_{m-1}} - 1),
//                                p_m = p0 + m dp, defined for 0 <= m <= g;
//   apparent orders (Eq. 35-36): the same with (p_U)_{g,m-1} in place of p_{m-1}, defined for
//                                g >= 2m (p_U[g][m] for g >= 2m+2; in the paper's 1-based g:
//                                3 <= g <= G, m <= int((g-3)/2)).
// Every undefined quantity is std::nullopt (printed NA); nothing here returns nan or inf.
#pragma once

#include <algorithm>
#include <cmath>
#include <limits>
#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

#include "errors.hpp"
#include "real_text.hpp"

namespace rre {

enum class Orders { known, apparent };

// Diagnosis of one (g, m) cell, from the two differences V[g-1][m] - V[g-2][m] and
// V[g][m] - V[g-1][m] (docs/levels-format.md, "What rre writes"). Precedence, first match wins:
// roundoff, oscillating, divergent, non_asymptotic, ok; with exact values, non_asymptotic also
// when p_E departs from p_m (effective_order_departs). `undefined` (printed NA) when fewer than
// two differences exist and the one there is above the noise.
enum class Diagnosis { undefined, ok, roundoff, oscillating, non_asymptotic, divergent };

inline const char* diagnosis_name(Diagnosis diagnosis) {
    switch (diagnosis) {
        case Diagnosis::undefined: return "NA";
        case Diagnosis::ok: return "ok";
        case Diagnosis::roundoff: return "roundoff";
        case Diagnosis::oscillating: return "oscillating";
        case Diagnosis::non_asymptotic: return "non-asymptotic";
        case Diagnosis::divergent: return "divergent";
    }
    return "NA";
}

// Highest m the scheme defines with `levels` levels (-1 for none).
inline int highest_m(int levels, Orders orders) {
    if (levels <= 0) return -1;
    return orders == Orders::known ? levels - 1 : (levels - 1) / 2;
}

// Lowest level g at which V[g][m] exists.
inline int first_level(int m, Orders orders) { return orders == Orders::known ? m : 2 * m; }

// Levels needed for V[.][m] to exist at all.
inline int levels_needed(int m, Orders orders) { return first_level(m, orders) + 1; }

template <class Real>
struct Settings {
    static_assert(std::numeric_limits<Real>::is_specialized, "Real needs std::numeric_limits");
    Orders orders = Orders::known;
    Real p0 = 2;   // Eq. (34): p_m = p0 + m dp; the extrapolation orders with known orders, and
    Real dp = 2;   // the orders p_U is checked against (non-asymptotic) in both modes
    int max_m = -1;  // highest m to compute; -1: as high as the levels allow
    Real order_tolerance = Real(1) / 10;  // non-asymptotic when |p_U - p_m| > this
    // Noise model: relative noise of one input value, and the safety factor on the propagated
    // noise bound below which a difference is round-off (docs/levels-format.md).
    Real input_epsilon = std::numeric_limits<Real>::epsilon();
    Real noise_factor = 10;
};

template <class Real>
struct Cell {
    std::optional<Real> value, p_U, psi_inf, U, error, abs_error, p_E;
    Real noise = 0;  // first-order bound of the absolute round-off in value, before the safety factor
    Diagnosis diagnosis = Diagnosis::undefined;
};

template <class Real>
struct Triangle {
    Orders orders = Orders::known;
    Real q = 0;  // refinement ratio; 0 with a single level
    // cells[g][m] for m = 0 .. last m defined at level g (sorted by level, then m).
    std::vector<std::vector<Cell<Real>>> cells;
    int top_m = 0;  // highest m computed
    // Measured noise floor of the differences V[g][m] - V[g-1][m] at each level (0: none seen).
    std::vector<Real> measured_floor;
};

// The final guard: any non-finite result becomes NA.
template <class Real>
std::optional<Real> finite_or_na(const Real& x) {
    using std::isfinite;
    using boost::multiprecision::isfinite;
    if (isfinite(x)) return x;
    return std::nullopt;
}

namespace detail {
template <class Real>
bool same_sign(const Real& a, const Real& b) {
    return (a > 0) == (b > 0);
}
// Measured noise floor (see measured_floor): a difference between levels is a noise sample when
// the extrapolation corrections at both levels are at most this fraction of it...
template <class Real>
Real noise_sample_correction() {
    return Real(1) / 4;
}
// ...and a difference up to this multiple of the measured floor is noise (the floor is a typical
// difference of two noisy values, not a bound).
template <class Real>
Real measured_floor_margin() {
    return Real(4);
}
}  // namespace detail

// An order from the logarithms of two moduli at consecutive levels, coarse then fine:
// (log|coarse| - log|fine|) / log q. With the differences between levels it is the apparent order,
// Eq. (29)/(35); with the true errors the effective order, Eq. (25). Logarithms of each modulus
// separately: their ratio could overflow.
template <class Real>
std::optional<Real> order_from_logs(const Real& log_coarse, const Real& log_fine, const Real& log_q) {
    return finite_or_na(Real((log_coarse - log_fine) / log_q));
}

// One Richardson step, Eq. (33)/(36) and Eq. (30), given the ratio r = q^p of the order it
// removes: fine + (fine - coarse) / (r - 1). NA when r - 1 <= 0 (p <= 0 for q > 1), as Eq. (30)
// requires p_U > 0.
template <class Real>
std::optional<Real> richardson_step_with_ratio(const Real& coarse, const Real& fine, const Real& ratio) {
    const Real denominator = ratio - 1;
    if (!(denominator > 0)) return std::nullopt;
    return finite_or_na(Real(fine + (fine - coarse) / denominator));
}

// The same step with the order p: r = q^p.
template <class Real>
std::optional<Real> richardson_step(const Real& coarse, const Real& fine, const Real& q, const Real& p) {
    using std::pow;
    if (!(p > 0)) return std::nullopt;
    return richardson_step_with_ratio(coarse, fine, Real(pow(q, p)));
}

// Checks of the h column (coarse to fine): h positive, no level twice, h strictly decreasing.
// `lines[g]` is the input line of level g for messages (may be empty).
template <class Real>
void check_h_column(const std::vector<Real>& h, const std::string& source = "", const std::vector<long>& lines = {}) {
    auto line = [&](std::size_t g) { return g < lines.size() ? lines[g] : 0L; };
    auto text = [](const Real& x) { return levels::format_real(x); };
    for (std::size_t g = 0; g < h.size(); ++g) {
        if (!(h[g] > 0))
            throw levels::InputError(source, line(g), "h = " + text(h[g]) + " is not positive");
        for (std::size_t k = 0; k < g; ++k)
            if (h[k] == h[g])
                throw levels::InputError(source, line(g),
                                         "duplicate level: h = " + text(h[g]) + " already appears on line " +
                                             std::to_string(line(k)) + " (remove one of the two rows)");
        if (g > 0 && !(h[g] < h[g - 1]))
            throw levels::InputError(source, line(g),
                                     "h = " + text(h[g]) + " is not smaller than the previous level's h = " +
                                         text(h[g - 1]) + " (order the rows from coarse to fine, h strictly decreasing)");
    }
}

// The refinement ratio from the h column (coarse to fine). Checks the column (check_h_column)
// and that every ratio h_{g-1}/h_g equals the first within `relative_tolerance`. A ratio within
// the tolerance of a fraction n/d with d <= 12 (2, 3, 3/2, 4/3, ...) is snapped to it: designed
// ratios are such fractions and the h column carries only its rounding, which would otherwise
// enter every extrapolation. Returns 0 for one level.
template <class Real>
Real refinement_ratio(const std::vector<Real>& h, const Real& relative_tolerance, const std::string& source = "",
                      const std::vector<long>& lines = {}) {
    using std::abs;
    auto line = [&](std::size_t g) { return g < lines.size() ? lines[g] : 0L; };
    auto text = [](const Real& x) { return levels::format_real(x); };
    check_h_column(h, source, lines);
    if (h.size() < 2) return Real(0);
    const Real first = h[0] / h[1];
    for (std::size_t g = 2; g < h.size(); ++g) {
        const Real ratio = h[g - 1] / h[g];
        if (abs(ratio / first - 1) > relative_tolerance)
            throw levels::InputError(
                source, line(g),
                "refinement ratio h[" + std::to_string(g - 1) + "]/h[" + std::to_string(g) + "] = " + text(ratio) +
                    " differs from the first ratio q = " + text(first) + " by more than the relative tolerance " +
                    text(relative_tolerance) + " (RRE needs a constant q; use levels with one ratio, or --ratio-tolerance)");
    }
    // Snap to the nearest n/d, d <= 12, if that is within the tolerance.
    Real best = first;
    Real best_distance = std::numeric_limits<Real>::max();
    for (int d = 1; d <= 12; ++d) {
        using std::round;
        const Real n = round(first * d);
        if (n <= d) continue;  // q > 1
        const Real candidate = n / d;
        const Real distance = abs(candidate - first);
        if (distance < best_distance) {
            best_distance = distance;
            best = candidate;
        }
    }
    if (best_distance <= relative_tolerance * first) return best;
    return first;
}

namespace detail {

// Noise threshold of the difference V[g][m] - V[g-1][m]: the larger of the a-priori bound (safety
// factor times the two propagated representation-noise bounds) and the measured floor of level g.
template <class Real>
Real difference_noise(const Cell<Real>& fine, const Cell<Real>& coarse, const Real& noise_factor,
                      const Real& measured_floor) {
    using std::max;
    return max(Real(noise_factor * (fine.noise + coarse.noise)), Real(measured_floor_margin<Real>() * measured_floor));
}

}  // namespace detail

namespace detail {

template <class Real>
bool cell_exists(const Triangle<Real>& t, int g, int m) {
    return g >= 0 && g < static_cast<int>(t.cells.size()) && m >= 0 && m < static_cast<int>(t.cells[g].size());
}

// The triangle of values, Eq. (33)/(36), with the a-posteriori quantities of every cell
// (Eq. 25, 26, 29/35, 30) and the propagated representation-noise bound; no diagnosis. With
// `values_only` the a-posteriori quantities are skipped (the noise probe of apparent mode).
//
// Transcendentals are the cost here (binary128 log and pow are library calls of a microsecond),
// so each is computed once: log q per triangle, q^{p_m} per column, log|D| of each difference
// D[g][m] = V[g][m] - V[g-1][m] and log|E| of each error once per cell, each serving the two
// apparent (effective) orders it enters. With the apparent order p_U of Eq. (35),
// q^{p_U} = D[g-1][m] / D[g][m] exactly, so Eq. (30) and Eq. (36) use that ratio instead of
// pow(q, p_U): the same formula, one rounding instead of a log, an exp and their errors.
template <class Real>
Triangle<Real> compute_values(const std::vector<Real>& values, const Real& q, const Settings<Real>& settings,
                              const std::vector<Real>& exact, bool values_only = false) {
    using std::abs;
    using std::log;
    using std::pow;
    const int G = static_cast<int>(values.size());
    const Orders orders = settings.orders;
    const Real work_epsilon = std::numeric_limits<Real>::epsilon();
    int top = highest_m(G, orders);
    if (settings.max_m >= 0) top = std::min(top, settings.max_m);

    Triangle<Real> t;
    t.orders = orders;
    t.q = G > 1 ? q : Real(0);
    t.top_m = top;
    t.cells.resize(G);
    for (int g = 0; g < G; ++g) t.cells[g].resize(std::min(orders == Orders::known ? g : g / 2, top) + 1);
    if (G == 0) return t;
    const Real log_q = G > 1 ? Real(log(q)) : Real(0);

    // Per column m: D[g] (NA where either value is), log|D[g]| (NA for D = 0), q^{p_U} of each
    // cell (the next column's step ratio in apparent mode) and log|E[g]|.
    std::vector<std::optional<Real>> difference(G), log_difference(G), growth(G), log_error(G);
    std::vector<std::optional<Real>> previous_growth(G);

    for (int m = 0; m <= top; ++m) {
        const int first = first_level(m, orders);
        // Eq. (33): the known order's ratio q^{p_{m-1}}, once for the column.
        std::optional<Real> known_ratio;
        if (m > 0 && orders == Orders::known) {
            const Real p = settings.p0 + settings.dp * (m - 1);
            if (p > 0) known_ratio = Real(pow(q, p));
        }
        for (int g = first; g < G; ++g) {
            Cell<Real>& cell = t.cells[g][m];
            if (m == 0) {
                cell.value = finite_or_na(values[g]);
                // Noise model, level 0: the input's relative precision times its magnitude.
                cell.noise = settings.input_epsilon * abs(values[g]);
            } else {
                const Cell<Real>& fine = t.cells[g][m - 1];
                const Cell<Real>& coarse = t.cells[g - 1][m - 1];
                const std::optional<Real>& ratio = orders == Orders::known ? known_ratio : previous_growth[g];
                if (fine.value && coarse.value && ratio) {
                    const Real r = *ratio;
                    cell.value = richardson_step_with_ratio(*coarse.value, *fine.value, r);
                    if (cell.value) {
                        // Round-off propagation, first order and worst case: V = (r V_f - V_c)/(r - 1),
                        // so n = (r n_f + n_c)/(r - 1) (that is (r+1)/(r-1) times equal inputs'),
                        // plus the rounding of this step in the working type.
                        cell.noise = (r * fine.noise + coarse.noise) / (r - 1) + 2 * work_epsilon * abs(*cell.value);
                    }
                }
            }
            if (!values_only && !exact.empty() && cell.value) {
                cell.error = finite_or_na(Real(exact[g] - *cell.value));  // E = Psi - psi (section 3.1)
                if (cell.error) cell.abs_error = abs(*cell.error);
            }
        }
        if (values_only) continue;
        // A-posteriori quantities of column m.
        for (int g = first; g < G; ++g) {
            Cell<Real>& cell = t.cells[g][m];
            difference[g] = log_difference[g] = growth[g] = log_error[g] = std::nullopt;
            if (g > first && cell.value && t.cells[g - 1][m].value) {
                difference[g] = finite_or_na(Real(*cell.value - t.cells[g - 1][m].value.value()));
                if (difference[g] && *difference[g] != 0) log_difference[g] = Real(log(abs(*difference[g])));
            }
            if (cell.error && *cell.error != 0) log_error[g] = Real(log(abs(*cell.error)));
            // Eq. (35); NA for a zero difference (never trusted) and for differences of opposite
            // sign (the error model U = K h^p has no sign change).
            if (g >= first + 2 && log_difference[g - 1] && log_difference[g] &&
                detail::same_sign(*difference[g - 1], *difference[g])) {
                cell.p_U = order_from_logs(*log_difference[g - 1], *log_difference[g], log_q);
                if (cell.p_U) {
                    growth[g] = finite_or_na(Real(*difference[g - 1] / *difference[g]));  // q^{p_U}
                    if (growth[g])
                        cell.psi_inf = richardson_step_with_ratio(*t.cells[g - 1][m].value, *cell.value, *growth[g]);  // Eq. (30)
                    if (cell.psi_inf) cell.U = finite_or_na(Real(*cell.psi_inf - *cell.value));  // Eq. (26)
                }
            }
            if (g > first && log_error[g - 1] && log_error[g])
                cell.p_E = order_from_logs(*log_error[g - 1], *log_error[g], log_q);  // Eq. (25)
        }
        previous_growth.swap(growth);
    }
    return t;
}

// Measured noise floor of the differences D[g][m] = V[g][m] - V[g-1][m] at each level.
// The digits bound only the representation of the input; a solver adds its own round-off, which
// grows with the number of unknowns. It shows itself where extrapolation stops changing the
// values: in the asymptotic range the correction a step makes at a level is about the error it
// removes, far larger than the difference left between levels; on noise the corrections
// D/(q^p - 1) are negligible and the difference between levels is the noise itself. A
// difference D[g][m] (m >= 1) is a noise sample when the corrections from m-1 to m at both
// levels g and g-1 are at most a quarter of it, and it is below sqrt(eps_in) |V| (the lower half
// of the digits, so that large differences that a wrong order shrinks slowly stay
// non-asymptotic). Requiring small corrections at the coarser level too rejects the edge of the
// triangle, where a step outside the asymptotic range spoils the coarse value. A sample is a
// difference of the noises of levels g and g-1 and counts for both; noise is taken not to
// decrease under refinement. Measured on the full known-order triangle: the floor is a property
// of the data, not of --orders or --max-m.
template <class Real>
std::vector<Real> measured_floor(const Triangle<Real>& known, const Real& input_epsilon) {
    using std::abs;
    using std::max;
    using std::sqrt;
    const int G = static_cast<int>(known.cells.size());
    const Real small = sqrt(input_epsilon);
    std::vector<Real> observed_at(G, Real(0));
    for (int g = 1; g < G; ++g) {
        Real observed = 0;
        for (int m = 1; m < static_cast<int>(known.cells[g].size()) && cell_exists(known, g - 1, m); ++m) {
            const auto& f = known.cells[g][m];
            const auto& c = known.cells[g - 1][m];
            const auto& fp = known.cells[g][m - 1];
            const auto& cp = known.cells[g - 1][m - 1];
            if (!f.value || !c.value || !fp.value || !cp.value) continue;
            const Real d = abs(*f.value - *c.value);
            const Real fine_correction = abs(*f.value - *fp.value);
            const Real coarse_correction = abs(*c.value - *cp.value);
            const Real scale = max(abs(*f.value), abs(*c.value));
            const Real limit = noise_sample_correction<Real>() * d;
            if (d > 0 && fine_correction <= limit && coarse_correction <= limit && d <= small * scale)
                observed = max(observed, d);
        }
        observed_at[g] = max(observed_at[g], observed);
        observed_at[g - 1] = max(observed_at[g - 1], observed);
    }
    std::vector<Real> floor(G, Real(0));
    for (int g = 0; g < G; ++g) floor[g] = max(g > 0 ? floor[g - 1] : Real(0), observed_at[g]);
    return floor;
}

// With exact values: the differences can be asymptotic while the values converge to a wrong
// limit (an error that does not depend on h: a fixed time step, a kernel that discretizes another
// equation). Only the effective order sees that. It departs when |p_E - p_m| exceeds the order
// tolerance plus what noise can do to p_E: with noise n in each error (the noise level of the
// differences there), p_E = log(|E[g-1]| / |E[g]|) / log q moves by up to
// (n[g-1] / |E[g-1]| + n[g] / |E[g]|) / log q. Both errors must be above their noise level: below
// it, p_E measures noise.
template <class Real>
bool effective_order_departs(const Triangle<Real>& t, const Settings<Real>& settings, int g, int m, const Real& p_m) {
    using std::abs;
    using std::log;
    const Cell<Real>& cell = t.cells[g][m];
    const Cell<Real>& c1 = t.cells[g - 1][m];
    const Cell<Real>& c2 = t.cells[g - 2][m];
    if (!cell.p_E || !cell.abs_error || !c1.abs_error) return false;
    const Real fine_noise = difference_noise(cell, c1, settings.noise_factor, t.measured_floor[g]);
    const Real coarse_noise = difference_noise(c1, c2, settings.noise_factor, t.measured_floor[g - 1]);
    if (!(*cell.abs_error > fine_noise && *c1.abs_error > coarse_noise)) return false;
    const Real noise_slack = (coarse_noise / *c1.abs_error + fine_noise / *cell.abs_error) / log(t.q);
    return abs(*cell.p_E - p_m) > settings.order_tolerance + noise_slack;
}

// The diagnosis of every cell from its two differences (see Diagnosis for the precedence), and
// from p_E when exact values are given (effective_order_departs).
template <class Real>
void diagnose(Triangle<Real>& t, const Settings<Real>& settings) {
    using std::abs;
    const int G = static_cast<int>(t.cells.size());
    for (int g = 0; g < G; ++g) {
        for (int m = 0; m < static_cast<int>(t.cells[g].size()); ++m) {
            Cell<Real>& cell = t.cells[g][m];
            if (!cell.value) {
                // Undefined because the step from m-1 was refused: that cell says why.
                if (m > 0) cell.diagnosis = t.cells[g][m - 1].diagnosis;
                continue;
            }
            if (!cell_exists(t, g - 1, m) || !t.cells[g - 1][m].value) continue;
            const Cell<Real>& c1 = t.cells[g - 1][m];
            const Real d2 = *cell.value - *c1.value;
            const bool d2_noise =
                abs(d2) <= difference_noise(cell, c1, settings.noise_factor, t.measured_floor[g]);
            if (!cell_exists(t, g - 2, m) || !t.cells[g - 2][m].value) {
                if (d2_noise) cell.diagnosis = Diagnosis::roundoff;
                continue;
            }
            const Cell<Real>& c2 = t.cells[g - 2][m];
            const Real d1 = *c1.value - *c2.value;
            const bool d1_noise =
                abs(d1) <= difference_noise(c1, c2, settings.noise_factor, t.measured_floor[g - 1]);
            const Real p_m = settings.p0 + settings.dp * m;
            if (d1_noise || d2_noise)
                cell.diagnosis = Diagnosis::roundoff;
            else if (!same_sign(d1, d2))
                cell.diagnosis = Diagnosis::oscillating;
            else if (abs(d2) >= abs(d1))
                cell.diagnosis = Diagnosis::divergent;
            else if (!cell.p_U || abs(*cell.p_U - p_m) > settings.order_tolerance)
                cell.diagnosis = Diagnosis::non_asymptotic;
            else if (effective_order_departs(t, settings, g, m, p_m))
                cell.diagnosis = Diagnosis::non_asymptotic;
            else
                cell.diagnosis = Diagnosis::ok;
        }
    }
}

}  // namespace detail

// Extrapolates `values` (one per level, coarse to fine) with refinement ratio q (unused with one
// level) and diagnoses every cell. `exact` is empty or one exact value per level.
// std::invalid_argument on misuse (the program checks its input before it gets here).
template <class Real>
Triangle<Real> extrapolate(const std::vector<Real>& values, const Real& q, const Settings<Real>& settings,
                           const std::vector<Real>& exact = {}) {
    const int G = static_cast<int>(values.size());
    if (G == 0) throw std::invalid_argument("rre::extrapolate: no levels");
    if (!exact.empty() && exact.size() != values.size())
        throw std::invalid_argument("rre::extrapolate: exact values do not match the levels");
    if (G > 1 && !(q > 1)) throw std::invalid_argument("rre::extrapolate: q must exceed 1");
    if (!(settings.p0 > 0) || settings.dp < 0)
        throw std::invalid_argument("rre::extrapolate: orders need p0 > 0 and dp >= 0");

    Triangle<Real> t = detail::compute_values(values, q, settings, exact);
    if (settings.orders == Orders::known && settings.max_m < 0) {
        t.measured_floor = detail::measured_floor(t, settings.input_epsilon);
    } else {
        Settings<Real> probe = settings;
        probe.orders = Orders::known;
        probe.max_m = -1;
        t.measured_floor =
            detail::measured_floor(detail::compute_values(values, q, probe, {}, true), settings.input_epsilon);
    }
    detail::diagnose(t, settings);
    return t;
}

}  // namespace rre
