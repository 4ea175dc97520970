// study_summary: the numbers and figure data of the failure studies, read off rre's output
// triangles. Every output is a table of the project's convention (comments, one header line,
// rows) written atomically; its provenance line names the inputs exactly as given (make runs the
// program from the top of the tree with relative paths). Each mode has its own options
// (study_summary MODE --help); the tables come from study_tables.hpp.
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
#include <algorithm>
#include <limits>
#include <map>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "errors.hpp"
#include "options.hpp"
#include "paper_values.hpp"
#include "program.hpp"
#include "report_number.hpp"
#include "study_tables.hpp"
#include "table_io.hpp"

namespace {

using levels::UsageError;
using studies::Number;

const char* usage =
    "usage: study_summary triangles --p0 P --dp D -o OUT LABEL=FILE...\n"
    "       study_summary floors -o OUT LABEL=FILE...\n"
    "       study_summary orders --p0 P --dp D -o OUT LABEL=FILE...\n"
    "       study_summary level --Np N -o OUT LABEL=FILE...\n"
    "       study_summary column --m M -o OUT LABEL=FILE...\n"
    "       study_summary cn-floor --steps N -o OUT\n"
    "       study_summary table1 --paper FILE --reference FILE --ours FILE --below X [--close C] [--far F]\n"
    "                            -o CELLS --summary OUT [--latex TEX]";

// One mode's command line: its own options, the LABEL=FILE triangles where the mode reads them,
// and the provenance line: the mode, then the options that change the numbers in the order of
// their names, then the triangles, as given.
class ModeLine {
public:
    ModeLine(const std::string& mode, const std::string& about, bool reads_triangles)
        : mode_(mode), reads_triangles_(reads_triangles), options_("study_summary " + mode, usage, about) {}

    // --name VALUE; `output`: a file written, left out of the provenance.
    ModeLine& value(const std::string& name, const std::string& help, bool required, bool output = false) {
        options_.text(name == "output" ? "output,o" : name, values_[name], "VALUE", help);
        if (required) options_.require(name);
        if (output) outputs_.push_back(name);
        return *this;
    }

    // false after --help or --version.
    bool parse(const std::vector<std::string>& arguments) {
        std::vector<std::string> positional;
        if (reads_triangles_) options_.positional("LABEL=FILE", positional, -1);
        if (options_.parse(arguments) == cli::Options::Outcome::done) return false;
        provenance_ = "study_summary " + mode_;
        for (const auto& [name, given] : values_) {
            if (!given || std::find(outputs_.begin(), outputs_.end(), name) != outputs_.end()) continue;
            provenance_ += " --" + name + " " + *given;
        }
        for (const std::string& word : positional) {
            const auto [label, path] = cli::parse_binding("triangle", word, "LABEL=FILE");
            for (const auto& other : triangles_)
                if (other.label == label) throw UsageError("label '" + label + "' given twice");
            provenance_ += " " + label + "=" + path;
            triangles_.push_back({label, path, {}});
        }
        if (reads_triangles_ && triangles_.empty()) throw UsageError("no LABEL=FILE given");
        for (auto& l : triangles_) l.triangle = studies::read_triangle(l.path);
        return true;
    }

    bool has(const std::string& name) const { return values_.at(name).has_value(); }
    const std::string& text(const std::string& name) const { return *values_.at(name); }
    Number number(const std::string& name) const {
        const auto d = report::parse_decimal(text(name));
        if (!d) throw UsageError("--" + name + " '" + text(name) + "' is not a number");
        return report::to_long_double(*d);
    }
    Number number(const std::string& name, Number fallback) const { return has(name) ? number(name) : fallback; }
    long integer(const std::string& name, long min) const {
        return cli::parse_integer("--" + name, text(name), min, std::numeric_limits<long>::max());
    }
    const std::string& provenance() const { return provenance_; }
    const std::vector<studies::LabelledTriangle>& triangles() const { return triangles_; }

private:
    std::string mode_;
    bool reads_triangles_;
    cli::Options options_;
    std::map<std::string, std::optional<std::string>> values_;  // by name: the provenance's order
    std::vector<std::string> outputs_;
    std::string provenance_;
    std::vector<studies::LabelledTriangle> triangles_;
};

void write(const std::string& path, const report::TextTable& table) { report::write_output(path, table.text()); }

// A mode over the a priori orders p0 + m dp: triangles and orders.
template <class MakeTable>
int with_orders(const std::vector<std::string>& arguments, const char* mode, const char* about, MakeTable make_table) {
    ModeLine line(mode, about, true);
    line.value("p0", "first a priori order", true).value("dp", "step of the a priori orders", true);
    line.value("output", "the file to write", true, true);
    if (!line.parse(arguments)) return levels::exit_ok;
    write(line.text("output"), make_table(line.provenance(), line.triangles(), line.number("p0"), line.number("dp")));
    return levels::exit_ok;
}

int triangles(const std::vector<std::string>& arguments) {
    return with_orders(arguments, "triangles",
                       "Per triangle: round-off onset, error floor, highest order obtained, diagnoses.",
                       studies::triangles_table);
}

int orders(const std::vector<std::string>& arguments) {
    return with_orders(arguments, "orders", "Per m, p_E of the ok cell closest to p_m in each triangle.",
                       studies::orders_table);
}

int floors(const std::vector<std::string>& arguments) {
    ModeLine line("floors", "Per level, the smallest |E| over m of each triangle.", true);
    line.value("output", "the file to write", true, true);
    if (!line.parse(arguments)) return levels::exit_ok;
    write(line.text("output"), studies::floors_table(line.provenance(), line.triangles()));
    return levels::exit_ok;
}

int cells(const std::vector<std::string>& arguments, bool by_level) {
    const std::string name = by_level ? "Np" : "m";
    ModeLine line(by_level ? "level" : "column",
                  by_level ? "Every cell of one level, triangle after triangle." : "Every cell of one column m.", true);
    line.value(name, by_level ? "the level" : "the extrapolation", true);
    line.value("output", "the file to write", true, true);
    if (!line.parse(arguments)) return levels::exit_ok;
    write(line.text("output"),
          studies::cells_table(line.provenance(), line.triangles(), by_level, line.integer(name, 0)));
    return levels::exit_ok;
}
int level(const std::vector<std::string>& arguments) { return cells(arguments, true); }
int column(const std::vector<std::string>& arguments) { return cells(arguments, false); }

int cn_floor(const std::vector<std::string>& arguments) {
    ModeLine line("cn-floor", "Crank-Nicolson's temporal error at dt = 1/N on case III's mode, in 100 digits.", false);
    line.value("steps", "time steps N to t = 1", true);
    line.value("output", "the file to write", true, true);
    if (!line.parse(arguments)) return levels::exit_ok;
    write(line.text("output"), studies::cn_floor_table(line.provenance(), line.integer("steps", 1)));
    return levels::exit_ok;
}

int table1(const std::vector<std::string>& arguments) {
    ModeLine line("table1", "The paper's Table 1 cells: discretization error or round-off noise.", false);
    line.value("paper", "paper_values.txt", true)
        .value("reference", "the round-off-free triangle", true)
        .value("ours", "our binary128 triangle", true)
        .value("below", "classify the paper's cells below this", true)
        .value("close", "discretization when |ratio - 1| <= this (default 0.25)", false)
        .value("far", "noise when the ratio exceeds this factor (default 10)", false);
    line.value("output", "the cells file", true, true)
        .value("summary", "the counts file", true, true)
        .value("latex", "the LaTeX table", false, true);
    if (!line.parse(arguments)) return levels::exit_ok;
    studies::Table1Settings settings;
    settings.below = line.number("below");
    settings.close = line.number("close", settings.close);
    settings.far = line.number("far", settings.far);
    if (!(settings.close > 0 && settings.close < 1) || !(settings.far > 1))
        throw UsageError("need 0 < --close < 1 and --far > 1");
    const studies::Triangle reference = studies::read_triangle(line.text("reference"));
    const studies::Triangle ours = studies::read_triangle(line.text("ours"));
    const std::vector<report::PaperValue> paper = report::read_paper_values(line.text("paper"));
    const studies::Table1Tables tables =
        studies::table1_tables(line.provenance(), reference, ours, paper, line.text("paper"), settings);
    write(line.text("output"), tables.cells);
    write(line.text("summary"), tables.summary);
    if (line.has("latex")) report::write_output(line.text("latex"), tables.latex);
    return levels::exit_ok;
}

// The modes, as ninja lists its tools.
struct Mode {
    const char* name;
    int (*run)(const std::vector<std::string>& arguments);
};
constexpr Mode modes[] = {{"triangles", triangles}, {"floors", floors}, {"orders", orders}, {"level", level},
                          {"column", column},       {"cn-floor", cn_floor}, {"table1", table1}};

int body(const std::vector<std::string>& arguments) {
    if (arguments.empty()) throw UsageError("no mode given (run study_summary --help)");
    const std::string& mode = arguments[0];
    if (mode == "--help" || mode == "-h" || mode == "--version") {
        cli::Options options("study_summary", usage,
                             "Summaries of rre output triangles for the failure studies (studies/README.md).\n"
                             "study_summary MODE --help lists the options of a mode.");
        options.parse({mode});
        return levels::exit_ok;
    }
    const std::vector<std::string> rest(arguments.begin() + 1, arguments.end());
    for (const Mode& m : modes)
        if (mode == m.name) return m.run(rest);
    throw UsageError("unknown mode '" + mode + "' (run study_summary --help)");
}

}  // namespace

int main(int argc, char** argv) { return cli::run_program("study_summary", argc, argv, body); }
