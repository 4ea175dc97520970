#include "exact_precision.hpp"

#include <algorithm>
#include <iomanip>
#include <limits>
#include <sstream>

#include "format/decimal.hpp"
#include "precision.hpp"

namespace levels {

namespace {

template <class Real>
bool holds_in(std::string_view token, int digits) {
    static_assert(std::numeric_limits<Real>::is_specialized, "Real needs std::numeric_limits");
    if (digits <= std::numeric_limits<Real>::digits10) return true;
    Real value;
    if (parse_real(token, value) != NumberProblem::none) return true;  // a range problem, not one of digits
    const int printed_digits = std::min(digits, round_trip_digits<Real>());
    std::ostringstream out;
    out << std::scientific << std::setprecision(printed_digits - 1) << value;
    return compare_decimal(out.str(), token) == 0;
}

std::string digits_note(std::string_view token) {
    return " (" + std::to_string(scan_number(token).significant_digits) + " significant digits)";
}

// The values to check: the cells of some columns of a table, then named values, or bare tokens.
struct Values {
    const LevelsTable* table = nullptr;
    std::vector<std::string> column_names;
    std::vector<std::size_t> column_indices;
    const std::vector<NamedValue>* named = nullptr;
    const std::vector<std::string>* tokens = nullptr;

    // The description of the first value `precision` does not hold, or nullopt.
    std::optional<std::string> first_not_held(Precision precision) const {
        if (table) {
            for (std::size_t c = 0; c < column_indices.size(); ++c)
                for (std::size_t r = 0; r < table->rows.size(); ++r) {
                    const Cell cell = table->rows.cell(r, column_indices[c]);
                    if (!holds_exactly(precision, cell))
                        return "column " + quoted_token(column_names[c]) + ", line " +
                               std::to_string(table->row_lines[r]) + ": " + quoted_token(cell) + digits_note(cell);
                }
        }
        if (named)
            for (const auto& value : *named)
                if (!holds_exactly(precision, value.token))
                    return value.name + " " + quoted_token(value.token) + digits_note(value.token);
        if (tokens)
            for (std::size_t i = 0; i < tokens->size(); ++i)
                if (!holds_exactly(precision, (*tokens)[i]))
                    return "value " + std::to_string(i + 1) + ": " + quoted_token((*tokens)[i]) +
                           digits_note((*tokens)[i]);
        return std::nullopt;
    }
};

Values table_values(const LevelsTable& table, const std::vector<std::string>& columns,
                    const std::vector<NamedValue>& named) {
    Values values;
    values.table = &table;
    values.column_names = columns;
    for (const auto& name : columns) values.column_indices.push_back(table.column_index(name));
    values.named = &named;
    return values;
}

PrecisionChoice choose(const Values& values, Precision narrowest) {
    PrecisionChoice choice;
    std::optional<std::string> refused;  // what the type below the current one does not hold
    for (int p = static_cast<int>(narrowest); p <= static_cast<int>(Precision::digits100); ++p) {
        const auto precision = static_cast<Precision>(p);
        const std::optional<std::string> not_held = values.first_not_held(precision);
        if (!not_held) {
            choice.precision = precision;
            if (refused) choice.deciding = *refused;
            return choice;
        }
        refused = not_held;
    }
    choice.precision = Precision::digits100;
    choice.exact = false;
    choice.inexact = *refused;
    choice.deciding = *refused;
    return choice;
}

}  // namespace

bool holds_exactly(Precision precision, std::string_view token) {
    const NumberSyntax syntax = scan_number(token);
    if (!syntax.valid || syntax.mantissa_is_zero) return true;
    return with_precision(precision, [&](auto zero) { return holds_in<decltype(zero)>(token, syntax.significant_digits); });
}

std::string PrecisionChoice::note() const {
    if (exact) return "";
    return std::string("the widest type (") + precision_name(precision) + " digits) rounds " + inexact;
}

PrecisionChoice narrowest_exact_precision(const LevelsTable& table, const std::vector<std::string>& columns,
                                          const std::vector<NamedValue>& values, Precision narrowest) {
    return choose(table_values(table, columns, values), narrowest);
}

PrecisionChoice narrowest_exact_precision(const std::vector<std::string>& tokens, Precision narrowest) {
    Values values;
    values.tokens = &tokens;
    return choose(values, narrowest);
}

std::optional<std::string> first_inexact_value(Precision precision, const LevelsTable& table,
                                               const std::vector<std::string>& columns,
                                               const std::vector<NamedValue>& values) {
    return table_values(table, columns, values).first_not_held(precision);
}

}  // namespace levels
