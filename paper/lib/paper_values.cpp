#include "paper_values.hpp"

#include <set>

#include "report_number.hpp"
#include "errors.hpp"
#include "table_io.hpp"

namespace report {

std::vector<PaperValue> read_paper_values(const std::string& path) {
    const Table t = read_table(path);
    std::vector<PaperValue> values;
    std::set<std::string> seen;
    for (std::size_t r = 0; r < t.rows.size(); ++r) {
        PaperValue v;
        v.id = t.cell(r, "id");
        v.table = t.cell(r, "table");
        v.row = t.cell(r, "row");
        v.column = t.cell(r, "column");
        v.case_ = t.cell(r, "case");
        v.var = t.cell(r, "var");
        v.Np = t.cell(r, "Np");
        v.m = t.cell(r, "m");
        v.quantity = t.cell(r, "quantity");
        v.paper = t.cell(r, "paper");
        v.line = t.row_lines[r];
        if (!seen.insert(v.id).second) throw levels::InputError(path, v.line, "id '" + v.id + "' appears twice");
        if (v.paper != "NA" && !parse_decimal(v.paper))
            throw levels::InputError(path, v.line, "paper value '" + v.paper + "' is neither a number nor NA");
        values.push_back(v);
    }
    return values;
}

const PaperValue& paper_value(const std::vector<PaperValue>& values, const std::string& id, const std::string& file) {
    for (const auto& v : values)
        if (v.id == id) return v;
    throw levels::InputError(file, 0, "no paper value '" + id + "'");
}

}  // namespace report
