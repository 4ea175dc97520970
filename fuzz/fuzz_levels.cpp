// libFuzzer target for the levels-file reader (format/levels_file.cpp, format/real_text.hpp), the
// streaming read with its limits and row checks, the exact decimal comparison and the precision
// choice. Any input may be rejected with levels::InputError; nothing else may happen: no crash, no
// sanitizer report, no other exception, and the invariants below hold for what is accepted.
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <set>
#include <sstream>
#include <string>
#include <vector>

#include "format/decimal.hpp"
#include "exact_precision.hpp"
#include "levels_file.hpp"
#include "precision.hpp"

namespace {

[[noreturn]] void broken(const char* what) {
    // An invariant failed: make libFuzzer record the input.
    std::fprintf(stderr, "fuzz_levels: invariant violated: %s\n", what);
    std::abort();
}

template <class Real>
bool parse_column(const levels::LevelsTable& table, const std::string& name, std::vector<Real>& out) {
    try {
        out = table.column<Real>(name);
    } catch (const levels::InputError& e) {
        if (e.line() <= 0 || e.file() != table.source) broken("a bad cell without its file and line");
        if (e.where_and_what().size() > 400) broken("a message longer than its cut tokens allow");
        return false;
    }
    if (out.size() != table.rows.size()) broken("column length differs from the row count");
    return true;
}

// What the limits below allow, measured on the input itself: the reader must refuse exactly the
// inputs that exceed them (when the unlimited read accepts).
struct Measured {
    std::size_t longest_line = 0;  // bytes, without "\n" or "\r\n"
};

Measured measure(const std::string& text) {
    Measured m;
    std::size_t start = text.compare(0, 3, "\xEF\xBB\xBF") == 0 ? 3 : 0;  // the reader skips a UTF-8 BOM
    while (start <= text.size()) {
        std::size_t end = text.find('\n', start);
        const bool last = end == std::string::npos;
        if (last) end = text.size();
        std::size_t length = end - start;
        if (length > 0 && text[end - 1] == '\r') --length;
        if (length > m.longest_line) m.longest_line = length;
        if (last) break;
        start = end + 1;
    }
    return m;
}

levels::ReadLimits small_limits() {
    levels::ReadLimits limits;
    limits.max_line_bytes = 64;
    limits.max_columns = 4;
    limits.max_rows = 8;
    limits.max_comment_lines = 4;
    return limits;
}

bool within(const levels::LevelsTable& table, const Measured& measured, const levels::ReadLimits& limits) {
    return measured.longest_line <= limits.max_line_bytes && table.columns.size() <= limits.max_columns &&
           table.rows.size() <= limits.max_rows && table.comments.size() <= limits.max_comment_lines;
}

// The first row of `table` whose first column breaks "positive, strictly decreasing, no value
// twice", by the quadratic definition (the reader's check bisects): -1 if none.
long first_bad_decreasing_row(const levels::LevelsTable& table) {
    for (std::size_t r = 0; r < table.rows.size(); ++r) {
        const levels::Cell value = table.rows.cell(r, 0);
        const auto positive = levels::compare_decimal(value, "0");
        if (!positive || *positive <= 0) return static_cast<long>(r);
        for (std::size_t k = 0; k < r; ++k)
            if (*levels::compare_decimal(table.rows.cell(k, 0), value) <= 0) return static_cast<long>(r);
    }
    return -1;
}

// The streaming read with small limits and two row checks: a recorder (rows arrive in order, one
// call each) and the strictly-decreasing check on the first column.
void streaming_read(const std::string& text, const levels::LevelsTable* unlimited, const Measured& measured) {
    std::size_t begun = 0;
    std::size_t checked = 0;
    auto recorder = levels::row_check([&](const levels::LevelsTable&) { ++begun; },
                                      [&](const levels::LevelsTable& table, std::size_t row) {
                                          if (row != checked || row + 1 != table.rows.size())
                                              broken("a row check saw rows out of order");
                                          ++checked;
                                      });
    std::shared_ptr<levels::RowCheck> decreasing;
    auto first_column = levels::row_check(
        [&](const levels::LevelsTable& table) {
            decreasing = levels::check_strictly_decreasing(table.columns.front());
            decreasing->begin(table);
        },
        [&](const levels::LevelsTable& table, std::size_t row) { decreasing->check(table, row); });
    levels::ReadOptions options;
    options.limits = small_limits();
    options.row_checks = {recorder, first_column};
    std::istringstream in(text);
    try {
        const levels::LevelsTable table = levels::read_levels(in, "fuzz.levels", options);
        if (begun != 1 || checked != table.rows.size()) broken("row checks not called once per row");
        if (!unlimited) broken("the limited read accepted what the unlimited one refused");
        if (!within(*unlimited, measured, options.limits)) broken("accepted past a limit");
        if (table.rows != unlimited->rows || table.columns != unlimited->columns)
            broken("the limited read differs from the unlimited one");
        if (first_bad_decreasing_row(table) >= 0) broken("the decreasing check let a bad row through");
    } catch (const levels::InputError& e) {
        if (e.file() != "fuzz.levels") broken("an error without the file name");
        if (!unlimited) return;
        const long bad = first_bad_decreasing_row(*unlimited);
        const bool at_bad_row = bad >= 0 && e.line() == unlimited->row_lines[static_cast<std::size_t>(bad)];
        if (!within(*unlimited, measured, options.limits)) {
            // A limit, or the decreasing check if its bad row comes first.
            if (e.problem().find("limit") == std::string::npos && !at_bad_row)
                broken("a limit exceeded but not named");
            return;
        }
        // Within the limits, only the decreasing check can refuse, at the first bad row.
        if (bad < 0) broken("the decreasing check refused a good column");
        if (!at_bad_row) broken("the decreasing check stopped at another row than the first bad one");
        if (checked != static_cast<std::size_t>(bad) + 1) broken("rows after the bad one were checked");
    }
}

// compare_decimal against binary128 where binary128 separates the values, and as an order.
void decimal_invariants(const levels::LevelsTable& table) {
    const std::size_t count = std::min<std::size_t>(table.rows.size(), 6);
    for (std::size_t a = 0; a < count; ++a)
        for (std::size_t b = 0; b < count; ++b) {
            const levels::Cell x = table.rows.cell(a, 0);
            const levels::Cell y = table.rows.cell(b, 0);
            const auto xy = levels::compare_decimal(x, y);
            const auto yx = levels::compare_decimal(y, x);
            if (xy.has_value() != yx.has_value()) broken("compare_decimal not symmetric in validity");
            if (!xy) continue;
            if (*xy != -*yx) broken("compare_decimal not antisymmetric");
            if (a == b && *xy != 0) broken("a number differs from itself");
            levels::float128 fx, fy;
            if (levels::parse_real(x, fx) != levels::NumberProblem::none ||
                levels::parse_real(y, fy) != levels::NumberProblem::none)
                continue;
            // Rounding is monotone: distinct binary128 values keep the order of the decimals.
            if (fx < fy && *xy != -1) broken("compare_decimal disagrees with binary128 (<)");
            if (fx > fy && *xy != 1) broken("compare_decimal disagrees with binary128 (>)");
        }
}

// A type's own print of a value holds in that type; a token of at most digits10 digits holds.
template <class Real>
void precision_invariants(levels::Precision precision, std::string_view token) {
    Real value;
    if (levels::parse_real(token, value) != levels::NumberProblem::none) return;
    const std::string printed = levels::format_real(value);
    if (!levels::holds_exactly(precision, printed)) broken("a type's own print does not hold in it");
    if (levels::scan_number(token).significant_digits <= std::numeric_limits<Real>::digits10 &&
        !levels::holds_exactly(precision, token))
        broken("a token of digits10 digits does not hold");
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    const std::string text(reinterpret_cast<const char*>(data), size);
    const Measured measured = measure(text);
    std::istringstream in(text);
    levels::LevelsTable table;
    try {
        table = levels::read_levels(in, "fuzz.levels");
    } catch (const levels::InputError& e) {
        if (e.file() != "fuzz.levels") broken("an error without the file name");
        (void)e.where_and_what();
        streaming_read(text, nullptr, measured);
        return 0;
    }
    streaming_read(text, &table, measured);
    // Structure: rows and their line numbers agree, every row is as wide as the columns.
    if (table.columns.empty() || table.rows.empty()) broken("accepted without columns or rows");
    if (table.rows.size() != table.row_lines.size()) broken("rows and row_lines differ in length");
    for (std::size_t r = 0; r < table.rows.size(); ++r) {
        if (table.rows[r].size() != table.columns.size()) broken("a row of the wrong width");
        if (r > 0 && table.row_lines[r] <= table.row_lines[r - 1]) broken("line numbers not increasing");
    }
    decimal_invariants(table);
    for (const auto& name : table.columns) {
        if (!table.has_column(name)) broken("a listed column is not found");
        (void)table.max_significant_digits(name);
        std::vector<levels::float128> quad;
        std::vector<double> dbl;
        const bool quad_ok = parse_column(table, name, quad);
        const bool dbl_ok = parse_column(table, name, dbl);
        // binary128 has the wider range and more digits: what double reads, it reads too, and the
        // two agree to double's precision (strtod rounds once, float128 -> double may round twice).
        if (dbl_ok && !quad_ok) broken("double accepted a column that binary128 refused");
        if (dbl_ok && quad_ok) {
            for (std::size_t r = 0; r < dbl.size(); ++r) {
                const double via_quad = static_cast<double>(quad[r]);
                if (via_quad != dbl[r] && std::nextafter(via_quad, dbl[r]) != dbl[r])
                    broken("binary128 and double readings differ by more than one ulp");
            }
        }
        // The same between the 100-digit MPFR type (rre's choice for long input) and binary128.
        std::vector<levels::real100> wide;
        const bool wide_ok = parse_column(table, name, wide);
        if (quad_ok && !wide_ok) broken("binary128 accepted a column that the 100-digit type refused");
        if (quad_ok && wide_ok) {
            for (std::size_t r = 0; r < quad.size(); ++r) {
                const levels::float128 via_wide = static_cast<levels::float128>(wide[r]);
                if (via_wide != quad[r] && boost::multiprecision::nextafter(via_wide, quad[r]) != quad[r])
                    broken("100-digit and binary128 readings differ by more than one ulp");
            }
        }
        const levels::PrecisionChoice choice =
            levels::narrowest_exact_precision(table, {name}, {}, levels::Precision::double_);
        if (choice.exact != choice.inexact.empty()) broken("a precision choice both exact and not");
        if (choice.exact && levels::first_inexact_value(choice.precision, table, {name}))
            broken("the chosen precision does not hold a value");
        for (std::size_t r = 0; r < std::min<std::size_t>(table.rows.size(), 4); ++r) {
            const levels::Cell cell = table.rows.cell(r, table.column_index(name));
            precision_invariants<double>(levels::Precision::double_, cell);
            precision_invariants<levels::float128>(levels::Precision::float128, cell);
        }
    }
    // What was read can be written and read back to the same structure, control characters
    // escaped by the writer (without_line_breaks).
    const auto escaped = [](const std::vector<std::string>& cells) {
        std::vector<std::string> out;
        for (const auto& cell : cells) out.push_back(levels::without_line_breaks(cell));
        return out;
    };
    levels::LevelsWriter writer("fuzz round trip; type text; digits 0", table.columns);
    std::vector<std::vector<std::string>> expected_rows;
    for (const auto& row : table.rows) {
        writer.row(row);
        expected_rows.push_back(escaped(row.strings()));
    }
    std::istringstream again(writer.text());
    try {
        const levels::LevelsTable back = levels::read_levels(again, "again.levels");
        if (back.columns != escaped(table.columns) || back.rows != expected_rows)
            broken("write + read changed the table");
    } catch (const levels::InputError& e) {
        // Escaping can make two names one ("a\x01" and the four characters "a\\x01"): the only
        // way the written table may fail to read.
        const std::vector<std::string> names = escaped(table.columns);
        const std::set<std::string> distinct(names.begin(), names.end());
        if (distinct.size() == names.size()) broken("the written table does not read back");
    }
    return 0;
}
