// The extrapolation triangle of repeated Richardson extrapolation (RRE) on any strictly decreasing
// sequence of spacings h, with the a-posteriori quantities of the paper (da Silva et al. 2022,
// sections 3.1-3.2). Templated on the floating type; throws, never exits.
//
// Numbering (the paper's, 0-based): levels g = 0 .. G-1 from coarse to fine. V[g][m] is the value
// after m extrapolations at level g, D[g][m] = V[g][m] - V[g-1][m]. Every step is
//   V[g][m] = V[g][m-1] + (V[g][m-1] - V[g-1][m-1]) / (r[g][m] - 1)                  (Eq. 33/36)
// with the ratio r[g][m] of the term the step removes at the two levels:
//   constant refinement ratio q: r = q^p, p = p_{m-1} = p0 + (m-1) dp (known orders, Eq. 33-34) or
//                                p = (p_U)[g][m-1] (apparent orders, Eq. 35-36);
//   any other spacing:           r = Gamma_{m-1}(p; g-1) / Gamma_{m-1}(p; g), where Gamma_k(p; g)
//                                is what the steps 1 .. k of the triangle make of a term h^p
//                                (Gamma_0(p; g) = h_g^p). With known orders this is the
//                                E-algorithm (Brezinski 1980; Havie 1979): each step removes one
//                                term of V = L + sum_k c_k h^{p_k} exactly, whatever the spacing.
// With a constant ratio Gamma_k(p; g) is h_g^p times a constant, so r = q^p and the two are the
// same computation; the constant case keeps its closed forms (one pow per column) and its bytes.
// Known orders define V[g][m] for 0 <= m <= g; apparent orders for g >= 2m (p_U[g][m] needs
// g >= 2m+2; in the paper's 1-based g: 3 <= g <= G, m <= int((g-3)/2)).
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
#include "orders.hpp"
#include "real_text.hpp"

namespace rre {

// Diagnosis of one (g, m) cell (richardson.hpp, docs/levels-format.md "Diagnosis").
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
    // Noise model (noise.hpp): relative representation noise of one input value, and the safety
    // factor on the propagated worst-case bound of that noise.
    Real input_epsilon = std::numeric_limits<Real>::epsilon();
    Real noise_factor = 10;

    Real order(int m) const { return p0 + dp * m; }
};

template <class Real>
struct Cell {
    std::optional<Real> value, p_U, psi_inf, U, error, abs_error, p_E;
    // r[g][m], the ratio of the step that made this cell from column m-1 (NA for m = 0).
    std::optional<Real> step_ratio;
    Real noise = 0;  // first-order worst-case bound of the representation noise in value (noise.hpp)
    // How the step weights spread independent unit noise of the inputs (noise.hpp): the 2-norm of
    // the coefficients of V[g][m], and of D[g][m] = V[g][m] - V[g-1][m] (0 without a difference).
    Real value_spread = 0, difference_spread = 0;
    Diagnosis diagnosis = Diagnosis::undefined;
};

// The spacings of the levels: h coarse to fine, and whether the refinement ratio is constant.
template <class Real>
struct Spacing {
    std::vector<Real> h;  // may be empty when only q is known (extrapolate with a ratio)
    bool constant = true;
    Real q = 0;  // the constant ratio h[g-1]/h[g]; 0 with a single level or a varying ratio

    // h[g-1]/h[g] for g >= 1.
    Real ratio(int g) const { return constant ? q : h[g - 1] / h[g]; }
};

template <class Real>
struct Triangle {
    Orders orders = Orders::known;
    Spacing<Real> spacing;
    Real q = 0;  // the constant refinement ratio; 0 with a single level or a varying ratio
    // cells[g][m] for m = 0 .. last m defined at level g (sorted by level, then m).
    std::vector<std::vector<Cell<Real>>> cells;
    int top_m = 0;  // highest m computed
    // Estimated standard deviation of the noise in the input values at each level (noise.hpp),
    // 0 where none is seen.
    std::vector<Real> noise_level;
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

template <class Real>
bool cell_exists(const Triangle<Real>& t, int g, int m) {
    return g >= 0 && g < static_cast<int>(t.cells.size()) && m >= 0 && m < static_cast<int>(t.cells[g].size());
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

// One Richardson step, Eq. (33)/(36) and Eq. (30), given the ratio r of the term it removes at the
// two levels: fine + (fine - coarse) / (r - 1). NA when r - 1 <= 0 (p <= 0 for q > 1), as Eq. (30)
// requires p_U > 0.
template <class Real>
std::optional<Real> richardson_step_with_ratio(const Real& coarse, const Real& fine, const Real& ratio) {
    const Real denominator = ratio - 1;
    if (!(denominator > 0)) return std::nullopt;
    return finite_or_na(Real(fine + (fine - coarse) / denominator));
}

// The same step with a constant ratio q and the order p: r = q^p.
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

// The spacing of the levels from the h column (coarse to fine), after check_h_column. The ratio
// is constant when every h[g-1]/h[g] equals the first within `relative_tolerance`; then a ratio
// within that tolerance of a fraction n/d with d <= 12 (2, 3, 3/2, 4/3, ...) is snapped to it:
// designed ratios are such fractions and the h column carries only their rounding, which would
// otherwise enter every extrapolation. Otherwise the h values are used as they are.
template <class Real>
Spacing<Real> spacing_of(const std::vector<Real>& h, const Real& relative_tolerance, const std::string& source = "",
                         const std::vector<long>& lines = {}) {
    using std::abs;
    check_h_column(h, source, lines);
    Spacing<Real> s;
    s.h = h;
    if (h.size() < 2) return s;
    const Real first = h[0] / h[1];
    for (std::size_t g = 2; g < h.size(); ++g)
        if (abs(h[g - 1] / h[g] / first - 1) > relative_tolerance) {
            s.constant = false;
            return s;
        }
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
    s.q = best_distance <= relative_tolerance * first ? best : first;
    return s;
}

// ---- The leading-term model for any spacing --------------------------------------------------

namespace detail {

// Gamma_m(p; g) for g = lo .. hi (see the top of this file), from the step ratios of the cells
// (g', k), k = 1 .. m; NA when one of them is. Normalized by h_hi^p, which cancels in every ratio.
// What does not depend on p (the ratios h_g / h_hi, the denominators r - 1 of every step) is
// computed once, on construction, so that an order solve (solve_order), which evaluates the model
// at many p, pays for it once per cell. Each evaluation performs the same operations on the same
// operands as the plain recursion, so its results are the same to the last bit.
template <class Real>
class LeadingTerm {
public:
    LeadingTerm(const Triangle<Real>& t, int m, int lo, int hi) : m_(m), width_(hi - lo + 1) {
        const std::vector<Real>& h = t.spacing.h;
        if (lo - m < 0) return;
        const int size = width_ + m;
        for (int k = 1; k <= m; ++k)
            for (int i = size - 1; i >= k; --i) {
                const int g = lo - m + i;
                if (!cell_exists(t, g, k) || !t.cells[g][k].step_ratio) {
                    denominators_.clear();
                    return;
                }
                denominators_.push_back(Real(*t.cells[g][k].step_ratio - 1));
            }
        bases_.reserve(size);
        for (int g = lo - m; g <= hi; ++g) bases_.push_back(Real(h[g] / h[hi]));
    }

    // Gamma_m(p; lo + j) for j = 0 .. hi - lo, or false when NA.
    bool evaluate(const Real& p) const {
        using std::pow;
        if (bases_.empty()) return false;
        const int size = static_cast<int>(bases_.size());
        gamma_.resize(size);
        for (int i = 0; i < size; ++i) gamma_[i] = pow(bases_[i], p);
        std::size_t step = 0;
        Real change;
        for (int k = 1; k <= m_; ++k) {
            // gamma_[i] holds Gamma_{k-1}(p; lo - m + i); after the pass, Gamma_k from index k on.
            for (int i = size - 1; i >= k; --i) {
                change = gamma_[i];
                change -= gamma_[i - 1];
                change /= denominators_[step++];
                gamma_[i] += change;
            }
        }
        for (int j = m_; j < size; ++j)
            if (!finite_or_na(gamma_[j])) return false;
        return true;
    }

    // After a successful evaluate: Gamma_m(p; lo + j).
    const Real& operator[](int j) const { return gamma_[m_ + j]; }

private:
    int m_, width_;
    std::vector<Real> bases_;         // h_g / h_hi for g = lo - m .. hi; empty when NA
    std::vector<Real> denominators_;  // r - 1 of each step, in the order the recursion takes them
    mutable std::vector<Real> gamma_;
};

// Gamma_m(p; g-1) / Gamma_m(p; g) from a model built with lo = g-1, hi = g: the ratio of a term
// h^p at levels g-1 and g after m steps.
template <class Real>
std::optional<Real> value_ratio_of(const LeadingTerm<Real>& model, const Real& p) {
    if (!model.evaluate(p) || model[1] == 0) return std::nullopt;
    return finite_or_na(Real(model[0] / model[1]));
}

// (Gamma_m(p; g-1) - Gamma_m(p; g-2)) / (Gamma_m(p; g) - Gamma_m(p; g-1)) from a model built
// with lo = g-2, hi = g: what a term h^p predicts for D[g-1][m] / D[g][m].
template <class Real>
std::optional<Real> difference_ratio_of(const LeadingTerm<Real>& model, const Real& p) {
    if (!model.evaluate(p)) return std::nullopt;
    const Real fine = model[2] - model[1];
    if (fine == 0) return std::nullopt;
    return finite_or_na(Real((model[1] - model[0]) / fine));
}

template <class Real>
std::optional<Real> value_ratio(const Triangle<Real>& t, int m, int g, const Real& p) {
    using std::pow;
    if (t.spacing.constant) return finite_or_na(Real(pow(t.spacing.q, p)));
    return value_ratio_of(LeadingTerm<Real>(t, m, g - 1, g), p);
}

template <class Real>
std::optional<Real> difference_ratio(const Triangle<Real>& t, int m, int g, const Real& p) {
    using std::pow;
    if (t.spacing.constant) return finite_or_na(Real(pow(t.spacing.q, p)));
    return difference_ratio_of(LeadingTerm<Real>(t, m, g - 2, g), p);
}

// The value of D[g-1][m] / D[g][m] at which the apparent order of cell (g, m) is zero: the limit
// of difference_ratio as p -> 0+. Differences of a converging sequence shrink faster than this,
// growing (divergent) ones do not. With a constant ratio it is 1 (|D2| >= |D1| is growth); with a
// varying one each difference is weighted by the step it spans: for m = 0,
// ln(h[g-2]/h[g-1]) / ln(h[g-1]/h[g]), since h^p - h'^p -> p ln(h/h') as p -> 0; for m > 0 the
// model ratio at p = 2^-20, which differs from the limit by O(p) (a 1e-6 change of a threshold).
template <class Real>
std::optional<Real> zero_order_ratio(const Triangle<Real>& t, int m, int g) {
    using std::log;
    if (t.spacing.constant) return Real(1);
    const std::vector<Real>& h = t.spacing.h;
    if (g < 2 || g >= static_cast<int>(h.size())) return std::nullopt;
    if (m == 0) return finite_or_na(Real(log(Real(h[g - 2] / h[g - 1])) / log(Real(h[g - 1] / h[g]))));
    return difference_ratio(t, m, g, Real(1) / 1048576);
}

// Whether the differences D1 = D[g-1][m], D2 = D[g][m] (non-zero, of one sign) fail to shrink:
// an apparent order <= 0, weighting each difference by its step (zero_order_ratio).
template <class Real>
bool differences_grow(const Triangle<Real>& t, int m, int g, const Real& d1, const Real& d2) {
    using std::abs;
    const std::optional<Real> threshold = zero_order_ratio(t, m, g);
    if (!threshold || !(*threshold > 0)) return abs(d2) >= abs(d1);
    return abs(d1) <= *threshold * abs(d2);
}

// The order p for which the model ratio `ratio(p)` (value_ratio or difference_ratio) equals
// exp(log_target), for a varying spacing. Celik et al. (2008), step 3, solve the three-grid case by
// the fixed-point iteration p = (ln|eps32/eps21| + q(p)) / ln r21; in the form used here,
// p <- p + (log_target - ln ratio(p)) / ln(h_{g-1}/h_g), which for m = 0 and differences is that
// iteration exactly (without Celik's modulus, so that a negative order, growing differences, stays
// negative: sign-safe). With a constant ratio the first step is exact. When the iteration does not
// settle in 100 steps, or leaves the domain (a model ratio that is not positive), the root nearest
// to the first iterate is bracketed on a grid of step 1/8 within +-64 of it and bisected.
template <class Real, class RatioOf>
std::optional<Real> solve_order(const RatioOf& ratio_of, const Real& log_target, const Real& log_local) {
    using std::abs;
    using std::log;
    using std::max;
    const Real tolerance = 64 * std::numeric_limits<Real>::epsilon();
    auto residual = [&](const Real& p) -> std::optional<Real> {
        const std::optional<Real> r = ratio_of(p);
        if (!r || !(*r > 0)) return std::nullopt;
        return finite_or_na(Real(log(*r) - log_target));
    };
    const Real start = log_target / log_local;
    const std::optional<Real> at_start = residual(start);  // the first iterate and both brackets' first end
    Real p = start;
    for (int k = 0; k < 100; ++k) {
        const std::optional<Real> f = k == 0 ? at_start : residual(p);
        if (!f) break;
        const Real step = -*f / log_local;
        p += step;
        if (abs(step) <= tolerance * max(Real(1), abs(p))) return finite_or_na(p);
    }
    // Bracketing: the sign change of the residual nearest to the start. A bracket k steps out
    // holds roots at least (k-1)/8 from the start; once that exceeds the distance of the root
    // already found by more than a step, no later bracket can hold a nearer one.
    std::optional<Real> best;
    for (int side : {1, -1}) {
        Real a = start;
        std::optional<Real> fa = at_start;
        for (int k = 1; k <= 512; ++k) {
            if (best && Real(k - 2) / 8 > abs(*best - start)) break;
            const Real b = start + Real(side * k) / 8;
            const std::optional<Real> fb = residual(b);
            if (fa && fb && ((*fa > 0) != (*fb > 0) || *fb == 0)) {
                Real lo = a, hi = b, flo = *fa;
                for (int i = 0; i < 400 && abs(hi - lo) > tolerance * max(Real(1), abs(lo)); ++i) {
                    const Real mid = (lo + hi) / 2;
                    const std::optional<Real> fm = residual(mid);
                    if (!fm) break;
                    if ((*fm > 0) == (flo > 0)) {
                        lo = mid;
                        flo = *fm;
                    } else {
                        hi = mid;
                    }
                }
                const Real root = (lo + hi) / 2;
                if (!best || abs(root - start) < abs(*best - start)) best = root;
                break;
            }
            a = b;
            fa = fb;
        }
    }
    return best;
}

}  // namespace detail

// ---- The values and the a-posteriori quantities -----------------------------------------------

namespace detail {

// The triangle of values, Eq. (33)/(36), with the a-posteriori quantities of every cell
// (Eq. 25, 26, 29/35, 30) and the propagated worst-case representation-noise bound; no noise
// estimate, no diagnosis. With `values_only` the a-posteriori quantities are skipped (the noise
// probe, known orders only: apparent orders need p_U for their steps).
//
// Constant ratio: transcendentals are the cost here (binary128 log and pow are library calls of
// a microsecond), so each is computed once: log q per triangle, q^{p_m} per column, log|D| of
// each difference D[g][m] = V[g][m] - V[g-1][m] and log|E| of each error once per cell, each
// serving the two apparent (effective) orders it enters. With the apparent order p_U of Eq. (35),
// q^{p_U} = D[g-1][m] / D[g][m] exactly, so Eq. (30) and Eq. (36) use that ratio instead of
// pow(q, p_U): the same formula, one rounding instead of a log, an exp and their errors.
// Varying ratio: the same quantities from the leading-term model (value_ratio, difference_ratio,
// solve_order).
template <class Real>
Triangle<Real> compute_values(const std::vector<Real>& values, const Spacing<Real>& spacing,
                              const Settings<Real>& settings, const std::vector<Real>& exact, bool values_only = false) {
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
    t.spacing = spacing;
    t.q = G > 1 && spacing.constant ? spacing.q : Real(0);
    t.top_m = top;
    t.cells.resize(G);
    for (int g = 0; g < G; ++g) t.cells[g].resize(std::min(orders == Orders::known ? g : g / 2, top) + 1);
    if (G == 0) return t;
    const bool constant = spacing.constant;
    const Real log_q = G > 1 && constant ? Real(log(spacing.q)) : Real(0);
    std::vector<Real> log_local(G, Real(0));  // log(h[g-1]/h[g])
    if (!constant)
        for (int g = 1; g < G; ++g) log_local[g] = log(spacing.ratio(g));

    // Per column m: D[g] (NA where either value is), log|D[g]| (NA for D = 0), the ratio of each
    // cell's p_U term at levels g-1, g (the next column's step ratio in apparent mode), log|E[g]|.
    std::vector<std::optional<Real>> difference(G), log_difference(G), growth(G), log_error(G);
    std::vector<std::optional<Real>> previous_growth(G);

    for (int m = 0; m <= top; ++m) {
        const int first = first_level(m, orders);
        // Eq. (33): the known order's ratio q^{p_{m-1}}, once for the column.
        std::optional<Real> known_ratio;
        if (m > 0 && orders == Orders::known && constant) {
            const Real p = settings.order(m - 1);
            if (p > 0) known_ratio = Real(pow(spacing.q, p));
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
                std::optional<Real> ratio;
                if (orders == Orders::apparent)
                    ratio = previous_growth[g];
                else if (constant)
                    ratio = known_ratio;
                else if (settings.order(m - 1) > 0)
                    ratio = value_ratio(t, m - 1, g, settings.order(m - 1));  // E-algorithm
                cell.step_ratio = ratio;
                if (fine.value && coarse.value && ratio) {
                    const Real r = *ratio;
                    cell.value = richardson_step_with_ratio(*coarse.value, *fine.value, r);
                    if (cell.value) {
                        // Round-off propagation, first order and worst case: V = (r V_f - V_c)/(r - 1),
                        // so n = (|r| n_f + n_c)/(r - 1) (that is (r+1)/(r-1) times equal inputs'),
                        // plus the rounding of this step in the working type.
                        cell.noise = (abs(r) * fine.noise + coarse.noise) / (r - 1) + 2 * work_epsilon * abs(*cell.value);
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
                same_sign(*difference[g - 1], *difference[g])) {
                if (constant) {
                    cell.p_U = order_from_logs(*log_difference[g - 1], *log_difference[g], log_q);
                    if (cell.p_U) growth[g] = finite_or_na(Real(*difference[g - 1] / *difference[g]));  // q^{p_U}
                } else {
                    const LeadingTerm<Real> differences(t, m, g - 2, g);
                    cell.p_U = solve_order([&](const Real& x) { return difference_ratio_of(differences, x); },
                                           Real(*log_difference[g - 1] - *log_difference[g]), log_local[g]);
                    if (cell.p_U) growth[g] = value_ratio(t, m, g, *cell.p_U);
                }
                if (cell.p_U && growth[g]) {
                    cell.psi_inf = richardson_step_with_ratio(*t.cells[g - 1][m].value, *cell.value, *growth[g]);  // Eq. (30)
                    if (cell.psi_inf) cell.U = finite_or_na(Real(*cell.psi_inf - *cell.value));  // Eq. (26)
                }
            }
            if (g > first && log_error[g - 1] && log_error[g]) {
                if (constant)
                    cell.p_E = order_from_logs(*log_error[g - 1], *log_error[g], log_q);  // Eq. (25)
                else if (m == 0)
                    cell.p_E = order_from_logs(*log_error[g - 1], *log_error[g], log_local[g]);
                else
                    cell.p_E = solve_order(
                        [&, values = LeadingTerm<Real>(t, m, g - 1, g)](const Real& x) -> std::optional<Real> {
                            const auto r = value_ratio_of(values, x);
                            if (!r) return r;
                            return abs(*r);
                        },
                        Real(*log_error[g - 1] - *log_error[g]), log_local[g]);
            }
        }
        previous_growth.swap(growth);
    }
    return t;
}

}  // namespace detail

}  // namespace rre
