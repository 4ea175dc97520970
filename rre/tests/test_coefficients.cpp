// The noise model's coefficients (noise.hpp) against their definition: with known orders the
// triangle is a linear map of the inputs whose step ratios do not depend on the values, so the
// triangle of the unit input e_j holds, in cell (g, m), the weight of input j in V[g][m]. The
// spreads of every cell are then the 2-norms of those weights (and of their differences between
// levels), computed here from G triangles of unit inputs, independently of noise.hpp's windows.
#include <catch2/catch.hpp>

#include <cmath>
#include <vector>

#include "precision.hpp"
#include "richardson.hpp"

using levels::float128;
using Real = float128;

namespace {

void check_spreads(const std::vector<Real>& h) {
    using std::abs;
    using std::sqrt;
    const int G = static_cast<int>(h.size());
    rre::Settings<Real> settings;
    settings.orders = rre::Orders::known;
    const rre::Spacing<Real> spacing = rre::spacing_of(h, Real(1) / 1000000);
    std::vector<Real> values;
    for (const Real& x : h) values.push_back(1 + x * x + x * x * x * x / 3);
    const rre::Triangle<Real> t = rre::extrapolate(values, spacing, settings);
    std::vector<rre::Triangle<Real>> unit;
    for (int j = 0; j < G; ++j) {
        std::vector<Real> e(G, Real(0));
        e[j] = 1;
        unit.push_back(rre::detail::compute_values(e, spacing, settings, {}, true));
    }
    int checked = 0;
    for (int g = 0; g < G; ++g)
        for (int m = 0; m <= g; ++m) {
            const rre::Cell<Real>& cell = t.cells[g][m];
            REQUIRE(cell.value);
            Real value_sum = 0, difference_sum = 0;
            for (int j = 0; j < G; ++j) {
                const Real w = unit[j].cells[g][m].value.value();
                // V[g][m] depends on the inputs g - m .. g only.
                if (j < g - m || j > g) CHECK(w == 0);
                value_sum += w * w;
                if (m < g) {
                    const Real d = w - unit[j].cells[g - 1][m].value.value();
                    difference_sum += d * d;
                }
            }
            const Real tolerance = 1024 * std::numeric_limits<Real>::epsilon();
            INFO("g = " << g << ", m = " << m);
            CHECK(abs(cell.value_spread - sqrt(value_sum)) <= tolerance * sqrt(value_sum));
            if (m < g) CHECK(abs(cell.difference_spread - sqrt(difference_sum)) <= tolerance * sqrt(difference_sum));
            ++checked;
        }
    CHECK(checked == G * (G + 1) / 2);
}

}  // namespace

TEST_CASE("the noise coefficients are the triangle's weights of the inputs, constant ratio", "[noise][coefficients]") {
    std::vector<Real> h;
    for (int g = 0; g < 10; ++g) h.push_back(Real(1) / (1L << g));
    check_spreads(h);
}

TEST_CASE("the noise coefficients are the triangle's weights of the inputs, varying ratio", "[noise][coefficients]") {
    // Ratios 2.2, 1.8, 2.0 in turn (the E-algorithm's step ratios).
    std::vector<Real> h{Real(1)};
    const Real ratios[] = {Real(22) / 10, Real(18) / 10, Real(2)};
    for (int g = 1; g < 9; ++g) h.push_back(h.back() / ratios[g % 3]);
    check_spreads(h);
}
