// How the report's generated files look: the text twin of a table, the booktabs float,
// and the number formats the text and tables print.
//
// A text twin is a table file of the project's convention (format/levels_file.hpp): comment lines
// ("# ", provenance first), then one plain header line of column names, then the rows. Cells are
// aligned in columns for a readable diff and quoted by the one rule of format/table_text.hpp, so
// that pandas read_csv(path, sep=r"\s+", comment="#"), R read.table(header = TRUE) and
// levels::read_levels all read it in one call with one token per cell. A cell must not contain '#', which those
// readers take for the start of a comment.
#pragma once

#include <string>
#include <vector>

#include "report_number.hpp"
#include "format/table_text.hpp"
#include "format/escape.hpp"

namespace report {

using levels::latex_escape;     // format/escape.hpp
using levels::fixed_text;       // format/table_text.hpp
using levels::scientific_text;  // format/table_text.hpp

class TextTable {
public:
    TextTable(std::string provenance, std::vector<std::string> columns);
    // Comment lines follow the provenance, in order; "" gives a bare "#".
    void comment(const std::string& text);
    void comments(const std::vector<std::string>& lines);
    // One cell per column (std::logic_error otherwise); a cell holding '#' or a line break is a
    // logic error too.
    void row(std::vector<std::string> cells);
    std::string text() const;
    std::size_t row_count() const { return rows_.size(); }

private:
    std::string provenance_;
    std::vector<std::string> comments_;
    std::vector<std::string> columns_;
    std::vector<std::vector<std::string>> rows_;
};

// A booktabs float: comment lines ("% "), \begin{table}, \caption, \label, the tabular with
// `spec`, `header` and `rows` already LaTeX. A row of one cell is written as it is (a rule such as
// "\midrule"). `size` is a font-size command; notes go under the table in \footnotesize.
std::string latex_table(const std::vector<std::string>& comments, const std::string& caption,
                        const std::string& label, const std::string& size, const std::string& spec,
                        const std::vector<std::string>& header, const std::vector<std::vector<std::string>>& rows,
                        const std::vector<std::string>& notes = {});

// An order such as 2, 10 or 2.5: a whole number without a point, else up to 6 digits.
std::string order_text(long double order);
// LaTeX for a number: \ensuremath{d.dd\times10^{e}} with n significant digits, cut or rounded.
std::string latex_scientific(const Decimal& d, std::size_t n, bool round);
// A factor such as paper/exact: three decimals between 0.1 and 10 ("1.002", "0.106"), whole
// up to 1000 ("144"), else two significant digits ("3.0e+05").
std::string factor_text(long double factor);

}  // namespace report
