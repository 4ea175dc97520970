// study_summary: the numbers and figure data of the failure studies, read off rre's output
// triangles. Every output is a table of the project's convention (comments, one header line,
// rows) written atomically; its provenance line names the inputs exactly as given (make runs the
// program from the top of the tree with relative paths).
//
//   study_summary triangles --p0 P --dp D -o OUT LABEL=FILE...
//       key value: per triangle, the onset of round-off, the smallest |E| diagnosed ok, the
//       highest order obtained (the one criterion), the diagnosis counts (study_analysis.hpp)
//   study_summary floors -o OUT LABEL=FILE...
//       Np LABEL...: per level, the smallest |E| over m (NA where a triangle has no such level)
//   study_summary orders --p0 P --dp D -o OUT LABEL=FILE...
//       m p_m LABEL...: per m, p_E of the ok cell closest to p_m (NA where none)
//   study_summary level --Np N -o OUT LABEL=FILE...
//       label Np m abs_error p_E p_U diagnosis: every cell of one level, triangle after triangle
//   study_summary column --m M -o OUT LABEL=FILE...
//       label m Np abs_error p_E p_U diagnosis: every cell of one column
//   study_summary cn-floor --steps N -o OUT
//       key value: the temporal error of Crank-Nicolson with dt = 1/N on case III's mode sin(pi x),
//       |e^{-pi^2} - R^N| with R = (1 - pi^2 dt/2)/(1 + pi^2 dt/2): the h -> 0 limit of the error
//       at fixed dt (psi(1/2); psi_mean is 2/pi times it), computed in 100 digits
//   study_summary table1 --paper paper_values.txt --reference FILE --ours FILE --below X
//                        [--close C] [--far F] -o CELLS --summary OUT [--latex TEX]
//       the paper's Table 1 cells below X, each set beside the round-off-free |E| of the
//       reference triangle (100 digits) and our binary128 |E|; verdicts below
//
// Exit 0, 1 (bad data: "study_summary: error: FILE:LINE: problem") or 2 (bad command line).
#include <cmath>
#include <cstdio>
#include <iostream>
#include <map>
#include <optional>
#include <string>
#include <vector>

#include "big_float.hpp"
#include "decimal.hpp"
#include "errors.hpp"
#include "layout.hpp"
#include "options.hpp"
#include "paper_values.hpp"
#include "program.hpp"
#include "study_analysis.hpp"
#include "table_io.hpp"

namespace {

using levels::InputError;
using levels::UsageError;
using studies::Cell;
using studies::Number;
using studies::number_text;
using studies::Triangle;

struct Labelled {
    std::string label, path;
    Triangle triangle;
};

struct Arguments {
    std::string mode;
    std::map<std::string, std::string> options;  // --name -> value
    std::vector<Labelled> triangles;
    std::string provenance;

    bool has(const std::string& name) const { return options.count(name) > 0; }
    const std::string& get(const std::string& name) const {
        const auto found = options.find(name);
        if (found == options.end()) throw UsageError("mode '" + mode + "' needs " + name + " (see study_summary --help)");
        return found->second;
    }
    Number number(const std::string& name) const {
        const auto d = report::parse_decimal(get(name));
        if (!d) throw UsageError(name + " '" + get(name) + "' is not a number");
        return report::to_long_double(*d);
    }
    Number number(const std::string& name, Number fallback) const { return has(name) ? number(name) : fallback; }
};

const char* usage =
    "usage: study_summary triangles --p0 P --dp D -o OUT LABEL=FILE...\n"
    "       study_summary floors -o OUT LABEL=FILE...\n"
    "       study_summary orders --p0 P --dp D -o OUT LABEL=FILE...\n"
    "       study_summary level --Np N -o OUT LABEL=FILE...\n"
    "       study_summary column --m M -o OUT LABEL=FILE...\n"
    "       study_summary cn-floor --steps N -o OUT\n"
    "       study_summary table1 --paper FILE --reference FILE --ours FILE --below X [--close C] [--far F]\n"
    "                            -o CELLS --summary OUT [--latex TEX]";

Arguments parse(const std::vector<std::string>& arguments, bool& done) {
    Arguments a;
    std::vector<std::string> positional;
    std::map<std::string, std::optional<std::string>> values;
    const std::vector<std::pair<std::string, std::string>> valued = {
        {"p0", "first a priori order"},       {"dp", "step of the a priori orders"},
        {"output,o", "the file to write"},    {"Np", "the level (level mode)"},
        {"m", "the extrapolation (column mode)"},
        {"paper", "paper_values.txt (table1 mode)"}, {"reference", "the round-off-free triangle (table1 mode)"},
        {"ours", "our binary128 triangle (table1 mode)"}, {"below", "classify the paper's cells below this"},
        {"close", "discretization when |ratio - 1| <= this"}, {"far", "noise when the ratio exceeds this factor"},
        {"summary", "the counts file (table1 mode)"}, {"steps", "time steps (cn-floor mode)"},
        {"latex", "the LaTeX table (table1 mode)"}};
    cli::Options options("study_summary", usage, "Summaries of rre output triangles for the failure studies (studies/README.md).");
    for (const auto& [names, help] : valued) options.text(names, values[names], "VALUE", help);
    options.positional("MODE LABEL=FILE", positional, -1);
    if (options.parse(arguments) == cli::Options::Outcome::done) {
        done = true;
        return a;
    }
    if (positional.empty()) throw UsageError("no mode given (run study_summary --help)");
    a.mode = positional.front();
    a.provenance = "study_summary " + a.mode;
    for (const auto& [names, value] : values) {
        if (!value) continue;
        const std::string name = names.substr(0, names.find(','));
        const std::string flag = name == "output" ? "-o" : "--" + name;
        a.options[flag] = *value;
        if (flag == "-o" || flag == "--summary" || flag == "--latex") continue;  // outputs do not change the numbers
        a.provenance += " " + flag + " " + *value;
    }
    for (std::size_t i = 1; i < positional.size(); ++i) {
        const std::string& word = positional[i];
        const std::size_t equals = word.find('=');
        if (equals == std::string::npos || equals == 0 || equals + 1 == word.size())
            throw UsageError("'" + word + "': expected LABEL=FILE");
        Labelled l{word.substr(0, equals), word.substr(equals + 1), {}};
        for (const auto& other : a.triangles)
            if (other.label == l.label) throw UsageError("label '" + l.label + "' given twice");
        a.provenance += " " + l.label + "=" + l.path;
        a.triangles.push_back(std::move(l));
    }
    if (!a.has("-o")) throw UsageError("-o OUT is required (run study_summary --help)");
    for (auto& l : a.triangles) l.triangle = studies::read_triangle(l.path);
    return a;
}

void write(const std::string& path, const report::TextTable& table) { report::write_output(path, table.text()); }

std::string integer_text(long x) { return std::to_string(x); }

// Fixed decimals, for orders quoted to more places than the report's formats give.
std::string fixed_text(Number x, int decimals) {
    char buffer[64];
    std::snprintf(buffer, sizeof buffer, "%.*Lf", decimals, x);
    return buffer;
}

// LaTeX d.dd\times10^{e} of a positive number, 3 significant digits (rounded).
std::string latex_sci(const std::optional<Number>& x) {
    if (!x) return "NA";
    if (*x == 0) return "$0$";
    char buffer[64];
    std::snprintf(buffer, sizeof buffer, "%.2Le", *x);
    const std::string text = buffer;
    const std::size_t e = text.find('e');
    return "$" + text.substr(0, e) + "\\times10^{" + std::to_string(std::stoi(text.substr(e + 1))) + "}$";
}

// ---- triangles ---------------------------------------------------------------------------------

void add_key(report::TextTable& w, const std::string& key, const std::string& value) { w.row({key, value}); }

void triangles(const Arguments& a) {
    const Number p0 = a.number("--p0"), dp = a.number("--dp");
    report::TextTable w(a.provenance, {"key", "value"});
    w.comment("onset: the first cell diagnosed roundoff (by level, then m); floor: the smallest |E| among cells "
              "diagnosed ok; order: the highest order the one criterion obtains from p_E, with the cell that decided it:");
    for (const auto& line : report::criterion_text(report::fixed_tolerance(report::Number(1) / 10))) w.comment("  " + line);
    for (const auto& l : a.triangles) {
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
        add_key(w, k + "-order-pE-fixed4", order ? fixed_text(*order->p_E, 4) : "NA");
        const Cell* from = studies::stays_ok_from(t, 0);
        add_key(w, k + "-m0-ok-from-Np", from ? integer_text(from->Np) : "NA");
        add_key(w, k + "-cells", integer_text(static_cast<long>(t.cells.size())));
        for (const auto& [name, count] : studies::diagnosis_counts(t)) add_key(w, k + "-n-" + name, integer_text(count));
    }
    write(a.get("-o"), w);
}

// ---- floors, orders ----------------------------------------------------------------------------

void floors(const Arguments& a) {
    std::vector<std::string> columns{"Np"};
    std::map<long, std::vector<std::string>> rows;
    for (std::size_t k = 0; k < a.triangles.size(); ++k) {
        columns.push_back(a.triangles[k].label);
        for (const auto& [Np, e] : studies::smallest_error_per_level(a.triangles[k].triangle)) {
            auto& row = rows[Np];
            row.resize(a.triangles.size(), "NA");
            row[k] = number_text(e);
        }
    }
    report::TextTable w(a.provenance, columns);
    w.comment("per level, the smallest |E| over every extrapolation m (the best the level offers)");
    for (auto& [Np, cells] : rows) {
        cells.resize(a.triangles.size(), "NA");
        std::vector<std::string> row{integer_text(Np)};
        row.insert(row.end(), cells.begin(), cells.end());
        w.row(row);
    }
    write(a.get("-o"), w);
}

void orders(const Arguments& a) {
    const Number p0 = a.number("--p0"), dp = a.number("--dp");
    std::vector<std::string> columns{"m", "p_m"};
    std::vector<std::vector<const Cell*>> closest;
    int top = -1;
    for (const auto& l : a.triangles) {
        columns.push_back(l.label);
        closest.push_back(studies::closest_ok_orders(l.triangle, p0, dp));
        top = std::max(top, static_cast<int>(closest.back().size()) - 1);
    }
    report::TextTable w(a.provenance, columns);
    w.comment("per m, p_E of the cell diagnosed ok whose p_E is closest to p_m = p0 + m dp (NA: no ok cell)");
    for (int m = 0; m <= top; ++m) {
        std::vector<std::string> row{integer_text(m), number_text(studies::a_priori_order(m, p0, dp))};
        for (const auto& c : closest) {
            const Cell* cell = static_cast<std::size_t>(m) < c.size() ? c[static_cast<std::size_t>(m)] : nullptr;
            row.push_back(cell ? number_text(cell->p_E) : "NA");
        }
        w.row(row);
    }
    write(a.get("-o"), w);
}

// ---- one level, one column ------------------------------------------------------------------

void cells_of(const Arguments& a, bool by_level) {
    const std::string option = by_level ? "--Np" : "--m";
    long wanted = 0;
    try {
        std::size_t end = 0;
        wanted = std::stol(a.get(option), &end);
        if (end != a.get(option).size()) throw std::invalid_argument(option);
    } catch (const std::logic_error&) {
        throw UsageError(option + " '" + a.get(option) + "' is not an integer");
    }
    report::TextTable w(a.provenance, {"label", by_level ? "Np" : "m", by_level ? "m" : "Np", "abs_error", "p_E",
                                          "p_U", "diagnosis"});
    for (const auto& l : a.triangles) {
        bool any = false;
        for (const Cell& c : l.triangle.cells) {
            if ((by_level ? c.Np : c.m) != wanted) continue;
            any = true;
            w.row({l.label, integer_text(wanted), integer_text(by_level ? c.m : c.Np), number_text(c.abs_error),
                   number_text(c.p_E),
                   number_text(c.p_U), c.diagnosis});
        }
        if (!any)
            throw InputError(l.path, 0, std::string("no cell with ") + (by_level ? "Np = " : "m = ") +
                                            std::to_string(wanted) + " (choose one the triangle has)");
    }
    write(a.get("-o"), w);
}

// ---- Crank-Nicolson's temporal floor at fixed dt ---------------------------------------------

void cn_floor(const Arguments& a) {
    using reference::BigFloat;
    long steps = 0;
    try {
        std::size_t end = 0;
        steps = std::stol(a.get("--steps"), &end);
        if (end != a.get("--steps").size() || steps < 1) throw std::invalid_argument("steps");
    } catch (const std::logic_error&) {
        throw UsageError("--steps '" + a.get("--steps") + "' is not a positive integer");
    }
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
    report::TextTable w(a.provenance, {"key", "value"});
    w.comment("Crank-Nicolson, dt = 1/steps, on psi_t = psi_xx with psi(x, 0) = sin(pi x): time-discrete psi(1/2, 1) "
              "= R^steps, R = (1 - pi^2 dt/2)/(1 + pi^2 dt/2); floor = |e^{-pi^2} - R^steps| (420-bit MPFR)");
    w.row({"steps", std::to_string(steps)});
    w.row({"limit-mid", limit.text()});
    w.row({"exact-mid", exact.text()});
    w.row({"floor-mid", number_text(floor.to_long_double())});
    w.row({"floor-mean", number_text((floor * two / pi).to_long_double())});
    write(a.get("-o"), w);
}

// ---- Table 1 of the paper: discretization error or noise -----------------------------------

void table1(const Arguments& a) {
    using std::abs;
    const Number below = a.number("--below");
    const Number close = a.number("--close", Number(1) / 4), far = a.number("--far", Number(10));
    if (!(close > 0 && close < 1) || !(far > 1)) throw UsageError("need 0 < --close < 1 and --far > 1");
    const Triangle reference = studies::read_triangle(a.get("--reference"));
    const Triangle ours = studies::read_triangle(a.get("--ours"));
    const std::vector<report::PaperValue> paper = report::read_paper_values(a.get("--paper"));

    report::TextTable w(a.provenance, {"id", "Np", "m", "paper", "float128", "digits100", "paper_ratio",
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
        if (!printed) throw InputError(a.get("--paper"), row.line, "'" + row.paper + "' is not a number");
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
                          fixed_text(*paper_ratio, 3) + " & " + paper_verdict + " \\\\\n";
        ++paper_counts[paper_verdict];
        ++ours_counts[ours_verdict];
        // "T1.g06.m05" -> "g06.m05": the ids the report lists
        std::string& list = paper_ids[paper_verdict];
        list += (list.empty() ? "" : ",") + row.id.substr(row.id.find('.') + 1);
        w.row({row.id, row.Np, row.m, row.paper, our ? number_text(our->abs_error) : "NA",
               ref ? number_text(ref->abs_error) : "NA", number_text(paper_ratio), number_text(ours_ratio),
               paper_verdict, ours_verdict});
    }
    write(a.get("-o"), w);

    report::TextTable s(a.provenance, {"key", "value"});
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
    write(a.get("--summary"), s);

    if (a.has("--latex")) {
        // The cells whose printed value is (at least partly) discretization error, as a float for
        // the report; every other classified cell is noise (counted in the caption).
        std::string tex = "% " + a.provenance + "\n% Generated: do not edit.\n";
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
        report::write_output(a.get("--latex"), tex);
    }
}

int body(const std::vector<std::string>& arguments) {
    bool done = false;
    const Arguments a = parse(arguments, done);
    if (done) return levels::exit_ok;
    if (a.mode != "table1" && a.mode != "cn-floor" && a.triangles.empty()) throw UsageError("no LABEL=FILE given");
    if (a.mode == "triangles") triangles(a);
    else if (a.mode == "floors") floors(a);
    else if (a.mode == "orders") orders(a);
    else if (a.mode == "level") cells_of(a, true);
    else if (a.mode == "column") cells_of(a, false);
    else if (a.mode == "table1") table1(a);
    else if (a.mode == "cn-floor") cn_floor(a);
    else throw UsageError("unknown mode '" + a.mode + "' (run study_summary --help)");
    return levels::exit_ok;
}

}  // namespace

int main(int argc, char** argv) { return cli::run_program("study_summary", argc, argv, body); }
