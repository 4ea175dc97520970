#include "work_precision_run.hpp"

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <limits>
#include <map>
#include <sstream>
#include <utility>

#include "atomic_file.hpp"
#include "errors.hpp"
#include "format/table_text.hpp"
#include "names.hpp"
#include "format/escape.hpp"
#include "levels_file.hpp"
#include "options.hpp"
#include "precision_names.hpp"
#include "program.hpp"
#include "rre_timing.hpp"
#include "timing.hpp"
#include "work_precision.hpp"

namespace bench {

namespace {

// The RRE of one (series, m) is timed in 3 samples of at least 0.5 ms each: its cost ranges from
// microseconds (2 levels, binary128) to milliseconds (14 levels, 100 digits).
constexpr int rre_samples = 3;
constexpr double rre_min_sample_seconds = 5e-4;

struct VarSeries {
    std::string var;   // "mid" or "mean"
    double exact = 0;  // Psi(1/2) or Psi_mean
    std::vector<wp::Point> points;
    std::vector<double> rre_s;  // CPU seconds of the RRE over m + 1 levels, index m (0 at m = 0)
};

struct Series {
    int case_number = 0;
    std::string precision;
    double epsilon = 0;
    std::string levels_path, timing_path, machine;
    std::vector<double> intervals, cpu_psi, cpu_mean;
    VarSeries mid, mean;
};

int case_number_of(const std::string& name, const std::string& file, long line) {
    if (const auto c = sph::parse_heat_case(name)) return static_cast<int>(*c) + 1;
    throw levels::InputError(file, line, "case '" + name + "' is not I, II or III");
}

double epsilon_of(const std::string& precision, const std::string& file, long line) {
    const auto p = levels::parse_precision(precision);
    if (!p) throw levels::InputError(file, line, "precision '" + precision + "' is not one of " + levels::precision_choices());
    return std::ldexp(1.0, 1 - levels::significand_bits(*p));
}

double number(const std::string& text, const std::string& file, long line, const std::string& what) {
    double value = 0;
    if (levels::parse_real(text, value) != levels::NumberProblem::none)
        throw levels::InputError(file, line, what + " '" + text + "' is not a number");
    return value;
}

// The timing file and the levels file of one run, checked against each other level by level.
Series read_series(const WorkPrecisionOptions::Run& run) {
    Series s;
    s.levels_path = run.levels;
    s.timing_path = run.timing;
    const levels::LevelsTable timing = levels::read_levels_file(run.timing);
    const levels::LevelsTable table = levels::read_levels_file(run.levels);
    if (timing.rows.empty()) throw levels::InputError(run.timing, 0, "no levels in the timing file");
    const std::size_t c = timing.column_index("case"), p = timing.column_index("precision"),
                      np = timing.column_index("Np"), psi = timing.column_index("cpu_psi_s"),
                      mean = timing.column_index("cpu_psi_mean_s");
    for (const auto& comment : timing.comments)
        if (comment.find("CPU: ") != std::string::npos) s.machine = comment.substr(comment.find("CPU: "));
    s.case_number = case_number_of(timing.rows[0][c], run.timing, timing.row_lines[0]);
    s.precision = timing.rows[0][p];
    s.epsilon = epsilon_of(s.precision, run.timing, timing.row_lines[0]);
    const std::size_t levels_np = table.column_index("Np");
    if (table.rows.size() != timing.rows.size())
        throw levels::InputError(run.levels, 0, std::to_string(table.rows.size()) + " levels, but the timing file " +
                                                     run.timing + " has " + std::to_string(timing.rows.size()) +
                                                     " (pair each levels file with the timing file of its run)");
    for (std::size_t r = 0; r < timing.rows.size(); ++r) {
        const auto& row = timing.rows[r];
        const long line = timing.row_lines[r];
        if (row[c] != timing.rows[0][c] || row[p] != s.precision)
            throw levels::InputError(run.timing, line, "case or precision differs from the first row's");
        if (table.rows[r][levels_np] != row[np])
            throw levels::InputError(run.levels, table.row_lines[r],
                                     "N_p " + table.rows[r][levels_np] + " where the timing file " + run.timing +
                                         " has " + row[np] + " (pair each levels file with its own run's timing)");
        s.intervals.push_back(number(row[np], run.timing, line, "Np"));
        s.cpu_psi.push_back(number(row[psi], run.timing, line, "cpu_psi_s"));
        s.cpu_mean.push_back(number(row[mean], run.timing, line, "cpu_psi_mean_s"));
    }
    // |E| of every (N_p, m) from the triangle, and the RRE's cost per depth m.
    for (VarSeries* v : {&s.mid, &s.mean}) {
        v->var = v == &s.mid ? "mid" : "mean";
        const std::string var = "psi_" + v->var, exact = "exact_" + v->var;
        v->exact = number(table.rows[0][table.column_index(exact)], run.levels, table.row_lines[0], exact);
        std::istringstream in(rre_triangle_text(table, var, exact));
        const levels::LevelsTable triangle = levels::read_levels(in, "rre of " + run.levels);
        const std::size_t t_np = triangle.column_index("Np"), t_m = triangle.column_index("m"),
                          t_error = triangle.column_index("abs_error");
        v->rre_s.assign(s.intervals.size(), 0.0);
        for (std::size_t m = 1; m < s.intervals.size(); ++m)
            v->rre_s[m] = rre_cpu_seconds(table, m + 1, var, exact, rre_samples, rre_min_sample_seconds).seconds;
        for (std::size_t r = 0; r < triangle.rows.size(); ++r) {
            const auto& row = triangle.rows[r];
            if (row[t_error] == "NA") continue;
            wp::Point point;
            point.intervals = number(row[t_np], "rre of " + run.levels, triangle.row_lines[r], "Np");
            point.m = static_cast<int>(number(row[t_m], "rre of " + run.levels, triangle.row_lines[r], "m"));
            point.abs_error = number(row[t_error], "rre of " + run.levels, triangle.row_lines[r], "abs_error");
            point.level = -1;
            for (std::size_t k = 0; k < s.intervals.size(); ++k)
                if (s.intervals[k] == point.intervals) point.level = static_cast<int>(k);
            if (point.level < point.m) continue;  // rre writes no such cell
            double cost = v->rre_s[point.m];
            for (int k = point.level - point.m; k <= point.level; ++k)
                cost += s.cpu_psi[k] + (v == &s.mean ? s.cpu_mean[k] : 0.0);
            point.cpu_s = cost;
            v->points.push_back(point);
        }
        wp::mark_frontier(v->points);
    }
    return s;
}

std::string target_text(double t) { return "1e" + std::to_string(static_cast<int>(std::lround(std::log10(t)))); }

const char* precision_label(const std::string& p) {
    if (p == "double") return "double";
    if (p == "long-double") return "long double";
    if (p == "float128") return "binary128";
    if (p == "50") return "50 digits";
    if (p == "100") return "100 digits";
    return "?";
}

// 1.2e-4 as a compact table cell: "1.2e-4".
std::string compact_sci(double x) {
    const std::string s = levels::scientific_text(x, 2);
    const auto e = s.find('e');
    const int exponent = std::stoi(s.substr(e + 1));
    return s.substr(0, e) + (exponent == 0 ? std::string() : "e" + std::to_string(exponent));
}

// $1.2\times10^{-4}$
std::string latex_sci(double x) { return "$" + levels::latex_scientific_text(x, 2) + "$"; }

std::string cell_text(const wp::CostCell& c) {
    switch (c.kind) {
        case wp::CostCell::reached:
            return sci(c.seconds, 2) + "@" + std::to_string(static_cast<long>(c.intervals)) + "," + std::to_string(c.m);
        case wp::CostCell::round_off: return "unreachable:round-off";
        case wp::CostCell::floor: return "unreachable:floor=" + sci(c.floor_error, 2);
        case wp::CostCell::round_off_model: return "unreachable:round-off@~2^" + fixed(std::log2(c.intervals), 1);
        case wp::CostCell::estimated: return "~" + sci(c.seconds, 2) + "@~2^" + fixed(std::log2(c.intervals), 1);
        case wp::CostCell::not_reached: return "not-reached";
    }
    return "NA";
}

std::string tex_cell(const wp::CostCell& c) {
    switch (c.kind) {
        case wp::CostCell::reached: return compact_sci(c.seconds);
        case wp::CostCell::round_off:
        case wp::CostCell::floor:
        case wp::CostCell::round_off_model: return "--";
        case wp::CostCell::estimated: return "$\\approx$" + compact_sci(c.seconds);
        case wp::CostCell::not_reached: return "n.r.";
    }
    return "NA";
}

// What plain refinement does for a target, as a phrase of the report.
std::string plain_phrase(const wp::CostCell& c) {
    switch (c.kind) {
        case wp::CostCell::reached:
            return "reaches it after " + latex_sci(c.seconds) + "~s ($N_p = " +
                   std::to_string(static_cast<long>(c.intervals)) + "$)";
        case wp::CostCell::round_off: return "cannot represent it";
        case wp::CostCell::floor: return "stops improving at $|E| = $ " + latex_sci(c.floor_error);
        case wp::CostCell::round_off_model:
            return "cannot reach it: at the $N_p \\approx 2^{" + fixed(std::log2(c.intervals), 0) +
                   "}$ it would need at order~2, the solver's own round-off (about $\\sqrt{N_p}\\,\\epsilon\\max|\\psi|$) "
                   "exceeds the target";
        case wp::CostCell::estimated:
            return "would need about " + latex_sci(c.seconds) + "~s (extrapolated at order~2 to $N_p \\approx 2^{" +
                   fixed(std::log2(c.intervals), 0) + "}$)";
        case wp::CostCell::not_reached: return "does not reach it within the levels run";
    }
    return "";
}

struct TableRow {
    const Series* series;
    const VarSeries* var;
    std::vector<wp::CostCell> plain, rre;
};

std::vector<TableRow> cost_rows(const std::vector<Series>& all) {
    std::vector<TableRow> rows;
    for (int c = 1; c <= 3; ++c)
        for (const char* var : {"mid", "mean"})
            for (const Series& s : all) {
                if (s.case_number != c) continue;
                const VarSeries& v = std::string(var) == "mid" ? s.mid : s.mean;
                TableRow row{&s, &v, {}, {}};
                for (double t : wp::targets()) {
                    row.plain.push_back(wp::cost_cell(v.points, t, false, s.epsilon, v.exact, s.case_number));
                    row.rre.push_back(wp::cost_cell(v.points, t, true, s.epsilon, v.exact, s.case_number));
                }
                rows.push_back(row);
            }
    return rows;
}

std::string inputs_text(const WorkPrecisionOptions& options) {
    std::string text;
    for (const auto& run : options.runs) text += " --run " + run.levels + "=" + run.timing;
    return text;
}

std::string points_text(const WorkPrecisionOptions& options, const std::vector<Series>& all) {
    levels::LevelsWriter w("work_precision" + inputs_text(options) + "; " + cli::version_text(),
                           {"case", "var", "precision", "Np", "m", "cpu_solve_s", "cpu_rre_s", "cpu_s", "abs_error",
                            "frontier"});
    w.comment("|E| against CPU seconds, cubic spline, known-order RRE (Eq. 33); machine-dependent cpu_*, deterministic "
              "abs_error. " + (all.empty() ? std::string() : all.front().machine));
    w.comment("a point (Np, m): the solves of its m + 1 levels (Np / 2^m .. Np; psi_mean adds their quadrature) plus "
              "the RRE over m + 1 levels (none at m = 0, plain refinement); times from the runs' --timing files, the "
              "RRE timed here by the rre library (rre::run), medians of 3 samples of at least 0.5 ms");
    w.comment("frontier: yes when no cheaper point of the same case, var and precision has a smaller or equal |E| "
              "(the least error each CPU budget buys, any m)");
    for (const Series& s : all)
        for (const VarSeries* v : {&s.mid, &s.mean})
            for (const wp::Point& p : v->points) {
                const double rre = v->rre_s[p.m];
                w.row({sph::heat_case_name(s.case_number), v->var, s.precision, std::to_string(static_cast<long>(p.intervals)),
                       std::to_string(p.m), sci(p.cpu_s - rre, 4), sci(rre, 4), sci(p.cpu_s, 4), sci(p.abs_error, 4),
                       p.frontier ? "yes" : "no"});
            }
    return w.text();
}

std::string rre_timing_text(const WorkPrecisionOptions& options, const std::vector<Series>& all) {
    levels::LevelsWriter w("work_precision" + inputs_text(options) + "; " + cli::version_text(),
                           {"case", "precision", "Np", "cpu_rre_s"});
    w.comment("CPU seconds of the RRE of psi(1/2) and psi_mean (known orders, Eq. 33, with the exact values, as the "
              "pipeline's rre runs) over the levels up to Np, by the rre library in-process (rre::run, no file I/O); "
              "medians of 3 samples of at least 0.5 ms; NA at the first level (nothing to extrapolate). "
              "Machine-dependent.");
    for (const Series& s : all)
        for (std::size_t k = 0; k < s.intervals.size(); ++k)
            w.row({sph::heat_case_name(s.case_number), s.precision, std::to_string(static_cast<long>(s.intervals[k])),
                   k == 0 ? std::string("NA") : sci(s.mid.rre_s[k] + s.mean.rre_s[k], 4)});
    return w.text();
}

std::string costs_text(const WorkPrecisionOptions& options, const std::vector<TableRow>& rows) {
    levels::LevelsWriter w("work_precision" + inputs_text(options) + "; " + cli::version_text(),
                           {"case", "var", "precision", "target", "plain", "rre"});
    w.comment("cost of reaching |E| <= target in CPU seconds (the points' costs), cubic spline, known-order RRE; "
              "plain = m = 0 only, rre = the cheapest (Np, m) of any m. Machine-dependent.");
    w.comment("cells: SECONDS@NP,M reached; unreachable:round-off the target is below eps |Psi|; unreachable:floor=E "
              "the best error failed to halve over the last two levels, stopping at E; ~SECONDS@~2^K plain refinement "
              "still converging, extrapolated at order 2 (Np = Np_last sqrt(E_last / target), cost_last "
              "(Np / Np_last)^a, a = 1 steady, 2 case III); unreachable:round-off@~2^K the same, but the solver's "
              "round-off sqrt(Np) eps max|psi| exceeds the target there; not-reached still improving at the finest "
              "level");
    for (const TableRow& row : rows)
        for (std::size_t i = 0; i < wp::targets().size(); ++i)
            w.row({sph::heat_case_name(row.series->case_number), row.var->var, row.series->precision,
                   target_text(wp::targets()[i]), cell_text(row.plain[i]), cell_text(row.rre[i])});
    return w.text();
}

std::string report_tex(const WorkPrecisionOptions& options, const std::vector<Series>& all,
                       const std::vector<TableRow>& rows) {
    std::ostringstream tex;
    const std::string machine = all.empty() ? std::string() : all.front().machine;
    tex << "% Generated by work_precision (bench/work_precision_run.cpp) from the pipeline's runs:"
        << levels::latex_escape(inputs_text(options)) << ". Machine-dependent timings, not committed.\n"
        << "\\subsection{Speed against accuracy}\\label{sec:work-precision}\n"
        << "The charts and the table set the error of $\\psi(1/2)$ and $\\psi_{\\text{mean}}$ against the CPU time "
           "spent to get it, in every precision the pipeline runs: binary128 (the paper's runs) and double, long "
           "double, 50 and 100 digits (failure study~1). A point $(N_p, m)$ costs the solves of the $m+1$ levels "
           "its extrapolation uses ($N_p/2^m, \\dots, N_p$; $\\psi_{\\text{mean}}$ adds their quadrature) plus the "
           "RRE over them, none for $m = 0$, plain refinement. The solve times are the solver's own, measured "
           "during the pipeline's runs (\\texttt{solver --timing}; levels shorter than 2~ms repeated, medians); the "
           "RRE is timed in-process through the \\texttt{rre} library. Each chart draws, per precision, plain "
           "refinement (dashed, open symbols) and the frontier of RRE (solid, filled): the points no cheaper point "
           "matches in error. The errors are deterministic; the times are not (they were taken while "
           "\\texttt{make paper} ran other jobs). Machine: "
        << levels::latex_escape(machine.rfind("CPU: ", 0) == 0 ? machine.substr(5) : machine) << ".\n\n";
    // Headline per case: binary128, psi(1/2), the smallest target RRE reaches.
    for (const TableRow& row : rows) {
        if (row.series->precision != "float128" || row.var->var != "mid") continue;
        std::size_t best = wp::targets().size();
        for (std::size_t i = 0; i < wp::targets().size(); ++i)
            if (row.rre[i].kind == wp::CostCell::reached) best = i;
        if (best == wp::targets().size()) continue;
        const wp::CostCell& r = row.rre[best];
        tex << "Case~" << sph::heat_case_name(row.series->case_number) << ", binary128: RRE reaches $|E| \\le 10^{"
            << std::lround(std::log10(wp::targets()[best])) << "}$ for $\\psi(1/2)$ after " << latex_sci(r.seconds)
            << "~s of CPU ($N_p = " << static_cast<long>(r.intervals) << "$, $m = " << r.m
            << "$); plain refinement " << plain_phrase(row.plain[best]) << ".\n";
    }
    tex << "\n";
    for (int c = 1; c <= 3; ++c) {
        bool present = false;
        for (const Series& s : all) present = present || s.case_number == c;
        if (!present) continue;  // no run of this case, no chart
        tex << "\\PaperFigure{fig_work_precision_case" << c << "}{Work against precision, case~" << sph::heat_case_name(c)
            << ": $|E|$ of (a) $\\psi(1/2)$ and (b) $\\psi_{\\text{mean}}$ against CPU seconds, one colour per precision; "
               "dashed with open symbols: plain refinement ($m = 0$), one point per level; solid with filled symbols: "
               "the RRE frontier (known orders, Eq.~33); grey: the targets of Table~\\ref{tab:work-precision}; the "
               "axis stops at $10^{-34}$. Data: \\texttt{data/timing/work\\_precision.txt} "
               "(machine-dependent).}{\\textwidth}\n";
    }
    tex << "\n\\begin{table}[htbp]\\centering\\footnotesize\n"
        << "\\caption{CPU seconds to reach $|E| \\le$ target without RRE (plain refinement, $m = 0$) and with RRE "
           "(the cheapest level and extrapolation of any $m$). --: unreachable: the target lies below the type's "
           "round-off ($\\epsilon|\\Psi|$), below the floor where the error stopped improving, or, for plain "
           "refinement, below the solver's round-off (about $\\sqrt{N_p}\\,\\epsilon\\max|\\psi|$) at the $N_p$ it "
           "would need; $\\approx$: plain refinement was still converging at order 2 at the finest level, so the "
           "cost is extrapolated ($N_p \\propto |E|^{-1/2}$, cost $\\propto N_p$ in cases I and~II and $N_p^2$ in "
           "case~III); n.r.: not reached within the levels run. Seconds, 1.4e-4 meaning $1.4\\times10^{-4}$; "
           "machine-dependent.}\\label{tab:work-precision}\n"
        << "\\setlength{\\tabcolsep}{3pt}\n"
        << "\\begin{tabular}{lll" << std::string(2 * wp::targets().size(), 'r') << "}\n\\toprule\n & & ";
    for (double t : wp::targets()) tex << " & \\multicolumn{2}{c}{$10^{" << std::lround(std::log10(t)) << "}$}";
    tex << " \\\\\n";
    for (std::size_t i = 0; i < wp::targets().size(); ++i) tex << "\\cmidrule(lr){" << 4 + 2 * i << "-" << 5 + 2 * i << "}";
    tex << "\ncase & variable & precision";
    for (std::size_t i = 0; i < wp::targets().size(); ++i) tex << " & plain & RRE";
    tex << " \\\\\n\\midrule\n";
    int previous_case = 0;
    for (const TableRow& row : rows) {
        if (previous_case != 0 && row.series->case_number != previous_case) tex << "\\midrule\n";
        previous_case = row.series->case_number;
        tex << sph::heat_case_name(row.series->case_number) << " & "
            << (row.var->var == "mid" ? "$\\psi(1/2)$" : "$\\psi_{\\text{mean}}$") << " & "
            << precision_label(row.series->precision);
        for (std::size_t i = 0; i < row.plain.size(); ++i) tex << " & " << tex_cell(row.plain[i]) << " & " << tex_cell(row.rre[i]);
        tex << " \\\\\n";
    }
    tex << "\\bottomrule\n\\end{tabular}\n\\end{table}\n";
    return tex.str();
}

}  // namespace

std::optional<WorkPrecisionOptions> parse_work_precision_command_line(const std::vector<std::string>& arguments) {
    WorkPrecisionOptions o;
    std::vector<std::string> runs;
    cli::Options options(
        "work_precision",
        "usage: work_precision --run LEVELS=TIMING [--run ...] [--points FILE] [--rre-timing FILE]\n"
        "                      [--txt FILE] [--tex FILE]",
        "Error against CPU seconds from the pipeline's runs: each --run pairs a solver levels file with the\n"
        "timing file of the same run (solver --timing). The RRE (known orders, with the exact values) is\n"
        "computed and timed in-process by the rre library. Outputs: the chart data (--points), the RRE time\n"
        "per level (--rre-timing, Table 2's column), the cost-to-target table (--txt) and the report's\n"
        "section (--tex).");
    options.texts("run", runs, "LEVELS=TIMING", "a levels file and its run's timing file (repeatable)")
        .text("points", o.points, "FILE", "the chart data")
        .text("rre-timing", o.rre_timing, "FILE", "the RRE time per level")
        .text("txt", o.text, "FILE", "the cost-to-target table")
        .text("tex", o.tex, "FILE", "the report's section")
        .require("run");
    if (options.parse(arguments) == cli::Options::Outcome::done) return std::nullopt;
    for (const std::string& run : runs) {
        const auto [levels_file, timing_file] = cli::parse_binding(
            "--run", run, "LEVELS=TIMING, e.g. --run data/solver/case1_cubic.txt=data/timing/solver_case1_float128.txt");
        o.runs.push_back({levels_file, timing_file});
    }
    if (o.points.empty() && o.rre_timing.empty() && o.text.empty() && o.tex.empty())
        throw levels::UsageError("no output asked for: give --points, --rre-timing, --txt or --tex");
    return o;
}

void run_work_precision(const WorkPrecisionOptions& options) {
    // Every output checked and opened before the RRE runs, committed together after them: a bad
    // path costs no run, and no run leaves some outputs new and the others stale.
    std::vector<std::string> paths, names;
    for (const auto& [path, name] : {std::pair{options.points, "--points"}, std::pair{options.rre_timing, "--rre-timing"},
                                     std::pair{options.text, "--txt"}, std::pair{options.tex, "--tex"}})
        if (!path.empty()) {
            paths.push_back(path);
            names.push_back(name);
        }
    auto outputs = levels::open_outputs(paths, names);
    Progress progress("work_precision");
    std::vector<Series> all;
    for (const auto& run : options.runs) {
        progress.show("RRE of " + run.levels);
        all.push_back(read_series(run));
    }
    progress.clear();
    const std::vector<TableRow> rows = cost_rows(all);
    std::size_t next = 0;
    if (!options.points.empty()) outputs[next++]->write(points_text(options, all));
    if (!options.rre_timing.empty()) outputs[next++]->write(rre_timing_text(options, all));
    if (!options.text.empty()) outputs[next++]->write(costs_text(options, rows));
    if (!options.tex.empty()) outputs[next++]->write(report_tex(options, all, rows));
    levels::commit_together(outputs);
}

}  // namespace bench
