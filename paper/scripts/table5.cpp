// table5: Table 5 of da Silva et al. (2022), the SPH benchmark solutions of psi(1/2): per case the
// analytical value, our binary128 solution at a chosen (level, m) of the known-order RRE, its true
// error, and beside it the exact-arithmetic error of the same cell and our round-off bound there.
//
// Which cells: the paper's own where it names one (case I: 1025 particles, m = 4, Sec. 4.1;
// case III: 2049 particles, m = 7, Sec. 4.1), and in every case the rule's pick: the cell with the
// smallest guaranteed error |E_exact| + b, b our binary128 bound (roundoff_bound.hpp), a tie to
// the coarser level, then the lower m. The smallest binary128 |E| is not used: below b its digits
// are round-off luck (the comments give that cell too).
//
//   table5 --rre CASE:mid:known=FILE (3) --exact-rre CASE:mid:known=FILE (3) --levels CASE=FILE (3)
//          --exact-levels CASE=FILE (3) [--require 1e-31] --txt paper/tables/table5.txt --tex paper/tables/table5.tex
// --require X: fail (exit 1, no output) unless every row's binary128 |E| <= X.
#include <cmath>
#include <optional>
#include <string>
#include <vector>

#include "report_number.hpp"
#include "errors.hpp"
#include "format/table_text.hpp"
#include "layout.hpp"
#include "options.hpp"
#include "program.hpp"
#include "table_io.hpp"
#include "three_way.hpp"

namespace {

using report::Number;

struct Cell {
    std::string source;  // paper, rule
    long Np = 0;
    int m = 0;
};

// The paper's named cells (Sec. 4.1): N_t = Np + 1 particles.
std::optional<Cell> paper_cell(const std::string& case_) {
    if (case_ == "I") return Cell{"paper", 1024, 4};
    if (case_ == "III") return Cell{"paper", 2048, 7};
    return std::nullopt;
}

Number guaranteed_error(const report::RreCell& exact, const report::CellBound& b) {
    return *exact.abs_error + b.error;
}

std::string sci(const std::string& text, std::size_t digits) {
    return report::scientific_rounded(report::decimal_or_throw(text, "Table 5"), digits);
}
std::string sci(Number x, std::size_t digits) {
    return report::upper_exponent(levels::scientific_text(x, static_cast<int>(digits)));
}

int body(const std::vector<std::string>& arguments) {
    std::string require_text;
    report::TableFiles files;
    report::ThreeWayInputs inputs;
    cli::Options options("table5", "usage: table5 --rre CASE:mid:known=FILE... --exact-rre CASE:mid:known=FILE... "
                                   "--levels CASE=FILE... --exact-levels CASE=FILE... [--require X] --txt FILE --tex FILE",
                         "Table 5: benchmark solutions of psi(1/2), binary128 and exact-arithmetic errors.");
    inputs.declare(options);
    options.text("require", require_text, "X", "fail unless every binary128 |E| shown is at most X");
    files.declare(options);
    if (options.parse(arguments) == cli::Options::Outcome::done) return levels::exit_ok;
    files.open();  // both outputs checked before the work
    inputs.check();
    std::optional<report::Decimal> require;
    if (!require_text.empty()) {
        require = report::parse_decimal(require_text);
        if (!require || require->negative) throw levels::UsageError("--require '" + require_text + "': expected a number >= 0");
    }
    const std::string provenance = "table5 " + inputs.provenance() + (require ? " --require " + require_text : "");

    report::TextTable twin(provenance, {"case", "cell", "Np", "m", "analytical", "value", "abs_error", "exact_abs_error",
                                        "bound", "guaranteed"});
    twin.comments({
        "Table 5 of da Silva et al. (2022): SPH benchmark solutions for psi(1/2), cubic spline, known-order RRE.",
        "cell: paper, the paper's own (case I: 1025 particles, m = 4; case III: 2049 particles, m = 7; it names",
        "none for case II); rule, the cell with the smallest guaranteed error (a tie to the coarser level, then the",
        "lower m). analytical: Psi(1/2); value, abs_error: our binary128 solution and |E|, every digit it has;",
        "exact_abs_error: |E| of the same cell in exact arithmetic (rre on the 100-digit reference levels);",
        "bound: our derived binary128 bound on |E - E_exact| there; guaranteed = exact_abs_error + bound.",
        "The smallest binary128 |E| would reward round-off luck: below the bound its digits are noise.",
    });
    std::vector<std::vector<std::string>> tex_rows;
    for (const char* case_ : {"I", "II", "III"}) {
        const report::TriangleKey key{case_, "mid", "known"};
        const report::RreOutput& ours = inputs.ours(key);
        const report::RreOutput& exact = inputs.exact(key);
        const report::RoundoffBound& bound = inputs.bound(key);
        const report::RreCell* best = report::best_guaranteed_cell(exact, bound);
        if (!best) throw levels::InputError(exact.source(), 0, "no cell with an error and a finite bound");
        const Cell pick{"rule", best->Np, best->m};
        const report::RreCell* luckiest = nullptr;
        for (const report::RreCell& c : ours.cells())
            if (c.abs_error && (!luckiest || *c.abs_error < *luckiest->abs_error)) luckiest = &c;
        std::vector<Cell> cells;
        if (const auto p = paper_cell(case_)) cells.push_back(*p);
        cells.push_back(pick);
        for (const Cell& cell : cells) {
            const std::string value = ours.number_text(cell.Np, cell.m, "value");
            const std::string abs_error = ours.number_text(cell.Np, cell.m, "abs_error");
            const std::string exact_error = exact.number_text(cell.Np, cell.m, "abs_error");
            const report::CellBound* b = bound.at(cell.Np, cell.m);
            const report::RreCell* e = exact.find(cell.Np, cell.m);
            const Number guaranteed = guaranteed_error(*e, *b);
            // the analytical value to binary128's 36 digits, from the 100-digit reference
            const std::string analytical =
                sci(inputs.exact_levels(case_).cell(0, "exact_mid"), 36);
            if (require && report::compare_magnitude(report::decimal_or_throw(abs_error, "abs_error"), *require) > 0)
                throw levels::InputError(ours.source(), 0, "case " + std::string(case_) + ": |E| = " + abs_error + " at Np = " +
                                                               std::to_string(cell.Np) + ", m = " + std::to_string(cell.m) +
                                                               " exceeds --require " + require_text);
            twin.row({case_, cell.source, std::to_string(cell.Np), std::to_string(cell.m), analytical,
                      report::upper_exponent(value), report::upper_exponent(abs_error), sci(exact_error, 6),
                      sci(b->error, 3), sci(guaranteed, 3)});
            if (!tex_rows.empty()) tex_rows.push_back({"\\midrule"});
            const std::string where = "$N_t = " + std::to_string(cell.Np + 1) + "$, $m = " + std::to_string(cell.m) + "$ (" +
                                      (cell.source == "paper" ? "the paper's cell" : "smallest guaranteed error") + ")";
            tex_rows.push_back({case_, "Solution taken", where});
            tex_rows.push_back({"", "Analytical solution", "\\texttt{" + analytical + "}"});
            tex_rows.push_back({"", "Numerical solution (binary128)", "\\texttt{" + report::upper_exponent(value) + "}"});
            tex_rows.push_back({"", "$|E|$, binary128", "\\texttt{" + report::upper_exponent(abs_error) + "}"});
            tex_rows.push_back({"", "$|E|$, exact arithmetic", "\\texttt{" + sci(exact_error, 6) + "}"});
            tex_rows.push_back({"", "Our round-off bound", "\\texttt{" + sci(b->error, 3) + "}"});
        }
        const report::RreCell* lucky_exact = exact.find(luckiest->Np, luckiest->m);
        const report::CellBound* lucky_bound = bound.at(luckiest->Np, luckiest->m);
        twin.comment("case " + std::string(case_) + ": the smallest binary128 |E| is " +
                     sci(*luckiest->abs_error, 3) + " at Np = " + std::to_string(luckiest->Np) + ", m = " +
                     std::to_string(luckiest->m) + ", where the exact |E| is " +
                     (lucky_exact && lucky_exact->abs_error ? sci(*lucky_exact->abs_error, 3) : std::string("NA")) +
                     " and our bound " + (lucky_bound ? sci(lucky_bound->error, 3) : std::string("NA")));
    }
    if (require) twin.comment("Every binary128 |E| above is at most " + require_text + " (--require).");
    const std::string latex = report::latex_table(
        {provenance, "Generated; do not edit."},
        "SPH benchmark solutions for $\\psi(1/2)$ (cubic spline, known-order RRE): the paper's own cell where it names "
        "one, and the cell with the smallest guaranteed error (exact-arithmetic $|E|$ plus our binary128 round-off "
        "bound). The smallest binary128 $|E|$ is not a criterion: below the bound its digits are round-off luck.",
        "tab:table5", "\\small", "lll", {"Case", "", "Value"}, tex_rows);
    files.write(twin.text(), latex);
    return levels::exit_ok;
}

}  // namespace

int main(int argc, char** argv) { return cli::run_program("table5", argc, argv, body); }
