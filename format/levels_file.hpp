// The levels file: the plain-text interface between a solver and rre (docs/levels-format.md).
//
//   # <generator and its arguments>; type <name>; digits <n>     (first line: provenance)
//   # any other comment
//   Np h psi_mid psi_mean exact_mid exact_mean [more...]          (the header line)
//   8 1.25000000000000000000000000000000000e-01 ...
//
// Comment lines first, then one plain header line, then the rows: pandas
// (read_csv(sep=r"\s+", comment="#")), R (read.table(header = TRUE)) and gnuplot (columnheaders)
// all take that in one call. The reader also accepts the older "# columns: NAMES" comment in place
// of the header line, which other solvers write.
//
// Reading keeps every cell as text: the reader of a column decides the floating type, so that
// 100-digit input is never squeezed through binary128. The file is read as a stream, one line at
// a time, with limits on the line length, the columns and the rows, and each row is checked as it
// arrives (RowCheck), so that a bad line 5 is reported without reading the rest of the file.
#pragma once

#include <cstdint>
#include <functional>
#include <iosfwd>
#include <iterator>
#include <memory>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "errors.hpp"
#include "message_text.hpp"
#include "real_text.hpp"

namespace levels {

// One cell of a table read from a file, without a copy: a view of its text, which the table
// stores with a NUL after it, so that c_str() is valid (and the same pointer) as long as the table
// lives.
class Cell : public std::string_view {
public:
    Cell(const char* text, std::size_t size) : std::string_view(text, size) {}
    const char* c_str() const { return data(); }
    std::string str() const { return std::string(*this); }
};

// The rows of a table, stored compactly: the text of all cells back to back in large blocks, and
// per row one block position and one 4-byte end offset per cell (8 + 4 * columns bytes per row
// besides the text, where a vector of strings per row costs 40 + 32 * columns bytes and one heap
// block per cell of more than 15 characters). rows[r][k] is the cell's text as a std::string (a
// copy: hold it, not a pointer into it); rows.cell(r, k) is a Cell, without a copy.
class Rows {
public:
    class Row {
    public:
        class iterator {
        public:
            using iterator_category = std::input_iterator_tag;
            using value_type = std::string;
            using difference_type = std::ptrdiff_t;
            using pointer = void;
            using reference = std::string;
            iterator(const Rows* rows, std::size_t row, std::size_t index) : rows_(rows), row_(row), index_(index) {}
            std::string operator*() const { return rows_->cell(row_, index_).str(); }
            iterator& operator++() {
                ++index_;
                return *this;
            }
            bool operator==(const iterator& other) const { return index_ == other.index_; }
            bool operator!=(const iterator& other) const { return index_ != other.index_; }

        private:
            const Rows* rows_;
            std::size_t row_;
            std::size_t index_;
        };

        Row(const Rows* rows, std::size_t index) : rows_(rows), index_(index) {}
        std::size_t size() const { return rows_->width_; }
        bool empty() const { return rows_->width_ == 0; }
        std::string operator[](std::size_t k) const { return rows_->cell(index_, k).str(); }
        std::string at(std::size_t k) const;
        Cell cell(std::size_t k) const { return rows_->cell(index_, k); }
        iterator begin() const { return iterator(rows_, index_, 0); }
        iterator end() const { return iterator(rows_, index_, size()); }
        std::vector<std::string> strings() const;
        operator std::vector<std::string>() const { return strings(); }  // LevelsWriter::row(row)

    private:
        const Rows* rows_;
        std::size_t index_;
    };

    class iterator {
    public:
        using iterator_category = std::input_iterator_tag;
        using value_type = Row;
        using difference_type = std::ptrdiff_t;
        using pointer = void;
        using reference = Row;
        iterator(const Rows* rows, std::size_t index) : rows_(rows), index_(index) {}
        Row operator*() const { return Row(rows_, index_); }
        iterator& operator++() {
            ++index_;
            return *this;
        }
        bool operator==(const iterator& other) const { return index_ == other.index_; }
        bool operator!=(const iterator& other) const { return index_ != other.index_; }

    private:
        const Rows* rows_;
        std::size_t index_;
    };

    std::size_t size() const { return places_.size(); }
    bool empty() const { return places_.empty(); }
    Row operator[](std::size_t r) const { return Row(this, r); }
    Row front() const { return Row(this, 0); }
    Row back() const { return Row(this, size() - 1); }
    iterator begin() const { return iterator(this, 0); }
    iterator end() const { return iterator(this, size()); }

    // Appends a row. Every row has as many cells as the first; a cell may not contain a NUL.
    void push_back(const std::vector<std::string_view>& cells);
    void push_back(const std::vector<std::string>& cells);
    // Removes the last row (a reader whose check refused it).
    void pop_back();

    Cell cell(std::size_t r, std::size_t k) const;

    friend bool operator==(const Rows& a, const Rows& b);
    friend bool operator!=(const Rows& a, const Rows& b) { return !(a == b); }
    friend bool operator==(const Rows& a, const std::vector<std::vector<std::string>>& b);
    friend bool operator==(const std::vector<std::vector<std::string>>& a, const Rows& b) { return b == a; }
    friend bool operator!=(const Rows& a, const std::vector<std::vector<std::string>>& b) { return !(a == b); }
    friend bool operator!=(const std::vector<std::vector<std::string>>& a, const Rows& b) { return !(b == a); }

private:
    struct Place {
        std::uint32_t block;
        std::uint32_t offset;
    };
    static constexpr std::size_t block_bytes = std::size_t(1) << 20;
    char* reserve(std::size_t bytes, Place& place);

    std::size_t width_ = 0;
    std::vector<std::string> blocks_;   // each filled up to its reserved capacity, never reallocated
    std::vector<Place> places_;         // where each row's text starts
    std::vector<std::uint32_t> ends_;   // per cell: end of its text, relative to the row's start
};

struct LevelsTable {
    std::string source;                  // file name for messages ("" for stdin)
    std::vector<std::string> comments;   // comment lines without the leading "#", in order
    std::vector<std::string> columns;    // from the header line (or a "# columns:" comment)
    Rows rows;                           // one row of cells per data line
    std::vector<long> row_lines;         // line number of each row, for messages
    char separator = ' ';                // ' ' blanks, ',' comma- or '\t' tab-separated (the header line decides)

    // Index of a column; throws InputError naming the available columns if absent.
    std::size_t column_index(const std::string& name) const;
    bool has_column(const std::string& name) const;

    // Most significant digits written in any cell of the column: how precise the input is.
    int max_significant_digits(const std::string& name) const;

    // The column parsed into Real. Throws InputError with the file and line of a bad cell.
    template <class Real>
    std::vector<Real> column(const std::string& name) const {
        const std::size_t index = column_index(name);
        std::vector<Real> values;
        values.reserve(rows.size());
        for (std::size_t r = 0; r < rows.size(); ++r) {
            Real value;
            const Cell cell = rows.cell(r, index);
            const NumberProblem problem = parse_real(cell, value);
            if (problem != NumberProblem::none) throw_bad_number(r, name, cell, problem);
            values.push_back(value);
        }
        return values;
    }

    // "column 'v': '1.6488x': not a number", at the row's line.
    [[noreturn]] void throw_bad_number(std::size_t row, const std::string& column, std::string_view token,
                                       NumberProblem problem) const;
};

// Limits of the reader, far above any real levels file (ours have at most 6 columns, 65537 rows
// and lines of 260 bytes) and low enough that a hostile input (/dev/zero, a 10 GB line) fails
// at once with a message naming the limit instead of eating the memory.
struct ReadLimits {
    std::size_t max_line_bytes = std::size_t(1) << 20;  // 1 MiB per line, newline excluded
    std::size_t max_columns = 10000;
    std::size_t max_rows = 10000000;
    std::size_t max_comment_lines = 100000;
};

// A program's own check of the rows while the file is read: the read stops at the first row
// that fails it. rre, for instance, refuses a duplicate level at line 5 of a 200 MB file without
// reading the other 199.99 MB.
class RowCheck {
public:
    virtual ~RowCheck() = default;
    // Once, after the header line: look the columns up (column_index throws InputError for a
    // column the file does not have).
    virtual void begin(const LevelsTable& table) = 0;
    // After each data row is stored: `row` is its index in table.rows (the last one) and
    // table.row_lines[row] its line. Throw InputError(table.source, table.row_lines[row], ...)
    // to stop the read there.
    virtual void check(const LevelsTable& table, std::size_t row) = 0;
};

struct ReadOptions {
    ReadLimits limits;
    std::vector<std::shared_ptr<RowCheck>> row_checks;  // run in order on every row
};

// Each row's cells in `columns` are decimal numbers in the syntax column<Real>() accepts, and
// not nan or inf: the same message as column<Real>(), at the first bad row. (Whether a number
// overflows depends on the type, chosen after the read: column<Real>() checks that.)
std::shared_ptr<RowCheck> check_numbers(std::vector<std::string> columns);

// The column's values (numbers, as check_numbers) are positive and strictly decreasing, no value
// twice, compared exactly as written (compare_decimal): what rre needs of h. Messages, at the
// offending row: "h = 0 is not positive", "duplicate level: h = 2.5e-01 already appears on line 4
// (remove one of the two rows)", "h = 9.0e-01 is not smaller than the previous level's h =
// 5.0e-01 (order the rows from coarse to fine, h strictly decreasing)".
std::shared_ptr<RowCheck> check_strictly_decreasing(std::string column);

// A check from two functions: `begin` may be empty.
std::shared_ptr<RowCheck> row_check(std::function<void(const LevelsTable&)> begin,
                                    std::function<void(const LevelsTable&, std::size_t)> check);

// Parses the structure: comments, the column names (the first line that is not a comment, or a
// "# columns:" comment before it), and rows with as many cells as columns. The header line
// decides the separator: a comma outside double quotes makes the file comma-separated, else a tab
// tab-separated (cells are then the text between separators, blanks around it dropped), else
// cells are runs of non-blank characters. A cell may be a double-quoted string in which "" stands
// for one quote (and the separator is text). A UTF-8 byte
// order mark before the first line is skipped. Throws InputError, at the line, for an empty
// input, a NUL byte, a line, header or table past the limits, a missing or repeated header, a
// header of numbers (a data row where the names should be), a repeated column name, a row of the
// wrong width, a header without rows, and whatever a row check refuses; the first error ends the
// read. Cell contents are otherwise checked later, by column<Real>().
LevelsTable read_levels(std::istream& in, const std::string& source, const ReadOptions& options = {});

// Opens and reads a file; "-" reads standard input. A file that cannot be read is an InputError
// saying why: no such file, permission denied, a directory (standard input too).
LevelsTable read_levels_file(const std::string& path, const ReadOptions& options = {});

// The forms a table can be written in (--format): text is the levels file itself; csv the same
// with commas (comment lines kept, "#"-prefixed); json a list of records, one object per row,
//   [{"#provenance": "...", "#comments": [...], "Np": "8", "h": "1.25e-01", ...}, ...]
// which pandas.read_json(path) loads in one call: every number as a string, so that no digit is
// lost, NA as null (except in the name columns, LevelsWriter::name_columns), text as valid JSON
// whatever bytes it holds (escape.hpp).
enum class TableFormat { text, csv, json };
std::optional<TableFormat> parse_table_format(const std::string& name);
inline const char* table_format_choices() { return "text, csv, json"; }

// Builds a levels file (or any table of the project). `provenance` becomes the first comment line.
// In text and csv, control characters in the provenance, comments and cells are escaped
// (without_line_breaks), so that every comment is one line and every row one line whatever a file
// name or a copied comment holds.
class LevelsWriter {
public:
    LevelsWriter(const std::string& provenance, std::vector<std::string> columns);
    // Comment lines come before the header: none may follow the first row.
    void comment(const std::string& text);
    // Every row must have one cell per column; cells are preformatted (format_real, "NA", integers,
    // words). A cell with a blank or a quote in it is written double-quoted.
    void row(const std::vector<std::string>& cells);
    // Columns whose cells are names, not values: "NA" there is a name and stays text in JSON.
    void name_columns(std::vector<std::string> columns);
    std::string text() const { return render(TableFormat::text); }
    std::string render(TableFormat format) const;

private:
    std::string provenance_;
    std::vector<std::string> comments_;
    std::vector<std::string> columns_;
    std::vector<std::vector<std::string>> rows_;
    std::vector<std::string> name_columns_;
};

}  // namespace levels
