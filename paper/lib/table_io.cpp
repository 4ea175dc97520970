#include "table_io.hpp"

#include <sstream>

#include "atomic_file.hpp"
#include "errors.hpp"
#include "levels_file.hpp"
#include "options.hpp"

namespace report {

Table table_of(const levels::LevelsTable& t) {
    Table table;
    table.source = t.source;
    table.comments = t.comments;
    table.columns = t.columns;
    table.rows.reserve(t.rows.size());
    for (const auto& row : t.rows) table.rows.push_back(row.strings());
    table.row_lines = t.row_lines;
    return table;
}

std::size_t Table::column(const std::string& name) const {
    for (std::size_t i = 0; i < columns.size(); ++i)
        if (columns[i] == name) return i;
    std::string have;
    for (const auto& c : columns) have += (have.empty() ? "" : " ") + c;
    throw levels::InputError(source, 0, "no column '" + name + "' (the file has: " + have + ")");
}

bool Table::has(const std::string& name) const {
    for (const auto& c : columns)
        if (c == name) return true;
    return false;
}

const std::string& Table::cell(std::size_t row, const std::string& column_name) const {
    return rows.at(row).at(column(column_name));
}

std::string Table::provenance() const {
    if (comments.empty()) return "";
    const std::string& first = comments.front();
    return first.size() > 1 && first[0] == ' ' ? first.substr(1) : first;
}

Table read_table(const std::string& path) { return table_of(levels::read_levels_file(path)); }

Table parse_table(const std::string& text, const std::string& name) {
    std::istringstream in(text);
    return table_of(levels::read_levels(in, name));
}


void write_output(const std::string& path, const std::string& text) { levels::write_file_atomically(path, text); }

void TableFiles::declare(cli::Options& options) {
    options.text("txt", txt, "FILE", "the text twin to write")
        .text("tex", tex, "FILE", "the LaTeX table to write")
        .require("txt")
        .require("tex");
}

OutputSet::OutputSet() = default;
OutputSet::~OutputSet() = default;

void OutputSet::open(const std::vector<std::string>& paths, const std::vector<std::string>& options) {
    outputs_ = levels::open_outputs(paths, options);
}

void OutputSet::write(std::size_t i, const std::string& text) { outputs_.at(i)->write(text); }

void OutputSet::commit() {
    levels::commit_together(outputs_);
    outputs_.clear();
}

void TableFiles::open() { outputs_.open({txt, tex}, {"--txt", "--tex"}); }

void TableFiles::write(const std::string& twin_text, const std::string& latex) {
    if (!outputs_.is_open()) open();
    outputs_.write(0, twin_text);
    outputs_.write(1, latex);
    outputs_.commit();
}

}  // namespace report
