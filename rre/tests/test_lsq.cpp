// rre --lsq, the least-squares procedure of Eca and Hoekstra (2014) (lsq.hpp). On data that lie
// on a single power the paper's abstract says the method "reduces to the well known Grid
// Convergence Index": that is checked against Celik's procedure (gci.hpp). The other branches are
// checked against rre/tests/lsq_reference.py, the same procedure coded again in mpmath.
#include <catch2/catch.hpp>

#include <cmath>
#include <sstream>
#include <vector>

#include "gci.hpp"
#include "lsq.hpp"
#include "near.hpp"
#include "precision.hpp"
#include "program_harness.hpp"

using levels::float128;

TEST_CASE("on a single power the least-squares uncertainty is the GCI", "[lsq]") {
    // phi = 1 + h^1.5 / 2 on h = 1/2 .. 1/32: the RE fit is exact (sigma 0, p = 1.5), so
    // U = 1.25 |phi_1 - phi_0| = 1.25 |eps_21| / (r^p - 1), Celik's GCI_fine21_abs.
    using Real = float128;
    using std::pow;
    std::vector<Real> h, phi;
    for (int k = 1; k <= 5; ++k) {
        h.push_back(Real(1) / (1 << k));
        phi.push_back(1 + pow(h.back(), Real(3) / 2) / 2);
    }
    const rre::LsqReport<Real> r = rre::eca_hoekstra(h, phi);
    REQUIRE(r.note.empty());
    REQUIRE(r.p_established);
    CHECK(testing::near_relative(*r.p, Real(3) / 2, Real("1e-12")));
    CHECK(r.fit == rre::LsqFit::re);
    CHECK(*r.safety_factor == Real(5) / 4);
    CHECK(*r.sigma < Real("1e-15") * *r.uncertainty);
    CHECK(testing::near_relative(*r.uncertainty, Real(5) / 4 * (phi.back() - 1), Real("1e-12")));
    const auto celik = rre::celik_gci(h[4], h[3], h[2], phi[4], phi[3], phi[2]);
    REQUIRE(celik.gci_fine21_absolute);
    CHECK(testing::near_relative(*r.uncertainty, *celik.gci_fine21_absolute, Real("1e-12")));
}

TEST_CASE("least squares with an observed order above 2 and on scattered data", "[lsq]") {
    // Reference values: /usr/bin/python3 rre/tests/lsq_reference.py (50-digit mpmath).
    using Real = float128;
    const std::vector<Real> h{Real(1), Real(1) / 2, Real(1) / 4, Real(1) / 8, Real(1) / 16};
    std::vector<Real> steep;
    for (const Real& x : h) steep.push_back(1 + x * x * x + x * x * x * x);
    const auto a = rre::eca_hoekstra(h, steep);
    REQUIRE(a.note.empty());
    CHECK(a.p_established);
    CHECK(testing::near_relative(*a.p, Real("3.4138961648199579811"), Real("1e-9")));
    CHECK(a.fit == rre::LsqFit::second);  // p > 2: the better of the fits 1 and 2
    CHECK(a.weighted);
    CHECK(testing::near_relative(*a.phi0, Real("0.96090284778225806452"), Real("1e-15")));
    CHECK(testing::near_relative(*a.sigma, Real("0.096886957680405047218"), Real("1e-15")));
    CHECK(testing::near_relative(*a.data_range, Real("0.499935150146484375"), Real("1e-15")));
    CHECK(*a.safety_factor == 3);  // p outside 0.5 .. 2.1
    CHECK(testing::near_relative(*a.uncertainty, Real("0.15110990138630222464"), Real("1e-15")));

    const std::vector<Real> scatter{Real("1.1"), Real("0.95"), Real("1.03"), Real("0.99"), Real("1.004")};
    const auto b = rre::eca_hoekstra(h, scatter);
    REQUIRE(b.note.empty());
    CHECK_FALSE(b.p_established);  // the best RE fit sits at the edge of the search
    CHECK(b.fit == rre::LsqFit::second);
    CHECK(b.weighted);
    CHECK(testing::near_relative(*b.phi0, Real("0.99876702508960573477"), Real("1e-15")));
    CHECK(testing::near_relative(*b.sigma, Real("0.027240190530047837697"), Real("1e-15")));
    CHECK(testing::near_relative(*b.data_range, Real("0.0375"), Real("1e-15")));
    CHECK(*b.safety_factor == 3);
    CHECK(testing::near_relative(*b.uncertainty, Real("0.033046642142951063504"), Real("1e-15")));
}

TEST_CASE("rre --lsq writes one row per variable and refuses too few levels", "[lsq][program]") {
    std::string text = "# power\nNp h v w\n";
    using std::pow;
    for (int k = 1; k <= 5; ++k) {
        const float128 x = float128(1) / (1 << k);
        text += std::to_string(1 << k) + " " + levels::format_real(x) + " " +
                levels::format_real(float128(1 + pow(x, float128(3) / 2) / 2)) + " " +
                levels::format_real(float128(2 + x * x)) + "\n";
    }
    std::istringstream in(testing::run_rre("--lsq --var v,w --exact 1 --exact 2", text));
    const auto t = levels::read_levels(in, "out");
    REQUIRE(t.rows.size() == 2);
    CHECK(t.columns == std::vector<std::string>{"var", "Np", "h", "value", "uncertainty", "phi0", "p", "fit", "weighted",
                                                "sigma", "data_range", "F_s", "epsilon", "deviation", "error",
                                                "abs_error"});
    for (std::size_t r = 0; r < 2; ++r) {
        CHECK(t.rows[r][t.column_index("Np")] == "32");
        CHECK(t.column<float128>("abs_error")[r] <= t.column<float128>("uncertainty")[r]);
    }
    CHECK(t.rows[0][t.column_index("fit")] == "RE");
    const std::string three = "# g\nh v\n0.5 1.1\n0.25 1.03\n0.125 1.01\n";
    CHECK_THROWS_WITH(testing::run_rre("--lsq --var v", three),
                      "--lsq needs 4 levels, the file has 3 (add levels, or give the formal order with --p0 for three)");
}
