// The one reader of rre's output triangles (docs/levels-format.md, "What rre writes") for the
// report tools and the failure studies: one row per (level Np, extrapolation m).
//
// Numbers are read twice: as text (the exact digits, for digit comparisons and exact decimal
// differences, format/decimal.hpp) and as long double (orders, error moduli down to 1e-4900 and their
// ratios). Nothing here extrapolates: long double is enough for reading what rre computed.
#pragma once

#include <map>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "report_number.hpp"
#include "table_io.hpp"

namespace report {

struct RreCell {
    long Np = 0;
    int m = 0;
    std::size_t row = 0;       // the row in table(), for the text of any column
    std::size_t level = 0;     // position of Np among the file's levels (0 = coarsest)
    std::optional<Number> value, p_U, abs_error, p_E;  // NA (or no such column): empty
    std::string diagnosis;     // as rre prints it; "" when the file has no diagnosis column
};

class RreOutput {
public:
    // Needs the columns Np, h and m; value, p_U, abs_error, p_E and diagnosis are read when
    // present. levels::InputError (file, line) for a bad cell or a second row of one (Np, m).
    static RreOutput read(const std::string& path);
    static RreOutput from(Table table);

    const std::string& source() const { return table_.source; }
    const Table& table() const { return table_; }
    bool has_column(const std::string& name) const { return table_.has(name); }

    const std::vector<RreCell>& cells() const { return cells_; }  // file order: by level, then m
    const RreCell* find(long Np, int m) const;
    // The cell's text in `column` ("NA" included); nullptr when rre wrote no row (Np, m).
    // levels::InputError for a column the file does not have.
    const std::string* text(long Np, int m, const std::string& column) const;
    // The same, for a column that must hold a number there: levels::InputError otherwise.
    std::string number_text(long Np, int m, const std::string& column) const;

    const std::vector<long>& levels() const { return levels_; }  // in file order
    std::vector<int> ms_at(long Np) const;
    int max_m() const { return max_m_; }

private:
    Table table_;
    std::vector<RreCell> cells_;
    std::map<std::pair<long, int>, std::size_t> index_;  // (Np, m) -> cells_ index
    std::vector<long> levels_;
    int max_m_ = -1;
};

// True for rre's text of an undefined value.
inline bool is_na(const std::string& text) { return text == "NA"; }

}  // namespace report
