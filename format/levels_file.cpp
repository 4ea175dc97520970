#include "levels_file.hpp"

#include <algorithm>
#include <cerrno>
#include <cstdio>
#include <cstring>
#include <fcntl.h>
#include <istream>
#include <limits>
#include <stdexcept>
#include <sys/stat.h>
#include <unistd.h>
#include <unordered_set>

#include "format/decimal.hpp"
#include "format/escape.hpp"
#include "format/table_text.hpp"

namespace levels {

// --- Rows -----------------------------------------------------------------------------------

char* Rows::reserve(std::size_t bytes, Place& place) {
    if (bytes > std::numeric_limits<std::uint32_t>::max())
        throw std::length_error("levels::Rows: a row of more than 4 GiB");
    if (blocks_.empty() || blocks_.back().capacity() - blocks_.back().size() < bytes) {
        if (blocks_.size() >= std::numeric_limits<std::uint32_t>::max())
            throw std::length_error("levels::Rows: too many blocks");
        blocks_.emplace_back();
        blocks_.back().reserve(std::max(block_bytes, bytes));
    }
    std::string& block = blocks_.back();
    place.block = static_cast<std::uint32_t>(blocks_.size() - 1);
    place.offset = static_cast<std::uint32_t>(block.size());
    // Within the reserved capacity: the block's text never moves.
    block.resize(block.size() + bytes);
    return block.data() + place.offset;
}

void Rows::push_back(const std::vector<std::string_view>& cells) {
    if (places_.empty() && ends_.empty()) width_ = cells.size();
    if (cells.size() != width_) throw std::logic_error("levels::Rows: a row of another width");
    std::size_t bytes = 0;
    for (const auto cell : cells) {
        if (cell.find('\0') != std::string_view::npos) throw std::logic_error("levels::Rows: a NUL in a cell");
        bytes += cell.size() + 1;
    }
    Place place{};
    char* out = reserve(bytes, place);
    std::size_t end = 0;
    for (const auto cell : cells) {
        std::memcpy(out + end, cell.data(), cell.size());
        end += cell.size();
        out[end] = '\0';
        ends_.push_back(static_cast<std::uint32_t>(end));
        ++end;
    }
    places_.push_back(place);
}

void Rows::push_back(const std::vector<std::string>& cells) {
    push_back(std::vector<std::string_view>(cells.begin(), cells.end()));
}

void Rows::pop_back() {
    if (places_.empty()) return;
    const Place place = places_.back();
    places_.pop_back();
    ends_.resize(ends_.size() - width_);
    blocks_[place.block].resize(place.offset);
}

Cell Rows::cell(std::size_t r, std::size_t k) const {
    const Place& place = places_[r];
    const char* start = blocks_[place.block].data() + place.offset;
    const std::size_t first = r * width_;
    const std::size_t begin = k == 0 ? 0 : ends_[first + k - 1] + 1;
    return Cell(start + begin, ends_[first + k] - begin);
}

std::string Rows::Row::at(std::size_t k) const {
    if (k >= size()) throw std::out_of_range("levels::Rows::Row::at: no cell " + std::to_string(k));
    return (*this)[k];
}

std::vector<std::string> Rows::Row::strings() const {
    std::vector<std::string> out;
    out.reserve(size());
    for (std::size_t k = 0; k < size(); ++k) out.push_back((*this)[k]);
    return out;
}

bool operator==(const Rows& a, const Rows& b) {
    if (a.size() != b.size()) return false;
    if (a.empty()) return true;
    if (a.width_ != b.width_) return false;
    for (std::size_t r = 0; r < a.size(); ++r)
        for (std::size_t k = 0; k < a.width_; ++k)
            if (std::string_view(a.cell(r, k)) != std::string_view(b.cell(r, k))) return false;
    return true;
}

bool operator==(const Rows& a, const std::vector<std::vector<std::string>>& b) {
    if (a.size() != b.size()) return false;
    for (std::size_t r = 0; r < a.size(); ++r) {
        if (b[r].size() != a.width_) return false;
        for (std::size_t k = 0; k < a.width_; ++k)
            if (std::string_view(a.cell(r, k)) != b[r][k]) return false;
    }
    return true;
}

namespace {

// --- Reading lines ------------------------------------------------------------------------

// Where the bytes come from: a file descriptor (files, standard input) or an istream (tests,
// callers that hold the text).
class ByteSource {
public:
    virtual ~ByteSource() = default;
    // Up to `size` bytes into `buffer`; 0 at the end of the input.
    virtual std::size_t read(char* buffer, std::size_t size) = 0;
};

class StreamSource : public ByteSource {
public:
    StreamSource(std::istream& in, const std::string& source) : in_(in), source_(source) {}
    std::size_t read(char* buffer, std::size_t size) override {
        if (!in_) return 0;
        in_.read(buffer, static_cast<std::streamsize>(size));
        if (in_.bad()) throw InputError(source_, 0, "read error");
        return static_cast<std::size_t>(in_.gcount());
    }

private:
    std::istream& in_;
    const std::string& source_;
};

class DescriptorSource : public ByteSource {
public:
    DescriptorSource(int fd, const std::string& source) : fd_(fd), source_(source) {}
    std::size_t read(char* buffer, std::size_t size) override {
        while (true) {
            const ssize_t got = ::read(fd_, buffer, size);
            if (got >= 0) return static_cast<std::size_t>(got);
            if (errno == EINTR) continue;
            throw InputError(source_, 0, std::string("read error: ") + std::strerror(errno));
        }
    }

private:
    int fd_;
    const std::string& source_;
};

// What can stop a line before the parser sees it; the reader turns it into an InputError at the
// line's number.
struct LineTooLong {};
struct NulByte {
    std::size_t column;  // 1-based byte position in the line
};

// Splits the input into lines ('\n' ends one; the last may lack it), at most `max_bytes` bytes
// each, and stops at the first NUL byte: neither /dev/zero nor a 10 GB line gets buffered.
// peek() and skip() come before the first next().
class LineReader {
public:
    LineReader(ByteSource& source, std::size_t max_bytes) : source_(source), max_bytes_(max_bytes) {}

    // The next line without its '\n'; false at the end of the input.
    bool next(std::string& line) {
        line.clear();
        bool any = false;
        while (true) {
            if (position_ == filled_) {
                filled_ = source_.read(buffer_, sizeof buffer_);
                position_ = 0;
                if (filled_ == 0) {
                    if (any) check_length(line);
                    return any;
                }
            }
            any = true;
            const char* start = buffer_ + position_;
            const std::size_t available = filled_ - position_;
            const void* newline = std::memchr(start, '\n', available);
            const std::size_t take =
                newline ? static_cast<std::size_t>(static_cast<const char*>(newline) - start) : available;
            if (const void* nul = std::memchr(start, '\0', take))
                throw NulByte{line.size() + static_cast<std::size_t>(static_cast<const char*>(nul) - start) + 1};
            // One byte of slack for the '\r' of a CRLF line ending, checked when the line is whole.
            if (line.size() + take > max_bytes_ + 1) throw LineTooLong{};
            line.append(start, take);
            position_ += take;
            if (newline) {
                ++position_;
                check_length(line);
                return true;
            }
        }
    }

    // The first bytes of the input, before any line is read (for a byte-order mark).
    std::string_view peek(std::size_t count) {
        while (filled_ < count) {
            const std::size_t got = source_.read(buffer_ + filled_, sizeof buffer_ - filled_);
            if (got == 0) break;
            filled_ += got;
        }
        return std::string_view(buffer_, std::min(count, filled_));
    }
    void skip(std::size_t count) { position_ += count; }

private:
    ByteSource& source_;
    std::size_t max_bytes_;
    char buffer_[1 << 16];
    std::size_t position_ = 0;
    std::size_t filled_ = 0;

    // The limit counts the line's own bytes, not its line ending ("\n" or "\r\n").
    void check_length(const std::string& line) const {
        const std::size_t ending = !line.empty() && line.back() == '\r' ? 1 : 0;
        if (line.size() - ending > max_bytes_) throw LineTooLong{};
    }
};

// The characters std::isspace accepts in the C locale: blank lines, comment detection and the
// splitting of rows into cells must all agree on what a blank is.
constexpr const char* blanks = " \t\n\v\f\r";

bool is_blank_char(char c) { return std::isspace(static_cast<unsigned char>(c)) != 0; }

bool is_blank(const std::string& line) { return std::all_of(line.begin(), line.end(), is_blank_char); }

// The double-quoted cell that starts at line[i] (a '"'), "" inside standing for one quote: its
// text is appended to `text`; returns the position after the closing quote.
std::size_t read_quoted(std::string_view line, std::size_t i, std::string& text, const std::string& source,
                        long line_number) {
    ++i;
    while (true) {
        if (i == line.size()) throw InputError(source, line_number, "a quoted cell is not closed (add the closing \")");
        if (line[i] == '"') {
            if (i + 1 < line.size() && line[i + 1] == '"') {
                text += '"';
                i += 2;
                continue;
            }
            return i + 1;
        }
        text += line[i++];
    }
}

// The cells of a line: runs of non-blanks, or double-quoted strings ("" is one quote inside).
// Cell texts go into `text`, their (offset, length) into `spans`.
void split_blank_separated(std::string_view line, std::string& text,
                           std::vector<std::pair<std::size_t, std::size_t>>& spans, const std::string& source,
                           long line_number) {
    text.clear();
    spans.clear();
    std::size_t i = 0;
    while (true) {
        while (i < line.size() && is_blank_char(line[i])) ++i;
        if (i == line.size()) return;
        const std::size_t start = text.size();
        if (line[i] == '"') {
            i = read_quoted(line, i, text, source, line_number);
            if (i < line.size() && !is_blank_char(line[i]))
                throw InputError(source, line_number, "a quoted cell must be followed by a blank");
        } else {
            const std::size_t end = std::find_if(line.begin() + static_cast<std::ptrdiff_t>(i), line.end(), is_blank_char) -
                                    line.begin();
            text.append(line.substr(i, end - i));
            i = end;
        }
        spans.emplace_back(start, text.size() - start);
    }
}

// The cells of a comma- or tab-separated line: the text between separators, blanks around it
// dropped, or a double-quoted string ("" is one quote inside) in which the separator is text.
// An empty field is an empty cell.
void split_at(char separator, std::string_view line, std::string& text,
              std::vector<std::pair<std::size_t, std::size_t>>& spans, const std::string& source, long line_number) {
    text.clear();
    spans.clear();
    const auto is_pad = [separator](char c) { return c != separator && is_blank_char(c); };
    std::size_t i = 0;
    while (true) {
        while (i < line.size() && is_pad(line[i])) ++i;
        const std::size_t start = text.size();
        if (i < line.size() && line[i] == '"') {
            i = read_quoted(line, i, text, source, line_number);
            while (i < line.size() && is_pad(line[i])) ++i;
            if (i < line.size() && line[i] != separator)
                throw InputError(source, line_number,
                                 std::string("a quoted cell must be followed by the separator ") +
                                     (separator == ',' ? "','" : "(a tab)"));
        } else {
            std::size_t end = i;
            while (end < line.size() && line[end] != separator) ++end;
            std::size_t last = end;
            while (last > i && is_pad(line[last - 1])) --last;
            text.append(line.substr(i, last - i));
            i = end;
        }
        spans.emplace_back(start, text.size() - start);
        if (i == line.size()) return;
        ++i;  // the separator
    }
}

// How the header line separates its names: a comma outside double quotes makes the file
// comma-separated, else a tab makes it tab-separated, else cells are separated by blanks.
char detect_separator(std::string_view line) {
    bool quoted = false, tab = false;
    for (const char c : line) {
        if (c == '"') quoted = !quoted;
        if (quoted) continue;
        if (c == ',') return ',';
        if (c == '\t') tab = true;
    }
    return tab ? '\t' : ' ';
}

void split_cells(char separator, std::string_view line, std::string& text,
                 std::vector<std::pair<std::size_t, std::size_t>>& spans, const std::string& source, long line_number) {
    if (separator == ' ')
        split_blank_separated(line, text, spans, source, line_number);
    else
        split_at(separator, line, text, spans, source, line_number);
}

void split_cells(std::string_view line, std::string& text, std::vector<std::pair<std::size_t, std::size_t>>& spans,
                 const std::string& source, long line_number) {
    split_blank_separated(line, text, spans, source, line_number);
}

std::vector<std::string> cell_strings(const std::string& text,
                                      const std::vector<std::pair<std::size_t, std::size_t>>& spans) {
    std::vector<std::string> out;
    out.reserve(spans.size());
    for (const auto& [start, length] : spans) out.push_back(text.substr(start, length));
    return out;
}

// "   columns:  Np h" -> the text after the colon.
std::optional<std::string_view> columns_comment(std::string_view comment) {
    const std::string_view key = "columns:";
    const std::size_t start = comment.find_first_not_of(blanks);
    if (start == std::string_view::npos || comment.substr(start, key.size()) != key) return std::nullopt;
    return comment.substr(start + key.size());
}

// A header whose every name reads as a number is a data row in the place of the header.
bool all_numbers(const std::vector<std::string>& cells) {
    return std::all_of(cells.begin(), cells.end(), [](const std::string& cell) { return scan_number(cell).valid; });
}

// Linear in the number of names: a hash set of the names seen.
void check_names(const std::vector<std::string>& names, const ReadLimits& limits, const std::string& source,
                 long line_number) {
    if (names.size() > limits.max_columns)
        throw InputError(source, line_number,
                         std::to_string(names.size()) + " columns, more than the reader's limit of " +
                             std::to_string(limits.max_columns) + " (is this a levels file?)");
    std::unordered_set<std::string_view> seen;
    seen.reserve(names.size());
    for (const auto& name : names)
        if (!seen.insert(name).second) throw InputError(source, line_number, "column " + quoted_token(name) + " named twice");
}

// Why a row of another width may be a question of the separator.
std::string separator_note(char separator) {
    if (separator == ',') return " (read as comma-separated: the header line has a comma)";
    if (separator == '\t') return " (read as tab-separated: the header line has a tab)";
    return "";
}

std::string megabytes_note(std::size_t bytes) {
    if (bytes % (std::size_t(1) << 20) == 0) return " (" + std::to_string(bytes >> 20) + " MiB)";
    return "";
}

// The structure of a levels file, read line by line from `bytes`.
LevelsTable read_table(ByteSource& bytes, const std::string& source, const ReadOptions& options) {
    const ReadLimits& limits = options.limits;
    LevelsTable table;
    table.source = source;
    LineReader reader(bytes, limits.max_line_bytes);
    // A UTF-8 byte-order mark (Windows editors write one) is not part of the first line.
    const std::string_view head = reader.peek(3);
    if (head == "\xEF\xBB\xBF") reader.skip(3);
    if (head.size() >= 2 && (head.substr(0, 2) == "\xFF\xFE" || head.substr(0, 2) == "\xFE\xFF"))
        throw InputError(source, 1,
                         "the file starts with a UTF-16 byte-order mark: save it as UTF-8 or ASCII text");
    bool have_columns = false;
    long line_number = 0;
    std::string line;
    std::string cell_text;
    std::vector<std::pair<std::size_t, std::size_t>> spans;
    std::vector<std::string_view> views;
    const auto set_columns = [&](std::vector<std::string> names) {
        check_names(names, limits, source, line_number);
        table.columns = std::move(names);
        have_columns = true;
        for (const auto& check : options.row_checks) check->begin(table);
    };
    while (true) {
        try {
            if (!reader.next(line)) break;
        } catch (const LineTooLong&) {
            throw InputError(source, line_number + 1,
                             "the line is longer than the reader's limit of " + std::to_string(limits.max_line_bytes) +
                                 " bytes" + megabytes_note(limits.max_line_bytes) +
                                 " (a levels file holds one level per line: is this a levels file?)");
        } catch (const NulByte& nul) {
            throw InputError(source, line_number + 1,
                             "the line contains a NUL byte (at byte " + std::to_string(nul.column) +
                                 "): a levels file is text (is this a binary file?)");
        }
        ++line_number;
        if (!line.empty() && line.back() == '\r') line.pop_back();
        if (is_blank(line)) continue;
        const std::size_t first = line.find_first_not_of(blanks);
        if (line[first] == '#') {
            const std::string_view comment = std::string_view(line).substr(first + 1);
            if (const auto names_text = columns_comment(comment)) {
                if (have_columns) throw InputError(source, line_number, "a second header ('# columns:' line)");
                split_cells(*names_text, cell_text, spans, source, line_number);
                if (spans.empty()) throw InputError(source, line_number, "'# columns:' names no column");
                std::vector<std::string> names = cell_strings(cell_text, spans);
                // Written back, such names would be a header line of numbers, which is refused below.
                if (all_numbers(names))
                    throw InputError(source, line_number, "'# columns:' names only numbers (name the columns, e.g. 'Np h psi_mid')");
                set_columns(std::move(names));
            } else {
                if (table.comments.size() == limits.max_comment_lines)
                    throw InputError(source, line_number,
                                     "more than " + std::to_string(limits.max_comment_lines) +
                                         " comment lines, the reader's limit (is this a levels file?)");
                table.comments.emplace_back(comment);
            }
            continue;
        }
        if (!have_columns) table.separator = detect_separator(line);
        split_cells(table.separator, line, cell_text, spans, source, line_number);
        if (!have_columns) {
            std::vector<std::string> names = cell_strings(cell_text, spans);
            if (all_numbers(names))
                throw InputError(source, line_number,
                                 "a row of numbers where the header should be (start the table with a line "
                                 "naming the columns, e.g. 'Np h psi_mid')");
            set_columns(std::move(names));
            continue;
        }
        if (spans.size() != table.columns.size())
            throw InputError(source, line_number,
                             "expected " + std::to_string(table.columns.size()) + " columns, got " +
                                 std::to_string(spans.size()) + separator_note(table.separator));
        if (table.rows.size() == limits.max_rows)
            throw InputError(source, line_number,
                             "more than " + std::to_string(limits.max_rows) +
                                 " data rows, the reader's limit (split the file)");
        views.clear();
        for (const auto& [start, length] : spans) views.emplace_back(cell_text.data() + start, length);
        table.rows.push_back(views);
        table.row_lines.push_back(line_number);
        for (const auto& check : options.row_checks) check->check(table, table.rows.size() - 1);
    }
    if (line_number == 0) throw InputError(source, 0, "empty input: expected a levels file");
    if (!have_columns) throw InputError(source, 0, "no header line naming the columns");
    if (table.rows.empty()) throw InputError(source, 0, "header but no data rows");
    return table;
}

// --- Row checks -----------------------------------------------------------------------------

NumberProblem syntax_problem(std::string_view token) {
    const NumberSyntax syntax = scan_number(token);
    if (syntax.names_non_finite) return NumberProblem::not_finite;
    if (!syntax.valid) return NumberProblem::not_a_number;
    return NumberProblem::none;
}

class NumbersCheck : public RowCheck {
public:
    explicit NumbersCheck(std::vector<std::string> columns) : columns_(std::move(columns)) {}
    void begin(const LevelsTable& table) override {
        indices_.clear();
        for (const auto& name : columns_) indices_.push_back(table.column_index(name));
    }
    void check(const LevelsTable& table, std::size_t row) override {
        for (std::size_t i = 0; i < columns_.size(); ++i) {
            const Cell cell = table.rows.cell(row, indices_[i]);
            const NumberProblem problem = syntax_problem(cell);
            if (problem != NumberProblem::none) table.throw_bad_number(row, columns_[i], cell, problem);
        }
    }

private:
    std::vector<std::string> columns_;
    std::vector<std::size_t> indices_;
};

class DecreasingCheck : public RowCheck {
public:
    explicit DecreasingCheck(std::string column) : column_(std::move(column)) {}
    void begin(const LevelsTable& table) override { index_ = table.column_index(column_); }
    void check(const LevelsTable& table, std::size_t row) override {
        const Cell value = table.rows.cell(row, index_);
        const NumberProblem problem = syntax_problem(value);
        if (problem != NumberProblem::none) table.throw_bad_number(row, column_, value, problem);
        const std::string shown = column_ + " = " + shown_token(value);
        if (*compare_decimal(value, "0") <= 0)
            throw InputError(table.source, table.row_lines[row], shown + " is not positive");
        if (row == 0) return;
        const Cell previous = table.rows.cell(row - 1, index_);
        if (*compare_decimal(value, previous) < 0) return;
        // The rows before are strictly decreasing: a value seen before is found by bisection.
        std::size_t low = 0;
        std::size_t high = row;
        while (low < high) {
            const std::size_t middle = low + (high - low) / 2;
            const int order = *compare_decimal(table.rows.cell(middle, index_), value);
            if (order == 0)
                throw InputError(table.source, table.row_lines[row],
                                 "duplicate level: " + shown + " already appears on line " +
                                     std::to_string(table.row_lines[middle]) + " (remove one of the two rows)");
            if (order > 0)
                low = middle + 1;
            else
                high = middle;
        }
        throw InputError(table.source, table.row_lines[row],
                         shown + " is not smaller than the previous level's " + column_ + " = " +
                             shown_token(previous) + " (order the rows from coarse to fine, " + column_ +
                             " strictly decreasing)");
    }

private:
    std::string column_;
    std::size_t index_ = 0;
};

class FunctionCheck : public RowCheck {
public:
    FunctionCheck(std::function<void(const LevelsTable&)> begin,
                  std::function<void(const LevelsTable&, std::size_t)> check)
        : begin_(std::move(begin)), check_(std::move(check)) {}
    void begin(const LevelsTable& table) override {
        if (begin_) begin_(table);
    }
    void check(const LevelsTable& table, std::size_t row) override { check_(table, row); }

private:
    std::function<void(const LevelsTable&)> begin_;
    std::function<void(const LevelsTable&, std::size_t)> check_;
};

// --- Writing --------------------------------------------------------------------------------

bool has_control(std::string_view text) {
    return std::any_of(text.begin(), text.end(), [](char c) {
        const auto byte = static_cast<unsigned char>(c);
        return (byte < 0x20 && c != '\t') || byte == 0x7f;
    });
}

std::string one_line_text(const std::string& text) { return has_control(text) ? without_line_breaks(text) : text; }

std::string text_cell(const std::string& raw) { return table_cell(one_line_text(raw)); }

std::string csv_cell(const std::string& raw) {
    const std::string cell = one_line_text(raw);
    const bool plain = !cell.empty() && cell.front() != '#' &&
                       std::none_of(cell.begin(), cell.end(), [](char c) {
                           return c == ',' || c == '"' || c == '\n' || c == '\r' || c == ' ' || c == '\t';
                       });
    return plain ? cell : quoted_text(cell, '"');
}

// The columns for a message: every name up to a point, then how many there are.
std::string column_list(const std::vector<std::string>& columns) {
    constexpr std::size_t shown_columns = 20;
    std::string out;
    for (std::size_t i = 0; i < columns.size() && i < shown_columns; ++i)
        out += (i ? " " : "") + shown_token(columns[i]);
    if (columns.size() > shown_columns) out += " ... (" + std::to_string(columns.size()) + " columns)";
    return out;
}

}  // namespace

// --- LevelsTable ------------------------------------------------------------------------------

std::size_t LevelsTable::column_index(const std::string& name) const {
    const auto found = std::find(columns.begin(), columns.end(), name);
    if (found == columns.end())
        throw InputError(source, 0, "no column " + quoted_token(name) + " (columns are: " + column_list(columns) + ")");
    return static_cast<std::size_t>(found - columns.begin());
}

bool LevelsTable::has_column(const std::string& name) const {
    return std::find(columns.begin(), columns.end(), name) != columns.end();
}

int LevelsTable::max_significant_digits(const std::string& name) const {
    const std::size_t index = column_index(name);
    int digits = 0;
    for (std::size_t r = 0; r < rows.size(); ++r)
        digits = std::max(digits, scan_number(rows.cell(r, index)).significant_digits);
    return digits;
}

void LevelsTable::throw_bad_number(std::size_t row, const std::string& column, std::string_view token,
                                   NumberProblem problem) const {
    throw InputError(source, row < row_lines.size() ? row_lines[row] : 0,
                     "column " + quoted_token(column) + ": " + quoted_token(token) + ": " + describe(problem));
}

std::shared_ptr<RowCheck> check_numbers(std::vector<std::string> columns) {
    return std::make_shared<NumbersCheck>(std::move(columns));
}

std::shared_ptr<RowCheck> check_strictly_decreasing(std::string column) {
    return std::make_shared<DecreasingCheck>(std::move(column));
}

std::shared_ptr<RowCheck> row_check(std::function<void(const LevelsTable&)> begin,
                                    std::function<void(const LevelsTable&, std::size_t)> check) {
    return std::make_shared<FunctionCheck>(std::move(begin), std::move(check));
}

LevelsTable read_levels(std::istream& in, const std::string& source, const ReadOptions& options) {
    StreamSource bytes(in, source);
    return read_table(bytes, source, options);
}

namespace {

// Closes the descriptor on every path out of read_levels_file.
struct Descriptor {
    int fd;
    ~Descriptor() {
        if (fd >= 0) ::close(fd);
    }
};

std::string open_problem(int error) {
    switch (error) {
        case ENOENT: return std::string("cannot open file: ") + std::strerror(error) + " (check the path)";
        case EACCES:
        case EPERM: return "cannot open file: permission denied (check the permissions of the file and its directories)";
        case ENOTDIR: return "cannot open file: a part of the path is not a directory (check the path)";
        default: return std::string("cannot open file: ") + std::strerror(error);
    }
}

}  // namespace

LevelsTable read_levels_file(const std::string& path, const ReadOptions& options) {
    struct stat status {};
    if (path == "-") {
        if (::fstat(STDIN_FILENO, &status) == 0 && S_ISDIR(status.st_mode))
            throw InputError("", 0, "standard input is a directory (pipe a levels file in, or name the file)");
        DescriptorSource bytes(STDIN_FILENO, "");
        return read_table(bytes, "", options);
    }
    const Descriptor file{::open(path.c_str(), O_RDONLY | O_CLOEXEC | O_NOCTTY)};
    if (file.fd < 0) throw InputError(path, 0, open_problem(errno));
    if (::fstat(file.fd, &status) == 0 && S_ISDIR(status.st_mode))
        throw InputError(path, 0, "is a directory, not a levels file (name a file in it)");
    DescriptorSource bytes(file.fd, path);
    return read_table(bytes, path, options);
}

// --- LevelsWriter -----------------------------------------------------------------------------

std::optional<TableFormat> parse_table_format(const std::string& name) {
    if (name == "text") return TableFormat::text;
    if (name == "csv") return TableFormat::csv;
    if (name == "json") return TableFormat::json;
    return std::nullopt;
}

LevelsWriter::LevelsWriter(const std::string& provenance, std::vector<std::string> columns)
    : provenance_(provenance), columns_(std::move(columns)) {}

void LevelsWriter::comment(const std::string& text) {
    if (!rows_.empty()) throw std::logic_error("LevelsWriter: comment after the rows began");
    comments_.push_back(text);
}

void LevelsWriter::name_columns(std::vector<std::string> columns) { name_columns_ = std::move(columns); }

void LevelsWriter::row(const std::vector<std::string>& cells) {
    if (cells.size() != columns_.size()) throw std::logic_error("LevelsWriter: row width differs from columns");
    rows_.push_back(cells);
}

std::string LevelsWriter::render(TableFormat format) const {
    std::string out;
    if (format == TableFormat::json) {
        // Records: one object per row, so that pandas.read_json(path) and jsonlite::fromJSON(path)
        // load the table in one call; the provenance and the comments go with every record under
        // "#provenance" and "#comments" (a name no header of ours uses), so that no record is
        // without its origin. A cell of a name column is its text; NA elsewhere is null.
        std::string meta = "\"#provenance\": " + json_string(provenance_) + ", \"#comments\": [";
        for (std::size_t i = 0; i < comments_.size(); ++i) meta += (i ? ", " : "") + json_string(comments_[i]);
        meta += "]";
        std::vector<std::string> keys;
        std::vector<bool> names;
        for (const auto& column : columns_) {
            keys.push_back(json_string(column) + ": ");
            names.push_back(std::find(name_columns_.begin(), name_columns_.end(), column) != name_columns_.end());
        }
        out = "[";
        for (std::size_t r = 0; r < rows_.size(); ++r) {
            out += r ? ",\n  {" : "\n  {";
            out += meta;
            for (std::size_t i = 0; i < rows_[r].size(); ++i)
                out += ", " + keys[i] +
                       (rows_[r][i] == "NA" && !names[i] ? std::string("null") : json_string(rows_[r][i]));
            out += "}";
        }
        out += rows_.empty() ? "]\n" : "\n]\n";
        return out;
    }
    const bool csv = format == TableFormat::csv;
    const char* separator = csv ? "," : " ";
    const auto cell = [csv](const std::string& text) { return csv ? csv_cell(text) : text_cell(text); };
    out += "# " + one_line_text(provenance_) + "\n";
    for (const auto& comment : comments_) out += "# " + one_line_text(comment) + "\n";
    for (std::size_t i = 0; i < columns_.size(); ++i) out += (i ? separator : "") + cell(columns_[i]);
    out += "\n";
    for (const auto& row : rows_) {
        for (std::size_t i = 0; i < row.size(); ++i) out += (i ? separator : "") + cell(row[i]);
        out += "\n";
    }
    return out;
}

}  // namespace levels
