// The text of table cells, one rule for every table the project writes (levels files, rre's
// output, the report's text twins, the studies' summaries, the benchmark's tables): how a cell is
// quoted, and how a binary number is printed into one.
#pragma once

#include <string>

namespace levels {

// `text` between two `quote`s, each quote inside doubled: quoted_text("a\"b", '"') is "a""b".
std::string quoted_text(const std::string& text, char quote);

// A cell of a blank-separated table as written: double-quoted when it is empty, starts with '#',
// or holds a blank, '"' or '\'', so that pandas read_csv(sep=r"\s+", comment="#"), R read.table
// (which takes both quote characters) and levels::read_levels each read it as one token.
bool needs_quotes(const std::string& cell);
std::string table_cell(const std::string& cell);

// x in scientific notation with `digits` significant digits, rounded ("1.23e-05" for 3);
// "NA" for nan and inf.
std::string scientific_text(long double x, int digits);
// The same as LaTeX math without delimiters: "1.23\times10^{-5}"; "NA" for nan and inf.
std::string latex_scientific_text(long double x, int digits);
// x with `decimals` digits after the point, rounded ("16.35" for 2), never "-0.00";
// "NA" for nan and inf.
std::string fixed_text(long double x, int decimals);

}  // namespace levels
