// ledger: the reproduction ledger. Every number of paper/paper_values.txt (Tables 1, 3, 4, 5 and
// the checkable numbers of the abstract, Section 4 and the conclusions) beside ours (binary128)
// and the exact-arithmetic value of the same quantity, with a verdict by the one decision table
// (paper/lib/verdict.hpp) and its reason. Order sets (Tables 3 and 4) get one line per element and
// one per set.
//
//   ledger --paper paper/paper_values.txt
//          --rre CASE:VAR:ORDERS=FILE (12) --exact-rre CASE:VAR:ORDERS=FILE (12)
//          --levels CASE=FILE (3) --exact-levels CASE=FILE (3)
//          --txt paper/tables/ledger.txt --tex paper/tables/ledger.tex --sets-tex paper/tables/ledger_sets.tex
//          --summary paper/tables/ledger_summary.tex --grid paper/tables/fig_ledger_table1.txt
//          --sensitivity paper/tables/ledger_sensitivity.txt --sensitivity-tex paper/tables/ledger_sensitivity.tex
//          --paper-orders paper/tables/paper_orders.txt --paper-orders-tex paper/tables/paper_orders.tex
//
// The rules live in paper/lib/ledger.hpp; this program parses its options and calls them.
#include <string>
#include <vector>

#include "errors.hpp"
#include "layout.hpp"
#include "ledger.hpp"
#include "options.hpp"
#include "paper_values.hpp"
#include "program.hpp"
#include "three_way.hpp"

namespace {

int body(const std::vector<std::string>& arguments) {
    std::string paper_file, txt, tex, sets_tex, summary, grid, sensitivity, sensitivity_tex, orders, orders_tex;
    report::ThreeWayInputs inputs;
    cli::Options options("ledger", "usage: ledger --paper FILE --rre ... --exact-rre ... --levels ... --exact-levels ... "
                                   "--txt FILE --tex FILE --summary FILE --grid FILE",
                         "The reproduction ledger: the paper's numbers beside ours and exact arithmetic, with verdicts.");
    options.text("paper", paper_file, "FILE", "the paper's transcribed numbers (paper/paper_values.txt)");
    inputs.declare(options);
    options.text("txt", txt, "FILE", "the ledger as a text table")
        .text("tex", tex, "FILE", "the ledger as LaTeX grids (the report's appendix)")
        .text("sets-tex", sets_tex, "FILE", "Tables 3 and 4 as sets beside exact and resolved, LaTeX (the report's body)")
        .text("summary", summary, "FILE", "the counts as LaTeX \\DefNum macros")
        .text("grid", grid, "FILE", "Table 1's verdicts as figure data")
        .text("sensitivity", sensitivity, "FILE", "each set's verdict at fixed tolerances beside the rule's (text)")
        .text("sensitivity-tex", sensitivity_tex, "FILE", "the same as a LaTeX table")
        .text("paper-orders", orders, "FILE", "the paper's own p_E from its printed |E|, beside ours and exact (text)")
        .text("paper-orders-tex", orders_tex, "FILE", "the same as a LaTeX table")
        .require("paper").require("txt").require("tex").require("sets-tex").require("summary").require("grid").require("sensitivity")
        .require("sensitivity-tex").require("paper-orders").require("paper-orders-tex");
    if (options.parse(arguments) == cli::Options::Outcome::done) return levels::exit_ok;
    inputs.check();
    report::OutputSet files;  // all nine checked before the work, committed together after it
    files.open({txt, tex, summary, grid, sensitivity, sensitivity_tex, orders, orders_tex, sets_tex},
               {"--txt", "--tex", "--summary", "--grid", "--sensitivity", "--sensitivity-tex", "--paper-orders",
                "--paper-orders-tex", "--sets-tex"});
    const std::string provenance = "ledger --paper " + paper_file + " " + inputs.provenance();
    const std::vector<report::PaperValue> values = report::read_paper_values(paper_file);
    std::vector<report::LedgerLine> lines = report::build_ledger(inputs, values, paper_file);
    const std::vector<report::VerdictSensitivity> bands = report::verdict_sensitivity(inputs, values, paper_file);
    report::note_tolerance_dependence(lines, bands);
    const std::vector<report::PaperOrder> paper_orders = report::paper_orders(inputs, values);
    const std::string outputs[] = {
        report::ledger_text(lines, provenance, inputs),  report::ledger_latex(lines, provenance),
        report::ledger_summary(lines, provenance),       report::ledger_grid(lines, provenance),
        report::sensitivity_text(bands, provenance),     report::sensitivity_latex(bands, provenance),
        report::paper_orders_text(paper_orders, provenance), report::paper_orders_latex(paper_orders, provenance),
        report::ledger_sets_latex(lines, provenance)};
    for (std::size_t i = 0; i < 9; ++i) files.write(i, outputs[i]);
    files.commit();
    return levels::exit_ok;
}

}  // namespace

int main(int argc, char** argv) { return cli::run_program("ledger", argc, argv, body); }
