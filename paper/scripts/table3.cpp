// table3: Table 3 of da Silva et al. (2022), the orders of accuracy of psi_mean for case II: per
// extrapolation m, the true order p_m (a priori, Eq. 34) beside the apparent order p_U and the
// effective order p_E obtained a posteriori by the one criterion (order_criterion.hpp), with the
// measured order at the level that decided each and the exact-arithmetic order there.
//
//   table3 --rre II:mean:apparent=data/rre/case2_cubic_mean_apparent.txt
//          --rre II:mean:known=data/rre/case2_cubic_mean_known.txt
//          --exact-rre II:mean:apparent=data/reference/rre/case2_mean_apparent.txt
//          --exact-rre II:mean:known=data/reference/rre/case2_mean_known.txt
//          --levels II=data/solver/case2_cubic.txt --exact-levels II=data/reference/case2.txt
//          --txt paper/tables/table3.txt --tex paper/tables/table3.tex
#include <algorithm>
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

// The paper's Table 3 has the rows m = 0 .. 5.
constexpr int paper_rows = 6;

struct Column {
    std::string name;  // p_U, p_E
    report::TriangleKey key;
    report::SetComparison sets;
};

int body(const std::vector<std::string>& arguments) {
    report::TableFiles files;
    report::ThreeWayInputs inputs;
    cli::Options options("table3", "usage: table3 --rre II:mean:apparent=FILE --rre II:mean:known=FILE --exact-rre ... "
                                   "--levels II=FILE --exact-levels II=FILE --txt FILE --tex FILE",
                         "Table 3: orders of accuracy of psi_mean for case II, ours beside exact arithmetic.");
    inputs.declare(options);
    files.declare(options);
    if (options.parse(arguments) == cli::Options::Outcome::done) return levels::exit_ok;
    files.open();  // both outputs checked before the work
    inputs.check();

    const report::OrderCriterion criterion;
    std::vector<Column> columns;
    for (const char* orders : {"apparent", "known"}) {
        const report::TriangleKey key{"II", "mean", orders};
        const std::string name = report::order_column(orders);
        columns.push_back({name, key,
                           report::compare_sets(inputs.ours(key), inputs.exact(key), inputs.bound(key), name, criterion)});
    }
    std::size_t rows = paper_rows;
    for (const auto& c : columns) rows = std::max({rows, c.sets.ours_set().size(), c.sets.guaranteed_set().size()});

    report::TextTable twin("table3 " + inputs.provenance(),
                           {"m", "p_m", "p_U", "p_E", "p_U_Np", "p_U_measured", "p_U_exact", "p_E_Np", "p_E_measured",
                            "p_E_exact"});
    twin.comments({
        "Table 3 of da Silva et al. (2022): orders of accuracy of psi_mean for case II, cubic spline, binary128.",
        "p_m a priori (Eq. 34); p_U, p_E the orders obtained a posteriori (NA: none at this m). X_Np, X_measured:",
        "the level that decided X at this m (the hit nearest the order, or the closest miss) and its measured",
        "order; X_exact: the order of the exact-arithmetic triangle at that level.",
    });
    twin.comments(report::criterion_text(criterion));
    std::vector<std::vector<std::string>> tex_rows;
    for (std::size_t m = 0; m < rows; ++m) {
        std::vector<std::string> row{std::to_string(m), report::order_text(criterion.p0 + Number(m) * criterion.dp)};
        std::vector<std::string> decided;
        std::vector<std::string> tex_row{"$" + std::to_string(m) + "$", "$" + row[1] + "$"};
        for (const auto& c : columns) {
            const bool have = m < c.sets.ours.size();
            const bool obtained = have && c.sets.ours[m].obtained;
            row.push_back(obtained ? report::order_text(c.sets.ours[m].order) : "NA");
            tex_row.push_back(obtained ? "$" + row.back() + "$" : "NA");
            if (have && c.sets.ours[m].any_value) {
                const auto& e = c.sets.ours[m];
                const auto exact = report::exact_order(inputs.exact(c.key), e.decided_Np, e.m, c.name);
                decided.push_back(std::to_string(e.decided_Np));
                decided.push_back(report::fixed_text(e.decided_value, 3));
                decided.push_back(exact ? report::fixed_text(*exact, 3) : "NA");
            } else {
                decided.insert(decided.end(), {"NA", "NA", "NA"});
            }
        }
        row.insert(row.end(), decided.begin(), decided.end());
        twin.row(row);
        for (int k = 0; k < 2; ++k)
            tex_row.push_back(decided[3 * k] == "NA" ? "" : decided[3 * k + 1] + " (" + decided[3 * k + 2] + ") at " + decided[3 * k]);
        tex_rows.push_back(tex_row);
    }
    for (const auto& c : columns) {
        twin.comment("Evidence, " + c.name + " (ours):");
        for (const auto& line : report::evidence_lines(c.sets.ours, c.name)) twin.comment("  " + line);
    }
    const std::string latex = report::latex_table(
        {"table3 " + inputs.provenance(), "Generated; do not edit."},
        "Orders of accuracy of $\\psi_{\\mathrm{mean}}$ for case~II (cubic spline, binary128): a priori $p_m$ and "
        "the orders obtained a posteriori, $p_U$ (apparent-order RRE) and $p_E$ (known-order RRE); NA: none "
        "obtained. The last two columns give the order measured at the level that decided each (the exact-arithmetic "
        "order there in parentheses).",
        "tab:table3", "\\small", "cccccc",
        {"$m$", "$p_m$", "$p_U$", "$p_E$", "$p_U$ measured (exact) at $N_p$", "$p_E$ measured (exact) at $N_p$"}, tex_rows,
        {report::criterion_latex(criterion)});
    files.write(twin.text(), latex);
    return levels::exit_ok;
}

}  // namespace

int main(int argc, char** argv) { return cli::run_program("table3", argc, argv, body); }
