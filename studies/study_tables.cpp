#include "study_tables.hpp"

#include <algorithm>
#include <map>
#include <optional>
#include <utility>

#include "big_float.hpp"
#include "errors.hpp"
#include "format/table_text.hpp"
#include "order_criterion.hpp"
#include "report_number.hpp"

namespace studies {

namespace {

std::string integer_text(long x) { return std::to_string(x); }

// LaTeX d.dd\times10^{e} of a positive number, 3 significant digits (rounded).
std::string latex_sci(const std::optional<Number>& x) {
    if (!x) return "NA";
    if (*x == 0) return "$0$";
    return "$" + levels::latex_scientific_text(*x, 3) + "$";
}

void add_key(report::TextTable& w, const std::string& key, const std::string& value) { w.row({key, value}); }

}  // namespace

// ---- triangles ---------------------------------------------------------------------------------

report::TextTable triangles_table(const std::string& provenance, const std::vector<LabelledTriangle>& triangles,
                                  Number p0, Number dp) {
    report::TextTable w(provenance, {"key", "value"});
    w.comment("onset: the first cell diagnosed roundoff (by level, then m); floor: the smallest |E| among cells "
              "diagnosed ok; order: the highest order the one criterion obtains from p_E, with the cell that decided it:");
    for (const auto& line : report::criterion_text(report::fixed_tolerance(report::Number(1) / 10))) w.comment("  " + line);
    for (const auto& l : triangles) {
        const Triangle& t = l.triangle;
        const std::string& k = l.label;
        const Cell* onset = studies::roundoff_onset(t);
        add_key(w, k + "-onset-Np", onset ? integer_text(onset->Np) : "NA");
        add_key(w, k + "-onset-m", onset ? integer_text(onset->m) : "NA");
        add_key(w, k + "-onset-abs_error", onset ? number_text(onset->abs_error) : "NA");
        const Cell* floor = studies::smallest_ok_error(t);
        add_key(w, k + "-floor", floor ? number_text(floor->abs_error) : "NA");
        add_key(w, k + "-floor-Np", floor ? integer_text(floor->Np) : "NA");
        add_key(w, k + "-floor-m", floor ? integer_text(floor->m) : "NA");
        const Cell* order = studies::highest_order_obtained(t, p0, dp);
        add_key(w, k + "-order", number_text(studies::highest_order(t, p0, dp)));
        add_key(w, k + "-order-m", order ? integer_text(order->m) : "NA");
        add_key(w, k + "-order-pE", order ? number_text(order->p_E) : "NA");
        add_key(w, k + "-order-Np", order ? integer_text(order->Np) : "NA");
        add_key(w, k + "-order-pE-fixed4", order ? levels::fixed_text(*order->p_E, 4) : "NA");
        const Cell* from = studies::stays_ok_from(t, 0);
        add_key(w, k + "-m0-ok-from-Np", from ? integer_text(from->Np) : "NA");
        add_key(w, k + "-cells", integer_text(static_cast<long>(t.cells.size())));
        for (const auto& [name, count] : studies::diagnosis_counts(t)) add_key(w, k + "-n-" + name, integer_text(count));
    }
    return w;
}

// ---- floors, orders ----------------------------------------------------------------------------

report::TextTable floors_table(const std::string& provenance, const std::vector<LabelledTriangle>& triangles) {
    std::vector<std::string> columns{"Np"};
    std::map<long, std::vector<std::string>> rows;
    for (std::size_t k = 0; k < triangles.size(); ++k) {
        columns.push_back(triangles[k].label);
        for (const auto& [Np, e] : studies::smallest_error_per_level(triangles[k].triangle)) {
            auto& row = rows[Np];
            row.resize(triangles.size(), "NA");
            row[k] = number_text(e);
        }
    }
    report::TextTable w(provenance, columns);
    w.comment("per level, the smallest |E| over every extrapolation m (the best the level offers)");
    for (auto& [Np, cells] : rows) {
        cells.resize(triangles.size(), "NA");
        std::vector<std::string> row{integer_text(Np)};
        row.insert(row.end(), cells.begin(), cells.end());
        w.row(row);
    }
    return w;
}

report::TextTable orders_table(const std::string& provenance, const std::vector<LabelledTriangle>& triangles,
                               Number p0, Number dp) {
    std::vector<std::string> columns{"m", "p_m"};
    std::vector<std::vector<const Cell*>> closest;
    int top = -1;
    for (const auto& l : triangles) {
        columns.push_back(l.label);
        closest.push_back(studies::closest_ok_orders(l.triangle, p0, dp));
        top = std::max(top, static_cast<int>(closest.back().size()) - 1);
    }
    report::TextTable w(provenance, columns);
    w.comment("per m, p_E of the cell diagnosed ok whose p_E is closest to p_m = p0 + m dp (NA: no ok cell)");
    for (int m = 0; m <= top; ++m) {
        std::vector<std::string> row{integer_text(m), number_text(studies::a_priori_order(m, p0, dp))};
        for (const auto& c : closest) {
            const Cell* cell = static_cast<std::size_t>(m) < c.size() ? c[static_cast<std::size_t>(m)] : nullptr;
            row.push_back(cell ? number_text(cell->p_E) : "NA");
        }
        w.row(row);
    }
    return w;
}

// ---- one level, one column ------------------------------------------------------------------

report::TextTable cells_table(const std::string& provenance, const std::vector<LabelledTriangle>& triangles,
                              bool by_level, long wanted) {
    report::TextTable w(provenance, {"label", by_level ? "Np" : "m", by_level ? "m" : "Np", "abs_error", "p_E",
                                          "p_U", "diagnosis"});
    for (const auto& l : triangles) {
        bool any = false;
        for (const Cell& c : l.triangle.cells) {
            if ((by_level ? c.Np : c.m) != wanted) continue;
            any = true;
            w.row({l.label, integer_text(wanted), integer_text(by_level ? c.m : c.Np), number_text(c.abs_error),
                   number_text(c.p_E),
                   number_text(c.p_U), c.diagnosis});
        }
        if (!any)
            throw levels::InputError(l.path, 0, std::string("no cell with ") + (by_level ? "Np = " : "m = ") +
                                            std::to_string(wanted) + " (choose one the triangle has)");
    }
    return w;
}

// ---- Crank-Nicolson's temporal floor at fixed dt ---------------------------------------------

report::TextTable cn_floor_table(const std::string& provenance, long steps) {
    using reference::BigFloat;
    // Case III's solution is the single mode sin(pi x) e^{-pi^2 t}, and sin(pi x_i) is an exact
    // eigenvector of the 3-point stencil, so the h -> 0 limit of the fully discrete solution at
    // fixed dt is the time-discrete one: R^N with the CN factor R of the continuous eigenvalue.
    // In 420-bit MPFR (reference/big_float.hpp), printed with 100 digits.
    const BigFloat one(1), two(2), pi = BigFloat::pi();
    const BigFloat z = -(pi * pi) / BigFloat(steps);
    const BigFloat r = (one + z / two) / (one - z / two);
    const BigFloat limit = pow(r, static_cast<unsigned long>(steps));
    const BigFloat exact = exp(-(pi * pi));
    const BigFloat floor = abs(exact - limit);
    report::TextTable w(provenance, {"key", "value"});
    w.comment("Crank-Nicolson, dt = 1/steps, on psi_t = psi_xx with psi(x, 0) = sin(pi x): time-discrete psi(1/2, 1) "
              "= R^steps, R = (1 - pi^2 dt/2)/(1 + pi^2 dt/2); floor = |e^{-pi^2} - R^steps| (420-bit MPFR)");
    w.row({"steps", std::to_string(steps)});
    w.row({"limit-mid", limit.text()});
    w.row({"exact-mid", exact.text()});
    w.row({"floor-mid", number_text(floor.to_long_double())});
    w.row({"floor-mean", number_text((floor * two / pi).to_long_double())});
    return w;
}

// ---- Table 1 of the paper: discretization error or noise -----------------------------------

Table1Tables table1_tables(const std::string& provenance, const Triangle& reference, const Triangle& ours,
                           const std::vector<report::PaperValue>& paper, const std::string& paper_path,
                           const Table1Settings& settings) {
    const Number below = settings.below, close = settings.close, far = settings.far;
    report::TextTable w(provenance, {"id", "Np", "m", "paper", "float128", "digits100", "paper_ratio",
                                          "float128_ratio", "paper_verdict", "float128_verdict"});
    w.comment("Table 1 cells of the paper below the threshold, beside our binary128 |E| and the round-off-free |E| "
              "of the 100-digit run (digits100); ratio = |E| / digits100");
    w.comment("verdict: discretization when |ratio - 1| <= " + number_text(close) + ", noise when ratio > " +
              number_text(far) + " or < 1/" + number_text(far) + ", mixed in between; no-cell: the triangle has "
              "no such cell (the paper's misprint)");
    std::map<std::string, int> paper_counts, ours_counts;
    std::map<std::string, std::string> paper_ids;
    for (const char* v : {"discretization", "mixed", "noise", "no-cell"}) {
        paper_counts[v] = ours_counts[v] = 0;
        paper_ids[v] = "";
    }
    int classified = 0;
    std::optional<Number> noise_low, noise_high;
    std::string latex_rows;
    for (const report::PaperValue& row : paper) {
        if (row.table != "1" || row.quantity != "abs_error") continue;
        const auto printed = report::parse_decimal(row.paper);
        if (!printed) throw levels::InputError(paper_path, row.line, "'" + row.paper + "' is not a number");
        const Number value = report::to_long_double(*printed);
        if (!(value < below)) continue;
        ++classified;
        const long level = std::stol(row.Np);
        const int column = std::stoi(row.m);
        const Cell* ref = reference.find(level, column);
        const Cell* our = ours.find(level, column);
        std::string paper_verdict = "no-cell", ours_verdict = "no-cell";
        std::optional<Number> paper_ratio, ours_ratio;
        if (ref && ref->abs_error && *ref->abs_error > 0) {
            paper_ratio = value / *ref->abs_error;
            paper_verdict = studies::roundoff_verdict(*paper_ratio, close, far);
            if (our && our->abs_error) {
                ours_ratio = *our->abs_error / *ref->abs_error;
                ours_verdict = studies::roundoff_verdict(*ours_ratio, close, far);
            }
        }
        if (paper_verdict == "noise" && paper_ratio) {
            noise_low = noise_low ? std::min(*noise_low, *paper_ratio) : *paper_ratio;
            noise_high = noise_high ? std::max(*noise_high, *paper_ratio) : *paper_ratio;
        }
        if (paper_verdict == "discretization" || paper_verdict == "mixed")
            latex_rows += std::to_string(level) + " & " + std::to_string(column) + " & " + latex_sci(value) + " & " +
                          latex_sci(our ? our->abs_error : std::nullopt) + " & " +
                          latex_sci(ref ? ref->abs_error : std::nullopt) + " & " +
                          levels::fixed_text(*paper_ratio, 3) + " & " + paper_verdict + " \\\\\n";
        ++paper_counts[paper_verdict];
        ++ours_counts[ours_verdict];
        // "T1.g06.m05" -> "g06.m05": the ids the report lists
        std::string& list = paper_ids[paper_verdict];
        list += (list.empty() ? "" : ",") + row.id.substr(row.id.find('.') + 1);
        w.row({row.id, row.Np, row.m, row.paper, our ? number_text(our->abs_error) : "NA",
               ref ? number_text(ref->abs_error) : "NA", number_text(paper_ratio), number_text(ours_ratio),
               paper_verdict, ours_verdict});
    }

    report::TextTable s(provenance, {"key", "value"});
    s.comment("counts of the verdicts in the cells file, for the paper's printed |E| and for our binary128 |E|");
    s.row({"t1-below", number_text(below)});
    s.row({"t1-cells", integer_text(classified)});
    s.row({"t1-close-percent", number_text(100 * close)});
    s.row({"t1-far", number_text(far)});
    for (const auto& [v, n] : paper_counts) s.row({"t1-paper-" + v, integer_text(n)});
    for (const auto& [v, n] : ours_counts) s.row({"t1-ours-" + v, integer_text(n)});
    for (const auto& [v, list] : paper_ids) s.row({"t1-paper-" + v + "-ids", list.empty() ? "none" : list});
    s.row({"t1-paper-noise-min-ratio", number_text(noise_low)});
    s.row({"t1-paper-noise-max-ratio", number_text(noise_high)});

    // The cells whose printed value is (at least partly) discretization error, as a float for the
    // report; every other classified cell is noise (counted in the caption).
    std::string tex = "% " + provenance + "\n% Generated: do not edit.\n";
    tex += "\\begin{table}[htbp]\\centering\\small\n";
    tex += "\\caption{The cells of the paper's Table~1 below $" + latex_sci(below).substr(1) +
           " that are discretization error: the paper's $|E|$, ours in binary128 and the round-off-free "
           "$|E|$ of the 100-digit run; ratio = paper / 100 digits. The other " +
           std::to_string(paper_counts["noise"]) + " cells are round-off noise" +
           (paper_counts["no-cell"] ? " and " + std::to_string(paper_counts["no-cell"]) +
                                          " has no cell in the triangle (the misprint)"
                                    : std::string()) +
           ".}\\label{tab:study1-table1-cells}\n";
    tex += "\\begin{tabular}{rrlllrl}\n\\toprule\n";
    tex += "$N_p$ & $m$ & paper & binary128 & 100 digits & ratio & verdict \\\\\n\\midrule\n";
    tex += latex_rows;
    tex += "\\bottomrule\n\\end{tabular}\n\\end{table}\n";
    return {std::move(w), std::move(s), std::move(tex)};
}

}  // namespace studies
