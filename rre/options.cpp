// The command line of rre (cli::Options) and its normalised form for the provenance line.
#include <cstdlib>

#include "errors.hpp"
#include "escape.hpp"
#include "options.hpp"
#include "precision_names.hpp"
#include "real_text.hpp"
#include "rre_app.hpp"

namespace rre {

namespace {

using levels::UsageError;

const char* usage =
    "usage: rre [FILE|-] [--var COLUMN]... [--spacing COLUMN | --cells COLUMN --dim D] [--digits N]\n"
    "           [--orders known|apparent] [--p0 P] [--dp D]\n"
    "           [--exact VALUE... | --exact-column COLUMN...] [--max-m M] [--precision TYPE]\n"
    "           [--order-tolerance T] [--noise-factor S] [--ratio-tolerance R] [--format F] [-o FILE]\n"
    "       rre --best [FILE|-] [--var COLUMN]... [the same options]\n"
    "       rre --gci  [FILE|-] [--var COLUMN]... [--exact... | --exact-column...] [--precision TYPE]\n"
    "                  [--format text|csv|json|markdown|latex] [-o FILE]\n"
    "       rre --lsq  [FILE|-] [--var COLUMN]... [--p0 P] [--exact... | --exact-column...]\n"
    "                  [--precision TYPE] [--format F] [-o FILE]\n"
    "       rre --report FILE.html|FILE.md [FILE|-] [--var COLUMN]... [the options of the triangle]\n"
    "       --best, --gci and --lsq print one line per variable on a terminal; --table for the table";

const char* about =
    "Repeated Richardson extrapolation of the columns of a levels file (docs/levels-format.md):\n"
    "the triangle with p_U, psi_inf, U and a diagnosis of every cell; --best, the best estimate\n"
    "with an uncertainty the data back, or an abstention; --gci, the three-grid GCI of Celik et\n"
    "al. (2008) on every three successive levels; --lsq, the least-squares uncertainty of Eca and\n"
    "Hoekstra (2014), with --p0 P its formal order (three levels then suffice). The spacing h may\n"
    "vary from level to level: every difference is weighed by the step it spans. --best takes ok\n"
    "cells (F_s 1.25 or 3, Roache) and pre-asymptotic ones (p_m/2 <= p_U <= 2 p_m, a departure\n"
    "seen to shrink, next to an ok column: Xing and Stern's F_s), drops any that a finer level\n"
    "of its column contradicts, gives a constant sequence its value with U from the noise and\n"
    "two or three levels a two-level estimate (F_s = 3, labelled the weaker kind). Reads\n"
    "standard input when FILE is absent or '-'; writes standard output unless -o FILE. The input\n"
    "may be blank-, comma- or tab-separated (the header line decides), its rows in any order\n"
    "(sorted by h). Exit status: 0 success, 1 bad data (FILE:LINE: problem), 2 bad command line.";

// Syntax check of a numeric option at parse time; its value is read in the working type by run().
void check_number(const std::string& option, const std::string& text) {
    const levels::NumberSyntax syntax = levels::scan_number(text);
    if (syntax.names_non_finite) throw UsageError("--" + option + " " + text + ": nan or inf is not allowed");
    if (!syntax.valid) throw UsageError("--" + option + " " + text + ": not a number");
}

// Sign and range checks on a numeric option, in long double (enough to judge sign and order).
long double rough_value(const std::string& text) { return std::strtold(text.c_str(), nullptr); }

// --var a,b and --var a --var b alike; '\,' is a comma in a name, '\\' a backslash.
std::vector<std::string> split_list(const std::string& option, const std::vector<std::string>& given) {
    std::vector<std::string> out;
    for (const std::string& item : given) {
        std::string name;
        const auto finish = [&] {
            if (name.empty()) throw UsageError("--" + option + " '" + item + "': an empty column name");
            out.push_back(name);
            name.clear();
        };
        for (std::size_t i = 0; i < item.size(); ++i) {
            if (item[i] == '\\' && i + 1 < item.size() && (item[i + 1] == ',' || item[i + 1] == '\\'))
                name += item[++i];
            else if (item[i] == ',')
                finish();
            else
                name += item[i];
        }
        finish();
    }
    return out;
}

// A column name as split_list reads it back: ',' and '\' escaped.
std::string list_item(const std::string& name) {
    std::string out;
    for (const char c : name) {
        if (c == ',' || c == '\\') out += '\\';
        out += c;
    }
    return out;
}

const char* mode_option(Mode mode) {
    switch (mode) {
        case Mode::table: return "";
        case Mode::best: return "--best";
        case Mode::gci: return "--gci";
        case Mode::lsq: return "--lsq";
        case Mode::report: return "--report";
    }
    return "";
}

const char* format_name(OutputFormat format) {
    switch (format) {
        case OutputFormat::text: return "text";
        case OutputFormat::csv: return "csv";
        case OutputFormat::json: return "json";
        case OutputFormat::markdown: return "markdown";
        case OutputFormat::latex: return "latex";
    }
    return "text";
}

}  // namespace

Options parse_command_line(const std::vector<std::string>& arguments) {
    Options options;
    std::vector<std::string> vars, inputs;
    std::optional<std::string> orders, p0, dp, precision, format, output;
    std::optional<long> max_m, dim, digits;
    std::optional<std::string> spacing, report;
    bool best = false, gci = false, lsq = false, table = false, summary = false;
    cli::Options parser("rre", usage, about);
    std::vector<std::string> exact_columns;
    parser.texts("var", vars, "COLUMN", "column to extrapolate, repeatable or a comma-separated list ('\\,' for a comma "
                                        "in a name; default psi_mid, which the file must then have)")
        .text("spacing", spacing, "COLUMN", "the column of the grid spacing h (default h)")
        .text("cells", options.cells, "COLUMN", "take h = N^(-1/D) from the cell counts N of COLUMN (with --dim)")
        .integer("dim", dim, 1, 3, "D", "the dimension of the grids of --cells (1, 2 or 3)")
        .integer("digits", digits, 1, 1000, "N",
                 "at most N significant digits per number (default: the input's own digits at m = 0, the working "
                 "type's round-trip digits for computed values)")
        .text("report", report, "FILE",
              "write a report of the triangle, --best, --gci and --lsq with a convergence plot (gnuplot): FILE.html, "
              "or FILE.md for Markdown")
        .flag("table", table, "--best, --gci, --lsq: the full table, also on a terminal")
        .flag("summary", summary, "--best, --gci, --lsq: one line per variable, also into a file or pipe")
        .text("orders", orders, "MODE", "known: p_m = p0 + m dp (Eq. 33-34, default); apparent: p_U (Eq. 35-36)")
        .text("p0", p0, "P", "orders p_m = P + m D (default 2, 2); with apparent orders cells are judged against the p_U "
              "measured one level coarser instead; with --lsq, the formal order p_th")
        .text("dp", dp, "D", "see --p0")
        .texts("exact", options.exact_values, "VALUE", "exact solution, one per --var: adds error, abs_error, p_E (Eq. 25)")
        .texts("exact-column", exact_columns, "COLUMN",
               "exact solution per level from a column, one per --var (a list like --var)")
        .integer("max-m", max_m, 0, 100000, "M", "extrapolate up to m = M (default: as far as the levels allow)")
        .text("precision", precision, "TYPE",
              "float128, 50 or 100 (default: the narrowest of them that holds every input value exactly)")
        .text("order-tolerance", options.order_tolerance, "T",
              "non-asymptotic when |p_U - p_m| > T (default 0.1); with the exact solution also when |p_E - p_m| > T "
              "plus what noise can do to p_E")
        .text("noise-factor", options.noise_factor, "S",
              "safety factor on the worst-case bound of the representation noise that the digits imply (default 10)")
        .text("ratio-tolerance", options.ratio_tolerance, "R",
              "relative tolerance within which the refinement ratio counts as constant (default 1e-6)")
        .flag("best", best, "best estimate and its uncertainty per variable without the exact solution, or abstain")
        .flag("gci", gci, "the three-grid GCI (Celik et al. 2008) of every three successive levels")
        .flag("lsq", lsq, "the least-squares uncertainty of Eca and Hoekstra (2014), four levels or more; with --p0 P "
                         "(the formal order) three or more")
        .text("format", format, "F", "text (default), csv, json; --gci also markdown, latex")
        .text("output,o", output, "FILE", "write FILE atomically instead of standard output")
        .positional("FILE", inputs, 1);
    if (parser.parse(arguments) == cli::Options::Outcome::done) {
        options.help = true;
        return options;
    }
    if (int(best) + int(gci) + int(lsq) > 1) throw UsageError("--best, --gci and --lsq exclude each other: choose one");
    if (table && summary) throw UsageError("--table and --summary exclude each other: choose one");
    if (report) {
        if (best || gci || lsq) throw UsageError("--report holds --best, --gci and --lsq already: give none of them");
        if (output) throw UsageError("--report FILE names the output already: drop -o");
        if (format) throw UsageError("--report FILE takes its format from the name (.html or .md): drop --format");
        const auto ends_with = [&](const std::string& tail) {
            return report->size() > tail.size() && report->compare(report->size() - tail.size(), tail.size(), tail) == 0;
        };
        if (ends_with(".md"))
            options.report_markdown = true;
        else if (!ends_with(".html") && !ends_with(".htm"))
            throw UsageError("--report " + *report + ": name an .html or .md file");
        options.mode = Mode::report;
        options.output = *report;
    }
    if (table) options.layout = Layout::table;
    if (summary) options.layout = Layout::summary;
    if (best) options.mode = Mode::best;
    if (gci) options.mode = Mode::gci;
    if (lsq) options.mode = Mode::lsq;
    if (options.mode == Mode::gci || options.mode == Mode::lsq) {
        const char* mode = mode_option(options.mode);
        for (const char* unused : {"orders", "p0", "dp", "max-m", "order-tolerance", "noise-factor", "ratio-tolerance"})
            if (parser.given(unused) && !(options.mode == Mode::lsq && std::string(unused) == "p0"))
                throw UsageError(std::string(mode) + " does not use --" + unused +
                                 (options.mode == Mode::gci
                                      ? " (the procedure estimates its own order from each three levels)"
                                      : " (the procedure fits its own orders; --p0 gives it the formal order)"));
    }

    if (!inputs.empty()) options.input = inputs.front();
    if (output) {
        if (output->empty()) throw UsageError("-o needs a file name ('-' for standard output)");
        options.output = *output;
    }
    if (parser.given("var")) {
        options.vars = split_list("var", vars);
        options.vars_given = true;
    }
    if (parser.given("exact-column")) options.exact_columns = split_list("exact-column", exact_columns);
    if (spacing) {
        if (spacing->empty()) throw UsageError("--spacing needs a column name");
        if (options.cells) throw UsageError("--spacing and --cells exclude each other: give h one way");
        options.spacing = *spacing;
    }
    if (options.cells && options.cells->empty()) throw UsageError("--cells needs a column name");
    if (options.cells && !dim) throw UsageError("--cells needs --dim D, the dimension of the grids (h = N^(-1/D))");
    if (dim && !options.cells) throw UsageError("--dim applies to --cells only");
    if (dim) options.dim = static_cast<int>(*dim);
    if (digits) options.digits = static_cast<int>(*digits);
    if ((table || summary) && (options.mode == Mode::table || options.mode == Mode::report))
        throw UsageError(std::string("--") + (table ? "table" : "summary") + " applies to --best, --gci and --lsq");
    if (orders) {
        const std::optional<Orders> parsed = parse_orders(*orders);
        if (!parsed) throw UsageError("--orders " + *orders + ": expected known or apparent");
        options.orders = *parsed;
    }
    if (p0) {
        options.p0 = *p0;
        options.p0_given = true;
    }
    if (dp) options.dp = *dp;
    check_number("p0", options.p0);
    check_number("dp", options.dp);
    if (!(rough_value(options.p0) > 0)) throw UsageError("--p0 " + options.p0 + ": the first order must be positive");
    if (rough_value(options.dp) < 0) throw UsageError("--dp " + options.dp + ": the order increment must not be negative");

    if (!options.exact_values.empty() && !options.exact_columns.empty())
        throw UsageError("--exact and --exact-column exclude each other: give the exact solutions one way");
    for (const auto& value : options.exact_values) check_number("exact", value);
    const std::size_t exacts = options.exact_values.size() + options.exact_columns.size();
    if (exacts != 0 && exacts != options.vars.size())
        throw UsageError("with " + std::to_string(options.vars.size()) + " --var, give as many exact solutions (one per "
                         "--var, in the same order) or none; got " + std::to_string(exacts));

    if (max_m) options.max_m = static_cast<int>(*max_m);
    if (precision && !working_precision(*precision))
        throw UsageError("--precision " + *precision + ": expected " + working_precision_choices());
    options.precision = precision;  // whether it holds the input is checked with the table (run.cpp)
    auto positive = [&](const char* option, const std::optional<std::string>& target, bool allow_zero) {
        if (!target) return;
        check_number(option, *target);
        const long double value = rough_value(*target);
        if (allow_zero ? value < 0 : !(value > 0))
            throw UsageError(std::string("--") + option + " " + *target + ": must be " +
                             (allow_zero ? "non-negative" : "positive"));
    };
    positive("order-tolerance", options.order_tolerance, false);
    positive("noise-factor", options.noise_factor, true);
    positive("ratio-tolerance", options.ratio_tolerance, false);
    if (options.ratio_tolerance && !(rough_value(*options.ratio_tolerance) < 1))
        throw UsageError("--ratio-tolerance " + *options.ratio_tolerance + ": must be below 1");

    if (format) {
        if (*format == "text")
            options.format = OutputFormat::text;
        else if (*format == "csv")
            options.format = OutputFormat::csv;
        else if (*format == "json")
            options.format = OutputFormat::json;
        else if (*format == "markdown" || *format == "latex") {
            if (options.mode != Mode::gci)
                throw UsageError("--format " + *format + " applies to --gci reports only (others: text, csv, json)");
            options.format = *format == "markdown" ? OutputFormat::markdown : OutputFormat::latex;
        } else {
            throw UsageError("--format " + *format + ": expected text, csv or json" +
                             (options.mode == Mode::gci ? std::string(", markdown or latex") : std::string()));
        }
    }
    return options;
}

std::string command_text(const Options& options) {
    using levels::shell_word;
    std::string text = "rre";
    if (options.mode != Mode::table) text += std::string(" ") + mode_option(options.mode);
    if (options.mode == Mode::report) text += " " + shell_word(options.output);
    for (const auto& var : options.vars) text += " --var " + shell_word(list_item(var));
    if (options.spacing != "h") text += " --spacing " + shell_word(options.spacing);
    if (options.cells) text += " --cells " + shell_word(*options.cells);
    if (options.dim) text += " --dim " + std::to_string(*options.dim);
    if (options.mode == Mode::table || options.mode == Mode::best || options.mode == Mode::report) {
        text += std::string(" --orders ") + orders_name(options.orders);
        text += " --p0 " + shell_word(options.p0) + " --dp " + shell_word(options.dp);
    }
    if (options.mode == Mode::lsq && options.p0_given) text += " --p0 " + shell_word(options.p0);
    for (const auto& value : options.exact_values) text += " --exact " + shell_word(value);
    for (const auto& column : options.exact_columns) text += " --exact-column " + shell_word(list_item(column));
    if (options.max_m) text += " --max-m " + std::to_string(*options.max_m);
    if (options.precision) text += " --precision " + shell_word(*options.precision);
    if (options.order_tolerance) text += " --order-tolerance " + shell_word(*options.order_tolerance);
    if (options.noise_factor) text += " --noise-factor " + shell_word(*options.noise_factor);
    if (options.ratio_tolerance) text += " --ratio-tolerance " + shell_word(*options.ratio_tolerance);
    if (options.digits) text += " --digits " + std::to_string(*options.digits);
    if (options.format != OutputFormat::text) text += std::string(" --format ") + format_name(options.format);
    // A file name starting with '-' would read as an option: "--" before it.
    text += std::string(" ") + (!options.input.empty() && options.input[0] == '-' && options.input != "-" ? "-- " : "") +
            shell_word(options.input);
    return text;
}

}  // namespace rre
