// rre_coverage: the coverage benchmark of rre's error bars (rre/coverage/README.md). For every
// sequence of the manifest (written by generate.py beside its levels files) it runs rre --best,
// rre --lsq with the formal order p0 of the manifest, and rre --gci (its finest three levels),
// in-process through the library the rre program is, and compares the uncertainty U with
// the true error |E| = |limit - value| in 100 digits. One table, deterministic:
//   sequence kind method value U abs_error ratio outcome
// outcome: bounded (|E| <= U), missed (|E| > U), abstained (no estimate). With --check it exits 1
// unless the targets hold (coverage_targets below), naming every failure on stderr.
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <iostream>
#include <map>
#include <sstream>
#include <string>
#include <vector>

#include "atomic_file.hpp"
#include "errors.hpp"
#include "format/table_text.hpp"
#include "format/escape.hpp"
#include "levels_file.hpp"
#include "options.hpp"
#include "precision.hpp"
#include "program.hpp"
#include "rre_app.hpp"

namespace {

using levels::real100;

struct Outcome {
    std::string sequence, kind, method, value, uncertainty, abs_error, ratio, outcome;
    std::optional<real100> ratio_value;
};

std::string short_text(const real100& x) {
    return levels::scientific_text(static_cast<long double>(x), 6);
}

levels::LevelsTable parse(const std::string& text, const std::string& name) {
    std::istringstream in(text);
    return levels::read_levels(in, name);
}

// One method on one sequence: the row of rre's output for --var value.
Outcome evaluate(const std::string& method, const std::string& sequence, const std::string& kind,
                 const std::string& path, const levels::LevelsTable& data, const std::string& p0,
                 const std::string& dp) {
    rre::Options options;
    options.input = path;
    options.vars = {"value"};
    options.vars_given = true;
    options.mode = method == "best" ? rre::Mode::best : method == "gci" ? rre::Mode::gci : rre::Mode::lsq;
    if (method == "best") {
        options.p0 = p0;
        options.dp = dp;
    }
    if (method == "lsq") {  // the formal order p_th
        options.p0 = p0;
        options.p0_given = true;
    }
    const levels::LevelsTable out = parse(rre::run(options, data), "rre --" + method);
    // --gci: the finest three levels (the last row), phi1 with GCI_fine21_abs, the absolute GCI.
    const auto row = method == "gci" ? out.rows.back() : out.rows[0];
    const std::string value_text = row[out.column_index(method == "gci" ? "phi1" : "value")];
    const std::string u_text = row[out.column_index(method == "gci" ? "GCI_fine21_abs" : "uncertainty")];
    Outcome o{sequence, kind, method, "NA", "NA", "NA", "NA", "abstained", std::nullopt};
    if (value_text == "NA" || u_text == "NA") return o;
    real100 value, u, exact;
    if (levels::parse_real(value_text, value) != levels::NumberProblem::none ||
        levels::parse_real(u_text, u) != levels::NumberProblem::none)
        throw levels::InputError(path, 0, "rre --" + method + " wrote a value or uncertainty that is not a number");
    exact = data.column<real100>("exact").back();
    using std::abs;
    const real100 error = abs(exact - value);
    o.value = short_text(value);
    o.uncertainty = short_text(u);
    o.abs_error = short_text(error);
    if (u > 0) {
        o.ratio_value = error / u;
        o.ratio = short_text(*o.ratio_value);
    }
    o.outcome = error <= u ? "bounded" : "missed";
    return o;
}

real100 median(std::vector<real100> x) {
    std::sort(x.begin(), x.end());
    const std::size_t n = x.size();
    return n % 2 ? x[n / 2] : (x[n / 2 - 1] + x[n / 2]) / 2;
}

// The targets (rre/coverage/README.md): no --best or --lsq estimate misses its error; the kinds
// whose data back an estimate always get one from --best; the median |E|/U of the clean kind is at
// least 0.1 for --best and 1e-3 for --lsq (the bars are not uselessly wide). Untrustworthy kinds
// (wrong orders, oscillation, log terms, exponential convergence) may be bounded or abstained: the
// first rule covers them. --gci is reported, not held to a target (it has no abstention).
const std::vector<std::string> must_estimate = {"clean",          "noisy",      "non-constant-ratio", "few-levels",
                                                "ratio-3",        "absent-terms", "pre-asymptotic",   "late-terms",
                                                "constant"};
const std::map<std::string, const char*> minimum_median = {{"best", "1e-1"}, {"lsq", "1e-3"}};

std::vector<std::string> check_targets(const std::vector<Outcome>& rows) {
    std::vector<std::string> failures;
    for (const auto& [method, minimum] : minimum_median) {
        std::vector<real100> clean;
        for (const Outcome& o : rows) {
            if (o.method != method) continue;
            if (o.outcome == "missed")
                failures.push_back(o.sequence + ": --" + method + " missed, |E| = " + o.abs_error + " > U = " + o.uncertainty);
            if (method == "best" && o.outcome == "abstained" &&
                std::find(must_estimate.begin(), must_estimate.end(), o.kind) != must_estimate.end())
                failures.push_back(o.sequence + ": --best abstained on a " + o.kind + " sequence");
            if (o.kind == "clean" && o.ratio_value) clean.push_back(*o.ratio_value);
        }
        if (clean.empty())
            failures.push_back("no clean sequence has an estimate from --" + method);
        else if (median(clean) < real100(minimum))
            failures.push_back("median |E|/U of --" + method + " over the clean sequences is " + short_text(median(clean)) +
                               ", below " + minimum);
    }
    return failures;
}

std::vector<std::string> summary(const std::vector<Outcome>& rows) {
    std::vector<std::string> lines;
    for (const char* method : {"best", "lsq", "gci"}) {
        std::map<std::string, int> count;
        std::vector<real100> ratios, clean;
        std::string worst_name;
        real100 worst = 0;
        for (const Outcome& o : rows) {
            if (o.method != method) continue;
            ++count[o.outcome];
            if (o.ratio_value) {
                ratios.push_back(*o.ratio_value);
                if (o.kind == "clean") clean.push_back(*o.ratio_value);
                if (*o.ratio_value > worst) {
                    worst = *o.ratio_value;
                    worst_name = o.sequence;
                }
            }
        }
        std::string line = std::string(method) + ": " + std::to_string(count["bounded"]) + " bounded, " +
                           std::to_string(count["abstained"]) + " abstained, " + std::to_string(count["missed"]) +
                           " missed";
        if (!ratios.empty())
            line += "; |E|/U worst " + short_text(worst) + " (" + worst_name + "), median " + short_text(median(ratios)) +
                    (clean.empty() ? std::string() : ", median over the clean kind " + short_text(median(clean)));
        lines.push_back(line);
    }
    return lines;
}

// The report's table: per kind of sequence and method, the outcomes and the spread of |E|/U.
std::string latex_summary(const std::vector<Outcome>& rows, const std::string& provenance) {
    std::vector<std::string> kinds;
    for (const Outcome& o : rows)
        if (std::find(kinds.begin(), kinds.end(), o.kind) == kinds.end()) kinds.push_back(o.kind);
    const auto cells = [&](const std::string& kind, const char* method) {
        int bounded = 0, abstained = 0, missed = 0;
        std::vector<real100> ratios;
        for (const Outcome& o : rows) {
            if (o.kind != kind || o.method != method) continue;
            bounded += o.outcome == "bounded";
            abstained += o.outcome == "abstained";
            missed += o.outcome == "missed";
            if (o.ratio_value) ratios.push_back(*o.ratio_value);
        }
        if (bounded + abstained + missed == 0) return std::string("\\multicolumn{5}{c}{--}");
        const auto number = [](const real100& x) {
            return "\\num{" + levels::scientific_text(static_cast<long double>(x), 2) + "}";
        };
        std::string text = std::to_string(bounded) + " & " + std::to_string(abstained) + " & " + std::to_string(missed);
        if (ratios.empty()) return text + " & -- & --";
        return text + " & " + number(median(ratios)) + " & " + number(*std::max_element(ratios.begin(), ratios.end()));
    };
    std::string out = "% " + levels::latex_escape(provenance) + "\n% Generated by rre_coverage --tex; do not edit.\n";
    out += "\\providecommand\\num[1]{#1}\n";
    out += "\\begin{table}[htbp]\\centering\\small\n"
           "\\caption{Coverage of \\texttt{rre}'s uncertainty $U$ on sequences with known limits "
           "(\\texttt{rre/coverage}): per kind and method, the sequences bounded ($|E| \\le U$), abstained "
           "(value and $U$ NA) and missed ($|E| > U$), and the median and largest $|E|/U$ of the estimates.}"
           "\\label{tab:coverage}\n"
           "\\begin{tabular}{lrrrrrrrrrr}\n\\toprule\n"
           " & \\multicolumn{5}{c}{\\texttt{--best}} & \\multicolumn{5}{c}{\\texttt{--lsq}}\\\\\n"
           "\\cmidrule(lr){2-6}\\cmidrule(lr){7-11}\n"
           "kind & bnd & abst & miss & median & max & bnd & abst & miss & median & max\\\\\n\\midrule\n";
    for (const auto& kind : kinds)
        out += levels::latex_escape(kind) + " & " + cells(kind, "best") + " & " + cells(kind, "lsq") + "\\\\\n";
    out += "\\bottomrule\n\\end{tabular}\n\\end{table}\n";
    return out;
}

int body(const std::vector<std::string>& arguments) {
    std::string data = "rre/coverage/data", output = "-", tex;
    bool check = false;
    cli::Options parser("rre_coverage", "usage: rre_coverage [--data DIR] [-o FILE] [--tex FILE] [--check]",
                        "The coverage benchmark of rre --best, --lsq and --gci on the sequences of DIR/sequences.txt "
                        "(rre/coverage/README.md): one row per sequence and method.");
    parser.text("data", data, "DIR", "the generated sequences (default rre/coverage/data)")
        .text("output,o", output, "FILE", "write the table to FILE instead of standard output")
        .text("tex", tex, "FILE", "also write the report's summary table (LaTeX booktabs) to FILE")
        .flag("check", check, "exit 1 unless the targets hold (rre/coverage/README.md)");
    if (parser.parse(arguments) == cli::Options::Outcome::done) return levels::exit_ok;
    // Both outputs checked and opened before the runs, committed together after them: a bad
    // --tex path costs no run, and no run leaves the table without its summary.
    std::vector<std::string> paths{output}, names{"-o"};
    if (!tex.empty()) {
        paths.push_back(tex);
        names.push_back("--tex");
    }
    auto outputs = levels::open_outputs(paths, names);

    const levels::LevelsTable manifest = levels::read_levels_file(data + "/sequences.txt");
    const std::size_t name = manifest.column_index("sequence"), kind = manifest.column_index("kind");
    const std::size_t p0 = manifest.column_index("p0"), dp = manifest.column_index("dp");
    const std::vector<long double> levels_count = manifest.column<long double>("levels");
    std::vector<Outcome> rows;
    for (std::size_t r = 0; r < manifest.rows.size(); ++r) {
        const auto& row = manifest.rows[r];
        const std::string path = data + "/" + row[name] + ".txt";
        const levels::LevelsTable table = levels::read_levels_file(path);
        rows.push_back(evaluate("best", row[name], row[kind], path, table, row[p0], row[dp]));
        // Eca and Hoekstra's procedure with the formal order p_th = p0 (three levels or more).
        if (levels_count[r] >= 3) rows.push_back(evaluate("lsq", row[name], row[kind], path, table, row[p0], row[dp]));
        rows.push_back(evaluate("gci", row[name], row[kind], path, table, row[p0], row[dp]));
    }
    const std::string provenance = "rre_coverage --data " + data + "; " + cli::version_text();
    levels::LevelsWriter writer(provenance,
                                {"sequence", "kind", "method", "value", "U", "abs_error", "ratio", "outcome"});
    writer.comment("rre --best (p_m from the manifest), rre --lsq --p0 p0 (the formal order from the manifest) and "
                   "rre --gci (the finest three levels: phi1, U = GCI_fine21_abs) on the sequences of " + data +
                   "/sequences.txt; abs_error = |limit - value| in 100 digits, ratio = abs_error / U; numbers to six digits");
    for (const auto& line : summary(rows)) writer.comment(line);
    for (const Outcome& o : rows)
        writer.row({o.sequence, o.kind, o.method, o.value, o.uncertainty, o.abs_error, o.ratio, o.outcome});
    outputs[0]->write(writer.text());
    if (outputs.size() > 1) outputs[1]->write(latex_summary(rows, provenance));
    levels::commit_together(outputs);
    if (!check) return levels::exit_ok;
    const std::vector<std::string> failures = check_targets(rows);
    for (const auto& f : failures) std::cerr << "rre_coverage: target not met: " << f << "\n";
    return failures.empty() ? levels::exit_ok : levels::exit_bad_data;
}

}  // namespace

int main(int argc, char** argv) { return cli::run_program("rre_coverage", argc, argv, body); }
