#include "rre_app.hpp"

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <sstream>

#include <boost/program_options.hpp>

#include "best.hpp"
#include "gci.hpp"
#include "latex_text.hpp"

namespace rre {

namespace po = boost::program_options;

namespace {

using levels::UsageError;

// Syntax check of a numeric option now; its value is read in the working type later.
void check_number(const std::string& option, const std::string& text) {
    const levels::NumberSyntax syntax = levels::scan_number(text);
    if (syntax.names_non_finite) throw UsageError("--" + option + " " + text + ": nan or inf is not allowed");
    if (!syntax.valid) throw UsageError("--" + option + " " + text + ": not a number");
}

// Sign and range checks on a numeric option, in long double (enough to judge sign and order).
long double rough_value(const std::string& text) { return std::strtold(text.c_str(), nullptr); }

int parse_max_m(const std::string& text) {
    if (text.empty() || text.size() > 6 || !std::all_of(text.begin(), text.end(), ::isdigit))
        throw UsageError("--max-m " + text + ": expected a non-negative integer");
    return std::stoi(text);
}

}  // namespace

std::string usage_text() {
    return "usage: rre [FILE|-] [--var COLUMN] [--orders known|apparent] [--p0 P] [--dp D]\n"
           "           [--exact VALUE | --exact-column COLUMN] [--max-m M] [--precision TYPE]\n"
           "           [--order-tolerance T] [--noise-factor S] [--ratio-tolerance R] [-o FILE]\n"
           "       rre --best [FILE|-] [--var COLUMN]... [--exact VALUE... | --exact-column COLUMN...] [...]\n"
           "       rre --gci [FILE|-] [--var COLUMN] [--exact VALUE | --exact-column COLUMN]\n"
           "           [--format text|markdown|latex] [--precision TYPE] [-o FILE]\n"
           "\n"
           "Repeated Richardson extrapolation of one column of a levels file (docs/levels-format.md).\n"
           "Reads standard input when FILE is absent or '-'; writes standard output unless -o FILE.\n"
           "\n"
           "  --var COLUMN          variable to extrapolate (default psi_mid); --best takes several\n"
           "  --orders MODE         known: p_m = p0 + m dp (Eq. 33-34, default); apparent: p_U (Eq. 35-36)\n"
           "  --p0 P, --dp D        orders p_m = P + m D (default 2, 2); with apparent orders they are\n"
           "                        the orders p_U is checked against\n"
           "  --exact VALUE         exact solution: adds error, abs_error, p_E (Eq. 25)\n"
           "  --exact-column COLUMN exact solution per level from a column\n"
           "  --max-m M             extrapolate up to m = M; the file must have the levels for it\n"
           "                        (default: as far as the levels allow, at least m = 1)\n"
           "  --precision TYPE      double, long-double, float128, 50, 100 (default: float128, or 50/100\n"
           "                        digits when the input has more digits than binary128 holds)\n"
           "  --order-tolerance T   non-asymptotic when |p_U - p_m| > T (default 0.1); with the exact\n"
           "                        solution also when |p_E - p_m| > T plus what noise can do to p_E\n"
           "  --noise-factor S      safety factor of the round-off model (default 10)\n"
           "  --ratio-tolerance R   relative tolerance for a constant refinement ratio (default 1e-6)\n"
           "  --best                best estimate and its uncertainty per variable, without the exact\n"
           "                        solution: one row per --var\n"
           "  --gci                 three-grid GCI report (Celik et al. 2008) of the three finest levels;\n"
           "                        the refinement ratios may differ\n"
           "  --format F            --gci report as text (a levels file), markdown or latex\n"
           "  -o, --output FILE     write FILE atomically instead of standard output\n"
           "  --help                this text\n"
           "\n"
           "Exit status: 0 success, 1 bad data (message FILE:LINE: problem), 2 bad command line.\n";
}

Options parse_command_line(const std::vector<std::string>& arguments) {
    po::options_description named("Options");
    named.add_options()
        ("help", "")
        ("var", po::value<std::vector<std::string>>(), "")
        ("orders", po::value<std::string>(), "")
        ("p0", po::value<std::string>(), "")
        ("dp", po::value<std::string>(), "")
        ("exact", po::value<std::vector<std::string>>(), "")
        ("exact-column", po::value<std::vector<std::string>>(), "")
        ("max-m", po::value<std::string>(), "")
        ("precision", po::value<std::string>(), "")
        ("order-tolerance", po::value<std::string>(), "")
        ("noise-factor", po::value<std::string>(), "")
        ("ratio-tolerance", po::value<std::string>(), "")
        ("best", "")
        ("gci", "")
        ("format", po::value<std::string>(), "")
        ("output,o", po::value<std::string>(), "");
    po::options_description all;
    all.add(named).add_options()("input", po::value<std::string>(), "");
    po::positional_options_description positional;
    positional.add("input", 1);

    po::variables_map map;
    try {
        po::store(po::command_line_parser(arguments).options(all).positional(positional).run(), map);
        po::notify(map);
    } catch (const po::error& error) {
        throw UsageError(std::string(error.what()) + " (see rre --help)");
    }

    Options options;
    if (map.count("help")) {
        options.help = true;
        return options;
    }
    if (map.count("best") && map.count("gci")) throw UsageError("--best and --gci exclude each other");
    if (map.count("best")) options.mode = Mode::best;
    if (map.count("gci")) options.mode = Mode::gci;
    if (options.mode == Mode::gci) {
        for (const char* unused : {"orders", "p0", "dp", "max-m", "order-tolerance", "noise-factor", "ratio-tolerance"})
            if (map.count(unused))
                throw UsageError(std::string("--gci does not use --") + unused +
                                 " (the procedure estimates its own order from the three finest levels)");
    }

    if (map.count("input")) options.input = map["input"].as<std::string>();
    if (map.count("output")) {
        options.output = map["output"].as<std::string>();
        if (options.output.empty()) throw UsageError("-o needs a file name ('-' for standard output)");
    }
    if (map.count("var")) {
        options.vars = map["var"].as<std::vector<std::string>>();
        options.vars_given = true;
    }
    if (options.mode != Mode::best && options.vars.size() > 1)
        throw UsageError("--var given " + std::to_string(options.vars.size()) +
                         " times: the triangle and --gci take one variable (--best takes several)");
    if (map.count("orders")) {
        const std::string orders = map["orders"].as<std::string>();
        if (orders == "known")
            options.orders = Orders::known;
        else if (orders == "apparent")
            options.orders = Orders::apparent;
        else
            throw UsageError("--orders " + orders + ": expected known or apparent");
    }
    if (map.count("p0")) options.p0 = map["p0"].as<std::string>();
    if (map.count("dp")) options.dp = map["dp"].as<std::string>();
    check_number("p0", options.p0);
    check_number("dp", options.dp);
    if (!(rough_value(options.p0) > 0)) throw UsageError("--p0 " + options.p0 + ": the first order must be positive");
    if (rough_value(options.dp) < 0) throw UsageError("--dp " + options.dp + ": the order increment must not be negative");

    if (map.count("exact")) options.exact_values = map["exact"].as<std::vector<std::string>>();
    if (map.count("exact-column")) options.exact_columns = map["exact-column"].as<std::vector<std::string>>();
    if (!options.exact_values.empty() && !options.exact_columns.empty())
        throw UsageError("--exact and --exact-column exclude each other: give one exact solution");
    for (const auto& value : options.exact_values) check_number("exact", value);
    const std::size_t exacts = options.exact_values.size() + options.exact_columns.size();
    if (options.mode == Mode::best) {
        if (exacts != 0 && exacts != options.vars.size())
            throw UsageError("--best with " + std::to_string(options.vars.size()) + " --var needs as many exact " +
                             "solutions, one per --var in the same order, or none; got " + std::to_string(exacts));
    } else if (exacts > 1) {
        throw UsageError(std::string(options.exact_values.empty() ? "--exact-column" : "--exact") + " given " +
                         std::to_string(exacts) + " times: give one exact solution");
    }

    if (map.count("max-m")) options.max_m = parse_max_m(map["max-m"].as<std::string>());
    if (map.count("precision")) {
        const std::string name = map["precision"].as<std::string>();
        options.precision = levels::parse_precision(name);
        if (!options.precision)
            throw UsageError("--precision " + name + ": expected one of " + levels::precision_choices());
    }
    auto positive = [&](const char* option, std::optional<std::string>& target, bool allow_zero) {
        if (!map.count(option)) return;
        target = map[option].as<std::string>();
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

    if (map.count("format")) {
        if (options.mode != Mode::gci) throw UsageError("--format applies to --gci reports only");
        const std::string format = map["format"].as<std::string>();
        if (format == "text")
            options.format = ReportFormat::text;
        else if (format == "markdown")
            options.format = ReportFormat::markdown;
        else if (format == "latex")
            options.format = ReportFormat::latex;
        else
            throw UsageError("--format " + format + ": expected text, markdown or latex");
    }
    return options;
}

std::string command_text(const Options& options) {
    std::string text = "rre";
    if (options.mode == Mode::best) text += " --best";
    if (options.mode == Mode::gci) text += " --gci";
    for (const auto& var : options.vars) text += " --var " + var;
    if (options.mode != Mode::gci) {
        text += std::string(" --orders ") + (options.orders == Orders::known ? "known" : "apparent");
        text += " --p0 " + options.p0 + " --dp " + options.dp;
    }
    for (const auto& value : options.exact_values) text += " --exact " + value;
    for (const auto& column : options.exact_columns) text += " --exact-column " + column;
    if (options.max_m) text += " --max-m " + std::to_string(*options.max_m);
    if (options.precision) text += std::string(" --precision ") + levels::precision_name(*options.precision);
    if (options.order_tolerance) text += " --order-tolerance " + *options.order_tolerance;
    if (options.noise_factor) text += " --noise-factor " + *options.noise_factor;
    if (options.ratio_tolerance) text += " --ratio-tolerance " + *options.ratio_tolerance;
    if (options.mode == Mode::gci && options.format != ReportFormat::text)
        text += std::string(" --format ") + (options.format == ReportFormat::markdown ? "markdown" : "latex");
    text += " " + options.input;
    return text;
}

namespace {

template <class Real>
int digits_of() {
    return levels::round_trip_digits<Real>();
}

int digits_of(levels::Precision precision) {
    return levels::with_precision(precision, [](auto zero) { return digits_of<decltype(zero)>(); });
}

// Columns whose numbers enter the computation.
std::vector<std::string> columns_read(const Options& options) {
    std::vector<std::string> columns{"h"};
    for (const auto& var : options.vars) columns.push_back(var);
    for (const auto& column : options.exact_columns) columns.push_back(column);
    return columns;
}

}  // namespace

levels::Precision choose_precision(const Options& options, const levels::LevelsTable& table) {
    int digits = 0;
    std::string widest = "";
    for (const auto& column : columns_read(options)) {
        const int d = table.max_significant_digits(column);  // InputError for an unknown column
        if (d > digits) {
            digits = d;
            widest = "column '" + column + "'";
        }
    }
    for (const auto& value : options.exact_values) {
        const int d = levels::scan_number(value).significant_digits;
        if (d > digits) {
            digits = d;
            widest = "--exact";
        }
    }
    if (options.precision) {
        const int holds = digits_of(*options.precision);
        if (holds < digits)
            throw UsageError(std::string("--precision ") + levels::precision_name(*options.precision) + " holds " +
                             std::to_string(holds) + " significant digits but " + widest + " has " +
                             std::to_string(digits) + " (choose a wider type or omit --precision)");
        return *options.precision;
    }
    if (digits <= digits_of<levels::float128>()) return levels::Precision::float128;
    if (digits <= digits_of<levels::real50>()) return levels::Precision::digits50;
    return levels::Precision::digits100;  // the widest type: more digits than it holds are rounded
}

namespace {

template <class Real>
Real option_value(const std::string& option, const std::string& text) {
    Real value;
    const levels::NumberProblem problem = levels::parse_real(text, value);
    if (problem != levels::NumberProblem::none)
        throw UsageError("--" + option + " " + text + ": " + levels::describe(problem));
    return value;
}

std::string trimmed(const std::string& text) {
    const std::size_t first = text.find_first_not_of(" \t");
    if (first == std::string::npos) return "";
    const std::size_t last = text.find_last_not_of(" \t");
    return text.substr(first, last - first + 1);
}

template <class Real>
std::string cell_text(const std::optional<Real>& value) {
    if (!value) return "NA";
    return levels::format_real(*value == 0 ? Real(0) : *value);  // no "-0": a zero has no sign here
}

// Everything the three modes share: the numbers of the table in Real, checked.
template <class Real>
struct Prepared {
    std::vector<Real> h;
    std::vector<std::vector<Real>> vars;    // one per --var
    std::vector<int> var_digits;
    std::vector<std::vector<Real>> exacts;  // none, or one per --var (one value per level)
    std::vector<std::string> np;            // Np tokens, or 1-based level numbers
    Real q = 0;                             // 0 with --gci (the ratios may differ)
    Settings<Real> settings;
};

template <class Real>
Prepared<Real> prepare(const Options& options, const levels::LevelsTable& table) {
    Prepared<Real> prepared;
    Settings<Real>& settings = prepared.settings;
    settings.orders = options.orders;
    settings.p0 = option_value<Real>("p0", options.p0);
    settings.dp = option_value<Real>("dp", options.dp);
    if (!(settings.p0 > 0)) throw UsageError("--p0 " + options.p0 + ": the first order must be positive");
    if (settings.dp < 0) throw UsageError("--dp " + options.dp + ": the order increment must not be negative");
    settings.order_tolerance =
        option_value<Real>("order-tolerance", options.order_tolerance.value_or(default_order_tolerance));
    settings.noise_factor = option_value<Real>("noise-factor", options.noise_factor.value_or(default_noise_factor));
    const Real ratio_tolerance =
        option_value<Real>("ratio-tolerance", options.ratio_tolerance.value_or(default_ratio_tolerance));
    settings.max_m = options.max_m ? *options.max_m : -1;

    prepared.h = table.column<Real>("h");
    for (const auto& var : options.vars) {
        prepared.vars.push_back(table.column<Real>(var));
        prepared.var_digits.push_back(std::max(1, table.max_significant_digits(var)));
    }
    for (const auto& column : options.exact_columns) prepared.exacts.push_back(table.column<Real>(column));
    for (const auto& value : options.exact_values)
        prepared.exacts.emplace_back(table.rows.size(), option_value<Real>("exact", value));
    if (table.has_column("Np")) {
        (void)table.column<Real>("Np");  // copied verbatim, but only if it is a number
        const std::size_t index = table.column_index("Np");
        for (const auto& row : table.rows) prepared.np.push_back(row[index]);
    } else {
        for (std::size_t g = 0; g < table.rows.size(); ++g) prepared.np.push_back(std::to_string(g + 1));
    }

    const int levels_count = static_cast<int>(table.rows.size());
    if (options.mode == Mode::gci) {
        check_h_column(prepared.h, table.source, table.row_lines);
        if (levels_count < 3)
            throw levels::InputError(table.source, 0,
                                     "--gci needs three levels, the file has " + std::to_string(levels_count) +
                                         " (add levels)");
        return prepared;
    }
    prepared.q = refinement_ratio(prepared.h, ratio_tolerance, table.source, table.row_lines);
    const char* mode_name = options.orders == Orders::known ? "known" : "apparent";
    if (options.max_m) {
        const int needed = levels_needed(*options.max_m, options.orders);
        if (levels_count < needed)
            throw levels::InputError(table.source, 0,
                                     "--max-m " + std::to_string(*options.max_m) + " with " + mode_name +
                                         " orders needs " + std::to_string(needed) + " levels, the file has " +
                                         std::to_string(levels_count) + " (add finer levels or lower --max-m)");
    } else if (levels_count < levels_needed(1, options.orders)) {
        throw levels::InputError(table.source, 0,
                                 std::string("one extrapolation with ") + mode_name + " orders needs " +
                                     std::to_string(levels_needed(1, options.orders)) + " levels, the file has " +
                                     std::to_string(levels_count) + " (add levels, or pass --max-m 0 to tabulate only)");
    }
    return prepared;
}

template <class Type, class Real>
bool narrowest_holding(int digits, Real& epsilon) {
    if (digits > levels::round_trip_digits<Type>()) return false;
    epsilon = Real(std::numeric_limits<Type>::epsilon());
    return true;
}

// Relative noise of one input value when its column has `digits` significant digits: the larger
// of the decimal rounding of d digits, 5 10^-d, and the epsilon of the narrowest type that could
// have written them at full width (double up to 17 digits, x87 long double 21, binary128 36, 50
// digits 53, 100 digits 103): a file of 17-digit numbers is taken to come from a double solver
// (2.2e-16), one of 36 from binary128 (1.9e-34). Never below the working type's epsilon.
template <class Real>
Real input_epsilon(int digits) {
    using std::max;
    using std::pow;
    Real type_epsilon = 0;
    (void)(narrowest_holding<double>(digits, type_epsilon) || narrowest_holding<long double>(digits, type_epsilon) ||
           narrowest_holding<levels::float128>(digits, type_epsilon) ||
           narrowest_holding<levels::real50>(digits, type_epsilon) ||
           narrowest_holding<levels::real100>(digits, type_epsilon));
    const Real decimal = 5 * Real(pow(Real(10), -digits));
    return max(max(decimal, type_epsilon), std::numeric_limits<Real>::epsilon());
}

template <class Real>
std::string provenance(const Options& options, levels::Precision precision) {
    return command_text(options) + "; type " + levels::precision_name(precision) + "; digits " +
           std::to_string(levels::round_trip_digits<Real>());
}

std::string input_line(const levels::LevelsTable& table) {
    return "input: " + (table.comments.empty() ? std::string("(no comment line)") : trimmed(table.comments.front()));
}

template <class Real>
std::string settings_line(const Options& options, const Prepared<Real>& prepared, const std::string& epsilons) {
    return "q = " + (prepared.q > 0 ? levels::format_real(prepared.q) : std::string("NA")) + "; p_m = " + options.p0 +
           " + " + options.dp + " m; input epsilon = " + epsilons +
           "; noise factor = " + options.noise_factor.value_or(default_noise_factor) +
           "; order tolerance = " + options.order_tolerance.value_or(default_order_tolerance);
}

template <class Real>
Triangle<Real> triangle_of(const Prepared<Real>& prepared, std::size_t var, Settings<Real>& settings) {
    settings = prepared.settings;
    settings.input_epsilon = input_epsilon<Real>(prepared.var_digits[var]);
    return extrapolate(prepared.vars[var], prepared.q, settings,
                       prepared.exacts.empty() ? std::vector<Real>{} : prepared.exacts[var]);
}

template <class Real>
std::string run_table(const Options& options, const levels::LevelsTable& table, levels::Precision precision) {
    const Prepared<Real> prepared = prepare<Real>(options, table);
    Settings<Real> settings;
    const Triangle<Real> triangle = triangle_of(prepared, 0, settings);
    const bool with_error = !prepared.exacts.empty();

    std::vector<std::string> columns{"Np", "h", "m", "value", "p_U", "psi_inf", "U"};
    if (with_error) columns.insert(columns.end(), {"error", "abs_error", "p_E"});
    columns.push_back("diagnosis");
    levels::LevelsWriter writer(provenance<Real>(options, precision), columns);
    writer.comment(input_line(table));
    writer.comment(settings_line(options, prepared, levels::format_real(settings.input_epsilon)));
    for (std::size_t g = 0; g < triangle.cells.size(); ++g) {
        for (std::size_t m = 0; m < triangle.cells[g].size(); ++m) {
            const Cell<Real>& cell = triangle.cells[g][m];
            std::vector<std::string> row{prepared.np[g], levels::format_real(prepared.h[g]), std::to_string(m),
                                         cell_text(cell.value), cell_text(cell.p_U), cell_text(cell.psi_inf),
                                         cell_text(cell.U)};
            if (with_error) row.insert(row.end(), {cell_text(cell.error), cell_text(cell.abs_error), cell_text(cell.p_E)});
            row.push_back(diagnosis_name(cell.diagnosis));
            writer.row(row);
        }
    }
    return writer.text();
}

template <class Real>
std::string run_best(const Options& options, const levels::LevelsTable& table, levels::Precision precision) {
    const Prepared<Real> prepared = prepare<Real>(options, table);
    const bool with_error = !prepared.exacts.empty();
    std::vector<std::string> columns{"var", "Np", "h", "m", "value", "uncertainty", "F_s", "p_U", "diagnosis"};
    if (with_error) columns.insert(columns.end(), {"error", "abs_error"});
    std::vector<std::vector<std::string>> rows;
    std::string epsilons;
    for (std::size_t v = 0; v < prepared.vars.size(); ++v) {
        Settings<Real> settings;
        const Triangle<Real> triangle = triangle_of(prepared, v, settings);
        const BestEstimate<Real> best = best_estimate(triangle, settings);
        epsilons += (v ? ", " : "") + levels::format_real(settings.input_epsilon);
        std::vector<std::string> row{options.vars[v], prepared.np[best.g], levels::format_real(prepared.h[best.g]),
                                     std::to_string(best.m), cell_text(best.value), cell_text(best.uncertainty),
                                     cell_text(best.safety_factor), cell_text(best.p_U), diagnosis_name(best.diagnosis)};
        if (with_error) {
            std::optional<Real> error;
            if (best.value) error = finite_or_na(Real(prepared.exacts[v][best.g] - *best.value));
            std::optional<Real> abs_error;
            using std::abs;
            if (error) abs_error = abs(*error);
            row.insert(row.end(), {cell_text(error), cell_text(abs_error)});
        }
        rows.push_back(row);
    }
    levels::LevelsWriter writer(provenance<Real>(options, precision), columns);
    writer.comment(input_line(table));
    writer.comment(settings_line(options, prepared, epsilons));
    writer.comment("uncertainty = max(F_s |V[g][m] - V[g-1][m]| / (q^p_m - 1), |U|) + noise; F_s = 1.25 if p_U "
                   "agrees with p_m (diagnosis ok), else 3");
    for (const auto& row : rows) writer.row(row);
    return writer.text();
}

// --gci output: a list of (quantity, value) pairs in three dresses.
struct ReportLine {
    std::string quantity, value, meaning;
};

std::string escape_markdown_cell(const std::string& text) {
    std::string out;
    for (char c : text) {
        if (c == '|') out += '\\';
        out += c;
    }
    return out;
}

// A number in LaTeX: 1.5e-01 as $1.5\times10^{-1}$ would change its digits; keep the digits,
// in math mode, and leave NA and words as text.
std::string latex_value(const std::string& value) {
    const levels::NumberSyntax syntax = levels::scan_number(value);
    if (!syntax.valid) return "\\texttt{" + levels::latex_escape(value) + "}";
    return "$" + value + "$";
}

template <class Real>
std::string run_gci(const Options& options, const levels::LevelsTable& table, levels::Precision precision) {
    const Prepared<Real> prepared = prepare<Real>(options, table);
    const std::size_t G = prepared.h.size();
    const std::size_t i1 = G - 1, i2 = G - 2, i3 = G - 3;  // grid 1 is the finest
    const std::vector<Real>& phi = prepared.vars[0];
    const GciReport<Real> r = celik_gci(prepared.h[i1], prepared.h[i2], prepared.h[i3], phi[i1], phi[i2], phi[i3]);
    auto num = [](const Real& x) { return cell_text(std::optional<Real>(x)); };
    std::vector<ReportLine> lines = {
        {"variable", options.vars[0], "column of the levels file"},
        {"N1", prepared.np[i1], "Np of grid 1 (finest)"},
        {"N2", prepared.np[i2], "Np of grid 2"},
        {"N3", prepared.np[i3], "Np of grid 3 (coarsest of the three)"},
        {"h1", num(r.h1), "grid size"},
        {"h2", num(r.h2), "grid size"},
        {"h3", num(r.h3), "grid size"},
        {"r21", num(r.r21), "h2/h1"},
        {"r32", num(r.r32), "h3/h2"},
        {"phi1", num(r.phi1), "solution on grid 1"},
        {"phi2", num(r.phi2), "solution on grid 2"},
        {"phi3", num(r.phi3), "solution on grid 3"},
        {"eps21", num(r.eps21), "phi2 - phi1"},
        {"eps32", num(r.eps32), "phi3 - phi2"},
        {"R", cell_text(r.ratio_R), "eps21/eps32"},
        {"convergence", r.convergence, "monotone (0 < R < 1), oscillatory (R < 0), divergent, zero-difference"},
        {"p", cell_text(r.p), "apparent order, step 3"},
        {"iterations", std::to_string(r.iterations), "fixed-point iterations for p"},
        {"phi_ext21", cell_text(r.phi_ext21), "extrapolated value from grids 1, 2 (step 4)"},
        {"phi_ext32", cell_text(r.phi_ext32), "extrapolated value from grids 2, 3"},
        {"e_a21", cell_text(r.e_a21), "approximate relative error |eps21/phi1|"},
        {"e_ext21", cell_text(r.e_ext21), "extrapolated relative error"},
        {"GCI_fine21", cell_text(r.gci_fine21), "1.25 e_a21/(r21^p - 1), relative"},
        {"GCI_fine32", cell_text(r.gci_fine32), "1.25 e_a32/(r32^p - 1), relative"},
        {"GCI_fine21_abs", cell_text(r.gci_fine21_absolute), "1.25 |eps21|/(r21^p - 1)"},
        {"asymptotic_ratio", cell_text(r.asymptotic_ratio), "GCI_fine32/(r21^p GCI_fine21), near 1 if asymptotic"},
        {"u_num", cell_text(r.u_num), "GCI_fine21_abs/1.15 (V&V 20 reading of the GCI as U95)"},
    };
    if (!prepared.exacts.empty()) {
        const Real exact = prepared.exacts[0][i1];
        lines.push_back({"E1", num(Real(exact - r.phi1)), "exact - phi1"});
        std::optional<Real> e_ext;
        if (r.phi_ext21) e_ext = finite_or_na(Real(exact - *r.phi_ext21));
        lines.push_back({"E_ext21", cell_text(e_ext), "exact - phi_ext21"});
    }
    if (!r.note.empty()) lines.push_back({"note", "NA", r.note});

    const std::string title = "GCI by the three-grid procedure of Celik et al. (2008), J. Fluids Eng. 130, 078001";
    std::string out;
    switch (options.format) {
        case ReportFormat::text: {
            levels::LevelsWriter writer(provenance<Real>(options, precision), {"quantity", "value"});
            writer.comment(input_line(table));
            writer.comment(title);
            for (const auto& line : lines)
                if (line.quantity == "note") writer.comment("note: " + line.meaning);
            for (const auto& line : lines)
                if (line.quantity != "note") writer.row({line.quantity, line.value});
            return writer.text();
        }
        case ReportFormat::markdown: {
            out = "<!-- " + provenance<Real>(options, precision) + " -->\n<!-- " + input_line(table) + " -->\n\n";
            out += "**" + title + "**\n\n| quantity | value | meaning |\n|---|---|---|\n";
            for (const auto& line : lines)
                out += "| `" + line.quantity + "` | " + (line.quantity == "variable" ? "`" + line.value + "`" : line.value) +
                       " | " + escape_markdown_cell(line.meaning) + " |\n";
            return out;
        }
        case ReportFormat::latex: {
            out = "% " + provenance<Real>(options, precision) + "\n% " + input_line(table) + "\n";
            out += "\\begin{tabular}{lll}\n\\hline\n\\multicolumn{3}{l}{" + levels::latex_escape(title) +
                   "}\\\\\n\\hline\nquantity & value & meaning\\\\\n\\hline\n";
            for (const auto& line : lines)
                out += "\\texttt{" + levels::latex_escape(line.quantity) + "} & " + latex_value(line.value) + " & " +
                       levels::latex_escape(line.meaning) + "\\\\\n";
            out += "\\hline\n\\end{tabular}\n";
            return out;
        }
    }
    return out;
}

}  // namespace

std::string run(const Options& options, const levels::LevelsTable& table) {
    const levels::Precision precision = choose_precision(options, table);
    return levels::with_precision(precision, [&](auto zero) -> std::string {
        using Real = decltype(zero);
        switch (options.mode) {
            case Mode::table: return run_table<Real>(options, table, precision);
            case Mode::best: return run_best<Real>(options, table, precision);
            case Mode::gci: return run_gci<Real>(options, table, precision);
        }
        return run_table<Real>(options, table, precision);
    });
}

}  // namespace rre
