// rre on the data practitioners have: uneven refinement ratios, three levels, terms that appear
// late, orders nobody told it, grid-independent sequences. Every sequence is built here from a
// closed form whose limit is known exactly; the checks compare rre's uncertainty with that limit,
// or its order with one found by an independent root search.
#include <catch2/catch.hpp>

#include <cmath>
#include <sstream>
#include <string>
#include <vector>

#include "levels_file.hpp"
#include "near.hpp"
#include "precision.hpp"
#include "program_harness.hpp"

using levels::float128;

namespace {

// A levels file `h v` from the spacings and values, in binary128.
std::string levels_text(const std::vector<float128>& h, const std::vector<float128>& v) {
    std::string text = "# test levels; type test; digits 36\nh v\n";
    for (std::size_t g = 0; g < h.size(); ++g) text += levels::format_real(h[g]) + " " + levels::format_real(v[g]) + "\n";
    return text;
}

std::vector<float128> inverse(const std::vector<int>& n) {
    std::vector<float128> h;
    for (int k : n) h.push_back(float128(1) / k);
    return h;
}

levels::LevelsTable run_to_table(const std::string& arguments, const std::string& text) {
    std::istringstream back(testing::run_rre(arguments, text));
    return levels::read_levels(back, "out");
}

// The --best row: uncertainty, |E| against `limit`, diagnosis.
struct Best {
    std::string diagnosis;
    float128 uncertainty = 0, abs_error = 0;
};

Best best(const std::string& options, const std::string& text, const std::string& limit) {
    const auto t = run_to_table("--best --var v --exact " + limit + " " + options, text);
    Best b;
    b.diagnosis = t.rows[0][t.column_index("diagnosis")];
    if (b.diagnosis != "abstain") {
        b.uncertainty = t.column<float128>("uncertainty")[0];
        b.abs_error = t.column<float128>("abs_error")[0];
    }
    return b;
}

}  // namespace

TEST_CASE("uneven ratios: exact data are never read as noise, and --best bounds them", "[uneven]") {
    // v = 1 + h + h^2 on N = 4, 5, 6, 8, 10, 13, 16: the differences grow where the step grows
    // (1/6 - 1/8 > 1/5 - 1/6), which is not noise. Told p_m = 1 + m, no cell of the first two
    // columns may be roundoff, and the estimate bounds |E| (limit 1).
    const std::vector<float128> h = inverse({4, 5, 6, 8, 10, 13, 16});
    std::vector<float128> v;
    for (const float128& x : h) v.push_back(1 + x + x * x);
    const std::string text = levels_text(h, v);
    const auto t = run_to_table("--var v --p0 1 --dp 1", text);
    const auto m = t.column<long double>("m");
    for (std::size_t r = 0; r < t.rows.size(); ++r)
        if (m[r] <= 1) CHECK(t.rows[r][t.column_index("diagnosis")] != "roundoff");
    const Best b = best("--p0 1 --dp 1", text, "1");
    REQUIRE(b.diagnosis != "abstain");
    CHECK(b.abs_error <= b.uncertainty);
    // v = cos(1) + h^2 e^h (orders 2, 3, 4, ...) on N = 10, 12, 20, 24, 40, 48, 80, ratios 1.2
    // and 1.67 alternating: an estimate that bounds.
    const std::vector<float128> g = inverse({10, 12, 20, 24, 40, 48, 80});
    std::vector<float128> w;
    for (const float128& x : g) w.push_back(cos(float128(1)) + x * x * exp(x));
    const Best c = best("", levels_text(g, w), levels::format_real(float128(cos(float128(1)))));
    REQUIRE(c.diagnosis != "abstain");
    CHECK(c.abs_error <= c.uncertainty);
}

TEST_CASE("rre --gci weighs each difference by its step: a convergent uneven triplet is monotone", "[uneven]") {
    // Central differences of e^x at 0, (e^h - e^-h)/(2h) = sinh(h)/h, on N = 10, 12, 20: |eps21| >
    // |eps32| because r21 = 5/3 > r32 = 6/5, yet the data converge. The order solves
    // eps32/eps21 = r21^p (r32^p - 1)/(r21^p - 1); found here by bisection in double on [1, 3],
    // independently of Celik's fixed-point iteration in gci.hpp.
    const std::vector<float128> h = inverse({10, 12, 20});
    std::vector<float128> v;
    for (const float128& x : h) v.push_back(sinh(x) / x);
    const auto t = run_to_table("--gci --var v --exact 1", levels_text(h, v));
    CHECK(t.rows[0][t.column_index("convergence")] == "monotone");
    const double eps21 = static_cast<double>(v[1] - v[2]), eps32 = static_cast<double>(v[0] - v[1]);
    const double r21 = 20.0 / 12, r32 = 12.0 / 10;
    auto f = [&](double p) { return std::pow(r21, p) * (std::pow(r32, p) - 1) / (std::pow(r21, p) - 1) - eps32 / eps21; };
    double lo = 1, hi = 3;
    for (int i = 0; i < 200; ++i) {
        const double mid = (lo + hi) / 2;
        ((f(lo) > 0) == (f(mid) > 0) ? lo : hi) = mid;
    }
    const float128 p = t.column<float128>("p")[0];
    CHECK(std::fabs(static_cast<double>(p) - lo) < 1e-12);
    CHECK(std::fabs(static_cast<double>(p) - 2.0012) < 1e-4);  // the value Celik's iteration gives
    // GCI_fine21_abs bounds the finest error |E1| = |1 - sinh(1/20) * 20| = 4.2e-4.
    CHECK(t.column<float128>("GCI_fine21_abs")[0] >= abs(t.column<float128>("E1")[0]));
}

TEST_CASE("rre --best guards against a low-order term that appears late", "[uneven]") {
    // v = 1 + h^2 + c h^(1/2) on h = 2^-1 .. 2^-12: the coarse levels show order 2, the finest
    // ones the h^(1/2) term. For every c the estimate must bound |E| (limit 1) or abstain.
    std::vector<float128> h;
    for (int k = 1; k <= 12; ++k) h.push_back(float128(1) / (1 << k));
    for (const char* c : {"1e-2", "1e-3", "1e-4", "1e-5", "1e-6"}) {
        std::vector<float128> v;
        for (const float128& x : h) v.push_back(1 + x * x + float128(c) * sqrt(x));
        const Best b = best("", levels_text(h, v), "1");
        INFO("c = " << c << ": " << b.diagnosis << ", U " << levels::format_real(b.uncertainty) << ", |E| "
                    << levels::format_real(b.abs_error));
        if (b.diagnosis != "abstain") CHECK(b.abs_error <= b.uncertainty);
    }
}

TEST_CASE("rre --orders apparent judges cells by the orders it measures: trapezoid rule of sqrt(x), cbrt(x)",
          "[uneven]") {
    // The composite trapezoid rule for the integral of x^a over [0, 1] = 1/(1+a), a = 1/2 and 1/3,
    // errors of orders 1 + a, 2, ... (Navot): no default p0 fits them, and none is given.
    for (const int root : {2, 3}) {
        std::vector<float128> h, v;
        for (int k = 0; k <= 12; ++k) {
            const long n = 1L << k;
            float128 sum = 0;
            for (long i = 1; i < n; ++i) sum += root == 2 ? sqrt(float128(i) / n) : cbrt(float128(i) / n);
            h.push_back(float128(1) / n);
            v.push_back((sum + float128(1) / 2) / n);
        }
        const std::string limit = root == 2 ? "0.666666666666666666666666666666666666667" : "0.75";
        const Best b = best("--orders apparent", levels_text(h, v), limit);
        INFO("root " << root << ": " << b.diagnosis);
        REQUIRE(b.diagnosis != "abstain");
        CHECK(b.abs_error <= b.uncertainty);
    }
}

TEST_CASE("a grid-independent sequence gives its value with U from the noise", "[uneven]") {
    const std::vector<float128> h = inverse({2, 4, 8, 16, 32});
    const std::vector<float128> v(h.size(), float128(7) / 3);
    const auto t = run_to_table("--best --var v", levels_text(h, v));
    CHECK(t.rows[0][t.column_index("diagnosis")] == "constant");
    CHECK(t.column<float128>("value")[0] == float128(7) / 3);
    // The noise of a 36-digit value: at most a few hundred epsilon of 7/3, never zero.
    const float128 u = t.column<float128>("uncertainty")[0];
    CHECK(u > 0);
    CHECK(u < 1000 * testing::epsilon<float128>() * 7 / 3);
}

TEST_CASE("rre --lsq --p0 takes the formal order, and three levels with it", "[uneven][lsq]") {
    // Composite Simpson rule for the integral of cos over [0, pi/2] = 1 (orders 4, 6, ...), N = 2 .. 256.
    const float128 pi = boost::math::constants::pi<float128>();
    std::vector<float128> h, v;
    for (int k = 1; k <= 8; ++k) {
        const long n = 1L << k;
        const float128 step = pi / 2 / n;
        float128 sum = cos(float128(0)) + cos(pi / 2);
        for (long i = 1; i < n; ++i) sum += (i % 2 ? 4 : 2) * cos(i * step);
        h.push_back(step);
        v.push_back(sum * step / 3);
    }
    const auto four = run_to_table("--lsq --var v --p0 4 --exact 1", levels_text(h, v));
    const float128 u = four.column<float128>("uncertainty")[0], e = four.column<float128>("abs_error")[0];
    CHECK(e <= u);
    const auto two = run_to_table("--lsq --var v --exact 1", levels_text(h, v));
    CHECK(u < two.column<float128>("uncertainty")[0]);  // the formal order tightens the bar
    // Three levels: the fit 2 (h^4 here) alone, F_s = 3.
    const std::vector<float128> h3(h.end() - 3, h.end()), v3(v.end() - 3, v.end());
    const auto three = run_to_table("--lsq --var v --p0 4 --exact 1", levels_text(h3, v3));
    CHECK(three.rows[0][three.column_index("fit")] == "2");
    CHECK(three.column<float128>("F_s")[0] == 3);
    CHECK(three.column<float128>("abs_error")[0] <= three.column<float128>("uncertainty")[0]);
}
