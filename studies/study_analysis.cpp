#include "study_analysis.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <set>

#include "errors.hpp"
#include "format/table_text.hpp"

namespace studies {

const Cell* Triangle::find(long Np, int m) const {
    const Cell* c = output.find(Np, m);
    return c ? &cells[static_cast<std::size_t>(c - output.cells().data())] : nullptr;
}

std::vector<long> Triangle::levels() const { return output.levels(); }

int Triangle::max_m() const { return output.max_m(); }

Triangle triangle_from(report::Table table) {
    if (!table.has("diagnosis")) table.column("diagnosis");  // InputError naming the columns it has
    Triangle t;
    t.source = table.source;
    t.output = report::RreOutput::from(std::move(table));
    t.cells = t.output.cells();
    return t;
}

Triangle read_triangle(const std::string& path) { return triangle_from(report::read_table(path)); }

const Cell* roundoff_onset(const Triangle& t) {
    for (const Cell& c : t.cells)  // file order: by level, then m
        if (c.diagnosis == "roundoff") return &c;
    return nullptr;
}

const Cell* smallest_ok_error(const Triangle& t) {
    const Cell* best = nullptr;
    for (const Cell& c : t.cells)
        if (c.diagnosis == "ok" && c.abs_error && (!best || *c.abs_error < *best->abs_error)) best = &c;
    return best;
}

std::vector<const Cell*> closest_ok_orders(const Triangle& t, Number p0, Number dp) {
    using std::abs;
    std::vector<const Cell*> out(static_cast<std::size_t>(std::max(t.max_m() + 1, 0)), nullptr);
    for (const Cell& c : t.cells) {
        if (c.diagnosis != "ok" || !c.p_E) continue;
        const Number p_m = a_priori_order(c.m, p0, dp);
        const Cell*& best = out[static_cast<std::size_t>(c.m)];
        if (!best || abs(*c.p_E - p_m) < abs(*best->p_E - p_m)) best = &c;
    }
    return out;
}

const Cell* highest_order_obtained(const Triangle& t, Number p0, Number dp) {
    report::OrderCriterion criterion;
    criterion.p0 = p0;
    criterion.dp = dp;
    criterion.tolerance = Number(1) / 10;  // measured data without an exact reference: the fixed reading
    const auto entries = report::obtained_orders(report::order_samples(t.output, "p_E"), t.max_m(), criterion);
    const report::OrderAtM* last = nullptr;
    for (const auto& e : entries)
        if (e.obtained) last = &e;
    return last ? t.find(last->decided_Np, last->m) : nullptr;
}

std::optional<Number> highest_order(const Triangle& t, Number p0, Number dp) {
    report::OrderCriterion criterion;
    criterion.p0 = p0;
    criterion.dp = dp;
    criterion.tolerance = Number(1) / 10;  // measured data without an exact reference: the fixed reading
    const auto orders = report::orders_of(report::obtained_orders(report::order_samples(t.output, "p_E"), t.max_m(), criterion));
    if (orders.empty()) return std::nullopt;
    return orders.back();
}

const Cell* stays_ok_from(const Triangle& t, int m) {
    const Cell* from = nullptr;
    for (const Cell& c : t.cells) {
        if (c.m != m || c.diagnosis == "NA") continue;
        if (c.diagnosis != "ok") from = nullptr;
        else if (!from) from = &c;
    }
    return from;
}

std::map<std::string, int> diagnosis_counts(const Triangle& t) {
    std::map<std::string, int> counts;
    for (const char* name : {"ok", "roundoff", "oscillating", "non-asymptotic", "divergent", "NA"}) counts[name] = 0;
    for (const Cell& c : t.cells) ++counts[c.diagnosis];
    return counts;
}

std::vector<std::pair<long, std::optional<Number>>> smallest_error_per_level(const Triangle& t) {
    std::vector<std::pair<long, std::optional<Number>>> out;
    for (const Cell& c : t.cells) {
        if (out.empty() || out.back().first != c.Np) out.emplace_back(c.Np, std::nullopt);
        auto& best = out.back().second;
        if (c.abs_error && (!best || *c.abs_error < *best)) best = c.abs_error;
    }
    return out;
}

std::string roundoff_verdict(Number ratio, Number close, Number far) {
    using std::abs;
    if (!std::isfinite(ratio)) return "noise";
    if (abs(ratio - 1) <= close) return "discretization";
    if (ratio > far || ratio < 1 / far) return "noise";
    return "mixed";
}

std::string number_text(Number x) {
    if (!std::isfinite(x)) return "NA";
    if (x == 0) return "0";
    return levels::scientific_text(x, 7);
}

std::string number_text(const std::optional<Number>& x) { return x ? number_text(*x) : std::string("NA"); }

}  // namespace studies
