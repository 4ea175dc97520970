#include "rre_output.hpp"

#include <algorithm>
#include <cstdlib>

#include "report_number.hpp"
#include "errors.hpp"

namespace report {

namespace {

long whole_number(const Table& t, std::size_t r, const std::string& column, long min) {
    const std::string& text = t.cell(r, column);
    char* end = nullptr;
    const long value = std::strtol(text.c_str(), &end, 10);
    if (text.empty() || end != text.c_str() + text.size() || value < min)
        throw levels::InputError(t.source, t.row_lines[r],
                                 "column '" + column + "': '" + text + "' is not a whole number >= " +
                                     std::to_string(min) + " (is this rre output?)");
    return value;
}

std::optional<Number> optional_number(const Table& t, std::size_t r, std::size_t column) {
    const std::string& text = t.rows[r][column];
    if (is_na(text)) return std::nullopt;
    const auto d = parse_decimal(text);
    if (!d)
        throw levels::InputError(t.source, t.row_lines[r],
                                 "column '" + t.columns[column] + "': '" + text + "' is neither a number nor NA");
    return to_long_double(*d);
}

}  // namespace

RreOutput RreOutput::read(const std::string& path) { return from(read_table(path)); }

RreOutput RreOutput::from(Table table) {
    RreOutput out;
    out.table_ = std::move(table);
    const Table& t = out.table_;
    t.column("h");  // required: the refinement the file is about
    const auto optional_column = [&](const char* name) -> std::optional<std::size_t> {
        if (t.has(name)) return t.column(name);
        return std::nullopt;
    };
    const auto value = optional_column("value"), p_U = optional_column("p_U");
    const auto abs_error = optional_column("abs_error"), p_E = optional_column("p_E");
    const auto diagnosis = optional_column("diagnosis");
    for (std::size_t r = 0; r < t.rows.size(); ++r) {
        RreCell c;
        c.Np = whole_number(t, r, "Np", 1);
        c.m = static_cast<int>(whole_number(t, r, "m", 0));
        c.row = r;
        if (value) c.value = optional_number(t, r, *value);
        if (p_U) c.p_U = optional_number(t, r, *p_U);
        if (abs_error) c.abs_error = optional_number(t, r, *abs_error);
        if (p_E) c.p_E = optional_number(t, r, *p_E);
        if (diagnosis) c.diagnosis = t.rows[r][*diagnosis];
        if (!out.index_.emplace(std::make_pair(c.Np, c.m), out.cells_.size()).second)
            throw levels::InputError(t.source, t.row_lines[r],
                                     "a second row for Np = " + std::to_string(c.Np) + ", m = " + std::to_string(c.m));
        const auto at = std::find(out.levels_.begin(), out.levels_.end(), c.Np);
        c.level = static_cast<std::size_t>(at - out.levels_.begin());
        if (at == out.levels_.end()) out.levels_.push_back(c.Np);
        out.max_m_ = std::max(out.max_m_, c.m);
        out.cells_.push_back(c);
    }
    return out;
}

const RreCell* RreOutput::find(long Np, int m) const {
    const auto found = index_.find({Np, m});
    return found == index_.end() ? nullptr : &cells_[found->second];
}

const std::string* RreOutput::text(long Np, int m, const std::string& column) const {
    const std::size_t col = table_.column(column);
    const RreCell* c = find(Np, m);
    return c ? &table_.rows[c->row][col] : nullptr;
}

std::string RreOutput::number_text(long Np, int m, const std::string& column) const {
    const std::string* t = text(Np, m, column);
    if (!t) throw levels::InputError(source(), 0, "no row Np = " + std::to_string(Np) + ", m = " + std::to_string(m));
    if (!parse_decimal(*t))
        throw levels::InputError(source(), table_.row_lines[find(Np, m)->row],
                                 "column '" + column + "' at Np = " + std::to_string(Np) + ", m = " + std::to_string(m) +
                                     ": '" + *t + "' is not a number");
    return *t;
}

std::vector<int> RreOutput::ms_at(long Np) const {
    std::vector<int> ms;
    for (const auto& c : cells_)
        if (c.Np == Np) ms.push_back(c.m);
    return ms;
}

}  // namespace report
