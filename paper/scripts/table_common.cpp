#include "table_common.hpp"

#include <algorithm>
#include <cmath>
#include <iomanip>
#include <iostream>
#include <limits>
#include <map>
#include <sstream>
#include <stdexcept>

#include "atomic_file.hpp"
#include "decimal_text.hpp"
#include "errors.hpp"
#include "real_text.hpp"

namespace tables {

namespace po = boost::program_options;

// ---- Data layout ---------------------------------------------------------------------------------

std::string roman(int case_number) {
    switch (case_number) {
        case 1: return "I";
        case 2: return "II";
        case 3: return "III";
    }
    throw std::invalid_argument("case number " + std::to_string(case_number) + " is not 1, 2 or 3");
}

std::string solver_file(int case_number, const std::string& kernel) {
    return "solver/case" + std::to_string(case_number) + "_" + kernel + ".txt";
}

std::string rre_file(int case_number, const std::string& kernel, const std::string& var, const std::string& orders) {
    return "rre/case" + std::to_string(case_number) + "_" + kernel + "_" + var + "_" + orders + ".txt";
}

std::string in_dir(const std::string& dir, const std::string& relative) {
    if (dir.empty() || dir == ".") return relative;
    return dir.back() == '/' ? dir + relative : dir + "/" + relative;
}

// ---- Number formats ------------------------------------------------------------------------------

namespace {
paper::Decimal decimal_of(const std::string& number) {
    paper::Decimal d;
    if (!paper::parse_decimal(number, d)) throw std::invalid_argument("'" + number + "' is not a number");
    return d;
}
}  // namespace

std::string truncated(const std::string& number, std::size_t digits) {
    return paper::scientific_truncated(decimal_of(number), digits);
}

std::string rounded(const std::string& number, std::size_t digits) {
    // Rounding first leaves exactly `digits` digits, which the truncating printer keeps as they are.
    return paper::scientific_truncated(paper::round_digits(decimal_of(number), digits), digits);
}

std::string upper_exponent(const std::string& number) {
    std::string text = number;
    for (char& c : text)
        if (c == 'e') c = 'E';
    return text;
}

std::string order_text(const Real& order) {
    using std::floor;
    using std::abs;
    if (order == floor(order) && abs(order) < 1000000) return std::to_string(static_cast<long>(order));
    std::ostringstream out;
    out << std::setprecision(6) << order;
    return out.str();
}

// ---- Layout --------------------------------------------------------------------------------------

std::string text_twin(const std::vector<std::string>& comments, const std::vector<std::string>& columns,
                      const std::vector<std::vector<std::string>>& rows) {
    std::vector<std::size_t> width(columns.size(), 0);
    for (std::size_t c = 0; c < columns.size(); ++c) width[c] = columns[c].size();
    for (const auto& row : rows) {
        if (row.size() != columns.size()) throw std::logic_error("text_twin: row width differs from columns");
        for (std::size_t c = 0; c < row.size(); ++c) width[c] = std::max(width[c], row[c].size());
    }
    const auto line = [&](const std::vector<std::string>& cells) {
        std::string out;
        for (std::size_t c = 0; c < cells.size(); ++c) {
            out += cells[c];
            if (c + 1 < cells.size()) out += std::string(width[c] - cells[c].size() + 2, ' ');
        }
        return out;
    };
    const std::string prefix = "# columns: ";
    std::string text;
    for (const auto& comment : comments) text += comment.empty() ? "#\n" : "# " + comment + "\n";
    text += prefix + line(columns) + "\n";
    for (const auto& row : rows) text += std::string(prefix.size(), ' ') + line(row) + "\n";
    return text;
}

std::string latex_table(const std::string& comment, const std::string& caption, const std::string& label,
                        const std::string& size, const std::string& spec, const std::vector<std::string>& header,
                        const std::vector<std::vector<std::string>>& rows, const std::vector<std::string>& notes) {
    const auto line = [](const std::vector<std::string>& cells) {
        std::string out;
        for (std::size_t c = 0; c < cells.size(); ++c) out += (c ? " & " : "") + cells[c];
        return out + " \\\\\n";
    };
    std::string text;
    std::istringstream comments(comment);
    for (std::string l; std::getline(comments, l);) text += "% " + l + "\n";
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

// ---- Orders obtained a posteriori ----------------------------------------------------------------

namespace {

struct OrderValue {
    std::size_t level_index;  // position in table.levels(): consecutive levels differ by one
    long Np;
    std::string text;
    Real value;
};

std::vector<OrderValue> order_values(const paper::RreTable& table, int m, const std::string& column) {
    std::vector<OrderValue> values;
    const auto& levels_list = table.levels();
    for (std::size_t i = 0; i < levels_list.size(); ++i) {
        const auto cell = table.cell(levels_list[i], m, column);
        if (!cell || paper::is_na(*cell)) continue;
        Real value;
        if (levels::parse_real(*cell, value) != levels::NumberProblem::none)
            throw levels::InputError(table.path(), 0,
                                     "column '" + column + "' at Np = " + std::to_string(levels_list[i]) +
                                         ", m = " + std::to_string(m) + ": '" + *cell + "' is neither a number nor NA");
        values.push_back({i, levels_list[i], *cell, value});
    }
    return values;
}

std::string fixed3(const Real& value) {
    std::ostringstream out;
    out << std::fixed << std::setprecision(3) << value;
    return out.str();
}

}  // namespace

std::vector<OrderAtM> obtained_orders(const paper::RreTable& table, const std::string& column,
                                      const OrderCriterion& criterion) {
    using std::abs;
    using std::round;
    using std::ceil;
    if (!table.has_column(column))
        throw levels::InputError(table.path(), 0, "no column '" + column + "' (is this rre output?)");
    if (!(criterion.dp > 0)) throw levels::UsageError("--dp must be positive");
    std::vector<OrderAtM> result;
    long k_min = 0;  // orders below p0 + k_min dp are not admissible at this m
    for (int m = 0; m <= table.max_m(); ++m) {
        OrderAtM entry;
        entry.m = m;
        const std::vector<OrderValue> values = order_values(table, m, column);
        entry.any_value = !values.empty();
        // Hits per admissible order index k, in level order.
        std::map<long, std::vector<const OrderValue*>> hits;
        Real closest_deviation = std::numeric_limits<Real>::max();
        for (const OrderValue& v : values) {
            long k = static_cast<long>(round((v.value - criterion.p0) / criterion.dp));
            if (k < k_min) k = k_min;
            const Real P = criterion.p0 + Real(k) * criterion.dp;
            const Real deviation = abs(v.value - P);
            if (deviation < closest_deviation) {
                closest_deviation = deviation;
                entry.closest_text = v.text;
                entry.closest_Np = v.Np;
                entry.closest_order = P;
            }
            if (deviation <= criterion.tolerance) hits[k].push_back(&v);
        }
        // The best admissible order: longest run of consecutive levels, then most hits, then smallest.
        long best_k = -1;
        int best_run = 0;
        std::size_t best_count = 0;
        for (const auto& [k, list] : hits) {
            int run = 1, longest = 1;
            for (std::size_t i = 1; i < list.size(); ++i) {
                run = (list[i]->level_index == list[i - 1]->level_index + 1) ? run + 1 : 1;
                longest = std::max(longest, run);
            }
            if (longest > best_run || (longest == best_run && list.size() > best_count)) {
                best_k = k;
                best_run = longest;
                best_count = list.size();
            }
        }
        if (best_k >= 0 && best_run >= criterion.min_levels) {
            entry.obtained = true;
            entry.order = criterion.p0 + Real(best_k) * criterion.dp;
            entry.run = best_run;
            for (const OrderValue* v : hits[best_k]) entry.hits.push_back(v->Np);
            k_min = best_k;
        }
        result.push_back(entry);
        if (!entry.obtained) break;
    }
    return result;
}

std::string order_set(const std::vector<OrderAtM>& orders, const std::string& separator) {
    std::string text;
    for (const auto& entry : orders)
        if (entry.obtained) text += (text.empty() ? "" : separator) + order_text(entry.order);
    return "{" + text + "}";
}

std::vector<std::string> order_evidence(const std::vector<OrderAtM>& orders, const std::string& column,
                                        const OrderCriterion& criterion) {
    using std::abs;
    std::vector<std::string> lines;
    for (const auto& e : orders) {
        std::string line = "m=" + std::to_string(e.m) + ": ";
        if (e.obtained) {
            line += column + " = " + order_text(e.order) + " at Np =";
            for (std::size_t i = 0; i < e.hits.size(); ++i) line += (i ? ", " : " ") + std::to_string(e.hits[i]);
            line += " (" + std::to_string(e.hits.size()) + " level" + (e.hits.size() == 1 ? "" : "s") +
                    ", longest run " + std::to_string(e.run) + ")";
        } else if (!e.any_value) {
            line += "no " + column + " value (NA or no row at every level): not obtained";
        } else {
            Real value;
            levels::parse_real(e.closest_text, value);
            line += "not obtained: closest " + column + " = " + fixed3(value) + " at Np = " +
                    std::to_string(e.closest_Np) + ", " + fixed3(abs(value - e.closest_order)) + " from " +
                    order_text(e.closest_order) + " (tolerance " + order_text(criterion.tolerance) + ")";
        }
        lines.push_back(line);
    }
    return lines;
}

std::string criterion_latex(const OrderCriterion& c) {
    const std::string set = "\\{" + order_text(c.p0) + ", " + order_text(c.p0 + c.dp) + ", " +
                            order_text(c.p0 + 2 * c.dp) + ", \\dots\\}";
    const std::string where = c.min_levels == 1
                                  ? "at one level or more"
                                  : "at " + std::to_string(c.min_levels) + " consecutive levels or more";
    return "An order $P$ counts as obtained at extrapolation $m$ when the a-posteriori order at $m$ is "
           "within " + order_text(c.tolerance) + " of $P$ " + where + ", $P$ being a true order of the "
           "expansion, $P \\in " + set + "$, and at least the order obtained at $m-1$; a set stops at the "
           "first $m$ without such a $P$.";
}

std::vector<std::string> criterion_text(const OrderCriterion& c) {
    const std::string set = "{" + order_text(c.p0) + ", " + order_text(c.p0 + c.dp) + ", " +
                            order_text(c.p0 + 2 * c.dp) + ", ...}";
    const std::string where = c.min_levels == 1
                                  ? "at one level or more"
                                  : "at " + std::to_string(c.min_levels) + " consecutive levels or more";
    return {
        "Criterion: an order P is obtained at extrapolation m when the a-posteriori order at m",
        "(p_U or p_E of rre's rows) is within " + order_text(c.tolerance) + " of P " + where + ",",
        "where P is a true order of the error expansion, " + set + " (Eq. 6, 34), and P is at",
        "least the order obtained at m-1. The set stops at the first m without such a P (degeneration).",
        "p_U: apparent-order RRE (Eq. 35-36); p_E: known-order RRE with the exact value (Eq. 33, 25).",
    };
}

// ---- Command lines -------------------------------------------------------------------------------

void add_common_options(po::options_description& description, CommonOptions& options) {
    description.add_options()
        ("data", po::value<std::string>(&options.data)->default_value("data"), "the data directory (layout: README.md)")
        ("txt", po::value<std::string>(&options.txt), "the text twin to write")
        ("tex", po::value<std::string>(&options.tex), "the LaTeX table to write")
        ("help", po::bool_switch(&options.help), "this text");
}

void parse_command_line(int argc, char** argv, const po::options_description& description,
                        const CommonOptions& options) {
    try {
        po::variables_map map;
        po::store(po::command_line_parser(argc, argv).options(description).run(), map);
        po::notify(map);
    } catch (const po::error& error) {
        throw levels::UsageError(std::string(error.what()) + " (see --help)");
    }
    if (!options.help && (options.txt.empty() || options.tex.empty()))
        throw levels::UsageError("--txt FILE and --tex FILE are required (see --help)");
}

Real parse_option_real(const std::string& option, const std::string& text) {
    Real value;
    if (levels::parse_real(text, value) != levels::NumberProblem::none)
        throw levels::UsageError("--" + option + ": '" + text + "' is not a finite number");
    return value;
}

void write_outputs(const CommonOptions& options, const std::string& txt, const std::string& tex) {
    levels::write_file_atomically(options.txt, txt);
    levels::write_file_atomically(options.tex, tex);
}

int run_main(const char* program, int (*body)(int, char**), int argc, char** argv) {
    try {
        return body(argc, argv);
    } catch (const levels::UsageError& error) {
        std::cerr << program << ": error: " << error.what() << "\n";
        return levels::exit_usage;
    } catch (const levels::InputError& error) {
        std::cerr << program << ": error: " << error.where_and_what() << "\n";
        return levels::exit_bad_data;
    } catch (const std::exception& error) {
        std::cerr << program << ": error: " << error.what() << "\n";
        return levels::exit_bad_data;
    }
}

}  // namespace tables
