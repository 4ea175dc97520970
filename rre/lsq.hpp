// The least-squares uncertainty of L. Eca and M. Hoekstra, "A procedure for the estimation of the
// numerical uncertainty of CFD calculations based on grid refinement studies", J. Comput. Phys.
// 262 (2014) 104-130 (rre --lsq). Four levels or more, any spacing; written, as the paper is, for
// a nominally second-order method.
//
// The procedure as implemented (section numbers are the paper's):
//  - Four error expansions (section 2.2) are fitted to phi_i = phi(h_i), i = 1 .. n_g, in the
//    least-squares sense, each unweighted and weighted with w_i = (1/h_i) / sum_j (1/h_j)
//    (section 2.3), so eight fits:
//      RE   phi_0 + alpha h^p          (p fitted: the observed order)
//      1    phi_0 + alpha h
//      2    phi_0 + alpha h^2
//      12   phi_0 + alpha_1 h + alpha_2 h^2
//    Each fit's standard deviation is sigma = sqrt(sum_i n_g w_i (phi_i - fit_i)^2 / (n_g - n_p))
//    (w_i = 1/n_g unweighted), n_p its number of parameters.
//  - The observed order p is that of the RE fit, weighted or unweighted, with the smaller sigma;
//    it is established when it is positive and not at the edge of the search (0 < p < 10).
//  - The error estimate eps_phi(h_i) = |fit(h_i) - phi_0| of the chosen fit (section 2.4):
//      0.5 <= p <= 2:  the RE fit with the smaller sigma;
//      p > 2:          the fit with the smallest sigma among 1 and 2 (weighted and unweighted);
//      p < 0.5, or p not established (anomalous data): the smallest sigma among 1, 2 and 12.
//  - The data range Delta_phi = (max phi - min phi) / (n_g - 1). The factor of safety is
//    F_s = 1.25 when 0.5 <= p < 2.1 and sigma < Delta_phi, else F_s = 3 (section 3).
//  - The uncertainty of phi_i (section 3):
//      sigma < Delta_phi:   U_phi = F_s eps_phi + sigma + |phi_i - fit_i|
//      sigma >= Delta_phi:  U_phi = 3 (sigma / Delta_phi) (eps_phi + sigma + |phi_i - fit_i|)
// For data on a single power (phi = phi_0 + alpha h^p, 0.5 <= p < 2.1) sigma is zero and U_phi of
// the finest level is 1.25 |phi_1 - phi_0|: the GCI (the paper's abstract; rre_tests checks it
// against Celik's procedure).
//
// Precision: the fits see only the differences phi_i - phi_finest, scaled by their largest
// modulus, in long double; phi_0 and every uncertainty are then scaled back in Real. The fits need
// the shape of the data, not their 36 or 100 digits: the differences keep every digit that varies.
#pragma once

#include <cmath>
#include <limits>
#include <optional>
#include <string>
#include <vector>

#include "triangle.hpp"

namespace rre {

enum class LsqFit { re, first, second, first_second };

inline const char* lsq_fit_name(LsqFit fit) {
    switch (fit) {
        case LsqFit::re: return "RE";
        case LsqFit::first: return "1";
        case LsqFit::second: return "2";
        case LsqFit::first_second: return "12";
    }
    return "RE";
}

template <class Real>
struct LsqReport {
    int levels = 0;
    std::optional<Real> p;  // the observed order (RE fit with the smaller sigma), if established
    bool p_established = false;
    LsqFit fit = LsqFit::re;  // the fit behind the error estimate
    bool weighted = false;
    std::optional<Real> phi0, sigma, data_range, safety_factor, epsilon, deviation, uncertainty;
    std::string branch;  // which rule of section 2.4 chose the fit
    std::string note;    // why nothing could be computed, if so
};

namespace detail {

using lsq_float = long double;

struct FitResult {
    bool valid = false;
    lsq_float phi0 = 0, sigma = 0, p = 0;
    std::vector<lsq_float> fitted;  // fit at each level
    bool at_edge = false;           // RE: p at the edge of the search
};

// Weighted linear least squares y ~ sum_k c_k f_k(x) by the normal equations (up to three
// columns, well conditioned after the scaling of x and y); fitted values returned.
inline bool linear_fit(const std::vector<std::vector<lsq_float>>& columns, const std::vector<lsq_float>& y,
                       const std::vector<lsq_float>& w, std::vector<lsq_float>& coefficients,
                       std::vector<lsq_float>& fitted) {
    const std::size_t k = columns.size(), n = y.size();
    std::vector<std::vector<lsq_float>> a(k, std::vector<lsq_float>(k + 1, 0));
    for (std::size_t r = 0; r < k; ++r) {
        for (std::size_t c = 0; c < k; ++c)
            for (std::size_t i = 0; i < n; ++i) a[r][c] += w[i] * columns[r][i] * columns[c][i];
        for (std::size_t i = 0; i < n; ++i) a[r][k] += w[i] * columns[r][i] * y[i];
    }
    // Gauss-Jordan with partial pivoting.
    for (std::size_t c = 0; c < k; ++c) {
        std::size_t pivot = c;
        for (std::size_t r = c + 1; r < k; ++r)
            if (std::fabs(a[r][c]) > std::fabs(a[pivot][c])) pivot = r;
        if (!(std::fabs(a[pivot][c]) > 0)) return false;
        std::swap(a[c], a[pivot]);
        for (std::size_t r = 0; r < k; ++r) {
            if (r == c) continue;
            const lsq_float f = a[r][c] / a[c][c];
            for (std::size_t j = c; j <= k; ++j) a[r][j] -= f * a[c][j];
        }
    }
    coefficients.assign(k, 0);
    for (std::size_t c = 0; c < k; ++c) coefficients[c] = a[c][k] / a[c][c];
    fitted.assign(n, 0);
    for (std::size_t i = 0; i < n; ++i)
        for (std::size_t c = 0; c < k; ++c) fitted[i] += coefficients[c] * columns[c][i];
    for (lsq_float f : fitted)
        if (!std::isfinite(f)) return false;
    return true;
}

inline lsq_float fit_sigma(const std::vector<lsq_float>& y, const std::vector<lsq_float>& fitted,
                           const std::vector<lsq_float>& w, std::size_t parameters) {
    const std::size_t n = y.size();
    lsq_float sum = 0;
    for (std::size_t i = 0; i < n; ++i) sum += static_cast<lsq_float>(n) * w[i] * (y[i] - fitted[i]) * (y[i] - fitted[i]);
    return std::sqrt(sum / static_cast<lsq_float>(n - parameters));
}

// phi_0 + alpha x^p with fixed p; the weighted sum of squared residuals.
inline FitResult power_fit(const std::vector<lsq_float>& x, const std::vector<lsq_float>& y,
                           const std::vector<lsq_float>& w, lsq_float p) {
    FitResult r;
    std::vector<lsq_float> one(x.size(), 1), power(x.size());
    for (std::size_t i = 0; i < x.size(); ++i) power[i] = std::pow(x[i], p);
    std::vector<lsq_float> c;
    if (!linear_fit({one, power}, y, w, c, r.fitted)) return r;
    r.valid = true;
    r.phi0 = c[0];
    r.p = p;
    return r;
}

inline lsq_float squares(const FitResult& f, const std::vector<lsq_float>& y, const std::vector<lsq_float>& w) {
    lsq_float s = 0;
    for (std::size_t i = 0; i < y.size(); ++i) s += w[i] * (y[i] - f.fitted[i]) * (y[i] - f.fitted[i]);
    return s;
}

// The RE fit: p on a grid of step 1/64 over (0, 10], then golden-section refinement between the
// neighbours of the best grid point (section 2.3 solves the same minimum by its normal equations).
// A negative order is tried the same way on [-10, 0) when it fits better: divergence.
inline FitResult re_fit(const std::vector<lsq_float>& x, const std::vector<lsq_float>& y,
                        const std::vector<lsq_float>& w) {
    const int steps = 640;
    const lsq_float step = 1.0L / 64;
    FitResult best;
    lsq_float best_s = std::numeric_limits<lsq_float>::infinity();
    int best_k = 0;
    for (int k = -steps; k <= steps; ++k) {
        if (k == 0) continue;
        const FitResult f = power_fit(x, y, w, k * step);
        if (!f.valid) continue;
        const lsq_float s = squares(f, y, w);
        if (s < best_s) {
            best_s = s;
            best = f;
            best_k = k;
        }
    }
    if (!best.valid) return best;
    const bool edge = best_k == steps || best_k == -steps || best_k == 1 || best_k == -1;
    lsq_float a = (best_k - 1) * step, b = (best_k + 1) * step;
    if (best_k == 1) a = step / 64;
    if (best_k == -1) b = -step / 64;
    const lsq_float golden = (std::sqrt(5.0L) - 1) / 2;
    lsq_float c = b - golden * (b - a), d = a + golden * (b - a);
    auto s_at = [&](lsq_float p) {
        const FitResult f = power_fit(x, y, w, p);
        return f.valid ? squares(f, y, w) : std::numeric_limits<lsq_float>::infinity();
    };
    lsq_float sc = s_at(c), sd = s_at(d);
    for (int i = 0; i < 200 && b - a > 1e-15L * std::max(1.0L, std::fabs(a)); ++i) {
        if (sc < sd) {
            b = d;
            d = c;
            sd = sc;
            c = b - golden * (b - a);
            sc = s_at(c);
        } else {
            a = c;
            c = d;
            sc = sd;
            d = a + golden * (b - a);
            sd = s_at(d);
        }
    }
    FitResult refined = power_fit(x, y, w, (a + b) / 2);
    if (refined.valid && squares(refined, y, w) <= best_s) best = refined;
    best.at_edge = edge;
    best.sigma = fit_sigma(y, best.fitted, w, 3);
    return best;
}

inline FitResult polynomial_fit(const std::vector<lsq_float>& x, const std::vector<lsq_float>& y,
                                const std::vector<lsq_float>& w, LsqFit kind) {
    FitResult r;
    std::vector<std::vector<lsq_float>> columns{std::vector<lsq_float>(x.size(), 1)};
    std::vector<lsq_float> x1(x), x2(x.size());
    for (std::size_t i = 0; i < x.size(); ++i) x2[i] = x[i] * x[i];
    if (kind == LsqFit::first || kind == LsqFit::first_second) columns.push_back(x1);
    if (kind == LsqFit::second || kind == LsqFit::first_second) columns.push_back(x2);
    std::vector<lsq_float> c;
    if (!linear_fit(columns, y, w, c, r.fitted)) return r;
    r.valid = true;
    r.phi0 = c[0];
    r.sigma = fit_sigma(y, r.fitted, w, columns.size());
    return r;
}

}  // namespace detail

// The procedure on levels h (coarse to fine, strictly decreasing) and values phi; the uncertainty
// is that of the finest level's value.
//
// With the formal order p_th (`formal_order`, rre --lsq --p0 P) the procedure is the paper's for a
// method of order p_th, as the paper scales it from p_th = 2: with s = p_th / 2 the fits 1, 2 and
// 12 are phi_0 + alpha h^s, phi_0 + alpha h^{p_th} and phi_0 + alpha_1 h^s + alpha_2 h^{p_th}
// (for p_th = 2 exactly the paper's), and every threshold on p is scaled by s: the RE fit for
// 0.5 s <= p <= p_th, the fits 1 and 2 for p > p_th, F_s = 1.25 for 0.5 s <= p < 1.05 p_th.
// Without it, p_th = 2. With three levels (p_th given) the observed order cannot be fitted with a
// residual to judge it by (three parameters on three points), so the estimate is that of fit 2,
// the formal order alone, with F_s = 3 (Roache's factor for an order the data do not confirm).
template <class Real>
LsqReport<Real> eca_hoekstra(const std::vector<Real>& h, const std::vector<Real>& phi,
                             const std::optional<Real>& formal_order = std::nullopt) {
    using detail::lsq_float;
    using std::abs;
    using std::max;
    LsqReport<Real> r;
    const std::size_t n = phi.size();
    r.levels = static_cast<int>(n);
    const bool three_levels = n == 3 && formal_order;
    if (n < 4 && !three_levels) {
        r.note = formal_order ? "the least-squares fits need three levels or more with the formal order"
                              : "the least-squares fits need four levels or more, or three with the formal order (--p0)";
        return r;
    }
    const lsq_float unit = formal_order ? static_cast<lsq_float>(*formal_order) / 2 : 1.0L;  // s = p_th / 2
    const std::size_t finest = n - 1;
    Real scale = 0;
    for (const Real& v : phi) scale = max(scale, Real(abs(v - phi[finest])));
    if (!(scale > 0)) {
        r.note = "every level gives the same value: no error to estimate, the data range is zero";
        return r;
    }
    std::vector<lsq_float> x(n), y(n), unweighted(n, 1.0L / n), weighted(n);
    lsq_float inverse_sum = 0;
    for (std::size_t i = 0; i < n; ++i) {
        x[i] = static_cast<lsq_float>(h[i] / h[finest]);  // relative step size, 1 on the finest level
        y[i] = static_cast<lsq_float>((phi[i] - phi[finest]) / scale);
        inverse_sum += 1 / x[i];
    }
    for (std::size_t i = 0; i < n; ++i) weighted[i] = (1 / x[i]) / inverse_sum;
    std::vector<lsq_float> xs(n);  // x^s: the fits 1, 2, 12 are polynomials in it
    for (std::size_t i = 0; i < n; ++i) xs[i] = unit == 1 ? x[i] : std::pow(x[i], unit);

    struct Candidate {
        detail::FitResult fit;
        LsqFit kind;
        bool weighted;
    };
    std::vector<Candidate> polynomial;
    for (LsqFit kind : {LsqFit::first, LsqFit::second, LsqFit::first_second}) {
        if (three_levels && kind == LsqFit::first_second) continue;
        for (bool w : {false, true}) polynomial.push_back({detail::polynomial_fit(xs, y, w ? weighted : unweighted, kind), kind, w});
    }
    const Candidate re_plain{three_levels ? detail::FitResult{} : detail::re_fit(x, y, unweighted), LsqFit::re, false};
    const Candidate re_weighted{three_levels ? detail::FitResult{} : detail::re_fit(x, y, weighted), LsqFit::re, true};

    // The observed order: the RE fit with the smaller sigma.
    const Candidate* re = nullptr;
    for (const Candidate* c : {&re_plain, &re_weighted})
        if (c->fit.valid && (!re || c->fit.sigma < re->fit.sigma)) re = c;
    lsq_float p = 0;
    if (re) {
        p = re->fit.p;
        r.p = Real(p);
        r.p_established = p > 0 && !re->fit.at_edge;
    }
    auto best_of = [&](std::initializer_list<LsqFit> kinds) -> const Candidate* {
        const Candidate* best = nullptr;
        for (const Candidate& c : polynomial) {
            if (!c.fit.valid) continue;
            bool wanted = false;
            for (LsqFit k : kinds) wanted = wanted || k == c.kind;
            if (wanted && (!best || c.fit.sigma < best->fit.sigma)) best = &c;
        }
        return best;
    };
    const Candidate* chosen = nullptr;
    if (three_levels) {
        chosen = best_of({LsqFit::second});
        r.branch = "three levels: the fit 2 with the formal order alone (fitting p needs four), F_s = 3";
    } else if (r.p_established && p >= 0.5L * unit && p <= 2 * unit) {
        chosen = re;
        r.branch = formal_order ? "0.5 s <= p <= p_th: the RE fit" : "0.5 <= p <= 2: the RE fit";
    } else if (r.p_established && p > 2 * unit) {
        chosen = best_of({LsqFit::first, LsqFit::second});
        r.branch = formal_order ? "p > p_th: the best of the fits 1 and 2" : "p > 2: the best of the fits 1 and 2";
    } else {
        chosen = best_of({LsqFit::first, LsqFit::second, LsqFit::first_second});
        r.branch = r.p_established ? (formal_order ? "p < 0.5 s: the best of the fits 1, 2 and 12"
                                                   : "p < 0.5: the best of the fits 1, 2 and 12")
                                   : "p not established (anomalous data): the best of the fits 1, 2 and 12";
    }
    if (!chosen) {
        r.note = "no fit could be computed";
        return r;
    }
    r.fit = chosen->kind;
    r.weighted = chosen->weighted;
    const lsq_float sigma = chosen->fit.sigma;
    const lsq_float epsilon = std::fabs(chosen->fit.fitted[finest] - chosen->fit.phi0);
    const lsq_float deviation = std::fabs(y[finest] - chosen->fit.fitted[finest]);
    lsq_float lo = y[0], hi = y[0];
    for (lsq_float v : y) {
        lo = std::min(lo, v);
        hi = std::max(hi, v);
    }
    const lsq_float range = (hi - lo) / static_cast<lsq_float>(n - 1);
    const bool reliable = !three_levels && r.p_established && p >= 0.5L * unit && p < 2.1L * unit && sigma < range;
    const lsq_float safety = reliable ? 1.25L : 3.0L;
    lsq_float u;
    if (sigma < range)
        u = safety * epsilon + sigma + deviation;
    else
        u = 3 * (sigma / range) * (epsilon + sigma + deviation);
    r.phi0 = finite_or_na(Real(phi[finest] + scale * Real(chosen->fit.phi0)));
    r.sigma = finite_or_na(Real(scale * Real(sigma)));
    r.data_range = finite_or_na(Real(scale * Real(range)));
    r.safety_factor = Real(safety);
    r.epsilon = finite_or_na(Real(scale * Real(epsilon)));
    r.deviation = finite_or_na(Real(scale * Real(deviation)));
    r.uncertainty = finite_or_na(Real(scale * Real(u)));
    return r;
}

}  // namespace rre
