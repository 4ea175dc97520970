// Table cells: the one quoting rule, checked against the levels reader (a quoted cell must read
// back as the one token it was), and the number texts, checked on values whose digits are known
// by hand.
#include <catch2/catch.hpp>

#include <cmath>
#include <limits>
#include <sstream>
#include <string>
#include <vector>

#include "format/table_text.hpp"
#include "levels_file.hpp"

TEST_CASE("table_cell quotes exactly what a blank-separated reader would split or drop", "[table_text]") {
    CHECK(levels::table_cell("1.25e-01") == "1.25e-01");
    CHECK(levels::table_cell("NA") == "NA");
    CHECK(levels::table_cell("") == "\"\"");
    CHECK(levels::table_cell("a b") == "\"a b\"");
    CHECK(levels::table_cell("say \"hi\"") == "\"say \"\"hi\"\"\"");
    CHECK(levels::table_cell("paper's") == "\"paper's\"");  // R read.table takes ' for a quote
    CHECK(levels::table_cell("#1") == "\"#1\"");
    CHECK(levels::quoted_text("it's", '\'') == "'it''s'");
    // Every cell reads back as itself, one token each (levels::read_levels is the reader).
    const std::vector<std::string> cells = {"plain", "a b", "", "x\"y", "tab\there", "it's", "#hash"};
    std::string text = "# quoting\n";
    for (std::size_t k = 0; k < cells.size(); ++k) text += (k ? " c" : "c") + std::to_string(k);
    text += "\n";
    for (std::size_t k = 0; k < cells.size(); ++k) text += (k ? " " : "") + levels::table_cell(cells[k]);
    text += "\n";
    std::istringstream in(text);
    const levels::LevelsTable table = levels::read_levels(in, "cells.txt");
    REQUIRE(table.rows.size() == 1);
    for (std::size_t k = 0; k < cells.size(); ++k) CHECK(std::string(table.rows.cell(0, k)) == cells[k]);
}

TEST_CASE("scientific_text and fixed_text round to the digits asked for", "[table_text]") {
    // Hand-rounded: 1.2345e-5 to 3 significant digits is 1.23e-05 (the next digit, 4, rounds down);
    // 2.5 to 0 decimals is 2 (printf rounds the exact binary value 2.5 half to even).
    CHECK(levels::scientific_text(1.2345e-5L, 3) == "1.23e-05");
    CHECK(levels::scientific_text(-9.996L, 3) == "-1.00e+01");
    CHECK(levels::scientific_text(3.0L, 1) == "3e+00");
    CHECK(levels::fixed_text(16.349L, 2) == "16.35");
    CHECK(levels::fixed_text(2.5L, 0) == "2");
    CHECK(levels::fixed_text(-0.001L, 2) == "0.00");  // never "-0.00"
    CHECK(levels::fixed_text(-0.01L, 2) == "-0.01");
    CHECK(levels::fixed_text(1e300L, 1).size() == 303);  // 301 digits, the point, one decimal
    CHECK(levels::latex_scientific_text(1.234e-4L, 2) == "1.2\\times10^{-4}");
    const long double nan = std::numeric_limits<long double>::quiet_NaN();
    const long double inf = std::numeric_limits<long double>::infinity();
    for (const long double bad : {nan, inf, -inf}) {
        CHECK(levels::scientific_text(bad, 3) == "NA");
        CHECK(levels::fixed_text(bad, 2) == "NA");
        CHECK(levels::latex_scientific_text(bad, 2) == "NA");
    }
}
