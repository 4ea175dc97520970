// The facts behind each ledger verdict (verdict.hpp), computed from the three values of a number
// or the three sets of an order column. Kept apart from the ledger program so that tests can drive
// them on hand-made inputs.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "report_number.hpp"
#include "order_criterion.hpp"
#include "verdict.hpp"

namespace report {

// How a table prints its numbers (the paper's own rule, found from the cells it shares with exact
// arithmetic: Table 1 cuts, Table 5's digits agree with both cutting and rounding).
enum class PrintRule {
    truncated,             // the significant digits cut (toward zero)
    truncated_or_rounded,  // cut or rounded half up: either reading counts
    magnitude,             // "approximately 1.0E-32": the same power of ten, rounded (log10)
    at_most,               // a claim "N suffice": the exact number is N or less
};
const char* print_rule_name(PrintRule rule);

// One number: the paper's text, ours and the exact value (texts with every digit they have), our
// bound and our departure |ours - exact| (in the quantity the bound bounds), and any evidence that
// the paper contradicts itself.
struct NumberCheck {
    std::string paper, ours, exact;
    PrintRule rule = PrintRule::truncated;
    Number bound = 0;
    Number ours_departure = 0;
    std::string misprint;
};

// P: the paper's digits equal the exact value under the rule; O: ours under the rule, at the
// paper's digits, equals the exact value under it; B: ours_departure <= bound; C: true;
// F: every value the paper's digits can stand for lies farther than `bound` from the exact value.
Evidence number_evidence(const NumberCheck& check);

// An order set (Tables 3, 4, the headline orders): P: paper == guaranteed; O: ours ==
// guaranteed; B: guaranteed is a prefix of ours and ours a prefix of possible; C: the paper is a
// prefix of possible; F: the paper is a proper prefix of guaranteed (it stops first).
Evidence set_evidence(const std::vector<Number>& paper, const std::vector<Number>& ours,
                      const std::vector<Number>& guaranteed, const std::vector<Number>& possible,
                      const std::string& misprint = "");
// One element m of such sets (an absent element: the set stopped before m).
Evidence element_evidence(const std::vector<Number>& paper, const std::vector<Number>& ours,
                          const std::vector<Number>& guaranteed, const std::vector<Number>& possible, std::size_t m);
// A highest order claimed: the sets' last elements compared as numbers (P: equal to the
// guaranteed highest, O likewise, B: guaranteed <= ours <= possible, C: paper <= possible,
// F: paper < guaranteed).
Evidence highest_order_evidence(Number paper, Number ours, Number guaranteed, Number possible);

// The interval of precise values that print as `printed` under `rule`, and the distance from it
// to `value` (0 inside).
Number distance_to_printed(const Decimal& printed, PrintRule rule, const Decimal& value);

}  // namespace report
