// The rre program's internals, shared by its writers (write_*.hpp) and instantiated once per
// working type (run_*.cpp): reading the columns into the working type and checking them, the
// comment lines every output starts with, and cell text. Not part of the library's interface.
#pragma once

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <optional>
#include <string>
#include <vector>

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

template <class Real>
std::string cell_text(const std::optional<Real>& value) {
    if (!value) return "NA";
    return levels::format_real(*value == 0 ? Real(0) : *value);  // no "-0": a zero has no sign here
}

template <class Real>
std::string number_text(const Real& value) {
    return cell_text(std::optional<Real>(value));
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

// Everything the modes share: the numbers of the table in Real, checked.
template <class Real>
struct Prepared {
    std::vector<Real> h;
    Spacing<Real> spacing;
    std::vector<std::vector<Real>> vars;    // one per --var
    std::vector<int> var_digits;
    std::vector<std::vector<Real>> exacts;  // none, or one per --var (one value per level)
    std::vector<std::string> np;            // Np tokens, or 1-based level numbers
    Settings<Real> settings;

    bool with_exact() const { return !exacts.empty(); }
    // The settings for variable v: its input epsilon from its digits.
    Settings<Real> settings_for(std::size_t v) const {
        Settings<Real> s = settings;
        s.input_epsilon = input_epsilon<Real>(var_digits[v]);
        return s;
    }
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
    prepared.spacing = spacing_of(prepared.h, ratio_tolerance, table.source, table.row_lines);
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

// The input's provenance, and what the working type rounds if it rounds anything.
inline std::string input_line(const levels::LevelsTable& table, const WorkingType& type) {
    return "input: " + (table.comments.empty() ? std::string("(no comment line)") : trimmed(table.comments.front())) +
           (type.rounding_note.empty() ? "" : "; " + type.rounding_note);
}

// The spacing for the settings line: q, or the range of the varying ratios.
template <class Real>
std::string spacing_text(const Spacing<Real>& spacing) {
    if (spacing.h.size() < 2) return "q = NA (one level)";
    if (spacing.constant) return "q = " + levels::format_real(spacing.q);
    Real lo = spacing.ratio(1), hi = lo;
    for (int g = 2; g < static_cast<int>(spacing.h.size()); ++g) {
        lo = std::min(lo, spacing.ratio(g));
        hi = std::max(hi, spacing.ratio(g));
    }
    return "q = NA (the refinement ratio h[g-1]/h[g] varies from " + short_text(lo) + " to " + short_text(hi) + ")";
}

template <class Real>
std::string settings_line(const Options& options, const Prepared<Real>& prepared, const std::string& epsilons) {
    return spacing_text(prepared.spacing) + "; p_m = " + options.p0 + " + " + options.dp +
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
