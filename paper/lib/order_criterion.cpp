#include "order_criterion.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <map>
#include <stdexcept>

#include "layout.hpp"

namespace report {

std::vector<OrderSample> order_samples(const RreOutput& output, const std::string& column) {
    std::vector<OrderSample> samples;
    const bool p_U = column == "p_U";
    if (!p_U && column != "p_E") throw std::invalid_argument("order column must be p_U or p_E, not " + column);
    output.table().column(column);  // InputError when absent
    for (const RreCell& c : output.cells()) {
        const auto& v = p_U ? c.p_U : c.p_E;
        if (v) samples.push_back({c.Np, c.level, c.m, *v, 0});
    }
    return samples;
}

OrderCriterion fixed_tolerance(Number tolerance, Number p0, Number dp) {
    OrderCriterion c;
    c.p0 = p0;
    c.dp = dp;
    c.tolerance = tolerance;
    return c;
}

std::map<int, Number> exact_limits(const std::vector<OrderSample>& exact, const OrderCriterion& c) {
    std::map<int, std::vector<const OrderSample*>> by_m;
    for (const OrderSample& s : exact) by_m[s.m].push_back(&s);
    std::map<int, Number> limits;
    for (auto& [m, list] : by_m) {
        if (list.size() < 2) continue;
        std::sort(list.begin(), list.end(), [](const OrderSample* a, const OrderSample* b) { return a->level < b->level; });
        const Number finest = list.back()->value, before = list[list.size() - 2]->value;
        const Number P = c.p0 + Number(std::lround((finest - c.p0) / c.dp)) * c.dp;
        const Number half = c.dp / 2;
        if (std::fabs(finest - P) < half && std::fabs(before - P) < half && std::fabs(finest - P) <= std::fabs(before - P))
            limits[m] = P;
    }
    return limits;
}

void attach_drift(std::vector<OrderSample>& samples, const std::vector<OrderSample>& exact, const OrderCriterion& c) {
    const std::map<int, Number> limits = exact_limits(exact, c);
    std::map<std::pair<long, int>, Number> exact_value;
    for (const OrderSample& s : exact) exact_value[{s.Np, s.m}] = s.value;
    for (OrderSample& s : samples) {
        const auto limit = limits.find(s.m);
        const auto value = exact_value.find({s.Np, s.m});
        if (limit == limits.end() || value == exact_value.end()) {
            s.drift = s.limit = std::numeric_limits<Number>::quiet_NaN();
            continue;
        }
        s.limit = limit->second;
        s.drift = std::fabs(value->second - limit->second);
    }
}

namespace {

// Does sample s count as a hit of P under the criterion and the rule?
bool hits(const OrderSample& s, Number P, HitRule rule, const OrderCriterion& c) {
    const Number d = std::fabs(s.value - P);
    if (c.tolerance) {
        switch (rule) {
            case HitRule::as_measured: return d <= *c.tolerance;
            case HitRule::guaranteed: return d + s.spread <= *c.tolerance;
            case HitRule::possible: return std::max(d - s.spread, Number(0)) <= *c.tolerance;
        }
        return false;
    }
    if (!std::isfinite(s.drift) || !std::isfinite(s.spread)) return false;
    const Number band = s.spread + s.drift;
    if (!(band < c.dp / 2)) return false;
    switch (rule) {
        case HitRule::as_measured: return d <= band;
        case HitRule::guaranteed: return d + s.spread <= band;
        case HitRule::possible: return d - s.spread <= band;
    }
    return false;
}

// The criterion at m with the admissible orders P = p0 + k dp, k >= k_min (k_only >= 0: only that k).
OrderAtM decide(const std::vector<OrderSample>& samples, int m, long k_min, long k_only, const OrderCriterion& c,
                HitRule rule) {
    OrderAtM entry;
    entry.m = m;
    std::map<long, std::vector<const OrderSample*>> hits_of;
    Number closest = std::numeric_limits<Number>::infinity();
    for (const OrderSample& s : samples) {
        if (s.m != m) continue;
        entry.any_value = true;
        const Number guide = !c.tolerance && std::isfinite(s.limit) ? s.limit : s.value;
        long k = k_only >= 0 ? k_only : std::lround((guide - c.p0) / c.dp);
        if (k < k_min) k = k_min;
        const Number P = c.p0 + Number(k) * c.dp;
        if (hits(s, P, rule, c)) hits_of[k].push_back(&s);
        const Number d = std::fabs(s.value - P);
        if (d < closest) {
            closest = d;
            entry.decided_Np = s.Np;
            entry.decided_value = s.value;
            entry.decided_target = P;
            entry.decided_spread = s.spread;
            entry.decided_drift = s.drift;
        }
    }
    long best_k = -1;
    int best_run = 0;
    std::size_t best_count = 0;
    for (auto& [k, list] : hits_of) {
        std::sort(list.begin(), list.end(), [](const OrderSample* a, const OrderSample* b) { return a->level < b->level; });
        int run = 1, longest = 1;
        for (std::size_t i = 1; i < list.size(); ++i) {
            run = list[i]->level == list[i - 1]->level + 1 ? run + 1 : 1;
            longest = std::max(longest, run);
        }
        if (longest > best_run || (longest == best_run && list.size() > best_count)) {
            best_k = k;
            best_run = longest;
            best_count = list.size();
        }
    }
    if (best_k >= 0) {
        entry.obtained = true;
        entry.order = c.p0 + Number(best_k) * c.dp;
        entry.run = best_run;
        Number nearest = std::numeric_limits<Number>::infinity();
        entry.pre_asymptotic = !c.tolerance;
        for (const OrderSample* s : hits_of[best_k]) {
            entry.hits.push_back(s->Np);
            if (!(s->drift > s->spread)) entry.pre_asymptotic = false;
            const Number d = std::fabs(s->value - entry.order);
            if (d < nearest) {
                nearest = d;
                entry.decided_Np = s->Np;
                entry.decided_value = s->value;
                entry.decided_target = entry.order;
                entry.decided_spread = s->spread;
                entry.decided_drift = s->drift;
            }
        }
    }
    return entry;
}

}  // namespace

std::vector<OrderAtM> obtained_orders(const std::vector<OrderSample>& samples, int max_m, const OrderCriterion& c,
                                      HitRule rule) {
    std::vector<OrderAtM> result;
    long k_min = 0;
    for (int m = 0; m <= max_m; ++m) {
        OrderAtM entry = decide(samples, m, k_min, -1, c, rule);
        result.push_back(entry);
        if (!entry.obtained) break;
        k_min = std::lround((entry.order - c.p0) / c.dp);
    }
    return result;
}

OrderAtM order_at(const std::vector<OrderSample>& samples, int m, Number P, const OrderCriterion& c, HitRule rule) {
    const long k = std::lround((P - c.p0) / c.dp);
    return decide(samples, m, k, k, c, rule);
}

std::vector<Number> orders_of(const std::vector<OrderAtM>& entries) {
    std::vector<Number> orders;
    for (const auto& e : entries)
        if (e.obtained) orders.push_back(e.order);
    return orders;
}

bool is_prefix(const std::vector<Number>& a, const std::vector<Number>& b) {
    return a.size() <= b.size() && std::equal(a.begin(), a.end(), b.begin());
}

std::string set_text(const std::vector<Number>& orders, const std::string& separator) {
    std::string text;
    for (const Number p : orders) text += (text.empty() ? "" : separator) + order_text(p);
    return "{" + text + "}";
}

std::string a_priori_text(const OrderCriterion& c, const std::string& separator) {
    std::string text = "{";
    for (int k = 0; k < 4; ++k) text += order_text(c.p0 + Number(k) * c.dp) + separator;
    return text + "...}";
}

std::vector<std::string> evidence_lines(const std::vector<OrderAtM>& entries, const std::string& column) {
    std::vector<std::string> lines;
    for (const auto& e : entries) {
        std::string line = "m=" + std::to_string(e.m) + ": ";
        if (e.obtained) {
            line += column + " = " + order_text(e.order) + " at Np =";
            for (std::size_t i = 0; i < e.hits.size(); ++i) line += (i ? ", " : " ") + std::to_string(e.hits[i]);
            line += " (" + std::to_string(e.hits.size()) + (e.hits.size() == 1 ? " level" : " levels") +
                    "; closest " + fixed_text(e.decided_value, 3) + " at Np = " + std::to_string(e.decided_Np) + ")";
        } else if (!e.any_value) {
            line += "no " + column + " value (NA or no row at every level): not obtained";
        } else {
            line += "not obtained: closest " + column + " = " + fixed_text(e.decided_value, 3) + " at Np = " +
                    std::to_string(e.decided_Np) + ", " + fixed_text(std::fabs(e.decided_value - e.decided_target), 3) +
                    " from " + order_text(e.decided_target);
        }
        lines.push_back(line);
    }
    return lines;
}

std::vector<std::string> criterion_text(const OrderCriterion& c) {
    if (c.tolerance)
        return {
            "Criterion (fixed tolerance " + order_text(*c.tolerance) + ", a reported parameter): an order P is obtained at m when the",
            "a-posteriori order at m (p_U, Eq. 35; p_E, Eq. 25) is within " + order_text(*c.tolerance) +
                " of P at one level or more, P a true order " + a_priori_text(c, ", "),
            "(Eq. 6, 34) and at least the order obtained at m-1; a set stops at the first m without one.",
        };
    return {
        "Criterion (the data's band): at extrapolation m the exact-arithmetic sequence of p (p_U of the apparent-order",
        "RRE, Eq. 35; p_E of the known-order RRE, Eq. 25) converges to a true order P_m of " + a_priori_text(c, ", ") +
            " (Eq. 6, 34),",
        "the one nearest p at the finest level, when the two finest values lie within dp/2 = " + order_text(c.dp / 2) +
            " of it and the finer is nearer.",
        "At a cell, d = |p_exact - P_m| is the pre-asymptotic drift and u the uncertainty of the measured p (binary128:",
        "our derived bound on p; exact arithmetic: 0). P_m is obtained at the cell when |p - P_m| <= u + d and",
        "u + d < dp/2 (the cell tells P_m from P_m +- dp); at m when obtained at one level or more and at least the",
        "order obtained at m-1; a set stops at the first m without it. A hit is pre-asymptotic when d > u.",
    };
}

std::string criterion_latex(const OrderCriterion& c) {
    std::string set = a_priori_text(c, ", ");
    set = "\\{" + set.substr(1, set.size() - 5) + "\\dots\\}";
    if (c.tolerance)
        return "With a fixed tolerance " + order_text(*c.tolerance) + " (a reported parameter), an order $P$ counts as "
               "obtained at extrapolation $m$ when the a-posteriori order at $m$ is within " + order_text(*c.tolerance) +
               " of $P$ at one level or more, $P \\in " + set + "$ and at least the order obtained at $m-1$.";
    return "At extrapolation $m$ the exact-arithmetic sequence of the a-posteriori order $p$ ($p_U$ of the "
           "apparent-order RRE, $p_E$ of the known-order RRE) converges to a true order $P_m \\in " + set +
           "$: the one nearest $p$ at the finest level, when the two finest values lie within $\\Delta p/2 = " +
           order_text(c.dp / 2) + "$ of it and the finer is nearer. At a cell, $d = |p_{\\text{exact}} - P_m|$ is the "
           "pre-asymptotic drift and $u$ the uncertainty of the measured $p$ (binary128: our derived bound on $p$; exact "
           "arithmetic: 0). $P_m$ is obtained at the cell when $|p - P_m| \\le u + d$ and $u + d < \\Delta p/2$ (the "
           "cell tells $P_m$ from $P_m \\pm \\Delta p$); it is obtained at $m$ when obtained at one level or more and "
           "at least the order obtained at $m-1$, and a set stops at the first $m$ without it. A hit is "
           "\\emph{pre-asymptotic} when $d > u$.";
}

}  // namespace report
