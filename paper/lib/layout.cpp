#include "layout.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <stdexcept>

#include "format/table_text.hpp"

namespace report {

TextTable::TextTable(std::string provenance, std::vector<std::string> columns)
    : provenance_(std::move(provenance)), columns_(std::move(columns)) {}

void TextTable::comment(const std::string& text) { comments_.push_back(text); }

void TextTable::comments(const std::vector<std::string>& lines) {
    comments_.insert(comments_.end(), lines.begin(), lines.end());
}

void TextTable::row(std::vector<std::string> cells) {
    if (cells.size() != columns_.size())
        throw std::logic_error("TextTable: a row of " + std::to_string(cells.size()) + " cells for " +
                               std::to_string(columns_.size()) + " columns");
    for (auto& cell : cells) {
        if (cell.find_first_of("#\n\r") != std::string::npos)
            throw std::logic_error("TextTable: a cell may not hold '#' or a line break: " + cell);
        cell = levels::table_cell(cell);
    }
    rows_.push_back(std::move(cells));
}

std::string TextTable::text() const {
    std::vector<std::size_t> width(columns_.size(), 0);
    for (std::size_t c = 0; c < columns_.size(); ++c) width[c] = columns_[c].size();
    for (const auto& row : rows_)
        for (std::size_t c = 0; c < row.size(); ++c) width[c] = std::max(width[c], row[c].size());
    const auto line = [&](const std::vector<std::string>& cells) {
        std::string out;
        for (std::size_t c = 0; c < cells.size(); ++c) {
            out += cells[c];
            if (c + 1 < cells.size()) out += std::string(width[c] - cells[c].size() + 2, ' ');
        }
        return out + "\n";
    };
    std::string text = "# " + provenance_ + "\n";
    for (const auto& comment : comments_) text += comment.empty() ? "#\n" : "# " + comment + "\n";
    text += line(columns_);
    for (const auto& row : rows_) text += line(row);
    return text;
}

std::string latex_table(const std::vector<std::string>& comments, const std::string& caption,
                        const std::string& label, const std::string& size, const std::string& spec,
                        const std::vector<std::string>& header, const std::vector<std::vector<std::string>>& rows,
                        const std::vector<std::string>& notes) {
    const auto line = [](const std::vector<std::string>& cells) {
        std::string out;
        for (std::size_t c = 0; c < cells.size(); ++c) out += (c ? " & " : "") + cells[c];
        return out + " \\\\\n";
    };
    std::string text;
    for (const auto& l : comments) text += "% " + l + "\n";
    text += "\\begin{table}[htbp]\n\\centering\n";
    text += "\\caption{" + caption + "}\n\\label{" + label + "}\n";
    text += "{" + size + "\n\\begin{tabular}{" + spec + "}\n\\toprule\n";
    text += line(header);
    text += "\\midrule\n";
    for (const auto& row : rows) text += row.size() == 1 ? row.front() + "\n" : line(row);
    text += "\\bottomrule\n\\end{tabular}\\par}\n";
    if (!notes.empty()) {
        text += "\\smallskip\n{\\footnotesize\n";
        for (const auto& note : notes) text += note + "\\par\n";
        text += "}\n";
    }
    text += "\\end{table}\n";
    return text;
}

std::string order_text(long double order) {
    if (!std::isfinite(order)) return "NA";
    if (order == std::floor(order) && std::fabs(order) < 1e6L) return std::to_string(static_cast<long>(order));
    char buffer[64];
    std::snprintf(buffer, sizeof buffer, "%.6Lg", order);
    return buffer;
}

std::string latex_scientific(const Decimal& d, std::size_t n, bool round) {
    if (d.zero) return "\\ensuremath{0}";
    if (n == 0) n = 1;
    const Decimal t = round ? round_digits(d, n) : truncate_digits(d, n);
    std::string mantissa = t.digits.substr(0, 1);
    if (n > 1) mantissa += "." + t.digits.substr(1, n - 1);
    return std::string("\\ensuremath{") + (d.negative ? "-" : "") + mantissa + "\\times10^{" +
           std::to_string(t.exponent) + "}}";
}

std::string factor_text(long double factor) {
    if (!std::isfinite(factor)) return "NA";
    const long double magnitude = std::fabs(factor);
    if (magnitude >= 0.1L && magnitude < 10) return fixed_text(factor, 3);
    if (magnitude >= 10 && magnitude < 1000) return fixed_text(factor, 0);
    return scientific_text(factor, 2);
}

}  // namespace report
