// The closed forms of reference/ against two independent computations of the same discrete
// solutions: the solver library (sph::run_text, which assembles the Brookshaw sums from the
// kernel and solves by TDMA / Crank-Nicolson) run in 100 digits on small levels, and the
// binary128 levels the pipeline commits (data/solver/caseN_cubic.txt). The closed forms share no
// code with either: the agreement checks both the derivation and the solver.
#include <catch2/catch.hpp>

#include <cmath>
#include <sstream>
#include <string>

#include "discrete_solutions.hpp"
#include "errors.hpp"
#include "levels_file.hpp"
#include "levels_run.hpp"
#include "precision_names.hpp"

using reference::BigFloat;
using reference::HeatCase;

namespace {

levels::LevelsTable parse(const std::string& text, const std::string& name) {
    std::istringstream in(text);
    return levels::read_levels(in, name);
}

// 2^-k as a BigFloat, exactly.
BigFloat power_of_two(int k) {
    BigFloat x(1);
    for (int i = 0; i < k; ++i) x = x / BigFloat(2);
    return x;
}

// |a - b| <= tolerance * max(|a|, |b|).
bool near_relative(const BigFloat& a, const BigFloat& b, const BigFloat& tolerance) {
    const BigFloat scale = abs(a) < abs(b) ? abs(b) : abs(a);
    return !(tolerance * scale < abs(a - b));
}

std::string show(const BigFloat& a, const BigFloat& b) {
    return a.text(40) + " vs " + b.text(40) + " (difference " + (a - b).text(5) + ")";
}

}  // namespace

TEST_CASE("closed forms equal the solver library run in 100 digits", "[reference]") {
    // The solver's 100-digit type is MPFR with 333 bits (epsilon 2^-332, about 1.1e-100). Its
    // TDMA and Crank-Nicolson sweeps lose a few digits to the conditioning (about Np^2) and, in
    // case III, to Np steps; 2^-300 (about 4.9e-91) leaves 32 bits for that at Np = 256 and is
    // still 10^30 below anything the ledger resolves. Levels: N_p = 8 ... 256 (case III at 100
    // digits costs about a second there).
    const BigFloat tolerance = power_of_two(300);
    for (const HeatCase which : {HeatCase::I, HeatCase::II, HeatCase::III}) {
        sph::RunOptions options;
        options.which = which;
        options.first_level = 3;
        options.last_level = 8;
        options.precision = levels::Precision::digits100;
        const levels::LevelsTable solver = parse(sph::run_text(options), "solver");
        const levels::LevelsTable closed = parse(reference::levels_text(which, 3, 8), "reference");
        REQUIRE(solver.rows.size() == 6);
        REQUIRE(closed.rows.size() == 6);
        for (const char* column : {"psi_mid", "psi_mean", "exact_mid", "exact_mean"}) {
            const std::size_t s = solver.column_index(column), c = closed.column_index(column);
            for (std::size_t r = 0; r < solver.rows.size(); ++r) {
                INFO("case " << sph::heat_case_name(which) << ", Np = " << solver.rows[r][0] << ", " << column);
                REQUIRE(solver.rows[r][0] == closed.rows[r][0]);
                const BigFloat a = BigFloat::from_text(solver.rows[r][s]);
                const BigFloat b = BigFloat::from_text(closed.rows[r][c]);
                INFO(show(a, b));
                CHECK(near_relative(a, b, tolerance));
            }
        }
    }
}

TEST_CASE("closed forms equal the committed binary128 solver levels to round-off", "[reference]") {
    // The pipeline's levels (make paper: solver --precision float128, the paper's levels). Their
    // round-off grows with the number of unknowns and steps; the largest measured departure is
    // 8e-32 (case I mean at N_p = 65536). 2^-102 (about 2.0e-31, 1024 binary128 epsilons)
    // bounds it with a margin of 2.5 while catching any error of the scheme itself, which would
    // be h^2-sized.
    const BigFloat tolerance = power_of_two(102);
    const struct {
        HeatCase which;
        const char* file;
        int last;
    } runs[] = {{HeatCase::I, "case1_cubic.txt", 16}, {HeatCase::II, "case2_cubic.txt", 16},
                {HeatCase::III, "case3_cubic.txt", 15}};
    for (const auto& run : runs) {
        const levels::LevelsTable solver = levels::read_levels_file(std::string(SPH_SOURCE_DIR) + "/data/solver/" + run.file);
        REQUIRE(solver.rows.size() == static_cast<std::size_t>(run.last - 2));
        for (std::size_t r = 0; r < solver.rows.size(); ++r) {
            const long Np = std::stol(solver.rows[r][solver.column_index("Np")]);
            const reference::DiscreteLevel level = reference::discrete_level(run.which, Np);
            const BigFloat mid = BigFloat::from_text(solver.rows[r][solver.column_index("psi_mid")]);
            const BigFloat mean = BigFloat::from_text(solver.rows[r][solver.column_index("psi_mean")]);
            INFO(run.file << ", Np = " << Np);
            INFO("mid " << show(mid, level.psi_mid));
            CHECK(!(tolerance < abs(mid - level.psi_mid)));
            INFO("mean " << show(mean, level.psi_mean));
            CHECK(!(tolerance < abs(mean - level.psi_mean)));
        }
    }
}

TEST_CASE("the trapezoid sums in closed form equal the sums of the closed-form fields", "[reference]") {
    // psi_mean is written from summed closed forms (coth, cot); here the composite trapezoid
    // rule is summed particle by particle from the field formulas, for N_p = 8 and 64.
    const BigFloat one(1), two(2), four(4);
    const BigFloat pi = BigFloat::pi();
    const BigFloat tolerance = power_of_two(400);  // 20 bits below the 420-bit working precision
    for (const long Np : {8L, 64L}) {
        const BigFloat h = one / BigFloat(Np);
        const BigFloat e = exp(one);
        const BigFloat s1 = sinh(h / two);
        const BigFloat C1 = h * h / (four * s1 * s1);
        const BigFloat a = pi * h / two;
        const BigFloat C2 = a * a / (sin(a) * sin(a));
        BigFloat sum1, sum2;
        for (long i = 0; i <= Np; ++i) {
            const BigFloat x = BigFloat(i) / BigFloat(Np);
            const BigFloat weight = (i == 0 || i == Np) ? h / two : h;
            sum1 = sum1 + weight * (C1 * exp(x) + (one - C1) * (one + (e - one) * x));
            sum2 = sum2 + weight * C2 * sin(pi * x);
        }
        INFO("Np = " << Np);
        CHECK(near_relative(sum1, reference::discrete_level(HeatCase::I, Np).psi_mean, tolerance));
        CHECK(near_relative(sum2, reference::discrete_level(HeatCase::II, Np).psi_mean, tolerance));
    }
}

TEST_CASE("a reference levels file: provenance, columns, 100 digits, exact h", "[reference]") {
    const levels::LevelsTable t = parse(reference::levels_text(HeatCase::II, 3, 4), "reference");
    REQUIRE(!t.comments.empty());
    CHECK(t.comments.front() == " reference --case II --levels 3:4; type mpfr420; digits 100");
    CHECK(t.columns == std::vector<std::string>{"Np", "h", "psi_mid", "psi_mean", "exact_mid", "exact_mean"});
    REQUIRE(t.rows.size() == 2);
    CHECK(t.rows[0][1] == "1.25" + std::string(97, '0') + "e-01");
    CHECK(t.max_significant_digits("psi_mid") == 100);
    // 2/pi to 50 digits from `echo "scale=60; 2/(4*a(1))" | bc -l`.
    CHECK(t.rows[0][5].substr(0, 53) == "6.366197723675813430755350534900574481378385829618257");
    CHECK_THROWS_AS(reference::levels_text(HeatCase::I, 5, 4), levels::UsageError);
    CHECK_THROWS_AS(reference::parse_case("IV"), levels::UsageError);
}
