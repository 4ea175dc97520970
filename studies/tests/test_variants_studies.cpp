// Studies 3-6: jittered particles, wider kernels and k > 1, case III with a fixed time
// step, Crank-Nicolson on a step. Each test runs the solver command the Makefile runs (on fewer
// levels) and rre on it, in-process, and checks what rre's diagnosis says against an oracle
// computed here: the analytical value, a closed form of the discrete solution, the time-discrete
// limit of Crank-Nicolson, the Fourier series of the step's solution.
//
// Two failures are invisible to the differences between levels by construction: a scheme that
// converges in h, at the expected orders, to a wrong limit (Wendland C2 at h = dx; a fixed dt).
// Without the exact solution rre says `ok`, and the tests tagged [limitation] record that; with
// it, p_E departs from p_m and rre says `non-asymptotic` (studies/README.md, "What rre flags only
// with the exact solution").
#include <catch2/catch.hpp>

#include <cmath>
#include <string>
#include <vector>

#include <boost/math/constants/constants.hpp>

#include "oracles.hpp"
#include "pipeline.hpp"

using levels::real100;
using studies::Number;

namespace {

const std::vector<std::string> known_mid = {"--var", "psi_mid", "--exact-column", "exact_mid"};
const std::vector<std::string> known_mid_without_exact = {"--var", "psi_mid"};

studies::Triangle run(const std::vector<std::string>& solver_arguments) {
    return studies_test::rre_triangle(studies_test::solve(solver_arguments), known_mid);
}

std::vector<const studies::Cell*> column(const studies::Triangle& t, int m) {
    std::vector<const studies::Cell*> out;
    for (const auto& c : t.cells)
        if (c.m == m) out.push_back(&c);
    return out;
}

}  // namespace

// ---- Study 3: jittered particles ---------------------------------------------------------------

TEST_CASE("jitter: the Laplacian loses consistency, p_U is erratic and rre never says ok", "[studies][jitter]") {
    using std::abs;
    using std::exp;
    const levels::LevelsTable levels = studies_test::solve(
        {"--case", "I", "--kernel", "cubic", "--levels", "3:12", "--precision", "float128", "--jitter", "0.1", "--seed", "1"});
    const studies::Triangle t = studies_test::rre_triangle(levels, known_mid);
    const auto counts = studies::diagnosis_counts(t);
    CHECK(counts.at("ok") == 0);
    // The differences change sign and grow: rre's noise level, estimated from that scatter
    // (rre/noise.hpp), is of their size, so most cells read roundoff (at the noise level) and the
    // rest oscillating or divergent.
    CHECK(counts.at("oscillating") + counts.at("divergent") + counts.at("roundoff") >= 10);
    // Oracle: e^{1/2}. The error of psi(1/2) does not fall with h: N_p = 4096 is no better than a
    // tenth of N_p = 64's, where second order would give 1/4096.
    const std::vector<real100> psi = levels.column<real100>("psi_mid");
    const real100 exact = exp(real100(1) / 2);
    CHECK(abs(psi.back() - exact) > abs(psi[3] - exact) / 10);
    // p_U of the m = 0 column, where it exists, spreads over more than one order.
    Number low = 100, high = -100;
    for (const auto* c : column(t, 0))
        if (c->p_U) {
            low = std::min(low, *c->p_U);
            high = std::max(high, *c->p_U);
        }
    CHECK(high - low > 1);
}

TEST_CASE("jitter: amplitude 0 is the paper's uniform run, and rre says ok there", "[studies][jitter]") {
    const studies::Triangle t =
        run({"--case", "I", "--kernel", "cubic", "--levels", "3:12", "--precision", "float128", "--jitter", "0"});
    for (const auto* c : column(t, 0))
        if (c->Np >= 32) {
            INFO("Np " << c->Np);
            CHECK(c->diagnosis == "ok");
        }
}

// ---- Study 4: wider kernels, k > 1 ---------------------------------------------------------

TEST_CASE("kernels: second neighbours and short walls drop the order to 1, and rre says non-asymptotic",
          "[studies][kernels]") {
    using std::abs;
    using std::exp;
    using std::log2;
    const std::vector<std::vector<std::string>> runs = {
        {"--kernel", "quintic"}, {"--kernel", "gaussian"}, {"--kernel", "cubic", "--smoothing-ratio", "2"},
        {"--kernel", "quartic", "--smoothing-ratio", "2"}};
    for (const auto& kernel : runs) {
        std::vector<std::string> arguments = {"--case", "I", "--levels", "3:12", "--precision", "float128"};
        arguments.insert(arguments.end(), kernel.begin(), kernel.end());
        INFO(kernel[1] << (kernel.size() > 2 ? " k = " + kernel[3] : std::string(" k = 1")));
        const levels::LevelsTable levels = studies_test::solve(arguments);
        const studies::Triangle t = studies_test::rre_triangle(levels, known_mid);
        const auto counts = studies::diagnosis_counts(t);
        CHECK(counts.at("ok") == 0);
        CHECK(counts.at("non-asymptotic") >= 30);
        // p_U of m = 0 at the finest level is 1, not 2.
        const auto m0 = column(t, 0);
        REQUIRE(m0.back()->p_U);
        CHECK(abs(*m0.back()->p_U - 1) < Number(1) / 20);
        // Oracle: the true error against e^{1/2} falls no faster than first order (p_E < 1.1
        // between the two finest levels), where the paper's kernels give 2.
        const std::vector<real100> psi = levels.column<real100>("psi_mid");
        const real100 exact = exp(real100(1) / 2);
        const std::size_t n = psi.size();
        CHECK(log2(abs(psi[n - 2] - exact) / abs(psi[n - 1] - exact)) < real100(11) / 10);
    }
}

TEST_CASE("kernels: Wendland C2 at h = dx is 15/16 of the 3-point stencil: order 2 to a wrong limit, "
          "ok without the exact solution, non-asymptotic with it",
          "[studies][kernels][limitation]") {
    using std::abs;
    using std::exp;
    const levels::LevelsTable levels =
        studies_test::solve({"--case", "I", "--kernel", "wendland-c2", "--levels", "3:12", "--precision", "float128"});
    // Oracle: at h = dx only the first neighbours are inside the support (W' = 0 at 2h), and
    // W'(h) = (5/(8h^2)) (-3 q (1 - q/2)^2) at q = 1, i.e. -15/(32 h^2) against the cubic spline's
    // -1/(2 h^2): the system is (15/16) (psi_{i-1} - 2 psi_i + psi_{i+1})/h^2 = e^{x_i}. As for
    // case I, psi(1/2) = B e^{1/2} + (1 - B)(1 + e)/2 with B = (16/15) A (oracles.hpp).
    const std::vector<real100> h = levels.column<real100>("h");
    const std::vector<real100> psi = levels.column<real100>("psi_mid");
    for (std::size_t g = 0; g < h.size(); ++g) {
        const real100 closed = studies_test::case1_discrete_mid(h[g], real100(15) / 16);
        INFO("Np " << (8L << g));
        CHECK(abs(psi[g] - closed) < real100("1e-30"));
    }
    // Limitation: the differences are asymptotic (p_U = 2, 4), so without the exact solution the
    // diagnosis says ok ...
    const studies::Triangle blind = studies_test::rre_triangle(levels, known_mid_without_exact);
    for (const auto* c : column(blind, 0))
        if (c->Np >= 32) CHECK(c->diagnosis == "ok");
    for (const auto* c : column(blind, 1))
        if (c->Np >= 64) CHECK(c->diagnosis == "ok");
    // ... while the error stays at (1/15)(e^{1/2} - (1 + e)/2) = 1.4e-2 and p_E goes to 0, which
    // the diagnosis sees when it has the exact values: no cell is ok.
    const studies::Triangle t = studies_test::rre_triangle(levels, known_mid);
    for (const studies::Cell& c : t.cells) {
        INFO("Np " << c.Np << " m " << c.m);
        CHECK(c.diagnosis != "ok");
    }
    for (const auto* c : column(t, 0))
        if (c->Np >= 32) CHECK(c->diagnosis == "non-asymptotic");
    const real100 floor = (exp(real100(1) / 2) - (1 + exp(real100(1))) / 2) / 15;
    const studies::Cell* finest = t.find(4096, 2);
    REQUIRE(finest);
    CHECK(abs(real100(static_cast<double>(*finest->abs_error)) / abs(floor) - 1) < real100(1) / 1000);
    CHECK(abs(*finest->p_E) < Number(1) / 100);
}

// ---- Study 5: case III with a fixed time step ---------------------------------------------

TEST_CASE("fixed dt: RRE in h converges to Crank-Nicolson's time-discrete value, "
          "and the floor shows in p_E only: non-asymptotic with the exact solution, ok without",
          "[studies][fixed-dt][limitation]") {
    using std::abs;
    using std::exp;
    using std::pow;
    const levels::LevelsTable levels = studies_test::solve(
        {"--case", "III", "--kernel", "cubic", "--levels", "3:9", "--precision", "float128", "--dt", "0.015625"});
    const studies::Triangle t = studies_test::rre_triangle(levels, known_mid);
    // Oracle: sin(pi x_i) is an eigenvector of the stencil, so as h -> 0 at fixed dt = 1/64 the
    // value tends to R^64 with R = (1 - pi^2 dt/2)/(1 + pi^2 dt/2), not to e^{-pi^2}.
    const real100 pi = boost::math::constants::pi<real100>();
    const real100 z = -pi * pi / 64;
    const real100 limit = pow((1 + z / 2) / (1 - z / 2), real100(64));
    const real100 floor = abs(exp(-pi * pi) - limit);
    const studies::Cell* best = t.find(512, 3);
    REQUIRE((best && best->value));
    CHECK(abs(real100(static_cast<double>(*best->value)) / limit - 1) < real100("1e-12"));
    for (const studies::Cell& c : t.cells) {
        if (c.m < 1 || c.Np < 128 || c.Np < (16L << c.m)) continue;  // p_E needs the coarser cell
        INFO("Np " << c.Np << " m " << c.m);
        CHECK(abs(real100(static_cast<double>(*c.abs_error)) / floor - 1) < real100(1) / 1000);
        REQUIRE(c.p_E);
        CHECK(abs(*c.p_E) < Number(1) / 100);
    }
    // With the exact values, p_E = 0 against p_m = 2 + 2m: every cell with two differences is
    // non-asymptotic (from N_p = 64 on, m = 0 .. 2).
    for (const studies::Cell& c : t.cells)
        if (c.Np >= 64 && c.m <= 2 && c.Np >= (32L << c.m)) {
            INFO("Np " << c.Np << " m " << c.m);
            CHECK(c.diagnosis == "non-asymptotic");
        }
    // Limitation: the h-differences are those of a clean h^2 expansion, so without the exact
    // values the diagnosis says ok at the same cells.
    const studies::Triangle blind = studies_test::rre_triangle(levels, known_mid_without_exact);
    for (const studies::Cell& c : blind.cells)
        if (c.Np >= 64 && c.m <= 2 && c.Np >= (32L << c.m)) {
            INFO("Np " << c.Np << " m " << c.m);
            CHECK(c.diagnosis == "ok");
        }
}

// ---- Study 6: Crank-Nicolson on a step -------------------------------------------------------

namespace {

// psi(1/2, 1) for the step 1 on |x - 1/2| < 1/4: sum over odd k of b_k sin(k pi/2) e^{-k^2 pi^2},
// b_k = (4/(k pi)) sin(k pi/2) sin(k pi/4) (the sine series of the step).
real100 step_exact_mid() {
    using std::exp;
    using std::sin;
    const real100 pi = boost::math::constants::pi<real100>();
    real100 sum = 0;
    for (int k = 1; k <= 15; k += 2) {
        const real100 b = 4 / (k * pi) * sin(k * pi / 2) * sin(k * pi / 4);
        sum += b * sin(k * pi / 2) * exp(-real100(k * k) * pi * pi);
    }
    return sum;
}

}  // namespace

TEST_CASE("step: CN at dt = h leaves the step's fast modes undamped, and rre says oscillating", "[studies][step]") {
    const levels::LevelsTable levels = studies_test::solve(
        {"--case", "III", "--kernel", "cubic", "--levels", "3:9", "--precision", "float128", "--initial", "step"});
    const real100 exact = step_exact_mid();
    REQUIRE(exact > 0);
    // Oracle: the error against the Fourier series changes sign from level to level on the coarse
    // levels, and psi(1/2) itself comes out negative at N_p = 8, several hundred times |Psi|.
    const std::vector<real100> psi = levels.column<real100>("psi_mid");
    CHECK(psi[0] < 0);
    CHECK(-psi[0] > 100 * exact);
    int sign_changes = 0;
    for (std::size_t g = 1; g < 4; ++g) sign_changes += ((psi[g] - exact) > 0) != ((psi[g - 1] - exact) > 0);
    CHECK(sign_changes >= 2);
    const studies::Triangle t = studies_test::rre_triangle(levels, known_mid);
    for (long Np : {32L, 64L}) {
        INFO("Np " << Np);
        CHECK(t.find(Np, 0)->diagnosis == "oscillating");
    }
    CHECK(studies::diagnosis_counts(t).at("oscillating") >= 5);
}

TEST_CASE("step: with four steps per h the m = 0 column is monotone and ok, "
          "and the smooth start has no oscillation",
          "[studies][step]") {
    const real100 exact = step_exact_mid();
    const levels::LevelsTable levels =
        studies_test::solve({"--case", "III", "--kernel", "cubic", "--levels", "3:9", "--precision", "float128",
                             "--initial", "step", "--time-steps-per-h", "4"});
    const std::vector<real100> psi = levels.column<real100>("psi_mid");
    for (const real100& v : psi) CHECK(v > exact);  // one sign: the error no longer oscillates
    const studies::Triangle t = studies_test::rre_triangle(levels, known_mid);
    for (const auto* c : column(t, 0))
        if (c->Np >= 32) {
            INFO("Np " << c->Np);
            CHECK(c->diagnosis == "ok");
        }
    const studies::Triangle smooth =
        run({"--case", "III", "--kernel", "cubic", "--levels", "3:9", "--precision", "float128"});
    CHECK(studies::diagnosis_counts(smooth).at("oscillating") == 0);
    for (const auto* c : column(smooth, 0))  // pre-asymptotic (p_U 1.4, 1.9) below N_p = 128
        if (c->Np >= 128) CHECK(c->diagnosis == "ok");
}
