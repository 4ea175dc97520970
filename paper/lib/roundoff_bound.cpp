#include "roundoff_bound.hpp"

#include <cmath>
#include <limits>

#include "report_number.hpp"
#include "errors.hpp"

namespace report {

Number binary128_epsilon() { return std::ldexp(Number(1), -112); }

Number analytical_bound(Number psi) {
    const Number a = std::fabs(psi);
    return a == 0 ? binary128_epsilon() * std::numeric_limits<Number>::min()
                  : 2 * binary128_epsilon() * a * (1 + std::fabs(std::log(a)));
}

std::map<long, Number> level_departures(const Table& ours, const Table& exact, const std::string& column) {
    std::map<long, std::string> exact_by_level;
    for (std::size_t r = 0; r < exact.rows.size(); ++r) exact_by_level[std::stol(exact.cell(r, "Np"))] = exact.cell(r, column);
    std::map<long, Number> departures;
    for (std::size_t r = 0; r < ours.rows.size(); ++r) {
        const long Np = std::stol(ours.cell(r, "Np"));
        const auto found = exact_by_level.find(Np);
        if (found == exact_by_level.end())
            throw levels::InputError(exact.source, 0, "no level Np = " + std::to_string(Np) + " (it is in " + ours.source +
                                                          "): give the reference the same levels");
        const Decimal a = decimal_or_throw(ours.cell(r, column), ours.source + ", " + column);
        const Decimal b = decimal_or_throw(found->second, exact.source + ", " + column);
        departures[Np] = to_long_double(absolute(subtract(a, b)));
    }
    return departures;
}

namespace {

constexpr Number unbounded = std::numeric_limits<Number>::infinity();

}  // namespace

RoundoffBound::RoundoffBound(const RreOutput& exact, Orders orders, const std::map<long, Number>& departures,
                             Number analytical, Number p0, Number dp) {
    const Number eps = binary128_epsilon();
    const Number ln2 = std::log(Number(2));
    const auto& levels = exact.levels();
    // Exact values as decimals, for exact differences.
    std::map<std::pair<std::size_t, int>, Decimal> value;
    for (const RreCell& c : exact.cells()) {
        const std::string& t = exact.table().rows[c.row][exact.table().column("value")];
        if (const auto d = parse_decimal(t)) value[{c.level, c.m}] = *d;
    }
    const auto difference = [&](std::size_t i, std::size_t j, int m) -> std::optional<Number> {
        const auto a = value.find({i, m}), b = value.find({j, m});
        if (a == value.end() || b == value.end()) return std::nullopt;
        return std::fabs(to_long_double(subtract(a->second, b->second)));
    };
    std::map<std::pair<std::size_t, int>, CellBound> by_index;
    const auto bound_of = [&](std::size_t i, int m) -> const CellBound* {
        const auto found = by_index.find({i, m});
        return found == by_index.end() ? nullptr : &found->second;
    };
    for (const RreCell& c : exact.cells()) {  // by level, then m: every input of a cell comes first
        const std::size_t i = c.level;
        CellBound b;
        if (c.m == 0) {
            const auto d = departures.find(c.Np);
            if (d == departures.end())
                throw levels::InputError(exact.source(), 0, "no level departure for Np = " + std::to_string(c.Np));
            const auto v = value.find({i, 0});
            b.value = d->second + (v == value.end() ? 0 : eps * std::fabs(to_long_double(v->second)));
        } else {
            const CellBound* fine = bound_of(i, c.m - 1);
            const CellBound* coarse = i > 0 ? bound_of(i - 1, c.m - 1) : nullptr;
            const auto v = value.find({i, c.m});
            b.value = unbounded;
            if (fine && coarse && v != value.end()) {
                Number p = p0 + Number(c.m - 1) * dp;
                Number order_term = 0;
                bool usable = true;
                if (orders == Orders::apparent) {
                    const RreCell* previous = exact.find(c.Np, c.m - 1);
                    const auto D = difference(i, i - 1, c.m - 1);
                    if (!previous || !previous->p_U || !(*previous->p_U > 0) || !fine->p_U || !D || *fine->p_U >= 1) {
                        usable = false;
                    } else {
                        p = *previous->p_U;
                        const Number r = std::pow(Number(2), p);
                        order_term = *D * r * ln2 / ((r - 1) * (r - 1)) * *fine->p_U;
                    }
                }
                if (usable) {
                    const Number r = std::pow(Number(2), p);
                    b.value = (r * fine->value + coarse->value) / (r - 1) + order_term +
                              2 * eps * std::fabs(to_long_double(v->second));
                }
            }
        }
        b.error = b.value + analytical;
        if (i >= 2 && c.p_U) {
            const CellBound* b1 = bound_of(i - 1, c.m);
            const CellBound* b2 = bound_of(i - 2, c.m);
            const auto D1 = difference(i - 1, i - 2, c.m), D2 = difference(i, i - 1, c.m);
            if (b1 && b2 && D1 && D2 && *D1 > 0 && *D2 > 0)
                b.p_U = ((b1->value + b2->value) / *D1 + (b.value + b1->value) / *D2) / ln2 + 4 * eps * std::fabs(*c.p_U);
            else
                b.p_U = unbounded;
        }
        if (i >= 1 && c.p_E && c.abs_error) {
            const CellBound* b1 = bound_of(i - 1, c.m);
            const RreCell* coarse = exact.find(levels[i - 1], c.m);
            if (b1 && coarse && coarse->abs_error && *coarse->abs_error > 0 && *c.abs_error > 0)
                b.p_E = (b1->error / *coarse->abs_error + b.error / *c.abs_error) / ln2 + 4 * eps * std::fabs(*c.p_E);
            else
                b.p_E = unbounded;
        }
        by_index[{i, c.m}] = b;
        cells_[{c.Np, c.m}] = b;
    }
}

const CellBound* RoundoffBound::at(long Np, int m) const {
    const auto found = cells_.find({Np, m});
    return found == cells_.end() ? nullptr : &found->second;
}

}  // namespace report
