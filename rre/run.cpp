// rre::run: the working type for the table, then the mode's writer in that type (run_TYPE.cpp).
#include <map>

#include "decimal.hpp"
#include "exact_precision.hpp"
#include "precision.hpp"
#include "program.hpp"  // cli::version_text
#include "run_common.hpp"

namespace rre {

namespace program {

const char* version() { return cli::version_text(); }

namespace {

// Columns whose numbers enter the computation.
std::vector<std::string> columns_read(const Options& options) {
    std::vector<std::string> columns{order_column(options)};
    for (const auto& var : options.vars) columns.push_back(var);
    for (const auto& column : options.exact_columns) columns.push_back(column);
    return columns;
}

// The working type for this table: --precision if it holds every input value exactly (else
// UsageError), otherwise the narrowest of float128, 50 and 100 digits that does
// (format/exact_precision.hpp); when not even 100 digits do, the widest, with a note saying which
// value it rounds.
WorkingType choose_precision(const Options& options, const levels::LevelsTable& table) {
    std::vector<levels::NamedValue> values;
    for (const auto& value : options.exact_values) values.push_back({"--exact", value});
    if (options.precision) {
        const levels::Precision forced = *levels::parse_precision(*options.precision);  // checked by run()
        if (const auto inexact = levels::first_inexact_value(forced, table, columns_read(options), values))
            throw levels::UsageError("--precision " + *options.precision + " does not hold " + *inexact +
                                     " exactly (choose a wider type or omit --precision)");
        return {levels::precision_name(forced), ""};
    }
    const levels::PrecisionChoice choice = levels::narrowest_exact_precision(table, columns_read(options), values);
    return {levels::precision_name(choice.precision), choice.note()};
}

// Without --var, the default variable must be a column: else the message names the option to
// give and the file's columns.
void check_default_variable(const Options& options, const levels::LevelsTable& table) {
    if (options.vars_given || table.has_column(options.vars.front())) return;
    std::string columns;
    for (const auto& c : table.columns) columns += (columns.empty() ? "" : " ") + c;
    throw levels::InputError(table.source, 0,
                             "no column '" + options.vars.front() +
                                 "', the default variable: name the column to extrapolate with --var (columns are: " +
                                 columns + ")");
}

}  // namespace

}  // namespace program

namespace program {
namespace {

// rre's checks of each row as the file streams in: the columns it reads are numbers, h (or the
// cell count) positive. They are set up once the header is known, unless the default variable is missing:
// then the first row ends the read with the message that says to name a column (a file with a
// header and no rows still gets the reader's own message).
// The spacing (or cell count) of every row is positive and no level comes twice, checked as the
// rows stream in (a duplicate on line 3 of an endless input ends the read there); the rows may
// come in any order (prepare sorts them, run_common.hpp).
class LevelColumnCheck : public levels::RowCheck {
public:
    explicit LevelColumnCheck(std::string column) : column_(std::move(column)) {}
    void begin(const levels::LevelsTable& table) override { index_ = table.column_index(column_); }
    void check(const levels::LevelsTable& table, std::size_t row) override {
        const levels::Cell value = table.rows.cell(row, index_);
        const std::string shown = column_ + " = " + levels::shown_token(value);
        if (*levels::compare_decimal(value, "0") <= 0)
            throw levels::InputError(table.source, table.row_lines[row], shown + " is not positive");
        const auto [place, added] = seen_.emplace(value.str(), table.row_lines[row]);
        if (!added)
            throw levels::InputError(table.source, table.row_lines[row],
                                     "duplicate level: " + shown + " already appears on line " +
                                         std::to_string(place->second) + " (remove one of the two rows)");
    }

private:
    struct ByValue {
        bool operator()(const std::string& a, const std::string& b) const { return *levels::compare_decimal(a, b) < 0; }
    };
    std::string column_;
    std::size_t index_ = 0;
    std::map<std::string, long, ByValue> seen_;  // the values so far, compared as decimals
};

class InputChecks : public levels::RowCheck {
public:
    explicit InputChecks(const Options& options) : options_(options) {}
    void begin(const levels::LevelsTable& table) override {
        default_variable_missing_ = !options_.vars_given && !table.has_column(options_.vars.front());
        if (default_variable_missing_) return;
        checks_ = {levels::check_numbers(columns_read(options_)), std::make_shared<LevelColumnCheck>(order_column(options_))};
        for (const auto& check : checks_) check->begin(table);
    }
    void check(const levels::LevelsTable& table, std::size_t row) override {
        if (default_variable_missing_) check_default_variable(options_, table);
        for (const auto& check : checks_) check->check(table, row);
    }

private:
    const Options& options_;
    bool default_variable_missing_ = false;
    std::vector<std::shared_ptr<levels::RowCheck>> checks_;
};

}  // namespace
}  // namespace program

std::optional<int> working_precision(const std::string& name) {
    const auto precision = levels::parse_precision(name);
    if (!precision || *precision == levels::Precision::double_ || *precision == levels::Precision::long_double)
        return std::nullopt;
    return static_cast<int>(*precision);
}

levels::LevelsTable read_input(const Options& options) {
    levels::ReadOptions read;
    read.row_checks.push_back(std::make_shared<program::InputChecks>(options));
    return levels::read_levels_file(options.input, read);
}

std::string run(const Options& options, const levels::LevelsTable& table) {
    // In-process callers may set the name directly: the same check as the command line's.
    if (options.precision && !working_precision(*options.precision))
        throw levels::UsageError("--precision " + *options.precision + ": expected " + working_precision_choices());
    program::check_default_variable(options, table);
    const program::WorkingType type = program::choose_precision(options, table);
    switch (*levels::parse_precision(type.name)) {
        case levels::Precision::digits50: return program::run_typed<levels::real50>(options, table, type);
        case levels::Precision::digits100: return program::run_typed<levels::real100>(options, table, type);
        default: return program::run_typed<levels::float128>(options, table, type);
    }
}

}  // namespace rre
