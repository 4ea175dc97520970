// numbers: the numbers quoted in the text of the report (paper/main.tex, the failure studies'
// section) as LaTeX macros, so that none is typed by hand. A spec says, for each key, where the
// number comes from and how it is printed; the text writes \Num{key}.
//
//   numbers --spec paper/numbers_spec.txt --paper paper/paper_values.txt
//           --input NAME=FILE ... [--template FILE] -o paper/tables/numbers.tex
// --template: a LaTeX text that quotes the numbers, written after their definitions (one file
// then holds a section with its numbers: the failure studies, the kernels' identity).
//
// Spec lines (# starts a comment): KEY FORMAT OP ARGS...
//   cell NAME Np m COLUMN         an rre output cell at level Np and extrapolation m
//   where NAME KEYCOL KEY COLUMN  the COLUMN of the first row whose KEYCOL is KEY (any table)
//   rows NAME                     the number of data rows
//   first NAME COLUMN, last NAME COLUMN   the column's first / last row
//   count NAME COLUMN VALUE       how many rows have VALUE in COLUMN
//   find NAME COLUMN COL=VALUE... the COLUMN of the first row matching every COL=VALUE
//   min NAME COLUMN COL=VALUE..., max ...   the extreme number of COLUMN over the matching rows
//   sum NAME COLUMN               the sum of a column of whole numbers
//   differing NAME1 NAME2 COLUMN...  how many cells of these columns differ (as text) between two
//                                 files with the same rows: 0 says the files agree to the last digit
//   paper ID                      a number of paper/paper_values.txt
//   paperdiff ID1 ID2             |ID1 - ID2| of two paper numbers, exactly
// NAME is a name the spec gives a file (by convention its path under the tree, data:... or
// tables:...); every name must be bound on the command line with --input NAME=FILE, and every
// binding used.
// FORMAT: sci3t / sci3r (LaTeX d.dd\times10^{e}, cut / rounded to 3 digits), sci2r, sci1r,
//         E3t (the paper's 1.67E-08 style, cut), f0 ... f6 (fixed decimals, rounded), int, text,
//         set ("{2,4,6}" as \{2, 4, 6\}). NA stays NA. Numbers are wrapped in \ensuremath, so that
//         \Num works in text and in math alike.
#include <cmath>
#include <fstream>
#include <map>
#include <optional>
#include <memory>
#include <set>
#include <sstream>
#include <string>
#include <vector>

#include "report_number.hpp"
#include "errors.hpp"
#include "layout.hpp"
#include "options.hpp"
#include "paper_values.hpp"
#include "program.hpp"
#include "rre_output.hpp"
#include "table_io.hpp"

namespace {

using levels::InputError;
using levels::UsageError;

struct Context {
    std::string spec;
    std::map<std::string, std::string> files;  // name -> path
    std::set<std::string> used;
    std::map<std::string, std::string> paper;  // id -> printed value
    std::map<std::string, std::unique_ptr<report::Table>> tables;
    std::map<std::string, std::unique_ptr<report::RreOutput>> triangles;

    const std::string& path(const std::string& name, long line) {
        const auto found = files.find(name);
        if (found == files.end())
            throw InputError(spec, line, "file '" + name + "' is not bound: give --input " + name + "=FILE");
        used.insert(name);
        return found->second;
    }
    const report::Table& table(const std::string& name, long line) {
        auto& slot = tables[name];
        if (!slot) slot = std::make_unique<report::Table>(report::read_table(path(name, line)));
        return *slot;
    }
    const report::RreOutput& triangle(const std::string& name, long line) {
        auto& slot = triangles[name];
        if (!slot) slot = std::make_unique<report::RreOutput>(report::RreOutput::read(path(name, line)));
        return *slot;
    }
};

long whole(const std::string& text, const std::string& spec, long line) {
    char* end = nullptr;
    const long value = std::strtol(text.c_str(), &end, 10);
    if (text.empty() || *end != '\0') throw InputError(spec, line, "'" + text + "' is not a whole number");
    return value;
}

std::string format(const std::string& value, const std::string& how, const std::string& spec, long line) {
    if (value == "NA") return "NA";
    if (how == "text") return report::latex_escape(value);
    if (how == "set") {
        if (value.size() < 2 || value.front() != '{' || value.back() != '}')
            throw InputError(spec, line, "'" + value + "' is not a set {a,b,...}");
        std::string inner = value.substr(1, value.size() - 2), out;
        for (const char c : inner) out += c == ',' ? std::string(", ") : std::string(1, c);
        return "\\ensuremath{\\{" + out + "\\}}";
    }
    const auto d = report::parse_decimal(value);
    if (!d) throw InputError(spec, line, "'" + value + "' is not a number (format " + how + ")");
    if (how == "sci3t") return report::latex_scientific(*d, 3, false);
    if (how == "sci3r") return report::latex_scientific(*d, 3, true);
    if (how == "sci2r") return report::latex_scientific(*d, 2, true);
    if (how == "sci1r") return report::latex_scientific(*d, 1, true);
    if (how == "E3t") return report::scientific_truncated(*d, 3);
    const long double x = report::to_long_double(*d);
    if (how == "int") {
        const long long i = std::llround(x);
        if (static_cast<long double>(i) != x) throw InputError(spec, line, "'" + value + "' is not a whole number");
        return std::to_string(i);
    }
    if (how.size() == 2 && how[0] == 'f' && how[1] >= '0' && how[1] <= '6')
        return "\\ensuremath{" + report::fixed_text(x, how[1] - '0') + "}";
    throw InputError(spec, line, "unknown format '" + how + "'");
}

std::string evaluate(Context& c, const std::vector<std::string>& w, long line) {
    const std::string& op = w[2];
    const auto need = [&](std::size_t n) {
        if (w.size() != n) throw InputError(c.spec, line, "'" + op + "' takes " + std::to_string(n - 3) + " arguments");
    };
    if (op == "cell") {
        need(7);
        const auto& t = c.triangle(w[3], line);
        const std::string* cell = t.text(whole(w[4], c.spec, line), static_cast<int>(whole(w[5], c.spec, line)), w[6]);
        if (!cell) throw InputError(c.spec, line, t.source() + " has no row Np = " + w[4] + ", m = " + w[5]);
        return *cell;
    }
    if (op == "where") {
        need(7);
        const auto& t = c.table(w[3], line);
        const std::size_t key = t.column(w[4]), col = t.column(w[6]);
        for (const auto& row : t.rows)
            if (row[key] == w[5]) return row[col];
        throw InputError(c.spec, line, t.source + " has no row with " + w[4] + " = " + w[5]);
    }
    if (op == "rows") {
        need(4);
        return std::to_string(c.table(w[3], line).rows.size());
    }
    if (op == "first" || op == "last") {
        need(5);
        const auto& t = c.table(w[3], line);
        if (t.rows.empty()) throw InputError(c.spec, line, t.source + " has no rows");
        return (op == "first" ? t.rows.front() : t.rows.back())[t.column(w[4])];
    }
    if (op == "count") {
        need(6);
        const auto& t = c.table(w[3], line);
        const std::size_t col = t.column(w[4]);
        long n = 0;
        for (const auto& row : t.rows) n += row[col] == w[5];
        return std::to_string(n);
    }
    if (op == "find" || op == "min" || op == "max") {
        if (w.size() < 5) throw InputError(c.spec, line, "'" + op + "' takes a file, a column and filters COL=VALUE");
        const auto& t = c.table(w[3], line);
        const std::size_t col = t.column(w[4]);
        std::vector<std::pair<std::size_t, std::string>> filters;
        for (std::size_t k = 5; k < w.size(); ++k) {
            const std::size_t equals = w[k].find('=');
            if (equals == std::string::npos) throw InputError(c.spec, line, "filter '" + w[k] + "': expected COL=VALUE");
            filters.push_back({t.column(w[k].substr(0, equals)), w[k].substr(equals + 1)});
        }
        std::optional<std::string> best;
        long double best_value = 0;
        for (const auto& row : t.rows) {
            bool match = true;
            for (const auto& [f, value] : filters) match = match && row[f] == value;
            if (!match) continue;
            if (op == "find") return row[col];
            const auto d = report::parse_decimal(row[col]);
            if (!d) continue;
            const long double x = report::to_long_double(*d);
            if (!best || (op == "min" ? x < best_value : x > best_value)) {
                best = row[col];
                best_value = x;
            }
        }
        if (!best) throw InputError(c.spec, line, t.source + " has no row (with a number) matching the filters");
        return *best;
    }
    if (op == "sum") {
        need(5);
        const auto& t = c.table(w[3], line);
        const std::size_t col = t.column(w[4]);
        long total = 0;
        for (const auto& row : t.rows) total += whole(row[col], t.source, 0);
        return std::to_string(total);
    }
    if (op == "differing") {
        if (w.size() < 6) throw InputError(c.spec, line, "'differing' takes two files and at least one column");
        const auto& a = c.table(w[3], line);
        const auto& b = c.table(w[4], line);
        if (a.rows.size() != b.rows.size())
            throw InputError(c.spec, line, a.source + " and " + b.source + " have different numbers of rows");
        long differing = 0;
        for (std::size_t k = 5; k < w.size(); ++k) {
            const std::size_t ia = a.column(w[k]), ib = b.column(w[k]);
            for (std::size_t r = 0; r < a.rows.size(); ++r) differing += a.rows[r][ia] != b.rows[r][ib];
        }
        return std::to_string(differing);
    }
    if (op == "paper" || op == "paperdiff") {
        need(op == "paper" ? 4 : 5);
        const auto get = [&](const std::string& id) {
            const auto found = c.paper.find(id);
            if (found == c.paper.end()) throw InputError(c.spec, line, "no paper value '" + id + "'");
            return found->second;
        };
        if (op == "paper") return get(w[3]);
        const report::Decimal a = report::decimal_or_throw(get(w[3]), w[3]), b = report::decimal_or_throw(get(w[4]), w[4]);
        return report::scientific_rounded(report::absolute(report::subtract(a, b)), 20, 'e');
    }
    throw InputError(c.spec, line, "unknown operation '" + op + "'");
}

int body(const std::vector<std::string>& arguments) {
    Context c;
    std::string paper_file, output, template_file;
    std::vector<std::string> inputs;
    cli::Options options("numbers", "usage: numbers --spec FILE --paper FILE --input NAME=FILE... -o FILE",
                         "The numbers the report's text quotes, as LaTeX \\DefNum macros, from a spec.");
    options.text("spec", c.spec, "FILE", "the spec: KEY FORMAT OP ARGS... per line")
        .text("paper", paper_file, "FILE", "the paper's transcribed numbers (paper/paper_values.txt)")
        .texts("input", inputs, "NAME=FILE", "the file the spec calls NAME (repeatable)")
        .text("template", template_file, "FILE", "LaTeX text to append after the definitions")
        .text("output,o", output, "FILE", "the LaTeX file to write")
        .require("spec").require("paper").require("output");
    if (options.parse(arguments) == cli::Options::Outcome::done) return levels::exit_ok;
    std::string provenance = "numbers --spec " + c.spec + " --paper " + paper_file;
    for (const auto& item : inputs) {
        const auto [name, file] = cli::parse_binding("--input", item, "NAME=FILE");
        if (!c.files.emplace(name, file).second) throw UsageError("--input " + name + " is given twice");
        provenance += " --input " + item;
    }
    if (!template_file.empty()) provenance += " --template " + template_file;
    for (const auto& v : report::read_paper_values(paper_file)) c.paper[v.id] = v.paper;

    std::ifstream in(c.spec);
    if (!in) throw InputError(c.spec, 0, "cannot open the spec file (check the path)");
    std::string out = "% " + provenance + "\n% Generated: do not edit. Every number the report's text quotes.\n";
    out += "\\providecommand\\DefNum[2]{\\expandafter\\def\\csname num@#1\\endcsname{#2}}\n";
    std::map<std::string, long> keys;
    std::string text;
    long line = 0;
    while (std::getline(in, text)) {
        ++line;
        const std::size_t first = text.find_first_not_of(" \t");
        if (first == std::string::npos || text[first] == '#') continue;
        std::istringstream words(text);
        std::vector<std::string> w;
        for (std::string word; words >> word;) w.push_back(word);
        if (w.size() < 3) throw InputError(c.spec, line, "expected KEY FORMAT OP ARGS...");
        if (!keys.emplace(w[0], line).second)
            throw InputError(c.spec, line, "key '" + w[0] + "' already defined on line " + std::to_string(keys[w[0]]));
        out += "\\DefNum{" + w[0] + "}{" + format(evaluate(c, w, line), w[1], c.spec, line) + "}\n";
    }
    for (const auto& [name, path] : c.files)
        if (!c.used.count(name)) throw UsageError("--input " + name + "=" + path + " is not used by " + c.spec);
    if (!template_file.empty()) {
        std::ifstream t(template_file);
        if (!t) throw InputError(template_file, 0, "cannot open the template (check the path)");
        std::ostringstream text;
        text << t.rdbuf();
        out += text.str();
    }
    report::write_output(output, out);
    return levels::exit_ok;
}

}  // namespace

int main(int argc, char** argv) { return cli::run_program("numbers", argc, argv, body); }
