// The noise model of rre (docs/levels-format.md, "Noise"): how much of a difference between levels
// can be noise, from two sources.
//
// A priori, from the digits: every input value carries relative representation noise eps_in (the
// caller chooses it from the digits the file carries), propagated through the steps as a
// first-order worst-case bound (Cell::noise, triangle.hpp) and scaled by the safety factor
// Settings::noise_factor. This is only a lower bound: a solver adds its own round-off, and data
// may carry noise far above their digits.
//
// From the data: every V[g][m] is a linear combination of the inputs V[j][0]; with independent
// noise of standard deviation sigma in each input, V[g][m] and D[g][m] = V[g][m] - V[g-1][m] carry
// sigma times the 2-norms of their coefficients (Cell::value_spread, difference_spread). The
// estimate of sigma per level (estimate_noise_level) comes from how the differences scatter where
// they stop following the error expansion; a truncation error, including one that an absent term
// leaves behind, follows it and is never counted.
#pragma once

#include <algorithm>
#include <cmath>
#include <optional>
#include <vector>

#include "triangle.hpp"

namespace rre {

namespace noise {

// A difference is noise when it is at most this multiple of the estimated standard deviation of
// its noise (about four standard deviations of a normal variable: a one-in-15000 event).
template <class Real>
Real standard_deviations() {
    return Real(4);
}

// An irregular cell (estimate_noise_level) is dismissed when a finer level of its column shows a
// normalized difference this many times below the cell's excess (noise does not fall so far under
// refinement; for a normal variable the chance is about one in 80)...
template <class Real>
Real single_drop() {
    return Real(64);
}
// ...or two consecutive finer levels this many times below it (one in 100 for independent normals).
template <class Real>
Real double_drop() {
    return Real(8);
}

}  // namespace noise

namespace detail {

// The coefficients of one V[g][m] on the inputs V[0..G-1][0]: values[i] is the weight of input
// `first + i`. V[g][m] depends on the inputs g - m .. g only, so that is all a cell holds. Empty
// where the cell has no value.
template <class Real>
struct Weights {
    int first = 0;
    std::vector<Real> values;
    bool empty() const { return values.empty(); }
    // The weight of input j (0 outside the support).
    Real at(int j) const {
        return j >= first && j < first + static_cast<int>(values.size()) ? values[j - first] : Real(0);
    }
};

// The coefficients of every V[g][m], from the step ratios:
// w[g][m] = w[g][m-1] + (w[g][m-1] - w[g-1][m-1]) / (r[g][m] - 1), w[g][0] = e_g.
// Computed one column at a time, since every use takes a column: column(m) holds w[g][m] for every
// g, and only it and the column before are kept, each cell over its support. That is O(G m)
// numbers at a time; every cell's full vector would be G^3 / 2 (4 GB at 800 levels in binary128).
// Columns are cheapest in increasing order; asking for an earlier column recomputes from column 0.
template <class Real>
class Coefficients {
public:
    explicit Coefficients(const Triangle<Real>& t) : t_(&t) {}

    // w[g][m] for g = 0 .. G-1 (empty where the cell does not exist or has no value).
    const std::vector<Weights<Real>>& column(int m) const {
        if (m < m_) {
            m_ = -1;
            current_.clear();
        }
        while (m_ < m) advance();
        return current_;
    }

private:
    void advance() const {
        const std::vector<std::vector<Cell<Real>>>& cells = t_->cells;
        const int G = static_cast<int>(cells.size());
        const int m = ++m_;
        previous_.swap(current_);
        current_.assign(G, Weights<Real>{});
        for (int g = 0; g < G; ++g) {
            if (m >= static_cast<int>(cells[g].size())) continue;
            const Cell<Real>& cell = cells[g][m];
            if (!cell.value) continue;
            if (m == 0) {
                current_[g].first = g;
                current_[g].values.assign(1, Real(1));
                continue;
            }
            const Weights<Real>& fine = previous_[g];
            const Weights<Real>& coarse = previous_[g - 1];
            if (fine.empty() || coarse.empty() || !cell.step_ratio) continue;
            const Real r1 = *cell.step_ratio - 1;
            const int first = std::min(fine.first, coarse.first);
            const int last = std::max(fine.first + static_cast<int>(fine.values.size()),
                                      coarse.first + static_cast<int>(coarse.values.size()));
            Weights<Real>& out = current_[g];
            out.first = first;
            out.values.resize(static_cast<std::size_t>(last - first));
            for (int j = first; j < last; ++j) {
                const Real f = fine.at(j);
                out.values[j - first] = f + (f - coarse.at(j)) / r1;
            }
        }
    }

    const Triangle<Real>* t_;
    mutable int m_ = -1;
    mutable std::vector<Weights<Real>> current_, previous_;
};

template <class Real>
Coefficients<Real> coefficients(const Triangle<Real>& t) {
    return Coefficients<Real>(t);
}

// ||a - b|| (b may be empty: ||a||), over the inputs in increasing order: the terms outside both
// supports are zeros and change no sum.
template <class Real>
Real euclidean_distance(const Weights<Real>& a, const Weights<Real>& b) {
    using std::sqrt;
    const int a_last = a.first + static_cast<int>(a.values.size());
    const int first = b.empty() ? a.first : std::min(a.first, b.first);
    const int last = b.empty() ? a_last : std::max(a_last, b.first + static_cast<int>(b.values.size()));
    Real sum = 0;
    for (int j = first; j < last; ++j) {
        const Real x = b.empty() ? a.at(j) : Real(a.at(j) - b.at(j));
        sum += x * x;
    }
    return Real(sqrt(sum));
}

// value_spread and difference_spread of every cell with a value.
template <class Real>
void set_spreads(Triangle<Real>& t, const Coefficients<Real>& w) {
    std::size_t columns = 0;
    for (const auto& level : t.cells) columns = std::max(columns, level.size());
    for (std::size_t m = 0; m < columns; ++m) {
        const std::vector<Weights<Real>>& wm = w.column(static_cast<int>(m));
        for (std::size_t g = 0; g < t.cells.size(); ++g) {
            if (m >= t.cells[g].size() || wm[g].empty()) continue;
            Cell<Real>& cell = t.cells[g][m];
            cell.value_spread = euclidean_distance(wm[g], Weights<Real>{});
            if (g > 0 && !wm[g - 1].empty()) cell.difference_spread = euclidean_distance(wm[g], wm[g - 1]);
        }
    }
}

}  // namespace detail

// Estimated standard deviation of the noise in the input values, per level, from the known-order
// triangle `known` (every column, spreads set). The steps:
//
// 1. A cell (g, m) with two differences D1 = D[g-1][m], D2 = D[g][m] (D2 non-zero) is irregular
//    when they differ in sign, or when D2 does not shrink (|D2| >= |D1|, D1 may be zero) and the
//    growth is not steady: it does not go on with the same sign at a neighbouring level of the
//    column (at the corner of the triangle: in the column before, at the same level). A truncation
//    error does neither once it is asymptotic, whatever its order, and an absent term leaves a
//    smaller difference, not a larger one; noise does both half the time. Steady growth over
//    three differences is a divergent scheme, which the diagnosis reports as such, and a
//    difference that shrinks too slowly (an order lower than assumed) is non-asymptotic: neither
//    is noise.
// 2. Its excess is the part of D2 the order p_m does not explain, per unit noise:
//    e = |D2 - D1 / R(p_m)| / difference_spread. The cell is dismissed when a finer level g' > g
//    of column m has |D[g'][m]| / difference_spread < e / 64, or two consecutive finer levels
//    < e / 8: noise does not decrease under refinement, a pre-asymptotic or oscillating truncation
//    error does.
// 3. The levels g-1 and g of every remaining irregular cell are noise-dominated in column m. For every
//    two such levels j < k of a column, |V[k][m] - V[j][m]| / ||w_k - w_j|| (w the coefficients
//    on the inputs) is a sample of the noise at levels k and k-1. Pairs that are not neighbours
//    enter too, so that the scatter over a run of noisy levels counts, not only its steps.
// 4. sigma_g is the largest sample at levels <= g: noise is taken not to decrease under
//    refinement (a solver's round-off grows with the number of unknowns).
template <class Real>
std::vector<Real> estimate_noise_level(const Triangle<Real>& known, const detail::Coefficients<Real>& w,
                                       const Settings<Real>& settings) {
    using std::abs;
    using std::max;
    using std::sqrt;
    const int G = static_cast<int>(known.cells.size());
    auto normalized = [&](int g, int m) -> std::optional<Real> {
        if (!detail::cell_exists(known, g, m) || !detail::cell_exists(known, g - 1, m)) return std::nullopt;
        const auto& f = known.cells[g][m];
        const auto& c = known.cells[g - 1][m];
        if (!f.value || !c.value || !(f.difference_spread > 0)) return std::nullopt;
        return Real(abs(*f.value - *c.value) / f.difference_spread);
    };
    // D[g][m] where both values exist.
    auto difference = [&](int g, int m) -> std::optional<Real> {
        if (!detail::cell_exists(known, g, m) || !detail::cell_exists(known, g - 1, m)) return std::nullopt;
        const auto& f = known.cells[g][m];
        const auto& c = known.cells[g - 1][m];
        if (!f.value || !c.value) return std::nullopt;
        return Real(*f.value - *c.value);
    };
    // Non-zero D[g-1][m], D[g][m] of one sign, the second not smaller. Asked up to four times per
    // cell, and with a varying spacing each answer costs a leading-term model: kept.
    std::vector<std::vector<signed char>> grows_known(G, std::vector<signed char>(G, -1));
    auto grows = [&](int g, int m) {
        if (g >= 0 && g < G && grows_known[g][m] >= 0) return grows_known[g][m] == 1;
        const std::optional<Real> d1 = difference(g - 1, m), d2 = difference(g, m);
        const bool answer = d1 && d2 && *d1 != 0 && *d2 != 0 && detail::same_sign(*d1, *d2) &&
                            detail::differences_grow(known, m, g, *d1, *d2);
        if (g >= 0 && g < G) grows_known[g][m] = answer ? 1 : 0;
        return answer;
    };
    // Steady growth: a growing cell whose growth goes on at a neighbouring level of its column,
    // or (at the corner of the triangle, where the column has no neighbour) whose cell in the
    // column before is steady.
    std::vector<std::vector<bool>> steady(G, std::vector<bool>(G, false));
    for (int m = 0; m < G; ++m)
        for (int g = m + 2; g < G; ++g)
            steady[g][m] = grows(g, m) && (grows(g - 1, m) || grows(g + 1, m) || (m > 0 && steady[g][m - 1]));
    std::vector<Real> level(G, Real(0));
    for (int m = 0; m < G; ++m) {
        std::vector<bool> noisy(G, false);
        for (int g = m + 2; g < G; ++g) {
            const std::optional<Real> dd1 = difference(g - 1, m), dd2 = difference(g, m);
            if (!dd1 || !dd2 || !(known.cells[g][m].difference_spread > 0)) continue;
            const Real d1 = *dd1, d2 = *dd2;
            if (d2 == 0) continue;  // nothing to measure; a zero D1 under a non-zero D2 is growth
            const bool sign_change = d1 != 0 && !detail::same_sign(d1, d2);
            const bool growth = d1 == 0 || grows(g, m);  // d1, d2 non-zero here: grows' own test
            if (!sign_change && !(growth && !steady[g][m])) continue;
            const Real p = settings.order(m);
            const auto& c2 = known.cells[g][m];
            const std::optional<Real> predicted = detail::difference_ratio(known, m, g, p);
            if (!predicted || *predicted == 0) continue;
            const Real excess = abs(d2 - d1 / *predicted) / c2.difference_spread;
            bool dismissed = false;
            for (int finer = g + 1; finer < G && !dismissed; ++finer) {
                const std::optional<Real> z = normalized(finer, m);
                if (!z) break;
                if (*z < excess / noise::single_drop<Real>()) dismissed = true;
                const std::optional<Real> next = normalized(finer + 1, m);
                if (next && *z < excess / noise::double_drop<Real>() && *next < excess / noise::double_drop<Real>())
                    dismissed = true;
            }
            if (!dismissed) noisy[g - 1] = noisy[g] = true;
        }
        std::vector<int> run;
        const auto& wm = w.column(m);
        for (int g = 0; g < G; ++g)
            if (noisy[g] && !wm[g].empty()) run.push_back(g);
        for (std::size_t a = 0; a < run.size(); ++a)
            for (std::size_t b = a + 1; b < run.size(); ++b) {
                const Real spread = detail::euclidean_distance(wm[run[b]], wm[run[a]]);
                if (!(spread > 0)) continue;
                const int k = run[b];
                const Real sample = abs(*known.cells[k][m].value - *known.cells[run[a]][m].value) / spread;
                level[k] = max(level[k], sample);
                level[k - 1] = max(level[k - 1], sample);
            }
    }
    for (int g = 1; g < G; ++g) level[g] = max(level[g], level[g - 1]);
    return level;
}

namespace detail {

// The noise level of D[g][m] = V[g][m] - V[g-1][m]: the larger of the a-priori bound (safety
// factor times the two propagated representation-noise bounds) and four standard deviations of
// the estimated noise at level g.
template <class Real>
Real difference_noise(const Triangle<Real>& t, const Settings<Real>& settings, int g, int m) {
    using std::max;
    const Cell<Real>& fine = t.cells[g][m];
    const Cell<Real>& coarse = t.cells[g - 1][m];
    const Real sigma = g < static_cast<int>(t.noise_level.size()) ? t.noise_level[g] : Real(0);
    return max(Real(settings.noise_factor * (fine.noise + coarse.noise)),
               Real(noise::standard_deviations<Real>() * sigma * fine.difference_spread));
}

// The noise level of the value V[g][m] itself: the a-priori bound, or four standard deviations
// of the noise the data show at the finest level, whichever is larger. The finest level's, not
// level g's: noise is taken not to decrease under refinement, so no level carries more than the
// finest, and the noise of a level can hide from its differences when a neighbouring level
// carries nearly the same (a difference sees only what changes). An uncertainty needs an upper
// bound on the noise; the diagnosis, which asks whether a difference could be noise, a lower one.
template <class Real>
Real value_noise(const Triangle<Real>& t, const Settings<Real>& settings, int g, int m) {
    using std::max;
    const Cell<Real>& cell = t.cells[g][m];
    const Real sigma = t.noise_level.empty() ? Real(0) : t.noise_level.back();
    return max(Real(settings.noise_factor * cell.noise),
               Real(noise::standard_deviations<Real>() * sigma * cell.value_spread));
}

}  // namespace detail

}  // namespace rre
