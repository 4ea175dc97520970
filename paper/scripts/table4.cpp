// table4: Table 4 of da Silva et al. (2022), the orders of accuracy found a priori and a
// posteriori for each case and variable, by the one criterion (order_criterion.hpp), ours beside
// the exact-arithmetic triangles. One row per set (the paper's six rows, each with p_U and p_E):
// our set; the exact set a binary128 computation with our round-off is guaranteed to obtain; the
// exact set it may obtain; the set of exact arithmetic; and the levels that decided our last
// order and our first miss, with the measured and exact orders there.
//
//   table4 --rre CASE:VAR:ORDERS=FILE (12) --exact-rre CASE:VAR:ORDERS=FILE (12)
//          --levels CASE=FILE (3) --exact-levels CASE=FILE (3)
//          --txt paper/tables/table4.txt --tex paper/tables/table4.tex
#include <string>
#include <vector>

#include "errors.hpp"
#include "layout.hpp"
#include "options.hpp"
#include "order_criterion.hpp"
#include "program.hpp"
#include "table_io.hpp"
#include "three_way.hpp"

namespace {

using report::Number;

struct Row {
    std::string case_, var, figure;  // the paper's row order and its figure cross-references
};
const std::vector<Row> paper_rows{
    {"I", "mid", "4"}, {"II", "mid", "6"}, {"III", "mid", "8"}, {"I", "mean", "10"}, {"II", "mean", "12"}, {"III", "mean", "14"},
};

std::string var_tex(const std::string& var) { return var == "mid" ? "$\\psi(1/2)$" : "$\\psi_{\\mathrm{mean}}$"; }
// A set as LaTeX; a long one shortened to its first two orders and its last.
std::string set_tex(const std::vector<Number>& set) {
    if (set.size() > 6)
        return "$\\{" + report::order_text(set[0]) + ", " + report::order_text(set[1]) + ", \\dots, " +
               report::order_text(set.back()) + "\\}$";
    const std::string inner = report::set_text(set, ", ");
    return "$\\{" + inner.substr(1, inner.size() - 2) + "\\}$";
}

// "12: 12.120 at 2048 (exact 12.120)" for the deciding sample of one m.
struct Decided {
    std::string order = "NA", Np = "NA", measured = "NA", exact = "NA";
};
Decided decided(const report::OrderAtM* e, const report::RreOutput& exact, const std::string& column) {
    Decided d;
    if (!e || !e->any_value) return d;
    d.order = report::order_text(e->decided_target);
    d.Np = std::to_string(e->decided_Np);
    d.measured = report::fixed_text(e->decided_value, 3);
    const auto x = report::exact_order(exact, e->decided_Np, e->m, column);
    d.exact = x ? report::fixed_text(*x, 3) : "NA";
    return d;
}

int body(const std::vector<std::string>& arguments) {
    report::TableFiles files;
    report::ThreeWayInputs inputs;
    cli::Options options("table4", "usage: table4 --rre CASE:VAR:ORDERS=FILE... --exact-rre CASE:VAR:ORDERS=FILE... "
                                   "--levels CASE=FILE... --exact-levels CASE=FILE... --txt FILE --tex FILE",
                         "Table 4: orders of accuracy obtained a posteriori, ours beside exact arithmetic.");
    inputs.declare(options);
    files.declare(options);
    if (options.parse(arguments) == cli::Options::Outcome::done) return levels::exit_ok;
    files.open();  // both outputs checked before the work
    inputs.check();

    const report::OrderCriterion criterion;
    report::TextTable twin("table4 " + inputs.provenance(),
                           {"case", "var", "order", "ours", "resolved", "possible", "arithmetic", "last", "last_Np",
                            "last_measured", "last_exact", "miss", "miss_Np", "miss_measured", "miss_exact", "figure"});
    twin.comments({
        "Table 4 of da Silva et al. (2022): orders of accuracy obtained a posteriori, cubic spline; a priori",
        "p_m = " + report::a_priori_text(criterion) + " (Eq. 34) in every row. var: mid = psi(1/2), mean = psi_mean.",
        "order: p_U (apparent-order RRE, Eq. 35-36) or p_E (known-order RRE, Eq. 33 and 25). ours: the set of our",
        "binary128 triangle. On the exact-arithmetic triangle (rre on the 100-digit reference levels): resolved,",
        "the set whose every hit survives our binary128 round-off bound (roundoff_bound.hpp); possible, the set",
        "with every hit round-off can make; arithmetic, the set of exact arithmetic itself. last: our last order",
        "obtained, with the level that decided it (the hit nearest the order), its measured order and the exact",
        "order there; miss: the order our set stopped at, with the closest measured order and the exact one.",
        "figure: the paper's figures of the row, (a) p_U and (b) p_E.",
    });
    twin.comments(report::criterion_text(criterion));
    std::vector<std::string> evidence;
    std::vector<std::vector<std::string>> tex_rows;
    for (const Row& r : paper_rows) {
        for (const char* orders : {"apparent", "known"}) {
            const report::TriangleKey key{r.case_, r.var, orders};
            const std::string column = report::order_column(orders);
            const report::RreOutput& exact = inputs.exact(key);
            const report::SetComparison sets =
                report::compare_sets(inputs.ours(key), exact, inputs.bound(key), column, criterion);
            const report::OrderAtM* last = nullptr;
            const report::OrderAtM* miss = nullptr;
            for (const auto& e : sets.ours) (e.obtained ? last : miss) = &e;
            const Decided l = decided(last, exact, column), x = decided(miss, exact, column);
            const std::string figure = r.figure + (column == "p_U" ? "(a)" : "(b)");
            twin.row({r.case_, r.var, column, report::set_text(sets.ours_set()), report::set_text(sets.guaranteed_set()),
                      report::set_text(sets.possible_set()), report::set_text(sets.arithmetic_set()), l.order, l.Np,
                      l.measured, l.exact, x.order, x.Np, x.measured, x.exact, figure});
            const auto tex_decided = [](const Decided& d) {
                return d.order == "NA" ? std::string("--") : "$" + d.order + "$: " + d.measured + " (" + d.exact + "), " + d.Np;
            };
            tex_rows.push_back({column == "p_U" ? r.case_ : "", column == "p_U" ? var_tex(r.var) : "",
                                "$" + column + "$", set_tex(sets.ours_set()), set_tex(sets.guaranteed_set()),
                                set_tex(sets.arithmetic_set()), tex_decided(l), tex_decided(x), figure});
            evidence.push_back("Case " + r.case_ + " " + r.var + ", " + column + " (ours):");
            for (const auto& line : report::evidence_lines(sets.ours, column)) evidence.push_back("  " + line);
        }
        if (&r != &paper_rows.back()) tex_rows.push_back({"\\midrule"});
    }
    twin.comment("Evidence:");
    for (const auto& line : evidence) twin.comment("  " + line);
    const std::string latex = report::latex_table(
        {"table4 " + inputs.provenance(), "Generated; do not edit."},
        "Orders of accuracy obtained \\emph{a posteriori} (cubic spline; a priori $p_m = \\{2, 4, 6, \\dots\\}$ in every "
        "row). Ours: our binary128 set. Resolved: the exact-arithmetic set whose every hit survives our binary128 "
        "round-off bound. Exact: the set of exact arithmetic at the same levels. Last, miss: our last order obtained "
        "and the order our set stops at, each with the order measured at the level that decided it, the "
        "exact-arithmetic order there in parentheses, and that level $N_p$. Fig.: the paper's figure.",
        "tab:table4", "\\scriptsize\\setlength{\\tabcolsep}{2.5pt}", "lllllllll",
        {"Case", "Var.", "", "Ours", "Resolved", "Exact", "Last", "Miss", "Fig."}, tex_rows,
        {report::criterion_latex(criterion)});
    files.write(twin.text(), latex);
    return levels::exit_ok;
}

}  // namespace

int main(int argc, char** argv) { return cli::run_program("table4", argc, argv, body); }
