// When an order of accuracy counts as "obtained" a posteriori: the one criterion of the project,
// used by Tables 3 and 4, Fig. 15, the reproduction ledger and the report's text. The paper never
// states its test; its text counts a single level ("we now attain a single result in the order of
// accuracy equal to 10 for the p_U set, i.e., p_4 = 10", Sec. 4.1).
//
// The rule takes its band from the data, cell by cell, not from a chosen tolerance:
//
//   At extrapolation m the exact-arithmetic sequence of p (p_U of the apparent-order RRE, Eq. 35;
//   p_E of the known-order RRE, Eq. 25) over the levels converges to a true order P_m of the
//   expansion, P = p0 + k dp (Eq. 6, 34): P_m is the true order nearest p at the finest level,
//   established when the two finest values both lie within dp/2 of it and the finer is the nearer.
//   At a cell, d = |p_exact - P_m| is the pre-asymptotic drift (how far exact arithmetic itself
//   still is from P_m there) and u the uncertainty of the measured p (binary128: our derived bound
//   on p, roundoff_bound.hpp; exact arithmetic: 0). P_m is obtained at the cell when
//   |p - P_m| <= u + d and u + d < dp/2, that is when the cell can tell P_m from its neighbours
//   P_m +- dp. It is obtained at m when it is obtained at one level or more and is at least the
//   order obtained at m - 1; the set stops at the first m without it (degeneration).
//
// dp/2 is not a knob: it is half the spacing of the orders the expansion allows, the widest band
// that still singles out one of them. A hit is pre-asymptotic when d > u: the distance from P_m
// there is the sequence's own drift, larger than round-off can explain.
//
// On the exact triangle with our bound as spread the same rule tells what a binary128 computation
// resolves: a hit is guaranteed when |p - P| + u <= u + d, possible when |p - P| - u <= u + d
// (both with u + d < dp/2). A fixed tolerance (the sensitivity study's, and the failure studies'
// measured data, which carry no exact reference) replaces the band by |p - P| <= tolerance.
#pragma once

#include <limits>
#include <map>
#include <optional>
#include <string>
#include <vector>

#include "rre_output.hpp"

namespace report {

struct OrderCriterion {
    Number p0 = 2;                    // the first true order (Eq. 34)
    Number dp = 2;                    // the step of the true orders
    std::optional<Number> tolerance;  // empty: the data's band u + d; set: a fixed band
};

// The fixed-tolerance reading (a reported parameter, never the verdict's rule).
OrderCriterion fixed_tolerance(Number tolerance, Number p0 = 2, Number dp = 2);

struct OrderSample {
    long Np = 0;
    std::size_t level = 0;  // consecutive levels differ by one
    int m = 0;
    Number value = 0;
    Number spread = 0;      // u: 0 exact; infinity unbounded
    Number drift = std::numeric_limits<Number>::quiet_NaN();  // d; NaN: no exact sequence here
    Number limit = std::numeric_limits<Number>::quiet_NaN();  // P_m of the exact sequence
};

// Sets each sample's drift d and limit P_m from the exact-arithmetic samples of the same column
// (the sample of the same Np and m); samples without an exact counterpart, or at an m where the
// exact sequence establishes no limit, keep NaN and decide nothing under the data's band.
void attach_drift(std::vector<OrderSample>& samples, const std::vector<OrderSample>& exact, const OrderCriterion& criterion);
// The exact sequence's limit P_m at each m where one is established.
std::map<int, Number> exact_limits(const std::vector<OrderSample>& exact, const OrderCriterion& criterion);

enum class HitRule { as_measured, guaranteed, possible };

struct OrderAtM {
    int m = 0;
    bool obtained = false;
    Number order = 0;          // P, when obtained
    std::vector<long> hits;    // the levels (Np) that hit P
    int run = 0;               // the longest run of consecutive hit levels
    // The sample that decided: when obtained, the hit closest to P; otherwise the sample closest
    // to an admissible order (the closest miss). any_value is false when no sample exists at m.
    bool any_value = false;
    long decided_Np = 0;
    Number decided_value = 0;
    Number decided_target = 0;  // the P it was compared with
    Number decided_spread = 0;  // u and d of that sample
    Number decided_drift = std::numeric_limits<Number>::quiet_NaN();
    // When obtained: every hit is pre-asymptotic (d > u), the order rests on the drift alone.
    bool pre_asymptotic = false;
};

// Every number of `column` ("p_U" or "p_E") in an rre output, by level and m (NA left out).
std::vector<OrderSample> order_samples(const RreOutput& output, const std::string& column);

// The orders obtained at m = 0 .. first failure (that last entry has obtained == false), or up
// to max_m when none fails.
std::vector<OrderAtM> obtained_orders(const std::vector<OrderSample>& samples, int max_m,
                                      const OrderCriterion& criterion, HitRule rule = HitRule::as_measured);

// The criterion at one m against one order P alone (Fig. 15 follows every m up to the last the
// triangle has, with P = p_m, past the set's stop).
OrderAtM order_at(const std::vector<OrderSample>& samples, int m, Number P, const OrderCriterion& criterion,
                  HitRule rule = HitRule::as_measured);

// The orders obtained, in order of m.
std::vector<Number> orders_of(const std::vector<OrderAtM>& entries);
// True when `a` is a prefix of `b` (equal elements, a no longer).
bool is_prefix(const std::vector<Number>& a, const std::vector<Number>& b);
// "{2,4,6,8}" ("{}" when empty); separator ", " for prose and LaTeX.
std::string set_text(const std::vector<Number>& orders, const std::string& separator = ",");
// The a priori orders p0, p0 + dp, ... as the paper prints them: "{2,4,6,8,...}".
std::string a_priori_text(const OrderCriterion& criterion, const std::string& separator = ",");

// One line per m: the hits, or the closest miss.
std::vector<std::string> evidence_lines(const std::vector<OrderAtM>& entries, const std::string& column);

// The criterion in words: lines for the header comments of text twins, and one LaTeX sentence.
// Written once here; every table and the report state it through these.
std::vector<std::string> criterion_text(const OrderCriterion& criterion);
std::string criterion_latex(const OrderCriterion& criterion);

}  // namespace report
