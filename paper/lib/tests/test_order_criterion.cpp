// The one criterion of "order obtained" on hand-made orders: each expected set follows from
// reading the samples against the rule in order_criterion.hpp.
#include <catch2/catch.hpp>

#include "order_criterion.hpp"

using report::HitRule;
using report::Number;
using report::OrderSample;

namespace {

// samples[m] = the orders at levels 0, 1, ... of column m (NaN: no value there).
std::vector<OrderSample> samples(const std::vector<std::vector<Number>>& by_m, Number spread = 0) {
    std::vector<OrderSample> out;
    for (std::size_t m = 0; m < by_m.size(); ++m)
        for (std::size_t level = 0; level < by_m[m].size(); ++level)
            out.push_back({8L << level, level, static_cast<int>(m), by_m[m][level], spread});
    return out;
}

std::vector<Number> set_of(const std::vector<OrderSample>& s, HitRule rule = HitRule::as_measured) {
    return report::orders_of(report::obtained_orders(s, 10, report::fixed_tolerance(Number(1) / 10), rule));
}

}  // namespace

TEST_CASE("criterion: one level within 0.1 suffices; the set stops at the first miss", "[report][criterion]") {
    // m = 0: 2.05 at one level; m = 1: 3.95; m = 2: closest 6.15, 0.15 from 6: miss; m = 3 would hit 8
    // but the set has stopped.
    const auto s = samples({{1.5, 2.05}, {3.2, 3.95}, {5.2, 6.15}, {8.0}});
    CHECK(set_of(s) == std::vector<Number>{2, 4});
    const auto entries = report::obtained_orders(s, 10, report::fixed_tolerance(Number(1) / 10));
    REQUIRE(entries.size() == 3);
    CHECK_FALSE(entries[2].obtained);
    CHECK(entries[2].decided_Np == 16);  // the closest miss, 6.15 at the second level
    CHECK(entries[2].decided_value == Approx(6.15L));
    CHECK(entries[2].decided_target == 6);
    CHECK(entries[1].decided_Np == 16);  // the hit nearest 4
    CHECK(report::set_text(set_of(s)) == "{2,4}");
}

TEST_CASE("criterion: orders never decrease, so round-off's low orders do not count", "[report][criterion]") {
    // m = 1 reaches 4; at m = 2 a value 2.02 (round-off, below 4) is near an expansion order but
    // not admissible (< 4); 8.04 is admissible and hits 8.
    const auto s = samples({{2.0}, {4.01}, {2.02, 8.04}});
    CHECK(set_of(s) == std::vector<Number>{2, 4, 8});
    const auto t = samples({{2.0}, {4.01}, {2.02}});
    CHECK(set_of(t) == std::vector<Number>{2, 4});
    // Case II's psi_mean: 4 at m = 0 and again at m = 1 (an order may repeat).
    CHECK(set_of(samples({{4.0, 4.0}, {3.97, 4.02}})) == std::vector<Number>{4, 4});
}

TEST_CASE("criterion: several orders at one m - the longest run of levels wins", "[report][criterion]") {
    // m = 0: 2 at level 0 only; 4 at levels 1, 2 (a run of two): 4 wins.
    const auto s = samples({{2.03, 3.98, 4.02}});
    const auto e = report::obtained_orders(s, 0, report::fixed_tolerance(Number(1) / 10));
    REQUIRE(e.size() == 1);
    CHECK(e[0].order == 4);
    CHECK(e[0].run == 2);
    CHECK(e[0].hits == std::vector<long>{16, 32});
}

TEST_CASE("criterion: spreads separate guaranteed from possible hits", "[report][criterion]") {
    // 12.12 misses 12 by 0.02 beyond the tolerance; with a spread of 0.05 it is a possible hit
    // (0.12 - 0.05 <= 0.1), not a guaranteed one; 10.03 with spread 0.05 is guaranteed (0.08).
    std::vector<OrderSample> s = samples({{2.0}, {4.0}, {6.0}, {8.0}, {10.03}, {12.12}}, 0.05);
    CHECK(set_of(s, HitRule::guaranteed) == std::vector<Number>{2, 4, 6, 8, 10});
    CHECK(set_of(s, HitRule::possible) == std::vector<Number>{2, 4, 6, 8, 10, 12});
    CHECK(set_of(s) == std::vector<Number>{2, 4, 6, 8, 10});  // as measured, spreads ignored
    // order_at judges one m against one order, past the set's stop
    const auto at = report::order_at(s, 5, 12, report::fixed_tolerance(Number(1) / 10));
    CHECK_FALSE(at.obtained);
    CHECK(at.decided_value == Approx(12.12L));
    CHECK(report::order_at(s, 5, 12, report::fixed_tolerance(Number(1) / 10), HitRule::possible).obtained);
}

TEST_CASE("criterion: its text states the tolerance and the expansion's orders", "[report][criterion]") {
    const auto lines = report::criterion_text(report::fixed_tolerance(Number(1) / 10));
    std::string all;
    for (const auto& l : lines) all += l + " ";
    CHECK(all.find("within 0.1 of P at one level or more") != std::string::npos);
    CHECK(all.find("{2, 4, 6, 8, ...}") != std::string::npos);
    CHECK(report::criterion_latex(report::fixed_tolerance(Number(1) / 10)).find("\\{2, 4, 6, 8, \\dots\\}") != std::string::npos);
    CHECK(report::a_priori_text(report::fixed_tolerance(Number(1) / 10)) == "{2,4,6,8,...}");
    CHECK(report::is_prefix({2, 4}, {2, 4, 6}));
    CHECK_FALSE(report::is_prefix({2, 6}, {2, 4, 6}));
}

TEST_CASE("criterion: the data's band u + d decides, capped at dp/2", "[report][criterion]") {
    // Hand-made exact sequences at m = 0 and 1, converging to 2 and 4 (the paper's case III shape at
    // m = 7: 16.35, 16.08, 16.02 converging to 16). The drift d at each cell is |p_exact - P_m|.
    std::vector<OrderSample> exact = samples({{2.6, 2.15, 2.04, 2.01}, {5.2, 4.35, 4.08, 4.02}});
    const report::OrderCriterion rule;  // no tolerance: the band
    report::attach_drift(exact, exact, rule);
    const auto limits = report::exact_limits(exact, rule);
    CHECK(limits.at(0) == 2);
    CHECK(limits.at(1) == 4);
    // 4.35 lies 0.35 from 4: outside any tolerance up to 0.3, yet exact arithmetic obtains 4 there,
    // since d = 0.35 < dp/2 = 1; 5.2 (d = 1.2) cannot tell 4 from 6 and decides nothing.
    std::vector<OrderSample> coarse;
    for (const OrderSample& s : exact)
        if (s.level <= 1) coarse.push_back(s);
    const auto e = report::obtained_orders(coarse, 1, rule);
    REQUIRE(e.size() == 2);
    CHECK(e[1].obtained);
    CHECK(e[1].hits == std::vector<long>{16});
    CHECK(e[1].pre_asymptotic);  // d = 0.35 > u = 0
    // A measured value with uncertainty u = 0.1 at the same cell: 4.4 is within u + d = 0.45 of 4.
    std::vector<OrderSample> measured = coarse;
    for (OrderSample& s : measured) s.spread = Number(1) / 10;
    REQUIRE(measured.size() == 4);
    measured[3].value = Number(44) / 10;  // m = 1 at the second level
    report::attach_drift(measured, exact, rule);
    CHECK(report::orders_of(report::obtained_orders(measured, 1, rule)) == std::vector<Number>{2, 4});
    // With u = 0.7 the band 1.05 reaches dp/2: the cell no longer decides, and m = 1 is not obtained.
    for (OrderSample& s : measured) s.spread = Number(7) / 10;
    CHECK(report::orders_of(report::obtained_orders(measured, 1, rule)) == std::vector<Number>{2});
    // Without an exact sequence (d unknown) the band decides nothing.
    CHECK(report::orders_of(report::obtained_orders(samples({{2.0}}), 0, rule)).empty());
}
