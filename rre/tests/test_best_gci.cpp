// rre --best and rre --gci.
//
// --best: its uncertainty must bound the true error for the three cases of the paper and both
// variables, with levels in double and in binary128. The levels come from the closed forms of the
// discrete systems (independent of our solver), evaluated in 100 digits and rounded to the type,
// and, for case I, from a plain Thomas solve in the type itself, which carries a real solver's
// round-off. Closed forms, with h = 1/N_p and the 3-point stencil (to which the Brookshaw sum
// reduces for the cubic and quartic splines with h = dx):
//   case I   (psi'' = e^x, psi(0) = 1, psi(1) = e): psi_i = A e^{x_i} + (1 - A)(1 + (e - 1) x_i),
//            A = (h/2)^2/sinh^2(h/2); the trapezoid rule gives mean = A (e - 1)(h/2)coth(h/2)
//            + (1 - A)(1 + e)/2. Exact: e^{1/2}, e - 1.
//   case II  (psi'' = -pi^2 sin(pi x), zero walls): psi_i = B sin(pi x_i), B = (pi h/2)^2/sin^2(pi h/2)
//            (sin(pi x_i) is an eigenvector); mid = B, mean = B h cot(pi h/2) (the sum of
//            sin(i pi h), i = 1 .. N-1, is cot(pi h/2)). Exact: 1, 2/pi.
//   case III (psi_t = psi'', psi(x, 0) = sin(pi x), Crank-Nicolson Eq. 17 with dt = h to t = 1):
//            each step multiplies sin(pi x_i) by G = (1 + a)/(1 - a), a = dt mu/2 = -2 sin^2(pi h/2)/h,
//            so mid = G^N, mean = G^N h cot(pi h/2). Exact: e^{-pi^2}, (2/pi) e^{-pi^2}.
// The files are run through the program's library exactly as `rre --best` would be.
#include <catch2/catch.hpp>

#include <sstream>
#include <string>
#include <vector>

#include "gci.hpp"
#include "levels_file.hpp"
#include "near.hpp"
#include "precision.hpp"
#include "program.hpp"
#include "program_harness.hpp"
#include "rre_app.hpp"

using levels::float128;
using levels::real100;

namespace {

struct Levels {
    std::vector<real100> h, mid, mean;
    real100 exact_mid, exact_mean;
};

Levels closed_form(int which, int finest) {
    using std::cos;
    using std::exp;
    using std::pow;
    using std::sin;
    using std::sinh;
    using std::tanh;
    const real100 pi = boost::math::constants::pi<real100>();
    const real100 e = exp(real100(1));
    Levels l;
    for (int k = 3; k <= finest; ++k) {
        const long n = 1L << k;
        const real100 h = real100(1) / n;
        l.h.push_back(h);
        if (which == 1) {
            const real100 s = sinh(h / 2);
            const real100 a = (h / 2) * (h / 2) / (s * s);
            l.mid.push_back(a * exp(real100(1) / 2) + (1 - a) * (1 + e) / 2);
            l.mean.push_back(a * (e - 1) * (h / 2) / tanh(h / 2) + (1 - a) * (1 + e) / 2);
        } else {
            const real100 s = sin(pi * h / 2);
            const real100 trapezoid_sin = h * cos(pi * h / 2) / s;  // h cot(pi h/2)
            real100 amplitude;
            if (which == 2) {
                amplitude = (pi * h / 2) * (pi * h / 2) / (s * s);
            } else {
                const real100 a = -2 * s * s / h;
                amplitude = pow((1 + a) / (1 - a), real100(n));
            }
            l.mid.push_back(amplitude);
            l.mean.push_back(amplitude * trapezoid_sin);
        }
    }
    if (which == 1) {
        l.exact_mid = exp(real100(1) / 2);
        l.exact_mean = e - 1;
    } else if (which == 2) {
        l.exact_mid = 1;
        l.exact_mean = 2 / pi;
    } else {
        l.exact_mid = exp(-pi * pi);
        l.exact_mean = 2 / pi * exp(-pi * pi);
    }
    return l;
}

// Case I solved in Real by the Thomas algorithm, psi_mean by the trapezoid rule over the field.
template <class Real>
void thomas_case_one(int intervals, Real& mid, Real& mean) {
    using std::exp;
    const Real h = Real(1) / intervals;
    const int n = intervals - 1;
    std::vector<Real> diagonal(n, Real(-2)), rhs(n);
    for (int i = 0; i < n; ++i) rhs[i] = h * h * exp(h * (i + 1));
    rhs[0] -= 1;
    rhs[n - 1] -= exp(Real(1));
    for (int i = 1; i < n; ++i) {
        const Real w = 1 / diagonal[i - 1];
        diagonal[i] -= w;
        rhs[i] -= w * rhs[i - 1];
    }
    std::vector<Real> psi(n);
    psi[n - 1] = rhs[n - 1] / diagonal[n - 1];
    for (int i = n - 2; i >= 0; --i) psi[i] = (rhs[i] - psi[i + 1]) / diagonal[i];
    mid = psi[intervals / 2 - 1];
    Real sum = (1 + exp(Real(1))) / 2;
    for (const Real& p : psi) sum += p;
    mean = h * sum;
}

// A levels file with values written in Real (its round-trip digits), as a solver in Real would.
template <class Real>
std::string levels_text(const Levels& l, bool thomas) {
    std::string text = "# test levels; type test; digits " + std::to_string(levels::round_trip_digits<Real>()) +
                       "\n# columns: Np h psi_mid psi_mean exact_mid exact_mean\n";
    for (std::size_t g = 0; g < l.h.size(); ++g) {
        Real mid = static_cast<Real>(l.mid[g]), mean = static_cast<Real>(l.mean[g]);
        const long n = 1L << (g + 3);
        if (thomas) thomas_case_one<Real>(static_cast<int>(n), mid, mean);
        text += std::to_string(n) + " " + levels::format_real(static_cast<Real>(l.h[g])) + " " +
                levels::format_real(mid) + " " + levels::format_real(mean) + " " +
                levels::format_real(static_cast<Real>(l.exact_mid)) + " " +
                levels::format_real(static_cast<Real>(l.exact_mean)) + "\n";
    }
    return text;
}

levels::LevelsTable run_to_table(const std::string& arguments, const std::string& text) {
    std::istringstream back(testing::run_rre(arguments, text));
    return levels::read_levels(back, "out");
}

struct Outcome {
    std::string var, diagnosis;
    float128 uncertainty, abs_error;
    int m;
    long np;
};

std::vector<Outcome> best_of(const std::string& extra, const std::string& text) {
    const auto table =
        run_to_table("--best --var psi_mid --var psi_mean --exact-column exact_mid --exact-column exact_mean" + extra, text);
    std::vector<Outcome> out;
    const auto u = table.column<float128>("uncertainty");
    const auto e = table.column<float128>("abs_error");
    for (std::size_t r = 0; r < table.rows.size(); ++r)
        out.push_back({table.rows[r][0], table.rows[r][table.column_index("diagnosis")], u[r], e[r],
                       std::stoi(table.rows[r][table.column_index("m")]), std::stol(table.rows[r][1])});
    return out;
}

}  // namespace

TEST_CASE("the --best uncertainty bounds the true error: three cases, both variables, double and binary128",
          "[best]") {
    struct Run {
        const char* name;
        int which;
        bool thomas;
        bool binary128;
        const char* extra;
        float128 small;  // the uncertainty must also be below this: small where the data allow
    };
    const std::vector<Run> runs = {
        {"case I, binary128", 1, false, true, "", float128("1e-28")},
        {"case II, binary128", 2, false, true, "", float128("1e-28")},
        {"case III, binary128", 3, false, true, "", float128("1e-28")},
        // A plain Thomas solve's round-off grows with N_p to about 2e-28 in binary128 and 1e-10
        // in double at N_p = 65536 (test_table1.cpp); the value's noise term takes the finest
        // level's noise (noise.hpp), so that bounds U from below at every level.
        {"case I, binary128 Thomas solve", 1, true, true, "", float128("1e-27")},
        {"case I, double", 1, false, false, "", float128("1e-13")},
        {"case II, double", 2, false, false, "", float128("1e-13")},
        {"case III, double", 3, false, false, "", float128("1e-13")},
        {"case I, double Thomas solve", 1, true, false, "", float128("1e-8")},
    };
    for (const Run& run : runs) {
        const Levels l = closed_form(run.which, run.which == 3 ? 15 : 16);  // 13 or 14 levels, as the paper
        const std::string text = run.binary128 ? levels_text<float128>(l, run.thomas) : levels_text<double>(l, run.thomas);
        for (const Outcome& o : best_of(run.extra, text)) {
            INFO(run.name << ", " << o.var << ": N_p = " << o.np << ", m = " << o.m << ", " << o.diagnosis
                          << ", uncertainty " << levels::format_real(o.uncertainty) << ", |E| "
                          << levels::format_real(o.abs_error));
            REQUIRE(o.diagnosis == "ok");  // never abstains on these: every case converges cleanly
            CHECK(o.abs_error <= o.uncertainty);
            CHECK(o.uncertainty < run.small);
            // It extrapolated. In binary128 at least twice; in double one step at fine h already
            // reaches round-off (case I, h = 1/2048: |E| of m = 1 is 1.2e-17).
            CHECK(o.m >= (run.binary128 ? 2 : 1));
        }
    }
}

TEST_CASE("rre --best widens pre-asymptotic cells instead of dropping them: case III on N_p = 8 .. 2048",
          "[best]") {
    // Case III in binary128 from its closed form (above). On N_p = 8 .. 2048 the columns m = 5, 6
    // have p_U = 12.4 and 14.4 against p_m = 12, 14: non-asymptotic by the 0.1 tolerance. With the
    // ok cells alone the best is m = 4 at U = 1.8e-26; the pre-asymptotic cells must bound their
    // error at U <= 1e-28. On the paper's levels (N_p up to 32768) U must stay below 1e-30.
    for (const int finest : {11, 15}) {
        const std::string text = levels_text<float128>(closed_form(3, finest), false);
        for (const Outcome& o : best_of("", text)) {
            INFO("N_p up to " << (1L << finest) << ", " << o.var << ": N_p = " << o.np << ", m = " << o.m << ", "
                              << o.diagnosis << ", U " << levels::format_real(o.uncertainty) << ", |E| "
                              << levels::format_real(o.abs_error));
            CHECK(o.abs_error <= o.uncertainty);
            CHECK(o.uncertainty <= float128(finest == 11 ? "1e-28" : "1e-30"));
        }
    }
    // A round-off that only the last level carries, as a binary128 solver's on N_p = 8 .. 4096
    // (data/solver/case3_cubic.txt differs from the exact discrete solution data/reference/case3.txt
    // by 1.1e-35 at N_p = 2048 and 9.3e-34 at 4096): no difference can show it, and a second
    // unconfirmed column would hide it in an uncertainty of 4e-35. It must still bound.
    Levels l = closed_form(3, 12);
    l.mid.back() += real100("9.3e-34");
    l.mean.back() += real100("5.9e-34");
    for (const Outcome& o : best_of("", levels_text<float128>(l, false))) {
        INFO("last-level round-off, " << o.var << ": N_p = " << o.np << ", m = " << o.m << ", " << o.diagnosis << ", U "
                                      << levels::format_real(o.uncertainty) << ", |E| "
                                      << levels::format_real(o.abs_error));
        CHECK(o.abs_error <= o.uncertainty);
    }
}

TEST_CASE("rre --best writes one row per variable with the documented columns", "[best]") {
    const std::string text = levels_text<float128>(closed_form(1, 10), false);
    const std::string out = testing::run_rre("--best --var psi_mid --var psi_mean", text);
    std::istringstream lines(out);
    std::vector<std::string> all;
    std::string line;
    while (std::getline(lines, line)) all.push_back(line);
    // Provenance, input, settings, the uncertainty formula, one noise line per variable, the
    // header, one row per variable.
    REQUIRE(all.size() == 7 + 2);
    CHECK(all[0] == "# rre --best --var psi_mid --var psi_mean --orders known --p0 2 --dp 2 -; type float128; digits 36; " +
                        std::string(cli::version_text()));
    CHECK(all[1] == "# input: test levels; type test; digits 36");
    CHECK_THAT(all[4], Catch::StartsWith("# noise level of psi_mid per level"));
    CHECK_THAT(all[5], Catch::StartsWith("# noise level of psi_mean per level"));
    CHECK(all[6] == "var Np h m value uncertainty F_s p_m p_U error_estimate noise diagnosis");
    CHECK(testing::words(all[7])[0] == "psi_mid");
    CHECK(testing::words(all[8])[0] == "psi_mean");
    CHECK(testing::words(all[7]).size() == 12);
    // Pairing of exact solutions with variables.
    CHECK_THROWS_WITH(rre::parse_command_line(testing::words("--best --var a --var b --exact-column x")),
                      "with 2 --var, give as many exact solutions (one per --var, in the same order) or none; got 1");
    // csv and json carry the same cells.
    const auto json = testing::run_rre("--best --var psi_mid --format json", text);
    CHECK_THAT(json, Catch::StartsWith("[\n  {\"#provenance\": \"rre --best --var psi_mid") &&
                         Catch::Contains("\"var\": \"psi_mid\", \"Np\": "));
    const auto csv = testing::run_rre("--best --var psi_mid --format csv", text);
    CHECK_THAT(csv, Catch::Contains("\nvar,Np,h,m,value,uncertainty,F_s,p_m,p_U,error_estimate,noise,diagnosis\n"));
}

TEST_CASE("rre --best: two levels give the weaker two-level estimate; gross departures abstain", "[best]") {
    // v = 1 + h^2/4 at h = 1/2, 1/4: one difference, which no diagnosis can judge. The two-level
    // estimate: U = 3 |D| / (2^2 - 1) = |D| = 3/64 (F_s = 3); the true error of the finest value is
    // h^2/4 = 1/64.
    const std::string two =
        "# g\nh v\n5.0e-1 1.06250000000000000000000000000000000e+00\n2.5e-1 1.01562500000000000000000000000000000e+00\n";
    const std::string out = testing::run_rre("--best --var v --exact 1", two);
    const auto t = run_to_table("--best --var v --exact 1", two);
    CHECK(t.rows[0][t.column_index("diagnosis")] == "two-level");
    // (plus the noise floor of the value, ten times its 36-digit representation noise)
    CHECK(testing::near_relative(t.column<float128>("uncertainty")[0], float128(3) / 64, float128(1e-30)));
    CHECK(t.column<float128>("abs_error")[0] == float128(1) / 64);
    CHECK_THAT(out, Catch::Contains("# v: two-level estimate: the weaker kind"));
    // v = 1 + h/4 (exact binary values) told p_m = 2, 4, ...: column 0 has p_U = 1 = p_0 / 2, a
    // moderate departure, constant along the column: a pre-asymptotic candidate with Xing and
    // Stern's factor, FS(1/2) = 2.45 - 0.85/2 on |D| / (2^1 - 1), that is F_s = 2.025 (2^2 - 1) =
    // 6.075 on |D| / (2^2 - 1). The true error of V[g][0] is h/4 = |D| / (2^1 - 1).
    std::string first_order = "# first order\nh v\n";
    for (int k = 1; k <= 8; ++k) {
        const float128 h = float128(1) / (1 << k);
        first_order += levels::format_real(h) + " " + levels::format_real(float128(1 + h / 4)) + "\n";
    }
    const auto wrong = run_to_table("--best --var v --exact 1", first_order);
    CHECK(wrong.rows[0][wrong.column_index("diagnosis")] == "non-asymptotic");
    CHECK(testing::near_relative(wrong.column<float128>("F_s")[0], float128(6075) / 1000,
                                 float128(64) * testing::epsilon<float128>()));
    CHECK(wrong.column<float128>("abs_error")[0] <= wrong.column<float128>("uncertainty")[0]);
    // v = 1 + sqrt(h) on h = 4^-k (exact binary values) told p_m = 2, 4, ...: p_U = 1/2 in every
    // column against 2, 4, ...: gross departures, no candidate, and --best says so.
    std::string half_order = "# half order\nh v\n";
    for (int k = 1; k <= 8; ++k) {
        const float128 root = float128(1) / (1 << k);
        half_order += levels::format_real(float128(root * root)) + " " + levels::format_real(float128(1 + root)) + "\n";
    }
    const auto gross = run_to_table("--best --var v", half_order);
    CHECK(gross.rows[0][gross.column_index("diagnosis")] == "abstain");
    CHECK_THAT(testing::run_rre("--best --var v", half_order), Catch::Contains("# v: abstain: no cell is ok (cells: "));
    // Told the right orders, p_m = 1 + m, one step removes the only term: the estimate is exact.
    const auto right = run_to_table("--best --var v --p0 1 --dp 1 --exact 1", first_order);
    CHECK(right.rows[0][right.column_index("diagnosis")] == "ok");
    CHECK(right.column<float128>("abs_error")[0] <= right.column<float128>("uncertainty")[0]);
}

TEST_CASE("rre --best: F_s grows as p_U falls below p_m, and the noise of the value is a floor", "[best]") {
    // phi = 1 + h^2 + h^3 told p_m = 2, 4: column 0 has p_U < 2 (the h^3 term slows the
    // differences down), column 1 removes h^2 and leaves the h^3 term, p_U = 3 against p_1 = 4.
    // Built so that the chosen cell is in column 0: F_s = 1.25 max(1, (4 - 1) / (2^p_U - 1)) > 1.25.
    std::string text = "# two terms\nh v\n";
    for (int k = 4; k <= 14; ++k) {
        const float128 h = float128(1) / (1 << k);
        text += levels::format_real(h) + " " + levels::format_real(float128(1 + h * h + h * h * h / 1000)) + "\n";
    }
    const auto t = run_to_table("--best --var v --exact 1 --max-m 0", text);
    REQUIRE(t.rows[0][t.column_index("diagnosis")] == "ok");
    const float128 f_s = t.column<float128>("F_s")[0], p_u = t.column<float128>("p_U")[0];
    const float128 p_m = t.column<float128>("p_m")[0];
    using std::pow;
    INFO("F_s " << levels::format_real(f_s) << ", p_U " << levels::format_real(p_u) << ", p_m " << levels::format_real(p_m));
    if (p_u < p_m)
        CHECK(testing::near_relative(f_s, float128(5) / 4 * (pow(float128(2), p_m) - 1) / (pow(float128(2), p_u) - 1),
                                     float128(64) * testing::epsilon<float128>()));
    else
        CHECK(f_s == float128(5) / 4);
    const float128 u = t.column<float128>("uncertainty")[0];
    const float128 expected = f_s * t.column<float128>("error_estimate")[0] + t.column<float128>("noise")[0];
    CHECK(testing::near_relative(u, expected, float128(8) * testing::epsilon<float128>()));
    CHECK(t.column<float128>("abs_error")[0] <= u);
}

TEST_CASE("Celik's procedure recovers p, the limit and the GCI of a one-term expansion with unequal ratios", "[gci]") {
    // phi(h) = 2 + 3 h^1.5 on h = 0.1, 0.15, 0.3 (r21 = 1.5, r32 = 2). With one term Celik's
    // equation for p is exact, phi_ext21 = 2, and GCI_fine21_abs = 1.25 |phi1 - 2| (since
    // eps21 = 3 h1^p (r21^p - 1)); the asymptotic ratio is phi1/phi2.
    using R = float128;
    using std::pow;
    const R p = R(3) / 2;
    const R h1 = R(1) / 10, h2 = R(3) / 20, h3 = R(3) / 10;
    auto phi = [&](const R& h) { return R(2 + 3 * pow(h, p)); };
    const rre::GciReport<R> r = rre::celik_gci(h1, h2, h3, phi(h1), phi(h2), phi(h3));
    CHECK(r.convergence == "monotone");
    REQUIRE(r.p);
    INFO("p = " << levels::format_real(*r.p) << " after " << r.iterations << " iterations");
    CHECK(testing::near_relative(*r.p, p, R(1000) * testing::epsilon<R>()));
    CHECK(r.iterations > 1);  // unequal ratios need the iteration
    CHECK(testing::near_relative(*r.phi_ext21, R(2), R(1000) * testing::epsilon<R>()));
    CHECK(testing::near_relative(*r.gci_fine21_absolute, R(5) / 4 * (phi(h1) - 2), R(1000) * testing::epsilon<R>()));
    CHECK(testing::near_relative(*r.u_num, *r.gci_fine21_absolute / R("1.15"), R(8) * testing::epsilon<R>()));
    CHECK(testing::near_relative(*r.asymptotic_ratio, phi(h1) / phi(h2), R(1000) * testing::epsilon<R>()));
}

TEST_CASE("Celik's procedure is sign-safe: oscillation, divergence and zero differences give NA, not nan", "[gci]") {
    using R = double;
    // Oscillatory: eps21 = -0.004 - 0.01 < 0 < eps32: Celik's s = -1 branch, p finite.
    const auto osc = rre::celik_gci<R>(0.1, 0.2, 0.4, 1.001, 0.996, 1.01);
    CHECK(osc.convergence == "oscillatory");
    REQUIRE(osc.p);
    CHECK(std::isfinite(*osc.p));
    CHECK(*osc.ratio_R < 0);
    // Divergent: the differences grow toward the fine grid.
    const auto div = rre::celik_gci<R>(0.1, 0.2, 0.4, 1.4, 1.2, 1.1);
    CHECK(div.convergence == "divergent");
    CHECK_FALSE(div.p);
    CHECK_FALSE(div.gci_fine21);
    CHECK_FALSE(div.note.empty());
    // A zero difference.
    const auto zero = rre::celik_gci<R>(0.1, 0.2, 0.4, 1.0, 1.0, 1.1);
    CHECK(zero.convergence == "zero-difference");
    CHECK_FALSE(zero.p);
    CHECK_FALSE(zero.ratio_R);
}

TEST_CASE("rre --gci takes unequal ratios and writes text, Markdown and LaTeX", "[gci][program]") {
    // phi = 2 + 3 h^1.5 again, as a levels file with h = 0.3, 0.15, 0.1.
    const std::string text =
        "# g\n# columns: Np h v\n"
        // 2 + 3 h^1.5 to 36 digits (Python decimal, 60-digit arithmetic)
        "10 3.0e-1 2.49295030175464950211127280452072192e+00\n"
        "20 1.5e-1 2.17428425057933375983306694299020798e+00\n"
        "30 1.0e-1 2.09486832980505137995996680633298156e+00\n";
    const auto t = run_to_table("--gci --var v", text);
    REQUIRE(t.rows.size() == 1);  // one triplet
    CHECK(t.columns[0] == "var");
    auto value = [&](const std::string& quantity) { return t.rows[0][t.column_index(quantity)]; };
    CHECK(value("convergence") == "monotone");
    CHECK(value("N1") == "30");
    CHECK(value("note") == "NA");
    float128 p;
    REQUIRE(levels::parse_real(value("p"), p) == levels::NumberProblem::none);
    // The file holds 36-digit roundings of the expansion: p to about 1e-30.
    CHECK(testing::near_relative(p, float128(3) / 2, float128("1e-30")));
    const std::string md = testing::run_rre("--gci --var v --format markdown", text);
    CHECK(md.find("| `convergence` | monotone |") != std::string::npos);
    CHECK(md.find("| `p` | 1.") != std::string::npos);
    CHECK(md.find("\\|eps21/phi1\\|") != std::string::npos);  // a bar inside a cell is escaped
    const std::string tex = testing::run_rre("--gci --var v --format latex", text);
    CHECK(tex.find("\\begin{tabular}{lll}") != std::string::npos);
    CHECK(tex.find("\\texttt{GCI\\_fine21}") != std::string::npos);
    CHECK(tex.find("r21\\^{}p") != std::string::npos);
    CHECK(tex.find("\\texttt{monotone}") != std::string::npos);
    // Errors: too few levels, options that --gci does not use.
    const std::string two = "# g\n# columns: h v\n2.0e-1 1.1\n1.0e-1 1.05\n";
    CHECK_THROWS_WITH(testing::run_rre("--gci --var v", two), "--gci needs 3 levels, the file has 2 (add levels)");
    CHECK_THROWS_WITH(rre::parse_command_line(testing::words("--gci --orders apparent")),
                      "--gci does not use --orders (the procedure estimates its own order from each three levels)");
}

TEST_CASE("rre --gci on more levels reports every successive triplet, for every variable", "[gci][program]") {
    const std::string text = levels_text<float128>(closed_form(1, 8), false);  // N_p = 8 .. 256: 6 levels
    const auto t = run_to_table("--gci --var psi_mid,psi_mean", text);
    REQUIRE(t.rows.size() == 2 * 4);  // (6 - 2) triplets per variable
    CHECK(t.rows[0][0] == "psi_mid");
    CHECK(t.rows[4][0] == "psi_mean");
    CHECK(t.rows[0][t.column_index("N1")] == "32");
    CHECK(t.rows[3][t.column_index("N1")] == "256");
    // Each row is Celik's procedure on its three levels: the first row's p is that of N = 8, 16, 32.
    const Levels l = closed_form(1, 8);
    const auto r = rre::celik_gci(float128(l.h[2]), float128(l.h[1]), float128(l.h[0]), float128(l.mid[2]),
                                  float128(l.mid[1]), float128(l.mid[0]));
    REQUIRE(r.p);
    CHECK(t.rows[0][t.column_index("p")] == levels::format_real(*r.p));
}
