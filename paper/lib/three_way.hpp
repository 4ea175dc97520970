// Ours, the paper and exact arithmetic side by side: the inputs every comparing generator takes
// (table3, table4, table5, best_orders, ledger), and the three order sets of one triangle.
//
// Inputs are explicit paths bound to keys on the command line, printed in the provenance exactly
// as given:
//   --rre CASE:VAR:ORDERS=FILE          our binary128 rre output (data/rre/caseN_cubic_VAR_ORDERS.txt)
//   --exact-rre CASE:VAR:ORDERS=FILE    rre on the exact reference (data/reference/rre/caseN_VAR_ORDERS.txt)
//   --levels CASE=FILE                  our binary128 levels (data/solver/caseN_cubic.txt)
//   --exact-levels CASE=FILE            the exact reference levels (data/reference/caseN.txt)
// CASE is I, II or III, VAR mid or mean, ORDERS known or apparent.
#pragma once

#include <map>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "order_criterion.hpp"
#include "roundoff_bound.hpp"
#include "rre/orders.hpp"
#include "rre_output.hpp"
#include "table_io.hpp"

namespace cli {
class Options;
}

namespace report {

// "I:mid:known" and its parts.
struct TriangleKey {
    std::string case_;   // I, II, III
    std::string var;     // mid, mean
    std::string orders;  // known, apparent
    std::string text() const { return case_ + ":" + var + ":" + orders; }
    bool operator<(const TriangleKey& other) const { return text() < other.text(); }
};

class ThreeWayInputs {
public:
    // Declares --rre, --exact-rre, --levels, --exact-levels on `options`.
    void declare(cli::Options& options);
    // After parsing: checks the keys (levels::UsageError for a malformed or repeated key) and
    // reads nothing yet.
    void check();
    // The options as given, for the provenance line: "--rre I:mid:known=data/rre/... ...".
    std::string provenance() const;

    // The triangles and levels, read on first use; levels::UsageError naming the missing option
    // when a generator needs one that was not given.
    const RreOutput& ours(const TriangleKey& key) const;
    const RreOutput& exact(const TriangleKey& key) const;
    const Table& levels(const std::string& case_) const;
    const Table& exact_levels(const std::string& case_) const;
    // The bound of our triangle `key` (roundoff_bound.hpp), from the exact triangle and the
    // departures of our levels of the variable from the exact ones.
    const RoundoffBound& bound(const TriangleKey& key) const;
    // max |psi_ours - psi_exact| over the levels of the variable, and the level where it occurs.
    std::pair<long, Number> largest_departure(const std::string& case_, const std::string& var) const;
    bool has_ours(const TriangleKey& key) const;

private:
    std::vector<std::string> rre_, exact_rre_, levels_, exact_levels_;  // as given
    std::map<std::string, std::string> rre_files_, exact_rre_files_, levels_files_, exact_levels_files_;
    mutable std::map<std::string, std::unique_ptr<RreOutput>> rre_cache_;
    mutable std::map<std::string, std::unique_ptr<Table>> table_cache_;
    mutable std::map<std::string, std::unique_ptr<RoundoffBound>> bound_cache_;
};

// The order column a triangle's sets are read from: p_U from the apparent-order RRE, p_E from
// the known-order RRE.
inline std::string order_column(const std::string& orders) {
    return rre::parse_orders(orders) == rre::Orders::apparent ? "p_U" : "p_E";
}

// The three sets of one order column, by the one criterion (order_criterion.hpp):
//   ours        our binary128 triangle, as measured (u: our bound at the cell)
//   guaranteed  the exact triangle, a hit counting only when our round-off bound cannot undo it
//   possible    the exact triangle, a hit counting when our round-off bound can make it
//   arithmetic  the exact triangle as measured: what exact arithmetic obtains at these levels
// `max_Np` > 0 keeps the levels up to it only.
struct SetComparison {
    std::vector<OrderAtM> ours, guaranteed, possible, arithmetic;
    std::vector<Number> ours_set() const { return orders_of(ours); }
    std::vector<Number> guaranteed_set() const { return orders_of(guaranteed); }
    std::vector<Number> possible_set() const { return orders_of(possible); }
    std::vector<Number> arithmetic_set() const { return orders_of(arithmetic); }
};

SetComparison compare_sets(const RreOutput& ours, const RreOutput& exact, const RoundoffBound& bound,
                           const std::string& column, const OrderCriterion& criterion, long max_Np = 0);

// The exact triangle's order samples with the spread our bound allows them (u) and their drift d
// (order_criterion.hpp; the limit P_m from every reference level, whatever max_Np keeps).
std::vector<OrderSample> exact_samples(const RreOutput& exact, const RoundoffBound& bound, const std::string& column,
                                       long max_Np = 0, const OrderCriterion& criterion = {});
// Our triangle's samples: u our bound at the cell, d from the exact triangle.
std::vector<OrderSample> measured_samples(const RreOutput& ours, const RreOutput& exact, const RoundoffBound& bound,
                                          const std::string& column, long max_Np = 0, const OrderCriterion& criterion = {});
// The exact triangle as exact arithmetic: u = 0, d from itself.
std::vector<OrderSample> arithmetic_samples(const RreOutput& exact, const std::string& column, long max_Np = 0,
                                            const OrderCriterion& criterion = {});

// The cell with the smallest guaranteed error |E_exact| + b (b: our bound on |E|), a tie going to
// the coarser level, then the lower m; levels up to max_Np (0: all). Table 5's pick, and the
// optimum the paper's conclusions speak of. nullptr when no cell has an error and a finite bound.
const RreCell* best_guaranteed_cell(const RreOutput& exact, const RoundoffBound& bound, long max_Np = 0);

// The exact triangle's order at one cell (nullopt where undefined).
std::optional<Number> exact_order(const RreOutput& exact, long Np, int m, const std::string& column);

}  // namespace report
