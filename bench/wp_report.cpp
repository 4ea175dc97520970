// sph_bench wp-report: the cost of reaching each error target with and without RRE, from the
// work-precision files, as a text table and as the report's section (paper/tables/work_precision.tex).
#include <cmath>
#include <cstdlib>
#include <cstdio>
#include <map>
#include <optional>
#include <sstream>
#include <string>
#include <vector>

#include "atomic_file.hpp"
#include "bench.hpp"
#include "errors.hpp"
#include "latex_text.hpp"
#include "levels_file.hpp"
#include "timing.hpp"
#include "work_precision.hpp"

namespace bench {
namespace {

struct PointRow {
    std::string case_name, var, precision;
    double np = 0;
    int m = 0;
    double cpu_s = 0, abs_error = 0;
};

struct SeriesRow {
    double epsilon = 0, exact = 0, last_np = 0;
    std::string rre_stop, plain_stop;
};

// One cell of the cost table.
struct Cost {
    enum Kind { reached, unreachable_representation, unreachable_floor, unreachable_model, estimated, not_reached } kind =
        not_reached;
    double seconds = 0;   // reached or estimated
    double np = 0;        // where (estimated: the N_p needed)
    int m = 0;
    double floor = 0;     // unreachable_floor: the best error seen
};

std::string key(const std::string& c, const std::string& v, const std::string& p) { return c + "/" + v + "/" + p; }

std::vector<std::string> strings(const levels::LevelsTable& t, const std::string& name) {
    std::vector<std::string> out;
    const std::size_t i = t.column_index(name);
    for (const auto& row : t.rows) out.push_back(row[i]);
    return out;
}

std::string target_text(double t) {
    const int exponent = static_cast<int>(std::lround(std::log10(t)));
    return "1e" + std::to_string(exponent);
}

const char* precision_label(const std::string& p) {
    if (p == "double") return "double";
    if (p == "long-double") return "long double";
    if (p == "float128") return "binary128";
    if (p == "50") return "50 digits";
    if (p == "100") return "100 digits";
    return "?";
}

// 1.2e-4 as a compact table cell: "1.2e-4" (mantissa, e, exponent without padding).
std::string compact_sci(double x) {
    char buffer[32];
    std::snprintf(buffer, sizeof buffer, "%.1e", x);
    const std::string s = buffer;
    const auto e = s.find('e');
    const int exponent = std::stoi(s.substr(e + 1));
    return s.substr(0, e) + (exponent == 0 ? std::string() : "e" + std::to_string(exponent));
}

}  // namespace

int run_report(const ReportOptions& options) {
    const levels::LevelsTable points_table = levels::read_levels_file(options.points);
    const levels::LevelsTable levels_table = levels::read_levels_file(options.levels);
    const levels::LevelsTable series_table = levels::read_levels_file(options.series);

    std::map<std::string, std::vector<PointRow>> points;  // key(case, var, precision)
    {
        const auto c = strings(points_table, "case"), v = strings(points_table, "var"),
                   p = strings(points_table, "precision");
        const auto np = points_table.column<double>("Np"), m = points_table.column<double>("m"),
                   cpu = points_table.column<double>("cpu_s"), err = points_table.column<double>("abs_error");
        for (std::size_t i = 0; i < c.size(); ++i)
            points[key(c[i], v[i], p[i])].push_back({c[i], v[i], p[i], np[i], static_cast<int>(m[i]), cpu[i], err[i]});
    }
    std::map<std::string, double> solve_s;  // key(case, "", precision) + "/" + Np
    {
        const auto c = strings(levels_table, "case"), p = strings(levels_table, "precision"),
                   np = strings(levels_table, "Np");
        const auto t = levels_table.column<double>("cpu_solve_s");
        for (std::size_t i = 0; i < c.size(); ++i) solve_s[key(c[i], "", p[i]) + "/" + np[i]] = t[i];
    }
    std::map<std::string, SeriesRow> series;
    std::vector<std::string> series_order;
    {
        const auto c = strings(series_table, "case"), v = strings(series_table, "var"),
                   p = strings(series_table, "precision"), rs = strings(series_table, "rre_stop"),
                   ps = strings(series_table, "plain_stop");
        const auto eps = series_table.column<double>("epsilon"), exact = series_table.column<double>("exact"),
                   last = series_table.column<double>("last_Np");
        for (std::size_t i = 0; i < c.size(); ++i) {
            series[key(c[i], v[i], p[i])] = {eps[i], exact[i], last[i], rs[i], ps[i]};
            series_order.push_back(key(c[i], v[i], p[i]));
        }
    }

    // The cost of reaching `target` in one series, plain (m = 0) or with RRE (any m).
    auto cost_of = [&](const std::string& k, double target, bool with_rre) {
        Cost cost;
        const SeriesRow& s = series.at(k);
        const auto& rows = points[k];
        double best = -1;
        for (const auto& r : rows) {
            if (!with_rre && r.m != 0) continue;
            if (r.abs_error >= 0 && (best < 0 || r.abs_error < best)) best = r.abs_error;
            if (r.abs_error <= target && (cost.kind != Cost::reached || r.cpu_s < cost.seconds)) {
                cost.kind = Cost::reached;
                cost.seconds = r.cpu_s;
                cost.np = r.np;
                cost.m = r.m;
            }
        }
        if (cost.kind == Cost::reached) return cost;
        if (!wp::representable(target, s.epsilon, s.exact)) {
            cost.kind = Cost::unreachable_representation;
            return cost;
        }
        const std::string& stop = with_rre ? s.rre_stop : s.plain_stop;
        if (stop == "floor") {
            cost.kind = Cost::unreachable_floor;
            cost.floor = best;
            return cost;
        }
        if (!with_rre) {
            // Plain refinement still converging at order 2: extrapolate from the finest level run.
            const PointRow* last = nullptr;
            for (const auto& r : rows)
                if (r.m == 0 && (!last || r.np > last->np)) last = &r;
            if (last && last->abs_error > 0) {
                const int case_number = last->case_name == "I" ? 1 : 3;
                cost.np = wp::predicted_intervals(last->np, last->abs_error, target);
                cost.seconds = last->cpu_s * std::pow(cost.np / last->np, wp::cost_exponent(case_number));
                // At that N_p the solver's own round-off, about sqrt(N_p) eps max|psi|, may exceed the target.
                cost.kind = wp::roundoff_model(cost.np, s.epsilon, case_number) > target ? Cost::unreachable_model
                                                                                       : Cost::estimated;
                return cost;
            }
        }
        cost.kind = Cost::not_reached;
        cost.np = s.last_np;
        return cost;
    };

    std::string machine;
    for (const auto& comment : points_table.comments) {
        const auto at = comment.find("CPU: ");
        if (at != std::string::npos) machine = comment.substr(at);
    }

    // ---- The text table ----------------------------------------------------------------------------
    std::ostringstream text;
    text << "# Cost of reaching a target |E| (CPU seconds: solves of the levels used + RRE), cubic spline,\n"
         << "# known-order RRE (Eq. 33); plain = refinement alone (m = 0), rre = the cheapest (N_p, m) of any m.\n"
         << "# Machine-dependent: from " << options.points << "; " << machine << "\n"
         << "# Cells: seconds at Np,m; unreachable:round-off (target < eps |Psi|); unreachable:floor=E (the best\n"
         << "# error stopped improving at E); ~seconds at Np~N (m = 0 still converging at order 2 where the levels\n"
         << "# stopped: N_p = N_last sqrt(E_last / target), cost = cost_last (N / N_last)^a, a = 1 case I, 2 case III;\n"
         << "# an extrapolation); unreachable:round-off@~2^k (m = 0 would need N_p = 2^k, where the solver's round-off,\n"
         << "# about sqrt(N_p) eps max|psi| (solver/tests/test_closed_forms.cpp), exceeds the target); not-reached:Np<=N\n"
         << "# (the level cap ended the run).\n"
         << "# columns: case  var   precision    target  plain                           rre\n";
    auto cell_text = [&](const Cost& c) -> std::string {
        switch (c.kind) {
            case Cost::reached: return sci(c.seconds, 2) + "@" + std::to_string(static_cast<long>(c.np)) + "," + std::to_string(c.m);
            case Cost::unreachable_representation: return "unreachable:round-off";
            case Cost::unreachable_floor: return "unreachable:floor=" + sci(c.floor, 2);
            case Cost::unreachable_model: return "unreachable:round-off@~2^" + fixed(std::log2(c.np), 1);
            case Cost::estimated: return "~" + sci(c.seconds, 2) + "@~2^" + fixed(std::log2(c.np), 1);
            case Cost::not_reached: return "not-reached:Np<=" + std::to_string(static_cast<long>(c.np));
        }
        return "NA";
    };
    struct TableRow {
        std::string c, v, p;
        std::vector<Cost> plain, rre;
    };
    std::vector<TableRow> table_rows;
    for (const std::string& k : series_order) {
        const std::string c = k.substr(0, k.find('/'));
        const std::string rest = k.substr(k.find('/') + 1);
        const std::string v = rest.substr(0, rest.find('/'));
        const std::string p = rest.substr(rest.find('/') + 1);
        TableRow row{c, v, p, {}, {}};
        for (double t : wp::targets()) {
            row.plain.push_back(cost_of(k, t, false));
            row.rre.push_back(cost_of(k, t, true));
            char line[512];
            std::snprintf(line, sizeof line, "           %-4s  %-4s  %-11s  %-6s  %-30s  %s\n", c.c_str(), v.c_str(),
                          p.c_str(), target_text(t).c_str(), cell_text(row.plain.back()).c_str(),
                          cell_text(row.rre.back()).c_str());
            text << line;
        }
        table_rows.push_back(row);
    }
    levels::write_file_atomically(options.text, text.str());

    // ---- The report's section -----------------------------------------------------------------------
    std::map<std::string, std::string> summary;
    std::vector<std::string> summary_comments;
    if (!options.bench_summary.empty()) {
        const levels::LevelsTable t = levels::read_levels_file(options.bench_summary);
        const auto k = strings(t, "key"), v = strings(t, "value");
        for (std::size_t i = 0; i < k.size(); ++i) summary[k[i]] = v[i];
        summary_comments = t.comments;
    }
    auto s = [&](const std::string& name) {
        const auto it = summary.find(name);
        return it == summary.end() ? std::string("NA") : it->second;
    };

    std::ostringstream tex;
    tex << "% Generated by sph_bench wp-report (bench/wp_report.cpp) from " << levels::latex_escape(options.points)
        << ": machine-dependent timings, not committed.\n"
        << "\\subsection{Speed against accuracy}\\label{sec:work-precision}\n"
        << "The charts and the table below set the error of $\\psi(1/2)$ and $\\psi_{\\text{mean}}$ against the CPU "
           "time spent to get it, in every precision the solver offers. A point $(N_p, m)$ costs the solves of the "
           "$m+1$ levels its extrapolation uses ($N_p/2^m, \\dots, N_p$) plus the RRE over them (none for $m = 0$, "
           "plain refinement); solve times are medians of repeats of \\texttt{sph::solve\\_level}, the solver's own "
           "path, in process CPU time. Only the levels a chart needs were run: each series stops once it has met "
           "$10^{-30}$ (or the smallest target its type can represent) or its error has stopped improving. "
           "The errors are deterministic; the times are not, and they are measured while \\texttt{make paper} "
           "runs other jobs beside them. Machine: "
        << levels::latex_escape(machine.rfind("CPU: ", 0) == 0 ? machine.substr(5) : machine) << ".\n\n";
    if (!summary.empty()) {
        std::string load;
        for (const auto& c : summary_comments)
            if (c.find("load average") != std::string::npos) load = c;
        auto number = [&](const std::string& name) { return std::atof(s(name).c_str()); };
        auto verdict = [&](bool ok) { return std::string(ok ? "within" : "above"); };
        const bool ratio_ok = number("ratio_4096") <= 0.25 && number("ratio_8192") <= 0.25;
        const bool floor_ok = number("over_floor_4096") <= 1.2 && number("over_floor_8192") <= 1.2;
        tex << "\\paragraph{The benchmark (\\texttt{make bench}).} In case~III, binary128, our Crank--Nicolson "
               "(\\texttt{sph::solve\\_level}: the mirrored half domain, five operations per half-domain unknown and "
               "step) takes "
            << s("ratio_4096") << " ($N_p = 4096$) and " << s("ratio_8192")
            << " ($N_p = 8192$) of the time of a baseline written as the paper describes it (full domain, "
               "$B\\psi^n$ formed, Thomas factorisation redone every step), " << verdict(ratio_ok)
            << " the target of 0.25 (medians of " << s("repeats")
            << " alternating runs). Both give the same $\\psi(1/2)$ to round-off: ours lies within "
               "$4\\sqrt{N_p}\\,\\epsilon$ of the closed-form solution of the discrete system, the baseline "
            << s("baseline_eps_4096") << " and " << s("baseline_eps_8192")
            << "~$\\epsilon$ from it (its explicit $B\\psi^n$ adds terms $N_p$ times larger than their sum). Ours "
               "spends "
            << s("ns_per_particle_step_4096") << " and " << s("ns_per_particle_step_8192")
            << "~ns per particle-step. The floor is the measured cost of its operations, three additions and two "
               "multiplications per half-domain unknown, taken chained ("
            << s("chained_add_ns") << " and " << s("chained_multiply_ns")
            << "~ns), because the sweeps are recurrences in which each operation waits for the previous result: "
            << s("floor_ns_4096") << "~ns per particle-step, so ours runs at " << s("over_floor_4096") << " and "
            << s("over_floor_8192") << " times the floor, " << verdict(floor_ok)
            << " the target of 1.2. Against the same operations at full throughput (" << s("add_ns") << " and "
            << s("multiply_ns") << "~ns, a bound only overlapping independent chains could approach) it is "
            << s("over_floor_throughput_4096") << " and " << s("over_floor_throughput_8192") << " times.\n\n"
            << "The RRE of all the levels of a case, against the sum of their solve times: the extrapolation proper "
               "(Eq.~33, both variables) costs "
            << s("rre_values_percent_I") << "\\,\\%, " << s("rre_values_percent_II") << "\\,\\% and "
            << s("rre_values_percent_III")
            << "\\,\\% in cases I, II and~III; with the a-posteriori analysis (known orders, $p_U$, $|E|$, $p_E$, "
               "diagnosis) "
            << s("rre_known_percent_I") << "\\,\\%, " << s("rre_known_percent_II") << "\\,\\%, "
            << s("rre_known_percent_III") << "\\,\\%; the four triangles the pipeline computes (known and apparent "
            << "orders) " << s("rre_pipeline_percent_I") << "\\,\\%, " << s("rre_pipeline_percent_II") << "\\,\\%, "
            << s("rre_pipeline_percent_III") << "\\,\\%; the whole \\texttt{rre} program without file input and output "
            << s("rre_program_percent_I") << "\\,\\%, " << s("rre_program_percent_II") << "\\,\\%, "
            << s("rre_program_percent_III") << "\\,\\% (target: at most 1\\,\\%; the solves of all levels take "
            << s("solve_sum_s_I") << ", " << s("solve_sum_s_II") << " and, "
            << (s("solve_sum_complete_III") == "yes" ? "" : "at least (levels above $N_p = 8192$ not re-timed), ")
            << s("solve_sum_s_III") << "~s). "
            << levels::latex_escape(load.empty() ? std::string() : "During that run the " + load + ".") << "\n\n";
    } else {
        tex << "\\paragraph{The benchmark.} \\texttt{make bench} (case~III against a paper-style baseline, the cost "
               "floor, the share of RRE) has not been run in this tree; its results would be quoted here.\n\n";
    }
    tex << "\\PaperFigure{fig_work_precision_case1}{Work against precision, case~I: $|E|$ of $\\psi(1/2)$ (left) and "
           "$\\psi_{\\text{mean}}$ (right) against CPU seconds, one panel per precision, one series per extrapolation "
           "$m$ (known orders, Eq.~33; $m = 0$ is plain refinement). Data: \\texttt{data/timing/work\\_precision.txt} "
           "(machine-dependent).}{\\textwidth}\n"
        << "\\PaperFigure{fig_work_precision_case3}{Work against precision, case~III, as Fig.~\\ref{fig:fig_work_precision_case1}.}"
           "{\\textwidth}\n\n";

    tex << "\\begin{table}[htbp]\\centering\\footnotesize\n"
        << "\\caption{CPU seconds to reach $|E| \\le$ target without RRE (plain refinement, $m = 0$) and with RRE "
           "(the cheapest level and extrapolation of any $m$). --: unreachable, the target lies below the type's "
           "round-off ($\\epsilon|\\Psi|$), below the floor where its error stopped improving, or, for plain "
           "refinement, below the solver's round-off (about $\\sqrt{N_p}\\,\\epsilon\\max|\\psi|$) at the $N_p$ "
           "it would need; $\\approx$: plain refinement was still converging at order 2 where the levels stopped, "
           "so the cost is extrapolated ($N_p \\propto |E|^{-1/2}$, cost $\\propto N_p$ in case~I and $N_p^2$ in "
           "case~III); n.r.: not reached within the levels run. Seconds, 1.4e-4 meaning $1.4\\times10^{-4}$; "
           "machine-dependent.}\\label{tab:work-precision}\n"
        << "\\setlength{\\tabcolsep}{3pt}\n"
        << "\\begin{tabular}{lll" << std::string(2 * wp::targets().size(), 'r') << "}\n\\toprule\n"
        << " & & ";
    for (double t : wp::targets())
        tex << " & \\multicolumn{2}{c}{$10^{" << static_cast<int>(std::lround(std::log10(t))) << "}$}";
    tex << " \\\\\n";
    for (std::size_t i = 0; i < wp::targets().size(); ++i)
        tex << "\\cmidrule(lr){" << 4 + 2 * i << "-" << 5 + 2 * i << "}";
    tex << "\ncase & variable & precision";
    for (std::size_t i = 0; i < wp::targets().size(); ++i) tex << " & plain & RRE";
    tex << " \\\\\n\\midrule\n";
    auto tex_cell = [&](const Cost& c) -> std::string {
        switch (c.kind) {
            case Cost::reached: return compact_sci(c.seconds);
            case Cost::unreachable_representation:
            case Cost::unreachable_floor:
            case Cost::unreachable_model: return "--";
            case Cost::estimated: return "$\\approx$" + compact_sci(c.seconds);
            case Cost::not_reached: return "n.r.";
        }
        return "NA";
    };
    std::string previous_case;
    for (const auto& row : table_rows) {
        if (!previous_case.empty() && row.c != previous_case) tex << "\\midrule\n";
        previous_case = row.c;
        tex << row.c << " & " << (row.v == "mid" ? "$\\psi(1/2)$" : "$\\psi_{\\text{mean}}$") << " & "
            << precision_label(row.p);
        for (std::size_t i = 0; i < row.plain.size(); ++i) tex << " & " << tex_cell(row.plain[i]) << " & " << tex_cell(row.rre[i]);
        tex << " \\\\\n";
    }
    tex << "\\bottomrule\n\\end{tabular}\n\\end{table}\n";
    levels::write_file_atomically(options.tex, tex.str());
    return 0;
}

}  // namespace bench
