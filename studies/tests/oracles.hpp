// Independent oracles for the failure-study tests: closed forms of the discrete steady solutions
// and a plain Richardson triangle, written from the formulas and not taken from the solver or rre.
#pragma once

#include <cmath>
#include <vector>

#include <boost/math/constants/constants.hpp>

#include "precision.hpp"
#include "three_point_closed_forms.hpp"

namespace studies_test {

using levels::real100;

// The closed forms of the discrete steady solutions (tests/three_point_closed_forms.hpp).
using testing::case1_discrete_mid;
using testing::case2_discrete_mid;

// Repeated Richardson extrapolation with known orders p_m = p0 + m dp and ratio 2 (Eq. 33):
// X[g][m] for m = 0 .. g, from the formula alone.
template <class Real>
std::vector<std::vector<Real>> richardson(const std::vector<Real>& values, int p0, int dp) {
    std::vector<std::vector<Real>> x(values.size());
    for (std::size_t g = 0; g < values.size(); ++g) {
        x[g].push_back(values[g]);
        for (std::size_t m = 1; m <= g; ++m) {
            const Real r = std::ldexp(1.0, p0 + dp * static_cast<int>(m - 1));  // q^p, exact
            x[g].push_back(x[g][m - 1] + (x[g][m - 1] - x[g - 1][m - 1]) / (r - 1));
        }
    }
    return x;
}

}  // namespace studies_test
