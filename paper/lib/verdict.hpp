// The reproduction ledger's verdicts: one decision table for every number it checks, written here
// once and stated, through decision_table_text(), in the ledger's header comments and the report.
//
// Each paper number is set beside the exact-arithmetic value of the same quantity and ours
// (binary128). Five facts decide:
//   P  the paper's printed digits equal the exact value under the table's own printing rule
//   O  ours, printed by the same rule, equals the exact value printed by it
//   B  ours lies within our derived binary128 bound of the exact value (roundoff_bound.hpp)
//   C  exact arithmetic does not contradict the paper: for a number always; for an order set,
//      the paper's set is a prefix of the exact-arithmetic set over the same levels
//   F  the paper departs beyond our bound: no value within the bound of the exact one prints as
//      the paper's digits (an order set: the paper stops before the resolved set's end)
//   A  the departure is pre-asymptotic: where the paper and the resolved set part, the order
//      rests on hits whose exact-arithmetic drift exceeds our bound (order_criterion.hpp)
// and the verdict is the first that applies:
//   misprint        the paper contradicts itself (the evidence is in the reason)
//   differs         not B: ours is outside our own bound; or not C: exact arithmetic
//                   contradicts the paper
//   reproduced      P and O
//   our-roundoff    P, not O: ours departs within our bound
//   pre-asymptotic  not P, A: the paper and ours part where exact arithmetic itself is still
//                   pre-asymptotic, not where round-off acts
//   paper-roundoff  not P, and O or F: the paper departs from exact by more than our bound; ours
//                   is within our bound
//   both-roundoff   not P, not O, not F: both depart, the paper within our bound
#pragma once

#include <string>
#include <vector>

namespace report {

enum class Verdict { reproduced, paper_roundoff, our_roundoff, both_roundoff, misprint, differs, pre_asymptotic };

const char* verdict_name(Verdict verdict);  // "reproduced", "paper-roundoff", ...
const std::vector<Verdict>& all_verdicts();

struct Evidence {
    bool paper_agrees = false;         // P
    bool ours_agrees = false;          // O
    bool ours_within_bound = false;    // B
    bool paper_possible = true;        // C
    bool paper_beyond_bound = false;   // F
    bool pre_asymptotic = false;       // A
    std::string misprint;              // non-empty: the paper contradicts itself, and how
};

Verdict decide(const Evidence& evidence);

// The table above as comment lines (text) and as a LaTeX description list.
std::vector<std::string> decision_table_text();
std::string decision_table_latex();

}  // namespace report
