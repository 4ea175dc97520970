// rre for a user's own files: the digits it prints (the input's own text at m = 0, no digit of a
// wider type), the one-line summary and when it is chosen, comma- and tab-separated input, h from
// --spacing or --cells, rows in any order, and the provenance that re-runs as written.
#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>
#include <sstream>
#include <string>
#include <vector>

#include "decimal.hpp"
#include "levels_file.hpp"
#include "program_harness.hpp"
#include "rre_app.hpp"

using testing::run_rre;
using testing::lines_of;
using testing::words;

namespace {


// The data rows of a text output (after the comments and the header).
std::vector<std::vector<std::string>> rows_of(const std::string& out) {
    std::istringstream in(out);
    const levels::LevelsTable table = levels::read_levels(in, "out");
    std::vector<std::vector<std::string>> rows;
    for (const auto& row : table.rows) rows.push_back(row.strings());
    return rows;
}

std::string run_with(const std::vector<std::string>& arguments, const std::string& text, bool terminal = false) {
    rre::Options options = rre::parse_command_line(arguments);
    options.terminal = terminal;
    std::istringstream in(text);
    return rre::run(options, levels::read_levels(in, "t.levels"));
}

// Significant digits of a number's text (scan_number's count).
int digits_of(const std::string& token) { return levels::scan_number(token).significant_digits; }

// v on four levels, written with `digits` significant digits: the m = 0 rows must give back each
// token of the input exactly (the oracle is the input text itself).
void check_m0_echo(const std::vector<std::string>& values) {
    std::string text = "# digits test\nNp h v\n";
    const char* h[] = {"0.5", "0.25", "0.125", "0.0625"};
    for (std::size_t g = 0; g < values.size(); ++g)
        text += std::to_string(2 << g) + " " + h[g] + " " + values[g] + "\n";
    const auto rows = rows_of(run_rre("--var v --max-m 1", text));
    std::vector<std::string> m0, spacing;
    for (const auto& row : rows)
        if (row[2] == "0") {
            m0.push_back(row[3]);
            spacing.push_back(row[1]);
        }
    CHECK(m0 == values);
    CHECK(spacing == std::vector<std::string>(h, h + 4));
}

}  // namespace

TEST_CASE("m = 0 prints the input's own digits: 17, 36 and 60 significant digits", "[digits]") {
    // 17 digits (a double solver's output, printed with %.17g): binary128 would print
    // 1.64899504069369019999999999999999999e+00 for the first.
    check_m0_echo({"1.6489950406936902", "1.6487994950406937", "1.6487335623410123", "1.6487212707001282"});
    // 36 digits that binary128 does not hold exactly: the working type is 50 digits, which would
    // print 1.2345678901234567890123456789012345600000000000000014e+00.
    check_m0_echo({"1.23456789012345678901234567890123456", "1.23456789012345678901234567890123999",
                   "1.23456789012345678901234567890124111", "1.23456789012345678901234567890124123"});
    // 60 digits: e + h^2 + h^4 at h = 1/8 .. 1/64 (mpmath, 80 digits, printed with nstr(x, 60)).
    check_m0_echo({"2.73415096908404523536028747135266249775724709369995957496697",
                   "2.72220333724810773536028747135266249775724709369995957496697",
                   "2.71925934463336164161028747135266249775724709369995957496697",
                   "2.71852602868869001075091247135266249775724709369995957496697"});
}

TEST_CASE("computed values get the digits the input carries, not a wide type's tail; --digits N fewer", "[digits]") {
    const std::string text = "# 36 digits\nNp h v\n8 0.125 1.23456789012345678901234567890123456\n"
                             "16 0.0625 1.23456789012345678901234567890123999\n"
                             "32 0.03125 1.23456789012345678901234567890124111\n";
    const std::string out = run_rre("--var v --max-m 1", text);
    CHECK_THAT(lines_of(out)[0], Catch::Contains("type 50"));  // the working type does hold more digits
    for (const auto& row : rows_of(out)) {
        if (row[2] == "1") CHECK(digits_of(row[3]) == 36);
        if (row[4] != "NA") CHECK(digits_of(row[4]) == 36);
    }
    // The m = 1 value of levels 1, 2 is (4 v2 - v1)/3 = 1.23456789012345678901234567890124180 to 36
    // digits (4 * ...23999 - ...23456 = ...24180.999.../3: computed by hand, 3.70370...72542/3).
    CHECK(rows_of(out)[2][3] == "1.23456789012345678901234567890124180e+00");
    // --digits 5: every number, input values included, with five significant digits.
    for (const auto& row : rows_of(run_rre("--var v --max-m 1 --digits 5", text)))
        for (std::size_t k : {1, 3, 4, 5, 6})
            if (row[k] != "NA") CHECK(digits_of(row[k]) <= 5);
    CHECK(rows_of(run_rre("--var v --max-m 1 --digits 5", text))[0][3] == "1.2346e+00");
}

TEST_CASE("h from cell counts (--cells with --dim, h = N^(-1/D)), rows in any order, comma-separated: the h file's estimate", "[input]") {
    // T = 1 + h^2/2 + h^4 at h = 1/4 .. 1/64, exact decimals (python3 fractions); cells = h^-2.
    const std::string h_file = "# T = 1 + h^2/2 + h^4\nh T\n0.25 1.03515625\n0.125 1.008056640625\n"
                               "0.0625 1.0019683837890625\n0.03125 1.00048923492431640625\n"
                               "0.015625 1.000122129917144775390625\n";
    const std::string cells_file = "# T = 1 + h^2/2 + h^4, cells = 1/h^2, shuffled\ncells,T\n256,1.0019683837890625\n"
                                   "16,1.03515625\n4096,1.000122129917144775390625\n64,1.008056640625\n"
                                   "1024,1.00048923492431640625\n";
    const auto by_h = rows_of(run_rre("--best --var T --table", h_file));
    const auto by_cells = rows_of(run_rre("--best --var T --cells cells --dim 2 --table", cells_file));
    REQUIRE(by_h.size() == 1);
    REQUIRE(by_cells.size() == 1);
    // The same estimate, cell and diagnosis. The level label differs (cells, not a level number),
    // and h is computed (binary128's digits of 1/64) where the h file writes 0.015625.
    CHECK(*levels::compare_decimal(by_cells[0][2], by_h[0][2]) == 0);
    for (std::size_t k = 3; k < by_h[0].size(); ++k) CHECK(by_cells[0][k] == by_h[0][k]);
    CHECK(by_cells[0][1] == "4096");
    const std::string out = run_rre("--best --var T --cells cells --dim 2 --table", cells_file);
    CHECK_THAT(lines_of(out)[1], Catch::Contains("rows sorted from coarse to fine by cells") &&
                                     Catch::Contains("read as comma-separated") && Catch::Contains("h = cells^(-1/2)"));
    CHECK(lines_of(out)[4 + 1].rfind("var cells h", 0) == 0);
    // Without Np, the level is labelled as a level, in the table and in --gci's meanings.
    CHECK_THAT(run_rre("--best --var T --table", h_file), Catch::Contains("\nvar level h m value"));
    const std::string gci = run_rre("--gci --var T --format markdown", h_file);
    CHECK_THAT(gci, Catch::Contains("level of grid 1") && !Catch::Contains("Np of grid"));
    // Two rows of one level are refused, whatever their order.
    const std::string twice = "cells,T\n64,1.008056640625\n16,1.03515625\n64,1.008056640625\n";
    try {
        (void)run_rre("--var T --cells cells --dim 2 --max-m 0", twice);
        FAIL("expected an InputError");
    } catch (const levels::InputError& error) {
        CHECK(error.where_and_what() == "t.levels:4: duplicate level: cells = 64 already appears on line 2 (remove one of "
                                        "the two rows)");
    }
}

TEST_CASE("tab-separated input with blanks in names, --spacing and --exact-column lists", "[input]") {
    const std::string tabs = "# T = 1 + h^2/2 + h^4\ndx\tT [K]\tU [K]\texact\n0.0625\t1.0019683837890625\t2\t1\n"
                             "0.25\t1.03515625\t2\t1\n0.125\t1.008056640625\t2\t1\n";
    const std::string out = run_with({"--var", "T [K],U [K]", "--spacing", "dx", "--exact-column", "exact,exact",
                                      "--max-m", "1"},
                                     tabs);
    const auto rows = rows_of(out);
    REQUIRE(rows.size() == 2 * 5);
    CHECK(rows[0][0] == "T [K]");
    CHECK(rows[0][2] == "0.25");  // sorted coarse to fine
    CHECK(rows[0][4] == "1.03515625");
    // The provenance re-runs as written: names with blanks are quoted for the shell.
    CHECK(lines_of(out)[0].rfind("# rre --var 'T [K]' --var 'U [K]' --spacing dx --orders known --p0 2 --dp 2 "
                                 "--exact-column exact --exact-column exact --max-m 1 -;",
                                 0) == 0);
    CHECK_THAT(lines_of(out)[1], Catch::Contains("read as tab-separated"));
}

TEST_CASE("one line per variable: on a terminal by default, the table into files, pipes and with --table",
          "[summary]") {
    const std::string h_file = "# T = 1 + h^2/2 + h^4\nNp h T\n4 0.25 1.03515625\n8 0.125 1.008056640625\n"
                               "16 0.0625 1.0019683837890625\n32 0.03125 1.00048923492431640625\n"
                               "64 0.015625 1.000122129917144775390625\n";
    const std::vector<std::string> best{"--best", "--var", "T"};
    const std::string line = run_with(best, h_file, true);
    CHECK_THAT(line, Catch::Matches("T = [0-9.]+ ± [0-9.]+e-[0-9]+ \\(Np = 64, m = [0-9], p = [0-9.]+, ok\\)\n"));
    // The band holds the limit of 1 + h^2/2 + h^4, 1.
    const std::vector<std::string> parts = words(line);
    CHECK(std::abs(std::stod(parts[2]) - 1) <= std::stod(parts[4]));
    CHECK(std::count(line.begin(), line.end(), '\n') == 1);
    CHECK(run_with(best, h_file, false).rfind("# rre --best", 0) == 0);          // a pipe or a file
    CHECK(run_with({"--best", "--var", "T", "--table"}, h_file, true).rfind("# rre --best", 0) == 0);
    CHECK(run_with({"--best", "--var", "T", "-o", "x.txt"}, h_file, true).rfind("# rre --best", 0) == 0);
    CHECK(run_with({"--best", "--var", "T", "--format", "csv"}, h_file, true).rfind("# rre --best", 0) == 0);
    CHECK(run_with({"--best", "--var", "T", "--summary"}, h_file, false) == line);
    // --gci: the finest three levels, phi1 with its GCI; --lsq: the finest level with its uncertainty.
    CHECK_THAT(run_with({"--gci", "--var", "T"}, h_file, true),
               Catch::Matches("T = 1\\.00012 ± [0-9.]+ \\(GCI, Np = 64, 32, 16, p = [0-9.]+, monotone\\)\n"));
    CHECK_THAT(run_with({"--lsq", "--var", "T"}, h_file, true),
               Catch::Matches("T = 1\\.000[0-9]* ± [0-9.]+(e-[0-9]+)? \\(least squares, Np = 64, p = .*\\)\n"));
    // The triangle has no summary.
    CHECK_THROWS_WITH(rre::parse_command_line(words("--table")), "--table applies to --best, --gci and --lsq");
}

TEST_CASE("the value's digits stop at the uncertainty's second digit", "[summary]") {
    // Checked on the formatting directly: what the line prints for a value and an uncertainty.
    const std::string h_file = "# T\nNp h T\n4 0.25 1.03515625\n8 0.125 1.008056640625\n16 0.0625 1.0019683837890625\n"
                               "32 0.03125 1.00048923492431640625\n64 0.015625 1.000122129917144775390625\n";
    const std::string gci = run_with({"--gci", "--var", "T"}, h_file, true);
    // phi1 = 1.000122129917144775390625, eps21 = 3.67e-4, GCI_fine21_abs = 1.25 |eps21| / (2^p - 1)
    // with p near 2: about 1.5e-4, so phi1 is printed to 1e-5: 1.00012.
    CHECK(gci.rfind("T = 1.00012 ± 0.00015 ", 0) == 0);
}
