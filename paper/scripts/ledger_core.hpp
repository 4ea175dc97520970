// The reproduction ledger: every number the paper prints in Tables 1, 3, 4 and 5 beside ours, the
// digits that agree and a verdict. The logic lives here, as a library, so that tests can drive it;
// ledger.cpp is the command line.
#pragma once

#include <map>
#include <optional>
#include <string>
#include <vector>

#include "latex_text.hpp"
#include "levels_file.hpp"
#include "rre_table.hpp"

namespace paper {

using levels::latex_escape;  // latex_text.hpp

// One row of paper_values.txt.
struct PaperValue {
    std::string id, table, row, column, case_, var, Np, m, quantity, paper;
    long line = 0;
};

std::vector<PaperValue> read_paper_values(const std::string& path);

// Our numbers for the ledger, looked up by the paper value's key.
struct OurSources {
    std::optional<RreTable> table1;            // rre, case I, psi(1/2), cubic, known orders, exact
    std::optional<levels::LevelsTable> table3;  // our Table 3 (text twin)
    std::optional<levels::LevelsTable> table4;  // our Table 4 (text twin)
    std::optional<levels::LevelsTable> table5;  // our Table 5 (text twin)
};

// Remarks written by people who looked into a difference: "id text...". The ledger prints the
// remark as the reason (or, beside a match, as a remark).
std::map<std::string, std::string> read_notes(const std::string& path);

enum class Verdict { match, roundoff, differs };
const char* verdict_name(Verdict verdict);  // "match", "round-off region", "differs"

struct LedgerRow {
    PaperValue paper;
    std::string ours;         // our number's text, "NA", or "" when we have no such cell
    std::string digits;       // agreeing significant digits, "-" when not a digit comparison
    std::string printed;      // significant digits the paper prints, "-" likewise
    Verdict verdict = Verdict::differs;
    std::string reason;       // why it differs, or a remark; "" for a plain match
};

struct LedgerOptions {
    // Below this magnitude binary128 round-off dominates the cells (NOTES.md): |E| values, and
    // differences between a solution's printed digits and ours.
    long double roundoff = 1e-28L;
    std::string roundoff_text = "1e-28";  // as given, for the report
};

std::vector<LedgerRow> build_ledger(const std::vector<PaperValue>& values, const OurSources& ours,
                                    const std::map<std::string, std::string>& notes,
                                    const LedgerOptions& options);

// The three outputs. Deterministic: no dates, no host, no timings.
std::string ledger_text(const std::vector<LedgerRow>& rows, const std::string& provenance);
std::string ledger_latex(const std::vector<LedgerRow>& rows, const std::string& provenance);
std::string ledger_summary_tex(const std::vector<LedgerRow>& rows, const std::string& provenance,
                               const LedgerOptions& options);

}  // namespace paper
