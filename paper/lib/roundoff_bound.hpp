// How far binary128 round-off can move an RRE cell: a bound derived, not fitted, against which the
// ledger checks that our binary128 triangle departs from the exact-arithmetic one only as far as
// round-off allows (docs: paper/README.md, "The ledger's verdicts").
//
// Inputs: the exact triangle (rre on the 100-digit reference levels, data/reference/rre/) and the
// measured departure of each binary128 level from the exact one, delta_g = |psi_g - psi_g^exact|
// (data/solver/ against data/reference/). First-order worst-case propagation through rre's steps:
//
//   b[g][0] = delta_g + eps |V[g][0]|      (reading the level's text into binary128, printing it back)
//   known orders (Eq. 33), r = q^{p_{m-1}}:
//     b[g][m] = (r b[g][m-1] + b[g-1][m-1]) / (r - 1) + 2 eps |V[g][m]|
//   apparent orders (Eq. 36), r = q^{p}, p = p_U[g][m-1], D = V[g][m-1] - V[g-1][m-1]:
//     b[g][m] = (r b[g][m-1] + b[g-1][m-1]) / (r - 1) + |D| r ln q / (r - 1)^2 bp_U[g][m-1] + 2 eps |V[g][m]|
//   orders of three or two levels (Eq. 35, 25), with D1, D2 the exact differences and E the exact errors:
//     bp_U[g][m] = ((b[g-1] + b[g-2]) / |D1| + (b[g] + b[g-1]) / |D2|) / ln q + 4 eps |p_U|
//     bp_E[g][m] = (bE[g-1] / |E[g-1]| + bE[g] / |E[g]|) / ln q + 4 eps |p_E|,  bE = b + a
//
// eps = 2^-112 is binary128's epsilon; 2 eps |V| is rre's own rounding of one step (its noise
// model's allowance, docs/levels-format.md); a = analytical_bound(Psi) bounds the binary128
// analytical value rre subtracts V from. A linearization that no longer holds (an order bound of
// 1 or more feeding a step) gives an unbounded cell, as does an undefined input.
#pragma once

#include <map>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "rre/orders.hpp"
#include "rre_output.hpp"
#include "table_io.hpp"

namespace report {

// binary128: epsilon 2^-112 (about 1.93e-34).
Number binary128_epsilon();

// A bound on the error of a binary128 analytical value Psi (e^{1/2}, e - 1, 2/pi, e^{-pi^2}, ...):
// 2 eps |Psi| (1 + |ln |Psi||), the rounding of the result and of the library function (an ulp
// each), and for an exponential e^x the relative error of its argument, which the result carries
// |x| = |ln Psi| times (x = -pi^2 holds three roundings).
Number analytical_bound(Number psi);

// |ours - exact| of the column at every level both files have, by Np (exact decimal difference).
// levels::InputError when a level of `ours` is missing from `exact`.
std::map<long, Number> level_departures(const Table& ours, const Table& exact, const std::string& column);

using rre::Orders;

struct CellBound {
    Number value = 0;               // bound on |V_ours - V_exact|; infinity: unbounded
    Number error = 0;               // the same for E (value + the analytical bound)
    std::optional<Number> p_U, p_E; // bounds on the orders, where the exact order is defined
};

class RoundoffBound {
public:
    // `exact`: the exact-arithmetic triangle; `departures`: delta by Np for every level it has;
    // `analytical`: the bound a on the binary128 analytical value. Known orders p_m = p0 + m dp.
    RoundoffBound(const RreOutput& exact, Orders orders, const std::map<long, Number>& departures, Number analytical,
                  Number p0 = 2, Number dp = 2);
    // The bound of cell (Np, m); nullptr when the exact triangle has no such cell.
    const CellBound* at(long Np, int m) const;

private:
    std::map<std::pair<long, int>, CellBound> cells_;
};

}  // namespace report
