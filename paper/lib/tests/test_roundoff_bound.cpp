// The binary128 round-off bound (roundoff_bound.hpp) against what round-off actually does: levels
// of the exact discrete solution (reference/, closed forms) are perturbed by known amounts, or
// rounded to binary128, and run through the rre program's library; every cell of the result must
// lie within the bound of the exact triangle, and the worst-case perturbation must come close to
// it (a bound that is never approached would say nothing).
#include <catch2/catch.hpp>

#include <cmath>
#include <map>
#include <sstream>
#include <string>

#include "big_float.hpp"
#include "report_number.hpp"
#include "discrete_solutions.hpp"
#include "levels_file.hpp"
#include "precision.hpp"
#include "roundoff_bound.hpp"
#include "rre_app.hpp"
#include "rre_output.hpp"
#include "table_io.hpp"

using report::Number;

namespace {

levels::LevelsTable parse(const std::string& text) {
    std::istringstream in(text);
    return levels::read_levels(in, "levels");
}

report::RreOutput rre_output(const std::string& levels_text, const std::string& orders) {
    const rre::Options options = rre::parse_command_line(
        {"--var", "psi_mid", "--orders", orders, "--exact-column", "exact_mid"});
    return report::RreOutput::from(report::parse_table(rre::run(options, parse(levels_text)), "rre"));
}

// The levels file with psi_mid replaced (each level's value as text); exact_digits > 0 also writes
// h and exact_mid with that many digits, so that rre sees a file of that precision.
std::string with_psi_mid(const std::string& levels_text, const std::vector<std::string>& values, int exact_digits = 0) {
    const levels::LevelsTable t = parse(levels_text);
    const auto digits = [&](const std::string& text) {
        return exact_digits > 0 ? reference::BigFloat::from_text(text).text(exact_digits) : text;
    };
    std::string out = "# perturbed reference levels\nNp h psi_mid exact_mid\n";
    for (std::size_t r = 0; r < t.rows.size(); ++r)
        out += t.rows[r][t.column_index("Np")] + " " + digits(t.rows[r][t.column_index("h")]) + " " + values[r] + " " +
               digits(t.rows[r][t.column_index("exact_mid")]) + "\n";
    return out;
}

Number departure(const std::string& a, const std::string& b) {
    return report::to_long_double(report::absolute(report::subtract(report::decimal_or_throw(a, "a"),
                                                                    report::decimal_or_throw(b, "b"))));
}

// The largest |V - V_exact| / bound over the cells, and whether every cell is within its bound.
std::pair<Number, bool> worst(const report::RreOutput& perturbed, const report::RreOutput& exact,
                              const report::RoundoffBound& bound) {
    Number ratio = 0;
    bool within = true;
    for (const report::RreCell& c : exact.cells()) {
        const std::string* v = perturbed.text(c.Np, c.m, "value");
        const std::string* e = exact.text(c.Np, c.m, "value");
        const report::CellBound* b = bound.at(c.Np, c.m);
        if (!v || !e || report::is_na(*v) || report::is_na(*e) || !b || !std::isfinite(b->value)) continue;
        const Number d = departure(*v, *e);
        INFO("Np = " << c.Np << ", m = " << c.m << ": |dV| = " << d << ", bound " << b->value);
        CHECK(d <= b->value);
        within = within && d <= b->value;
        ratio = std::max(ratio, d / b->value);
    }
    return {ratio, within};
}

}  // namespace

TEST_CASE("bound: the recurrence on a small triangle, by hand", "[report][bound]") {
    // Three levels, known orders; delta = 1e-30, 2e-30, 4e-30, each plus eps |V| (reading the level).
    // Cell (16, 1): (4 b(16,0) + b(8,0))/3 plus rre's rounding 2 eps |V|; cell (32, 2):
    // (16 b(32,1) + b(16,1))/15 + 2 eps |V|, with b(32, 1) = (4 b(32,0) + b(16,0))/3 + 2 eps |V|.
    const std::string levels = reference::levels_text(reference::HeatCase::I, 3, 5);
    const report::RreOutput exact = rre_output(levels, "known");
    const std::map<long, Number> delta{{8, 1e-30L}, {16, 2e-30L}, {32, 4e-30L}};
    const report::RoundoffBound bound(exact, report::Orders::known, delta, 0);
    const Number eps = report::binary128_epsilon();
    const auto V = [&](long Np, int m) { return *exact.find(Np, m)->value; };
    const Number b80 = 1e-30L + eps * V(8, 0), b160 = 2e-30L + eps * V(16, 0), b320 = 4e-30L + eps * V(32, 0);
    const Number b161 = (4 * b160 + b80) / 3 + 2 * eps * V(16, 1);
    const Number b321 = (4 * b320 + b160) / 3 + 2 * eps * V(32, 1);
    const Number b322 = (16 * b321 + b161) / 15 + 2 * eps * V(32, 2);
    CHECK(bound.at(8, 0)->value == Approx(b80).epsilon(1e-15));
    CHECK(bound.at(16, 1)->value == Approx(b161).epsilon(1e-12));
    CHECK(bound.at(32, 2)->value == Approx(b322).epsilon(1e-12));
    // p_E of (32, 1): (b(16,1)/|E(16,1)| + b(32,1)/|E(32,1)|) / ln 2 + 4 eps p_E
    const Number bp = (b161 / *exact.find(16, 1)->abs_error + b321 / *exact.find(32, 1)->abs_error) / std::log(2.0L) +
                      4 * eps * *exact.find(32, 1)->p_E;
    REQUIRE(bound.at(32, 1)->p_E);
    CHECK(*bound.at(32, 1)->p_E == Approx(bp).epsilon(1e-12));
    CHECK(bound.at(64, 0) == nullptr);
}

TEST_CASE("bound: worst-case perturbations of the levels stay within it and reach it", "[report][bound]") {
    // Levels N_p = 8 ... 1024 of case I perturbed by delta_g = (g + 1) 1e-30 with alternating signs,
    // finest +: the known-order weights alternate in sign, so this pattern adds every |w| delta.
    // rre runs in 100 digits: its own rounding is 1e-100, far inside the bound's 2 eps |V|.
    const std::string levels = reference::levels_text(reference::HeatCase::I, 3, 10);
    const levels::LevelsTable t = parse(levels);
    std::vector<std::string> values;
    std::map<long, Number> delta;
    const std::size_t n = t.rows.size();
    for (std::size_t r = 0; r < n; ++r) {
        const Number d = Number(r + 1) * 1e-30L;
        const bool plus = (n - 1 - r) % 2 == 0;
        const reference::BigFloat v = reference::BigFloat::from_text(t.rows[r][t.column_index("psi_mid")]);
        const reference::BigFloat p = reference::BigFloat::from_text((plus ? "" : "-") + std::to_string(r + 1) + "e-30");
        values.push_back((v + p).text());
        delta[std::stol(t.rows[r][0])] = d;
    }
    for (const char* orders : {"known", "apparent"}) {
        INFO(orders << " orders");
        const report::RreOutput exact = rre_output(levels, orders);
        const report::RreOutput perturbed = rre_output(with_psi_mid(levels, values), orders);
        const report::RoundoffBound bound(exact, *rre::parse_orders(orders),
                                          delta, 0);
        const auto [ratio, within] = worst(perturbed, exact, bound);
        CHECK(within);
        // known orders: the pattern realizes the weights' absolute sum, so the bound is nearly met
        if (std::string(orders) == "known") CHECK(ratio > 0.9L);
        else CHECK(ratio > 0.1L);
    }
}

TEST_CASE("bound: levels rounded to binary128, extrapolated in binary128", "[report][bound]") {
    // The pipeline's situation in miniature: 36-digit levels (binary128) of case II, N_p = 8 ... 4096,
    // rre in binary128; delta measured as in the ledger.
    const std::string levels = reference::levels_text(reference::HeatCase::II, 3, 12);
    const levels::LevelsTable t = parse(levels);
    std::vector<std::string> values;
    std::map<long, Number> delta;
    for (std::size_t r = 0; r < t.rows.size(); ++r) {
        const std::string& exact = t.rows[r][t.column_index("psi_mid")];
        // The binary128 value nearest the exact one, in its 36-digit print: what a binary128 solver
        // with no other error would write (a 36-digit decimal rounding would not be a binary128 value).
        levels::float128 nearest;
        REQUIRE(levels::parse_real(exact, nearest) == levels::NumberProblem::none);
        values.push_back(levels::format_real(nearest));
        delta[std::stol(t.rows[r][0])] = departure(values.back(), exact);
    }
    const std::string rounded = with_psi_mid(levels, values, 36);
    for (const char* orders : {"known", "apparent"}) {
        INFO(orders << " orders");
        const report::RreOutput exact = rre_output(levels, orders);
        const report::RreOutput ours = rre_output(rounded, orders);
        REQUIRE(ours.table().provenance().find("type float128") != std::string::npos);
        const report::RoundoffBound bound(exact, *rre::parse_orders(orders),
                                          delta, report::analytical_bound(1));
        CHECK(worst(ours, exact, bound).second);
    }
}
