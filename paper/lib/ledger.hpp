// The reproduction ledger: every number of paper/paper_values.txt (Tables 1, 3, 4, 5 and the
// checkable numbers of the abstract, Section 4 and the conclusions) beside ours (binary128) and the
// exact-arithmetic value of the same quantity, with a verdict by the one decision table
// (verdict.hpp) and its reason. Order sets (Tables 3 and 4) get one line per element and one per
// set, judged by the one criterion of "order obtained" (order_criterion.hpp).
//
// Columns: exact holds exact-arithmetic values only (for a set, the exact-arithmetic set over the
// same levels); resolved what a binary128 computation with our round-off resolves under the
// criterion (sets and orders); guaranteed the error a binary128 solution is guaranteed,
// |E_exact| + our bound (the claims of an optimal error). A defect id (D1, D2, ...) names one
// contradiction in the paper; every number it touches carries it.
#pragma once

#include <map>
#include <string>
#include <vector>

#include "order_criterion.hpp"
#include "paper_values.hpp"
#include "three_way.hpp"
#include "verdict.hpp"

namespace report {

struct LedgerLine {
    std::string id, table, quantity, paper, ours, exact;
    std::string resolved = "NA", guaranteed = "NA";
    std::string paper_exact = "NA", ours_exact = "NA";  // the factors paper/exact, ours/exact
    Verdict verdict = Verdict::differs;
    std::string defect = "NA";  // D1, D2, ...: the paper's contradiction this number belongs to
    std::string reason;
    std::string drift_note;     // every hit pre-asymptotic: stated where a tolerance would decide otherwise
    bool is_set = false;
    bool definitional = false;  // h, a-priori p_m, level and particle counts: fixed by the setup
    std::string set_of;         // an element's set (the set line's id)
    long Np = 0;                // Table 1's grid
    int m = -1;
};

// The ledger's lines in file order, each set's line after its last element. levels::InputError
// for a quantity without a rule.
std::vector<LedgerLine> build_ledger(const ThreeWayInputs& inputs, const std::vector<PaperValue>& values,
                                     const std::string& paper_file, const OrderCriterion& criterion = {});

// Each line's verdict at fixed tolerances (a reported parameter) beside the criterion's own.
struct VerdictSensitivity {
    std::string id;
    bool is_set = false;
    Verdict rule;
    std::vector<std::pair<Number, Verdict>> at;  // (tolerance, verdict)
};
const std::vector<Number>& sensitivity_tolerances();  // 0.05, 0.1, 0.2, 0.5
std::vector<VerdictSensitivity> verdict_sensitivity(const ThreeWayInputs& inputs, const std::vector<PaperValue>& values,
                                            const std::string& paper_file);
// Appends "tolerance-dependent" with the band to the reason of every line whose verdict changes
// inside the band (and, for an element, its drift note: the drift is what a tolerance misses).
void note_tolerance_dependence(std::vector<LedgerLine>& lines, const std::vector<VerdictSensitivity>& sensitivity);

// The paper's own p_E wherever its printed |E| allow (Table 1; Section 4 and Table 5 with the
// exact error of the coarser cell where the paper prints none), beside ours and exact.
struct PaperOrder {
    std::string source;  // "Table 1", "Section 4"
    std::string case_, var;
    long Np = 0;
    int m = 0;
    std::string coarse, fine;   // the |E| used: printed, or "exact" for the exact value
    Number paper = 0, ours = 0, exact = 0;
    Number printing = 0;        // the spread the printed digits allow the paper's p_E
    Number bound = 0;           // our bound on p_E at the cell
    Verdict verdict = Verdict::reproduced;
};
std::vector<PaperOrder> paper_orders(const ThreeWayInputs& inputs, const std::vector<PaperValue>& values);

// The outputs: text table, LaTeX (the report's appendix), the counts as \DefNum macros, the
// Table 1 verdict grid, the sensitivity table (text and LaTeX), the paper's own p_E (text, LaTeX).
std::string ledger_text(const std::vector<LedgerLine>& lines, const std::string& provenance, const ThreeWayInputs& in);
std::string ledger_latex(const std::vector<LedgerLine>& lines, const std::string& provenance);
// Tables 3 and 4 as sets: the paper's, ours, exact, resolved, the verdicts (the report's body).
std::string ledger_sets_latex(const std::vector<LedgerLine>& lines, const std::string& provenance);
std::string ledger_summary(const std::vector<LedgerLine>& lines, const std::string& provenance);
std::string ledger_grid(const std::vector<LedgerLine>& lines, const std::string& provenance);
std::string sensitivity_text(const std::vector<VerdictSensitivity>& s, const std::string& provenance);
std::string sensitivity_latex(const std::vector<VerdictSensitivity>& s, const std::string& provenance);
std::string paper_orders_text(const std::vector<PaperOrder>& p, const std::string& provenance);
std::string paper_orders_latex(const std::vector<PaperOrder>& p, const std::string& provenance);

}  // namespace report
