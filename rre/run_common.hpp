// The rre program's internals, shared by its writers (write_*.hpp) and instantiated once per
// working type (run_*.cpp): reading the columns into the working type and checking them, the
// comment lines every output starts with, and cell text. Not part of the library's interface.
#pragma once

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <iomanip>
#include <sstream>
#include <optional>
#include <string>
#include <vector>

#include "decimal.hpp"
#include "errors.hpp"
#include "format/table_text.hpp"
#include "levels_file.hpp"
#include "memory_limit.hpp"
#include "richardson.hpp"
#include "rre_app.hpp"

namespace rre::program {

// rre and its version for the provenance line (cli::version_text, run.cpp).
const char* version();

// The working type: its --precision name, and the sentence saying which input value it rounds
// when even the widest type does not hold every value exactly (levels::PrecisionChoice::note;
// "" when every value is held).
struct WorkingType {
    std::string name;
    std::string rounding_note;
};

// The output text in the working type Real (run_typed.hpp, instantiated in run_TYPE.cpp).
template <class Real>
std::string run_typed(const Options& options, const levels::LevelsTable& table, const WorkingType& type);

// The epsilon of the narrowest of the 50- and 100-digit types that holds `digits` digits: only for
// a working type that holds more digits than binary128, defined beside their instantiations
// (run_wide.hpp), so that the other types compile without MPFR.
template <class Real>
Real wide_type_epsilon(int digits);

template <class Real>
Real option_value(const std::string& option, const std::string& text) {
    Real value;
    const levels::NumberProblem problem = levels::parse_real(text, value);
    if (problem != levels::NumberProblem::none)
        throw levels::UsageError("--" + option + " " + text + ": " + levels::describe(problem));
    return value;
}

inline std::string trimmed(const std::string& text) {
    const std::size_t first = text.find_first_not_of(" \t");
    if (first == std::string::npos) return "";
    const std::size_t last = text.find_last_not_of(" \t");
    return text.substr(first, last - first + 1);
}

// Scientific notation with `digits` significant digits (0: the round-trip digits of Real, which
// is format_real).
template <class Real>
std::string format_digits(const Real& value, int digits) {
    if (digits <= 0 || digits >= levels::round_trip_digits<Real>()) return levels::format_real(value);
    std::ostringstream out;
    out << std::scientific << std::setprecision(digits - 1) << value;
    return out.str();
}

template <class Real>
std::string cell_text(const std::optional<Real>& value, int digits = 0) {
    if (!value) return "NA";
    return format_digits(*value == 0 ? Real(0) : *value, digits);  // no "-0": a zero has no sign here
}

template <class Real>
std::string number_text(const Real& value, int digits = 0) {
    return cell_text(std::optional<Real>(value), digits);
}

// A short number for comment lines (six significant digits).
template <class Real>
std::string short_text(const Real& value) {
    return levels::scientific_text(static_cast<long double>(value), 6);
}

inline levels::TableFormat table_format(OutputFormat format) {
    switch (format) {
        case OutputFormat::csv: return levels::TableFormat::csv;
        case OutputFormat::json: return levels::TableFormat::json;
        default: return levels::TableFormat::text;
    }
}

template <class Type, class Real>
bool narrowest_holding(int digits, Real& epsilon) {
    if (digits > levels::round_trip_digits<Type>()) return false;
    epsilon = Real(std::numeric_limits<Type>::epsilon());
    return true;
}

// Relative representation noise of one input value when its column has `digits` significant
// digits: the larger of the decimal rounding of d digits, 5 10^-d, and the epsilon of the
// narrowest type that could have written them at full width (double up to 17 digits, x87 long
// double 21, binary128 36, 50 digits 53, 100 digits 103): a file of 17-digit numbers is taken to
// come from a double solver (2.2e-16), one of 36 from binary128 (1.9e-34). Never below the
// working type's epsilon. Only a lower bound on the noise: noise.hpp measures the rest. (The
// working type holds the digits, so the wide types enter only for a wide Real.)
template <class Real>
Real input_epsilon(int digits) {
    using std::max;
    using std::pow;
    Real type_epsilon = 0;
    if (!(narrowest_holding<double>(digits, type_epsilon) || narrowest_holding<long double>(digits, type_epsilon) ||
          narrowest_holding<boost::multiprecision::float128>(digits, type_epsilon))) {
        if constexpr (levels::round_trip_digits<Real>() > levels::round_trip_digits<boost::multiprecision::float128>())
            type_epsilon = wide_type_epsilon<Real>(digits);
    }
    const Real decimal = 5 * Real(pow(Real(10), -digits));
    return max(max(decimal, type_epsilon), std::numeric_limits<Real>::epsilon());
}

// Everything the modes share: the numbers of the table in Real, checked, the levels ordered from
// coarse to fine whatever the file's order.
template <class Real>
struct Prepared {
    std::vector<Real> h;
    std::vector<std::string> h_text;        // h as the input writes it (computed from --cells: format_real)
    Spacing<Real> spacing;
    std::vector<std::vector<Real>> vars;    // one per --var
    std::vector<std::vector<std::string>> var_text;  // the input's own text of every value
    std::vector<int> var_digits;
    std::vector<std::vector<Real>> exacts;  // none, or one per --var (one value per level)
    std::vector<std::string> np;            // the level's label: Np or --cells tokens, or 1-based level numbers
    std::string level_label = "Np";         // "Np", the --cells column, or "level"
    std::vector<std::string> notes;         // how the input was read, for the input line
    std::vector<long> lines;                // the file line of each level
    int digits = 0;                         // significant digits of a computed value (computed_digits)
    Settings<Real> settings;

    bool with_exact() const { return !exacts.empty(); }
    // The settings for variable v: its input epsilon from its digits.
    Settings<Real> settings_for(std::size_t v) const {
        Settings<Real> s = settings;
        s.input_epsilon = input_epsilon<Real>(var_digits[v]);
        return s;
    }
    // A computed value: the working type's round-trip digits, or --digits.
    std::string text(const std::optional<Real>& value) const { return cell_text(value, digits); }
    // An input value as the file writes it (no digit added, none lost), unless --digits asks for fewer.
    int requested_digits = 0;  // --digits, 0 for none
    std::string input_text(const std::string& token, const Real& value) const {
        if (requested_digits > 0 && levels::scan_number(token).significant_digits > requested_digits)
            return number_text(value, requested_digits);
        return token;
    }
    std::string value_text(std::size_t v, std::size_t g) const { return input_text(var_text[v][g], vars[v][g]); }
    std::string spacing_text_of(std::size_t g) const { return input_text(h_text[g], h[g]); }
};

// The memory rre takes for `levels` levels, estimated before anything is allocated: the cells of
// the triangle of each --var (one Cell per (g, m): its objects, and for the MPFR types their
// limbs, which live on the heap), the known-order triangle of every column the noise estimate
// probes when the orders are apparent or --max-m is given (noise.hpp), two columns of coefficients
// (noise.hpp: O(levels^2 / 2) numbers at the widest), and, in the default mode, the rows of the
// output, held as text until they are written (taken as 1 kB a row; 650 bytes measured at 800
// levels).
template <class Real>
double memory_needed(const Options& options, int levels_count, const Settings<Real>& settings) {
    constexpr bool wide = levels::round_trip_digits<Real>() > levels::round_trip_digits<boost::multiprecision::float128>();
    const double limbs = std::ceil(std::numeric_limits<Real>::digits / 64.0);
    // An MPFR number's limbs: one more for MPFR's header, and malloc's 16 bytes of overhead.
    const double heap_per_value = wide ? (limbs + 1) * 8 + 16 : 0;
    const double value_bytes = sizeof(Real) + heap_per_value;
    const double cell_bytes = sizeof(Cell<Real>) + 11 * heap_per_value;  // 8 optionals and 3 numbers
    auto cells = [&](Orders orders, int max_m) {
        double count = 0;
        for (int g = 0; g < levels_count; ++g) {
            int width = orders == Orders::known ? g : g / 2;
            if (max_m >= 0) width = std::min(width, max_m);
            count += width + 1;
        }
        return count;
    };
    const double main_cells = cells(settings.orders, settings.max_m);
    const bool probe = !(settings.orders == Orders::known && settings.max_m < 0);
    const double levels_d = levels_count;
    double bytes = static_cast<double>(options.vars.size()) * main_cells * cell_bytes;
    if (probe) bytes += cells(Orders::known, -1) * cell_bytes;
    bytes += levels_d * levels_d / 2 * value_bytes + levels_d * levels_d / 8;  // coefficients, steady flags
    if (options.mode == Mode::table) bytes += static_cast<double>(options.vars.size()) * main_cells * 1024;
    return bytes;
}

// The column that orders the levels: h, or the cell counts.
inline std::string order_column(const Options& options) { return options.cells ? *options.cells : options.spacing; }

// h = N^(-1/D) from a cell count N, with the correctly rounded root for D = 1, 2, 3.
template <class Real>
Real spacing_from_cells(const Real& cells, int dim) {
    using std::cbrt;
    using std::sqrt;
    if (dim == 1) return 1 / cells;
    if (dim == 2) return 1 / sqrt(cells);
    return 1 / cbrt(cells);
}

// The row order from coarse to fine: h decreasing, or cell counts increasing, compared exactly as
// written. Throws InputError for two rows of one level.
inline std::vector<std::size_t> level_order(const Options& options, const levels::LevelsTable& table) {
    const std::string column = order_column(options);
    const std::size_t index = table.column_index(column);
    const int sign = options.cells ? 1 : -1;  // cells ascending, h descending
    std::vector<std::size_t> order(table.rows.size());
    for (std::size_t r = 0; r < order.size(); ++r) order[r] = r;
    std::stable_sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) {
        return sign * *levels::compare_decimal(table.rows.cell(a, index), table.rows.cell(b, index)) < 0;
    });
    for (std::size_t k = 1; k < order.size(); ++k) {
        const auto a = table.rows.cell(order[k - 1], index), b = table.rows.cell(order[k], index);
        if (*levels::compare_decimal(a, b) == 0) {
            const std::size_t first = std::min(order[k - 1], order[k]), second = std::max(order[k - 1], order[k]);
            throw levels::InputError(table.source, table.row_lines[second],
                                     "duplicate level: " + column + " = " + levels::shown_token(b) +
                                         " already appears on line " + std::to_string(table.row_lines[first]) +
                                         " (remove one of the two rows)");
        }
    }
    return order;
}

template <class Real>
std::vector<Real> ordered_column(const levels::LevelsTable& table, const std::string& name,
                                 const std::vector<std::size_t>& order) {
    const std::vector<Real> values = table.column<Real>(name);
    std::vector<Real> out;
    out.reserve(values.size());
    for (const std::size_t r : order) out.push_back(values[r]);
    return out;
}

inline std::vector<std::string> ordered_text(const levels::LevelsTable& table, const std::string& name,
                                             const std::vector<std::size_t>& order) {
    const std::size_t index = table.column_index(name);
    std::vector<std::string> out;
    out.reserve(order.size());
    for (const std::size_t r : order) out.push_back(table.rows.cell(r, index).str());
    return out;
}

// The significant digits of a computed value: binary128's round-trip digits, or as many as the
// input carries when a wider working type holds it (a 36-digit decimal that binary128 rounds is
// read into 50 digits, but its results get 36 digits, not the 53 whose tail is the wide type's
// round-off), never more than the working type's round-trip digits; --digits N at most N.
template <class Real>
int computed_digits(const Options& options, const levels::LevelsTable& table) {
    int input = 0;
    std::vector<std::string> columns = options.vars;
    columns.insert(columns.end(), options.exact_columns.begin(), options.exact_columns.end());
    if (!options.cells) columns.push_back(options.spacing);
    for (const auto& column : columns) input = std::max(input, table.max_significant_digits(column));
    for (const auto& value : options.exact_values) input = std::max(input, levels::scan_number(value).significant_digits);
    int digits = std::min(levels::round_trip_digits<Real>(),
                          std::max(levels::round_trip_digits<boost::multiprecision::float128>(), input));
    if (options.digits) digits = std::min(digits, *options.digits);
    return digits;
}

template <class Real>
Prepared<Real> prepare(const Options& options, const levels::LevelsTable& table) {
    Prepared<Real> prepared;
    Settings<Real>& settings = prepared.settings;
    settings.orders = options.orders;
    settings.p0 = option_value<Real>("p0", options.p0);
    settings.dp = option_value<Real>("dp", options.dp);
    if (!(settings.p0 > 0)) throw levels::UsageError("--p0 " + options.p0 + ": the first order must be positive");
    if (settings.dp < 0) throw levels::UsageError("--dp " + options.dp + ": the order increment must not be negative");
    settings.order_tolerance =
        option_value<Real>("order-tolerance", options.order_tolerance.value_or(default_order_tolerance));
    settings.noise_factor = option_value<Real>("noise-factor", options.noise_factor.value_or(default_noise_factor));
    const Real ratio_tolerance =
        option_value<Real>("ratio-tolerance", options.ratio_tolerance.value_or(default_ratio_tolerance));
    settings.max_m = options.max_m ? *options.max_m : -1;

    const std::vector<std::size_t> order = level_order(options, table);
    if (!std::is_sorted(order.begin(), order.end()))
        prepared.notes.push_back("rows sorted from coarse to fine by " + order_column(options) +
                                 " (the file has them in another order)");
    if (table.separator == ',') prepared.notes.push_back("read as comma-separated");
    if (table.separator == '\t') prepared.notes.push_back("read as tab-separated");
    for (const std::size_t r : order) prepared.lines.push_back(table.row_lines[r]);
    if (options.cells) {
        const std::vector<Real> cells = ordered_column<Real>(table, *options.cells, order);
        for (const Real& n : cells) {
            prepared.h.push_back(spacing_from_cells(n, *options.dim));
            prepared.h_text.push_back(format_digits(prepared.h.back(), computed_digits<Real>(options, table)));
        }
        prepared.notes.push_back("h = " + *options.cells + "^(-1/" + std::to_string(*options.dim) + ")");
    } else {
        prepared.h = ordered_column<Real>(table, options.spacing, order);
        prepared.h_text = ordered_text(table, options.spacing, order);
    }
    for (const auto& var : options.vars) {
        prepared.vars.push_back(ordered_column<Real>(table, var, order));
        prepared.var_text.push_back(ordered_text(table, var, order));
        prepared.var_digits.push_back(std::max(1, table.max_significant_digits(var)));
    }
    for (const auto& column : options.exact_columns) prepared.exacts.push_back(ordered_column<Real>(table, column, order));
    for (const auto& value : options.exact_values)
        prepared.exacts.emplace_back(table.rows.size(), option_value<Real>("exact", value));
    prepared.digits = computed_digits<Real>(options, table);
    prepared.requested_digits = options.digits.value_or(0);
    if (table.has_column("Np")) {
        (void)table.column<Real>("Np");  // copied verbatim, but only if it is a number
        prepared.np = ordered_text(table, "Np", order);
    } else if (options.cells) {
        prepared.level_label = *options.cells;
        prepared.np = ordered_text(table, *options.cells, order);
    } else {
        prepared.level_label = "level";
        for (std::size_t g = 0; g < table.rows.size(); ++g) prepared.np.push_back(std::to_string(g + 1));
    }

    const int levels_count = static_cast<int>(table.rows.size());
    prepared.spacing = spacing_of(prepared.h, ratio_tolerance, table.source, prepared.lines);
    if (options.mode == Mode::gci || options.mode == Mode::lsq) {
        const int needed = options.mode == Mode::gci || options.p0_given ? 3 : 4;
        if (levels_count < needed)
            throw levels::InputError(table.source, 0,
                                     std::string(options.mode == Mode::gci ? "--gci" : "--lsq") + " needs " +
                                         std::to_string(needed) + " levels, the file has " +
                                         std::to_string(levels_count) +
                                         (options.mode == Mode::lsq && !options.p0_given
                                              ? " (add levels, or give the formal order with --p0 for three)"
                                              : " (add levels)"));
        return prepared;
    }
    const char* mode_name = orders_name(options.orders);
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
    if (options.mode == Mode::table || options.mode == Mode::best) {
        const double needed = memory_needed<Real>(options, levels_count, settings);
        if (const auto shortfall = levels::memory_shortfall(needed))
            throw levels::InputError(table.source, 0,
                                     std::to_string(levels_count) + " levels: the extrapolation " + *shortfall +
                                         " (use fewer levels: the noise estimate takes the whole triangle)");
    }
    return prepared;
}

template <class Real>
std::string provenance(const Options& options, const WorkingType& type) {
    return command_text(options) + "; type " + type.name + "; digits " +
           std::to_string(levels::round_trip_digits<Real>()) + "; " + version();
}

// The input's provenance, how it was read (separator, order, h from cells), and what the working
// type rounds if it rounds anything.
template <class Real>
std::string input_line(const levels::LevelsTable& table, const WorkingType& type, const Prepared<Real>& prepared) {
    std::string line =
        "input: " + (table.comments.empty() ? std::string("(no comment line)") : trimmed(table.comments.front()));
    for (const auto& note : prepared.notes) line += "; " + note;
    return line + (type.rounding_note.empty() ? "" : "; " + type.rounding_note);
}

// The spacing for the settings line: q, or the range of the varying ratios.
template <class Real>
std::string spacing_text(const Spacing<Real>& spacing, int digits = 0) {
    if (spacing.h.size() < 2) return "q = NA (one level)";
    if (spacing.constant) return "q = " + format_digits(spacing.q, digits);
    Real lo = spacing.ratio(1), hi = lo;
    for (int g = 2; g < static_cast<int>(spacing.h.size()); ++g) {
        lo = std::min(lo, spacing.ratio(g));
        hi = std::max(hi, spacing.ratio(g));
    }
    return "q = NA (the refinement ratio h[g-1]/h[g] varies from " + short_text(lo) + " to " + short_text(hi) + ")";
}

template <class Real>
std::string settings_line(const Options& options, const Prepared<Real>& prepared, const std::string& epsilons) {
    return spacing_text(prepared.spacing, prepared.digits) + "; p_m = " + options.p0 + " + " + options.dp +
           " m; input epsilon = " + epsilons + "; noise factor = " + options.noise_factor.value_or(default_noise_factor) +
           "; order tolerance = " + options.order_tolerance.value_or(default_order_tolerance);
}

// "noise level of VAR per level ...": the estimated standard deviations (noise.hpp).
template <class Real>
std::string noise_line(const std::string& var, const Triangle<Real>& triangle) {
    std::string text = "noise level of " + var +
                       " per level, the estimated standard deviation of one input value (0: none seen):";
    for (const Real& sigma : triangle.noise_level) text += " " + (sigma == 0 ? std::string("0") : short_text(sigma));
    return text;
}

template <class Real>
Triangle<Real> triangle_of(const Prepared<Real>& prepared, std::size_t var, bool with_exact) {
    return extrapolate(prepared.vars[var], prepared.spacing, prepared.settings_for(var),
                       with_exact && prepared.with_exact() ? prepared.exacts[var] : std::vector<Real>{});
}

}  // namespace rre::program
