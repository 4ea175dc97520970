// The streaming read: limits, row checks that stop the read, and what the messages say.
#include <catch2/catch.hpp>

#include <fcntl.h>
#include <functional>
#include <streambuf>
#include <sstream>
#include <string>
#include <sys/stat.h>
#include <unistd.h>
#include <vector>

#include "levels_file.hpp"
#include "precision.hpp"

using levels::InputError;

namespace {

// An endless input: `head` once, then line(n) for n = 1, 2, ... forever. Counts the bytes it has
// handed out, so that a test can see how much the reader consumed.
class EndlessInput : public std::streambuf {
public:
    EndlessInput(std::string head, std::function<std::string(long)> line) : pending_(std::move(head)), line_(line) {}
    std::size_t served() const { return served_; }

protected:
    int_type underflow() override {
        while (pending_.empty()) pending_ = line_(++count_);
        current_ = std::move(pending_);
        pending_.clear();
        served_ += current_.size();
        setg(current_.data(), current_.data(), current_.data() + current_.size());
        return traits_type::to_int_type(current_[0]);
    }

private:
    std::string pending_;
    std::string current_;
    std::function<std::string(long)> line_;
    long count_ = 0;
    std::size_t served_ = 0;
};

std::string error_of(std::istream& in, const levels::ReadOptions& options = {}) {
    try {
        (void)levels::read_levels(in, "t.levels", options);
    } catch (const InputError& error) {
        return error.where_and_what();
    }
    return "no error";
}

std::string error_of(const std::string& text, const levels::ReadOptions& options = {}) {
    std::istringstream in(text);
    return error_of(in, options);
}

levels::ReadOptions with_checks(std::vector<std::shared_ptr<levels::RowCheck>> checks) {
    levels::ReadOptions options;
    options.row_checks = std::move(checks);
    return options;
}

// Level n of an endless refinement, h = 2^-n written exactly (5^n / 10^n).
std::string level_row(long n) {
    std::string h = "1";
    for (long i = 0; i < n; ++i) h = std::to_string(std::stol(h) * 5);
    return std::to_string(1L << n) + " " + h + "e-" + std::to_string(n) + " 1.5\n";
}

}  // namespace

TEST_CASE("a row check stops an endless input at the first bad row", "[levels_file][stream]") {
    // Rows 1, 2, 3 (lines 3-5) are levels n = 1, 2, 3; line 6, the fourth row, repeats level 2.
    EndlessInput endless("# endless\nNp h v\n", [](long n) {
        if (n == 4) return level_row(2);
        return level_row(n < 4 ? n : (n % 20) + 5);
    });
    std::istream in(&endless);
    const auto options = with_checks({levels::check_strictly_decreasing("h")});
    CHECK(error_of(in, options) ==
          "t.levels:6: duplicate level: h = 25e-2 already appears on line 4 (remove one of the two rows)");
    // Read in blocks of 64 KiB, nothing near the endless rest.
    CHECK(endless.served() <= std::size_t(1) << 17);
}

TEST_CASE("the strictly decreasing check: positive, no value twice, decreasing", "[levels_file][stream]") {
    const auto options = with_checks({levels::check_strictly_decreasing("h")});
    CHECK(error_of("h v\n0.5 1\n0 1\n", options) == "t.levels:3: h = 0 is not positive");
    CHECK(error_of("h v\n-1e-3 1\n", options) == "t.levels:2: h = -1e-3 is not positive");
    // A value equal to an earlier, not adjacent, level: found by bisection of the rows before.
    CHECK(error_of("h v\n4 1\n2 1\n1 1\n4.000 1\n", options) ==
          "t.levels:5: duplicate level: h = 4.000 already appears on line 2 (remove one of the two rows)");
    CHECK(error_of("h v\n4 1\n2 1\n3 1\n", options) ==
          "t.levels:4: h = 3 is not smaller than the previous level's h = 2 (order the rows from coarse to fine, "
          "h strictly decreasing)");
    CHECK(error_of("h v\n4 1\n2x 1\n", options) == "t.levels:3: column 'h': '2x': not a number");
    CHECK(error_of("h v\n4 1\ninf 1\n", options) == "t.levels:3: column 'h': 'inf': nan or inf is not allowed");
    // Exact: two values that binary128 cannot tell apart are still two levels.
    CHECK(error_of("h v\n1.000000000000000000000000000000000000000002 1\n1.000000000000000000000000000000000000000001 1\n",
                   options) == "no error");
    // A column the file lacks: reported when the header is read, before any row.
    CHECK(error_of("Np v\n1 1\n", options) == "t.levels: no column 'h' (columns are: Np v)");
}

TEST_CASE("check_numbers gives column<Real>()'s message at the first bad row", "[levels_file][stream]") {
    const auto options = with_checks({levels::check_numbers({"h", "v"})});
    CHECK(error_of("h v\n1 2\n3 abc\n", options) == "t.levels:3: column 'v': 'abc': not a number");
    CHECK(error_of("h v\n1 2\n3 -Infinity\n", options) == "t.levels:3: column 'v': '-Infinity': nan or inf is not allowed");
    // Whether a number fits a type is not known during the read: 1e5000 passes here.
    CHECK(error_of("h v\n1 1e5000\n", options) == "no error");
    std::istringstream in("h v\n1 abc\n");
    const auto table = levels::read_levels(in, "t.levels");
    try {
        (void)table.column<levels::float128>("v");
        FAIL("expected an InputError");
    } catch (const InputError& error) {
        CHECK(error.where_and_what() == "t.levels:2: column 'v': 'abc': not a number");
    }
}

TEST_CASE("a check of the program's own stops the read where it throws", "[levels_file][stream]") {
    std::vector<long> seen;
    auto check = levels::row_check(nullptr, [&](const levels::LevelsTable& table, std::size_t row) {
        seen.push_back(table.row_lines[row]);
        if (table.rows[row][0] == "3") throw InputError(table.source, table.row_lines[row], "three is refused");
    });
    EndlessInput endless("a b\n", [](long n) { return std::to_string(n) + " x\n"; });
    std::istream in(&endless);
    CHECK(error_of(in, with_checks({check})) == "t.levels:4: three is refused");
    CHECK(seen == std::vector<long>{2, 3, 4});
}

TEST_CASE("the reader's limits stop hostile input at once, naming the limit", "[levels_file][stream]") {
    SECTION("/dev/zero: NUL bytes") {
        EndlessInput zeros("", [](long) { return std::string(4096, '\0'); });
        std::istream in(&zeros);
        CHECK(error_of(in) == "t.levels:1: the line contains a NUL byte (at byte 1): a levels file is text "
                              "(is this a binary file?)");
        CHECK(zeros.served() <= std::size_t(1) << 17);
    }
    SECTION("a line without end") {
        EndlessInput letters("Np h\n", [](long) { return std::string(4096, '7'); });
        std::istream in(&letters);
        CHECK(error_of(in) == "t.levels:2: the line is longer than the reader's limit of 1048576 bytes (1 MiB) "
                              "(a levels file holds one level per line: is this a levels file?)");
        CHECK(letters.served() <= (std::size_t(1) << 20) + (std::size_t(1) << 17));
    }
    SECTION("rows without end") {
        levels::ReadOptions options;
        options.limits.max_rows = 1000;
        EndlessInput rows("h\n", [](long n) { return std::to_string(n) + "\n"; });
        std::istream in(&rows);
        CHECK(error_of(in, options) == "t.levels:1002: more than 1000 data rows, the reader's limit (split the file)");
    }
    SECTION("comments without end") {
        levels::ReadOptions options;
        options.limits.max_comment_lines = 10;
        EndlessInput comments("", [](long) { return std::string("# again\n"); });
        std::istream in(&comments);
        CHECK(error_of(in, options) ==
              "t.levels:11: more than 10 comment lines, the reader's limit (is this a levels file?)");
    }
}

TEST_CASE("the default limits: 1 MiB lines, 10,000 columns", "[levels_file][stream]") {
    const levels::ReadLimits limits;
    CHECK(limits.max_line_bytes == 1048576);
    CHECK(limits.max_columns == 10000);
    CHECK(limits.max_rows == 10000000);
    CHECK(limits.max_comment_lines == 100000);
    // A line of exactly 1 MiB is read, with "\n" or "\r\n" after it; one byte more is refused.
    const std::string cell(limits.max_line_bytes - 2, '1');
    CHECK(error_of("h\n1 " + cell + "\n") == "t.levels:2: expected 1 columns, got 2");
    CHECK(error_of("h\n1 " + cell + "\r\n") == "t.levels:2: expected 1 columns, got 2");
    CHECK(error_of("h\n1 " + cell + "1\n").find("t.levels:2: the line is longer than") == 0);
    // 10,000 names, all different: accepted (the check is a hash set, linear in the names).
    std::string header;
    std::string row;
    for (int i = 0; i < 10000; ++i) {
        header += "c" + std::to_string(i) + " ";
        row += "1 ";
    }
    std::istringstream wide(header + "\n" + row + "\n");
    CHECK(levels::read_levels(wide, "t.levels").columns.size() == 10000);
    CHECK(error_of(header + "one_more\n" + row + "1\n") ==
          "t.levels:1: 10001 columns, more than the reader's limit of 10000 (is this a levels file?)");
    // A name given twice, far apart: c0 again after c1 ... c9998.
    const std::string last = "c9999 ";
    const std::string header_9999 = header.substr(0, header.size() - last.size());
    CHECK(error_of(header_9999 + "c0\n" + row + "\n") == "t.levels:1: column 'c0' named twice");
}

TEST_CASE("byte-order marks: UTF-8 skipped, UTF-16 named", "[levels_file][stream]") {
    std::istringstream bom("\xEF\xBB\xBF# gen\nNp h\n1 2\n");
    const auto table = levels::read_levels(bom, "t.levels");
    CHECK(table.comments == std::vector<std::string>{" gen"});
    CHECK(table.columns == std::vector<std::string>{"Np", "h"});
    std::istringstream bare_bom("\xEF\xBB\xBFNp h\n1 2\n");
    CHECK(levels::read_levels(bare_bom, "t.levels").columns == std::vector<std::string>{"Np", "h"});
    CHECK(error_of(std::string("\xFF\xFE#\0 \0g\0", 8)) ==
          "t.levels:1: the file starts with a UTF-16 byte-order mark: save it as UTF-8 or ASCII text");
}

TEST_CASE("messages: NUL bytes named, long tokens cut, one line", "[levels_file][stream]") {
    // The NUL in the middle of a token: named, and nothing after it is lost from the message.
    CHECK(error_of(std::string("h v\n1 1.648\0x\n", 14)) ==
          "t.levels:2: the line contains a NUL byte (at byte 8): a levels file is text (is this a binary file?)");
    // A 500,000-byte bad token: its first 40 bytes and its length.
    const std::string token = "1.6" + std::string(499997, 'x');
    std::istringstream in("h v\n1 " + token + "\n");
    const auto table = levels::read_levels(in, "t.levels");
    try {
        (void)table.column<double>("v");
        FAIL("expected an InputError");
    } catch (const InputError& error) {
        // 40 bytes kept: "1.6" and 37 of the x.
        CHECK(error.where_and_what() ==
              "t.levels:2: column 'v': '1.6" + std::string(37, 'x') + "'... (500000 bytes): not a number");
    }
    // A missing column among many: the list is cut too.
    std::string header;
    for (int i = 0; i < 30; ++i) header += "c" + std::to_string(i) + " ";
    std::string row;
    for (int i = 0; i < 30; ++i) row += "1 ";
    std::istringstream many(header + "\n" + row + "\n");
    const auto wide = levels::read_levels(many, "t.levels");
    try {
        (void)wide.column_index("psi_mid");
        FAIL("expected an InputError");
    } catch (const InputError& error) {
        CHECK(error.where_and_what() ==
              "t.levels: no column 'psi_mid' (columns are: c0 c1 c2 c3 c4 c5 c6 c7 c8 c9 c10 c11 c12 c13 c14 c15 "
              "c16 c17 c18 c19 ... (30 columns))");
    }
}

TEST_CASE("the writer escapes control characters: every comment and row is one line", "[levels_file]") {
    levels::LevelsWriter writer("rre data/a\nb.levels; type float128", {"id", "text"});
    writer.comment("input: a\rb\x01");
    writer.row({"1", "two\nlines"});
    writer.row({"2", "a\tb"});
    CHECK(writer.text() == "# rre data/a\\nb.levels; type float128\n# input: a\\rb\\x01\nid text\n"
                           "1 two\\nlines\n2 \"a\tb\"\n");
    // JSON keeps every character (its strings escape them).
    CHECK(writer.render(levels::TableFormat::json).find("\"rre data/a\\u000ab.levels; type float128\"") !=
          std::string::npos);
}

TEST_CASE("rows are stored compactly and read like vectors of strings", "[levels_file][rows]") {
    std::istringstream in("a b c\n1 \"x y\" 3\n4 5 666666666666666666666666666666\n");
    const auto table = levels::read_levels(in, "t.levels");
    CHECK(table.rows == std::vector<std::vector<std::string>>{{"1", "x y", "3"},
                                                               {"4", "5", "666666666666666666666666666666"}});
    const std::string copy = table.rows[1][2];
    CHECK(copy == "666666666666666666666666666666");
    // A cell's c_str() is one stable pointer into the table, NUL-terminated.
    const char* text = table.rows.cell(1, 2).c_str();
    CHECK(text == table.rows[1].cell(2).c_str());
    CHECK(std::string(text) == copy);
    std::vector<std::string> cells;
    for (const auto& cell : table.rows.back()) cells.push_back(cell);
    CHECK(cells == std::vector<std::string>{"4", "5", "666666666666666666666666666666"});
    const levels::Rows copied = table.rows;
    CHECK(copied == table.rows);
    levels::Rows rows;
    rows.push_back(std::vector<std::string>{"p", "q"});
    rows.push_back(std::vector<std::string>{"r", "s"});
    rows.pop_back();
    CHECK(rows == std::vector<std::vector<std::string>>{{"p", "q"}});
    CHECK_THROWS_AS(rows.push_back(std::vector<std::string>{"one"}), std::logic_error);
}

TEST_CASE("read_levels_file says why a file cannot be read", "[levels_file][files]") {
    char directory[] = "/tmp/format_tests.XXXXXX";
    REQUIRE(::mkdtemp(directory) != nullptr);
    const std::string dir = directory;
    const auto error_of_file = [](const std::string& path) {
        try {
            (void)levels::read_levels_file(path);
        } catch (const InputError& error) {
            return error.where_and_what();
        }
        return std::string("no error");
    };
    CHECK(error_of_file(dir + "/missing.levels") == dir + "/missing.levels: cannot open file: No such file or directory (check the path)");
    CHECK(error_of_file(dir) == dir + ": is a directory, not a levels file (name a file in it)");
    CHECK(error_of_file(dir + "/missing.levels/x") == dir + "/missing.levels/x: cannot open file: No such file or directory (check the path)");
    const std::string file = dir + "/x.levels";
    {
        const int fd = ::open(file.c_str(), O_WRONLY | O_CREAT, 0600);
        REQUIRE(fd >= 0);
        REQUIRE(::write(fd, "h\n1\n", 4) == 4);
        ::close(fd);
    }
    CHECK(error_of_file(file + "/y") == file + "/y: cannot open file: a part of the path is not a directory (check "
                                               "the path)");
    // Standard input that is a directory (`rre - < data`).
    const int saved = ::dup(0);
    const int dir_fd = ::open(dir.c_str(), O_RDONLY);
    REQUIRE(dir_fd >= 0);
    ::dup2(dir_fd, 0);
    const std::string stdin_error = error_of_file("-");
    ::dup2(saved, 0);
    ::close(saved);
    ::close(dir_fd);
    CHECK(stdin_error == "<stdin>: standard input is a directory (pipe a levels file in, or name the file)");
    if (::geteuid() != 0) {  // root reads a file of mode 0000; the CLI test covers it as another user
        ::chmod(file.c_str(), 0);
        CHECK(error_of_file(file) == file + ": cannot open file: permission denied (check the permissions of the "
                                            "file and its directories)");
    }
    ::unlink(file.c_str());
    ::rmdir(dir.c_str());
}
