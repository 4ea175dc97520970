#include "format/table_text.hpp"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstdio>

namespace levels {

std::string quoted_text(const std::string& text, char quote) {
    std::string out(1, quote);
    for (const char c : text) {
        if (c == quote) out += quote;
        out += c;
    }
    return out + quote;
}

bool needs_quotes(const std::string& cell) {
    return cell.empty() || cell.front() == '#' || std::any_of(cell.begin(), cell.end(), [](char c) {
               return std::isspace(static_cast<unsigned char>(c)) != 0 || c == '"' || c == '\'';
           });
}

std::string table_cell(const std::string& cell) { return needs_quotes(cell) ? quoted_text(cell, '"') : cell; }

namespace {

// printf's text of x with `places` digits after the point, whatever its length.
std::string printed(const char* format, int places, long double x) {
    std::string text(static_cast<std::size_t>(std::snprintf(nullptr, 0, format, places, x)), '\0');
    std::snprintf(text.data(), text.size() + 1, format, places, x);
    return text;
}

}  // namespace

std::string scientific_text(long double x, int digits) {
    if (!std::isfinite(x)) return "NA";
    return printed("%.*Le", std::max(digits, 1) - 1, x);
}

std::string latex_scientific_text(long double x, int digits) {
    const std::string text = scientific_text(x, digits);
    const std::size_t e = text.find('e');
    if (e == std::string::npos) return text;
    return text.substr(0, e) + "\\times10^{" + std::to_string(std::stoi(text.substr(e + 1))) + "}";
}

std::string fixed_text(long double x, int decimals) {
    if (!std::isfinite(x)) return "NA";
    std::string text = printed("%.*Lf", std::max(decimals, 0), x);  // 1e4000 has 4000 digits
    if (text[0] == '-' && text.find_first_not_of("-0.") == std::string::npos) text.erase(0, 1);  // no "-0.00"
    return text;
}

}  // namespace levels
