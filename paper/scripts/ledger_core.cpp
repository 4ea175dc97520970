#include "ledger_core.hpp"

#include <algorithm>
#include <cmath>
#include <fstream>
#include <iomanip>
#include <sstream>

#include <boost/multiprecision/cpp_bin_float.hpp>

#include "decimal_text.hpp"
#include "errors.hpp"

namespace paper {

namespace {

using levels::InputError;
// Enough digits to subtract two 36-digit printed numbers without loss (Table 5).
using Wide = boost::multiprecision::cpp_bin_float_50;

std::string column_text(const levels::LevelsTable& t, std::size_t r, const std::string& name) {
    return t.rows[r][t.column_index(name)];
}

long to_long(const std::string& text, const std::string& file, long line, const std::string& what) {
    char* end = nullptr;
    const long value = std::strtol(text.c_str(), &end, 10);
    if (end == text.c_str() || *end != '\0') throw InputError(file, line, what + " '" + text + "' is not an integer");
    return value;
}

int g_of(long Np) {  // the paper's level index: Np = 8 is g = 1, Np = 16 is g = 2, ...
    int g = 1;
    for (long n = 8; n < Np; n *= 2) ++g;
    return g;
}

// Rows of our Table 4 text twin: "{2,4,6,8}" or "2,4,6,8" -> elements; "NA" or "{}" -> none.
std::vector<std::string> set_elements(std::string cell) {
    std::vector<std::string> out;
    if (cell == "NA") return out;
    cell.erase(std::remove(cell.begin(), cell.end(), '{'), cell.end());
    cell.erase(std::remove(cell.begin(), cell.end(), '}'), cell.end());
    std::stringstream stream(cell);
    std::string item;
    while (std::getline(stream, item, ','))
        if (!item.empty() && item != "..." && item != "\\dots") out.push_back(item);
    return out;
}

// Finds the row of a text-twin table whose key columns hold the given values.
std::optional<std::size_t> find_row(const levels::LevelsTable& t,
                                    const std::vector<std::pair<std::string, std::string>>& key) {
    for (std::size_t r = 0; r < t.rows.size(); ++r) {
        bool all = true;
        for (const auto& [name, value] : key)
            if (column_text(t, r, name) != value) { all = false; break; }
        if (all) return r;
    }
    return std::nullopt;
}

struct Ours {
    std::string text;            // "" = no such cell
    std::string remark;          // context the lookup found (e.g. our set has more elements)
};

Ours lookup(const PaperValue& v, const OurSources& ours, const std::vector<PaperValue>& all) {
    Ours result;
    if (v.table == "1") {
        if (!ours.table1) throw levels::UsageError("Table 1 needs --table1-data (rre output, case I psi_mid cubic, known orders)");
        const long Np = to_long(v.Np, "paper_values", v.line, "Np");
        if (v.quantity == "h") {
            const auto cell = ours.table1->cell(Np, 0, "h");
            result.text = cell ? *cell : "";
        } else {
            const int m = static_cast<int>(to_long(v.m, "paper_values", v.line, "m"));
            const auto cell = ours.table1->cell(Np, m, "abs_error");
            result.text = cell ? *cell : "";
        }
        return result;
    }
    if (v.table == "3") {
        if (!ours.table3) throw levels::UsageError("Table 3 needs --table3 (our paper/tables/table3.txt)");
        const auto r = find_row(*ours.table3, {{"m", v.m}});
        result.text = r ? column_text(*ours.table3, *r, v.quantity) : "";
        // At the paper's last row (its p_E cell), say whether our table has more rows.
        const bool last = v.quantity == "p_E" && std::none_of(all.begin(), all.end(), [&](const PaperValue& p) {
            return p.table == "3" && p.m == std::to_string(to_long(v.m, "paper_values", v.line, "m") + 1);
        });
        if (last && r) {
            std::string more;
            for (std::size_t k = *r + 1; k < ours.table3->rows.size(); ++k)
                more += (more.empty() ? "" : "; ") + std::string("m = ") + column_text(*ours.table3, k, "m") +
                        ": p_U " + column_text(*ours.table3, k, "p_U") + ", p_E " + column_text(*ours.table3, k, "p_E");
            if (!more.empty()) result.remark = "our table goes on: " + more;
        }
        return result;
    }
    if (v.table == "4") {
        if (!ours.table4) throw levels::UsageError("Table 4 needs --table4 (our paper/tables/table4.txt)");
        const auto r = find_row(*ours.table4, {{"case", v.case_}, {"var", v.var}});
        if (!r) return result;
        const auto elements = set_elements(column_text(*ours.table4, *r, v.quantity));
        const std::size_t k = static_cast<std::size_t>(to_long(v.m, "paper_values", v.line, "m"));
        result.text = k < elements.size() ? elements[k] : "";
        // At the paper's last element, say whether our set goes on: orders the paper does not claim.
        const bool last = std::none_of(all.begin(), all.end(), [&](const PaperValue& p) {
            return p.table == "4" && p.case_ == v.case_ && p.var == v.var && p.quantity == v.quantity &&
                   p.m == std::to_string(k + 1);
        });
        if (last && k + 1 < elements.size()) {
            std::string more;
            for (std::size_t i = k + 1; i < elements.size(); ++i) more += (more.empty() ? "" : ", ") + elements[i];
            result.remark = "our set goes on: " + more;
        }
        return result;
    }
    if (v.table == "5") {
        if (!ours.table5) throw levels::UsageError("Table 5 needs --table5 (our paper/tables/table5.txt)");
        const auto r = find_row(*ours.table5, {{"case", v.case_}});
        if (!r) return result;
        const std::string column = v.quantity == "exact" ? "exact" : v.quantity;
        result.text = column_text(*ours.table5, *r, column);
        if (v.quantity == "value" && ours.table5->has_column("Np") && ours.table5->has_column("m")) {
            const std::string np = column_text(*ours.table5, *r, "Np"), m = column_text(*ours.table5, *r, "m");
            if (v.Np != "NA" && (np != v.Np || m != v.m))
                result.remark = "our Table 5 takes Np = " + np + ", m = " + m + ", the paper Np = " + v.Np + ", m = " + v.m;
            else if (v.Np == "NA")
                result.remark = "our Table 5 takes Np = " + np + ", m = " + m + "; the paper does not say which it takes";
        }
        return result;
    }
    throw InputError("paper_values", v.line, "table '" + v.table + "' is not one of 1, 3, 4, 5");
}

bool is_real_quantity(const std::string& q) { return q == "h" || q == "abs_error" || q == "exact" || q == "value"; }

Wide wide(const std::string& text) { return Wide(text); }

// Table 5: does the paper's own row hold together? |analytical - numerical| against the printed error.
std::string table5_consistency(const PaperValue& v, const std::vector<PaperValue>& all) {
    const PaperValue* exact = nullptr;
    const PaperValue* value = nullptr;
    const PaperValue* error = nullptr;
    for (const auto& p : all)
        if (p.table == "5" && p.case_ == v.case_) {
            if (p.quantity == "exact") exact = &p;
            if (p.quantity == "value") value = &p;
            if (p.quantity == "abs_error") error = &p;
        }
    if (!exact || !value || !error) return "";
    const Wide difference = abs(wide(exact->paper) - wide(value->paper));
    const Wide printed = wide(error->paper);
    // Compare at the paper's own resolution: its numbers print 33 to 36 digits, so a difference
    // below one unit in the last printed place of the solution cannot be checked.
    Decimal d;
    parse_decimal(value->paper, d);
    const Wide ulp = pow(Wide(10), d.exponent - static_cast<int>(d.digits.size()) + 1);
    if (abs(difference - printed) <= ulp) return "";
    std::ostringstream out;
    out << std::scientific << std::setprecision(3) << "misprint: the paper's own row is inconsistent, "
        << "|analytical - numerical| = " << static_cast<long double>(difference) << " but the printed error is "
        << static_cast<long double>(printed);
    return out.str();
}

}  // namespace

const char* verdict_name(Verdict verdict) {
    switch (verdict) {
        case Verdict::match: return "match";
        case Verdict::roundoff: return "round-off region";
        case Verdict::differs: return "differs";
    }
    return "?";
}

std::vector<PaperValue> read_paper_values(const std::string& path) {
    const levels::LevelsTable t = levels::read_levels_file(path);
    std::vector<PaperValue> values;
    std::vector<std::string> seen;
    for (std::size_t r = 0; r < t.rows.size(); ++r) {
        PaperValue v;
        v.id = column_text(t, r, "id");
        v.table = column_text(t, r, "table");
        v.row = column_text(t, r, "row");
        v.column = column_text(t, r, "column");
        v.case_ = column_text(t, r, "case");
        v.var = column_text(t, r, "var");
        v.Np = column_text(t, r, "Np");
        v.m = column_text(t, r, "m");
        v.quantity = column_text(t, r, "quantity");
        v.paper = column_text(t, r, "paper");
        v.line = t.row_lines[r];
        if (std::find(seen.begin(), seen.end(), v.id) != seen.end())
            throw InputError(path, v.line, "id '" + v.id + "' appears twice");
        seen.push_back(v.id);
        Decimal d;
        if (v.paper != "NA" && !parse_decimal(v.paper, d))
            throw InputError(path, v.line, "paper value '" + v.paper + "' is not a number or NA");
        values.push_back(v);
    }
    return values;
}

std::map<std::string, std::string> read_notes(const std::string& path) {
    std::ifstream in(path);
    if (!in) throw InputError(path, 0, "cannot open the notes file (check the path)");
    std::map<std::string, std::string> notes;
    std::string line;
    long number = 0;
    while (std::getline(in, line)) {
        ++number;
        const std::size_t first = line.find_first_not_of(" \t");
        if (first == std::string::npos || line[first] == '#') continue;
        const std::size_t space = line.find_first_of(" \t", first);
        if (space == std::string::npos) throw InputError(path, number, "a note needs an id and a text");
        const std::string id = line.substr(first, space - first);
        const std::string text = line.substr(line.find_first_not_of(" \t", space));
        if (!notes.emplace(id, text).second) throw InputError(path, number, "a second note for '" + id + "'");
    }
    return notes;
}

std::vector<LedgerRow> build_ledger(const std::vector<PaperValue>& values, const OurSources& ours,
                                    const std::map<std::string, std::string>& notes,
                                    const LedgerOptions& options) {
    std::vector<LedgerRow> rows;
    for (const auto& v : values) {
        LedgerRow row;
        row.paper = v;
        const Ours found = lookup(v, ours, values);
        row.ours = found.text;
        std::vector<std::string> remarks;
        if (!found.remark.empty()) remarks.push_back(found.remark);
        const auto note = notes.find(v.id);

        Decimal p, o;
        const bool paper_number = parse_decimal(v.paper, p);
        const bool our_number = !row.ours.empty() && parse_decimal(row.ours, o);
        std::string automatic;  // the reason found by rule, for a difference

        if (row.ours.empty()) {
            row.verdict = Verdict::differs;
            row.digits = row.printed = "-";
            if (v.table == "1") {
                const int g = g_of(to_long(v.Np, "paper_values", v.line, "Np"));
                automatic = "misprint: row g = " + std::to_string(g) + " can hold m = 0.." + std::to_string(g - 1) +
                            " only; this extra cell has no counterpart";
            } else {
                automatic = "we have no such value";
            }
        } else if (!paper_number || !our_number) {
            // NA on either side: they agree only if both are NA
            row.digits = row.printed = "-";
            if (v.paper == "NA" && row.ours == "NA") {
                row.verdict = Verdict::match;
            } else {
                row.verdict = Verdict::differs;
                automatic = v.paper == "NA" ? "the paper has no value here" : "we obtain no value here";
            }
        } else {
            const DigitAgreement a = compare_printed(p, o);
            row.digits = std::to_string(a.agreeing());
            row.printed = std::to_string(a.printed);
            if (a.all_agree()) {
                row.verdict = Verdict::match;
                if (is_real_quantity(v.quantity) && v.table == "1" && !a.truncated)
                    remarks.push_back("the printed digits are ours rounded, not truncated");
                if (v.quantity == "abs_error" &&
                    (std::abs(std::strtold(v.paper.c_str(), nullptr)) < options.roundoff ||
                     std::abs(std::strtold(row.ours.c_str(), nullptr)) < options.roundoff))
                    remarks.push_back("below the round-off level, where the digits depend on the order of operations");
            } else {
                const std::string inconsistency = v.table == "5" && v.quantity == "value"
                                                      ? table5_consistency(v, values)
                                                      : std::string();
                const long double paper_value = std::strtold(v.paper.c_str(), nullptr);
                const long double our_value = std::strtold(row.ours.c_str(), nullptr);
                const long double gap = static_cast<long double>(abs(wide(v.paper) - wide(row.ours)));
                bool roundoff = false;
                if (v.quantity == "abs_error")
                    roundoff = std::abs(paper_value) < options.roundoff || std::abs(our_value) < options.roundoff;
                else if (v.quantity == "value" || v.quantity == "exact")
                    roundoff = gap < options.roundoff;
                if (!inconsistency.empty()) {
                    row.verdict = Verdict::differs;
                    automatic = inconsistency;
                } else if (roundoff) {
                    row.verdict = Verdict::roundoff;
                } else {
                    row.verdict = Verdict::differs;
                }
            }
        }
        if (row.verdict == Verdict::differs) {
            if (note != notes.end()) row.reason = note->second;
            else if (!automatic.empty()) row.reason = automatic;
            else row.reason = "unexplained";
            if (note != notes.end() && !automatic.empty()) row.reason = automatic + "; " + note->second;
        } else if (note != notes.end()) {
            remarks.push_back(note->second);
        }
        for (const auto& remark : remarks) row.reason += (row.reason.empty() ? "" : "; ") + remark;
        rows.push_back(row);
    }
    return rows;
}

namespace {

std::string pad(const std::string& s, std::size_t width) {
    return s.size() >= width ? s : s + std::string(width - s.size(), ' ');
}

struct Counts {
    int total = 0, match = 0, roundoff = 0, differs = 0, unexplained = 0;
};

std::map<std::string, Counts> count_by_table(const std::vector<LedgerRow>& rows) {
    std::map<std::string, Counts> counts;
    for (const auto& r : rows) {
        for (const std::string& key : {r.paper.table, std::string("all")}) {
            Counts& c = counts[key];
            ++c.total;
            if (r.verdict == Verdict::match) ++c.match;
            if (r.verdict == Verdict::roundoff) ++c.roundoff;
            if (r.verdict == Verdict::differs) ++c.differs;
            if (r.verdict == Verdict::differs && r.reason.rfind("unexplained", 0) == 0) ++c.unexplained;
        }
    }
    return counts;
}

// Long digit strings break in a narrow column: allow a line break every 12 characters.
std::string breakable_number(const std::string& text) {
    std::string out;
    for (std::size_t i = 0; i < text.size(); ++i) {
        if (i > 0 && i % 12 == 0) out += "\\allowbreak{}";
        out += latex_escape(std::string(1, text[i]));
    }
    return out;
}

// Ours for the report: the paper's digits plus three more, truncated, so that a reader sees where
// the agreement ends; integers and NA as they are.
std::string ours_for_report(const LedgerRow& r) {
    Decimal o;
    if (r.ours.empty()) return "---";
    if (!parse_decimal(r.ours, o) || !is_real_quantity(r.paper.quantity)) return r.ours;
    Decimal p;
    std::size_t n = 6;
    if (parse_decimal(r.paper.paper, p) && !p.zero) n = p.digits.size() + 3;
    n = std::min<std::size_t>(n, o.zero ? 1 : o.digits.size());
    return scientific_truncated(o, n);
}

// The row and column labels of paper_values.txt as LaTeX: "Case_III,psi_mean" -> "Case III,
// $\psi_{\mathrm{mean}}$", "p_E[7]" -> "$p_E$[7]", "h=9.76E-04" -> "$h$ = 9.76E-04".
std::string latex_label(const std::string& label) {
    static const std::vector<std::pair<std::string, std::string>> tokens{
        {"psi(1/2)", "$\\psi(1/2)$"}, {"psi_mean", "$\\psi_{\\mathrm{mean}}$"}, {"p_m", "$p_m$"},
        {"p_U", "$p_U$"},           {"p_E", "$p_E$"},        {"h=", "$h$ = "},
        {"m=", "$m$ = "},           {",", ", "},             {"_", " "}};
    if (label == "h") return "$h$";
    std::string out;
    for (std::size_t i = 0; i < label.size();) {
        bool matched = false;
        for (const auto& [from, to] : tokens)
            if (label.compare(i, from.size(), from) == 0) {
                out += to;
                i += from.size();
                matched = true;
                break;
            }
        if (!matched) out += latex_escape(std::string(1, label[i++]));
    }
    return out;
}

std::string source_label(const PaperValue& v) { return latex_label(v.row) + ", " + latex_label(v.column); }

}  // namespace

std::string ledger_text(const std::vector<LedgerRow>& rows, const std::string& provenance) {
    std::ostringstream out;
    const auto counts = count_by_table(rows);
    out << "# " << provenance << "\n";
    out << "# Reproduction ledger: every number printed in Tables 1, 3, 4 and 5 of da Silva et al. (2022)\n";
    out << "# (paper/paper_values.txt) beside ours. digits: leading significant digits that agree, of `printed`;\n";
    out << "# all printed digits agree when the paper's number is ours truncated or rounded to its length.\n";
    out << "# verdict: match | round-off region (|E| below the round-off level, or solutions differing only\n";
    out << "# below it) | differs (reason: the rest of the line).\n";
    for (const auto& [table, c] : counts)
        out << "# " << (table == "all" ? std::string("all tables") : "Table " + table) << ": " << c.total
            << " numbers, " << c.match << " match, " << c.roundoff << " round-off region, " << c.differs
            << " differ (" << c.unexplained << " unexplained)\n";
    out << "# columns: id table paper ours digits printed verdict reason\n";
    std::size_t w_id = 2, w_paper = 5, w_ours = 4;
    for (const auto& r : rows) {
        w_id = std::max(w_id, r.paper.id.size());
        w_paper = std::max(w_paper, r.paper.paper.size());
        w_ours = std::max(w_ours, r.ours.empty() ? std::size_t(1) : r.ours.size());
    }
    for (const auto& r : rows) {
        std::string verdict = verdict_name(r.verdict);
        std::replace(verdict.begin(), verdict.end(), ' ', '_');  // one token per column
        std::string line = pad(r.paper.id, w_id) + " " + r.paper.table + " " + pad(r.paper.paper, w_paper) + " " +
                           pad(r.ours.empty() ? "-" : r.ours, w_ours) + " " + pad(r.digits, 2) + " " +
                           pad(r.printed, 2) + " " + pad(verdict, 16) + " " + r.reason;
        while (!line.empty() && line.back() == ' ') line.pop_back();
        out << line << "\n";
    }
    return out.str();
}

std::string ledger_latex(const std::vector<LedgerRow>& rows, const std::string& provenance) {
    std::ostringstream out;
    out << "% " << provenance << "\n";
    out << "% Generated: do not edit. Needs booktabs and longtable.\n";
    out << "{\\footnotesize\n";
    out << "\\begin{longtable}{@{}l>{\\raggedright\\arraybackslash}p{2.4cm}>{\\raggedright\\arraybackslash}p{2.5cm}"
           ">{\\raggedright\\arraybackslash}p{2.5cm}rl>{\\raggedright\\arraybackslash}p{3.6cm}@{}}\n";
    const std::string head =
        "Tab. & Row, column & Paper & Ours & Dig. & Verdict & Reason or remark \\\\\n";
    out << "\\toprule\n" << head << "\\midrule\n\\endfirsthead\n";
    out << "\\toprule\n" << head << "\\midrule\n\\endhead\n";
    out << "\\midrule\n\\multicolumn{7}{r@{}}{\\emph{continued}}\\\\\n\\endfoot\n\\bottomrule\n\\endlastfoot\n";
    std::string previous_table;
    for (const auto& r : rows) {
        if (!previous_table.empty() && r.paper.table != previous_table) out << "\\midrule\n";
        previous_table = r.paper.table;
        const std::string digits = r.digits == "-" ? "--" : r.digits + "/" + r.printed;
        std::string verdict = verdict_name(r.verdict);
        if (r.verdict == Verdict::differs) verdict = "\\textbf{differs}";
        out << r.paper.table << " & " << source_label(r.paper) << " & \\texttt{"
            << breakable_number(r.paper.paper) << "} & \\texttt{" << breakable_number(ours_for_report(r)) << "} & "
            << digits << " & " << verdict << " & " << latex_escape(r.reason) << " \\\\\n";
    }
    out << "\\end{longtable}\n}\n";
    return out.str();
}

std::string ledger_summary_tex(const std::vector<LedgerRow>& rows, const std::string& provenance,
                               const LedgerOptions& options) {
    std::ostringstream out;
    const auto counts = count_by_table(rows);
    out << "% " << provenance << "\n";
    out << "% Generated: do not edit. Counts of the reproduction ledger, used as \\Num{ledger-...}.\n";
    out << "\\providecommand\\DefNum[2]{\\expandafter\\def\\csname num@#1\\endcsname{#2}}\n";
    for (const auto& [table, c] : counts) {
        const std::string key = "ledger-" + (table == "all" ? std::string("all") : "t" + table);
        out << "\\DefNum{" << key << "-total}{" << c.total << "}\n";
        out << "\\DefNum{" << key << "-match}{" << c.match << "}\n";
        out << "\\DefNum{" << key << "-roundoff}{" << c.roundoff << "}\n";
        out << "\\DefNum{" << key << "-differs}{" << c.differs << "}\n";
        out << "\\DefNum{" << key << "-unexplained}{" << c.unexplained << "}\n";
    }
    {
        Decimal d;
        std::string threshold = latex_escape(options.roundoff_text);
        if (parse_decimal(options.roundoff_text, d) && !d.zero && d.digits.find_first_not_of('0', 1) == std::string::npos)
            threshold = (d.digits[0] == '1' ? std::string("\\ensuremath{")
                                            : "\\ensuremath{" + d.digits.substr(0, 1) + "\\times") +
                        "10^{" + std::to_string(d.exponent) + "}}";
        out << "\\DefNum{ledger-roundoff}{" << threshold << "}\n";
    }
    // Table 1 above 1e-26, the cells NOTES.md says reproduce exactly (issue 3: all 41 must match)
    int above = 0, above_match = 0;
    for (const auto& r : rows)
        if (r.paper.table == "1" && r.paper.quantity == "abs_error" && r.paper.paper != "NA" &&
            std::strtold(r.paper.paper.c_str(), nullptr) > 1e-26L) {
            ++above;
            if (r.verdict == Verdict::match) ++above_match;
        }
    // How Table 1 prints: cut or rounded (NOTES.md says cut)
    int cut_only = 0, rounded_only = 0;
    for (const auto& r : rows) {
        if (r.paper.table != "1" || r.paper.quantity != "abs_error" || r.ours.empty()) continue;
        Decimal p, o;
        if (!parse_decimal(r.paper.paper, p) || !parse_decimal(r.ours, o)) continue;
        const DigitAgreement a = compare_printed(p, o);
        cut_only += a.truncated && !a.rounded;
        rounded_only += a.rounded && !a.truncated;
    }
    out << "\\DefNum{ledger-t1-truncated-only}{" << cut_only << "}\n";
    out << "\\DefNum{ledger-t1-rounded-only}{" << rounded_only << "}\n";
    out << "\\DefNum{ledger-t1-above-threshold}{\\ensuremath{10^{-26}}}\n";
    out << "\\DefNum{ledger-t1-above26-total}{" << above << "}\n";
    out << "\\DefNum{ledger-t1-above26-match}{" << above_match << "}\n";
    return out.str();
}

}  // namespace paper
