// Shared code of the table generators table1 ... table5 (issue 3): the data layout, the
// plain-text and LaTeX layout, the paper's number formats and the criterion that calls an order
// of accuracy "obtained" a posteriori (Tables 3 and 4).
//
// Every generator writes two files:
//   - a text twin, a levels file (docs/levels-format.md) laid out like the paper's table: comment
//     lines (what the table is, where it comes from, the criterion used), one "# columns:" line and
//     one row per table row, aligned under the column names. The reproduction ledger
//     (ledger_core.cpp) reads it back with levels::read_levels_file, so every cell is one token;
//   - a LaTeX float (booktabs) for the report, labelled tab:tableN.
// Outputs are deterministic: they name their inputs by their place in the data layout, never by
// the directory the generator was given, so a regeneration elsewhere (make check) is
// byte-identical.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include <boost/program_options.hpp>

#include "latex_text.hpp"
#include "precision.hpp"
#include "rre_table.hpp"

namespace tables {

using Real = levels::float128;

// ---- The data layout (README.md, "Data layout"; the Makefile builds the same names) ----------

// "I", "II", "III" for case 1, 2, 3.
std::string roman(int case_number);
// "solver/case1_cubic.txt": relative to the data directory.
std::string solver_file(int case_number, const std::string& kernel);
// "rre/case1_cubic_mid_known.txt"; var is mid or mean, orders known or apparent.
std::string rre_file(int case_number, const std::string& kernel, const std::string& var, const std::string& orders);
// dir + "/" + relative, or relative alone when dir is "" or ".".
std::string in_dir(const std::string& dir, const std::string& relative);

// ---- Number formats --------------------------------------------------------------------------

// The paper's Table 1 format: `digits` significant digits, cut (not rounded), "2.73E-04"
// (NOTES.md). Works on the decimal text, so no digit of the input is lost or invented.
std::string truncated(const std::string& number, std::size_t digits);
// The same, rounded half up: for measured quantities (Table 2).
std::string rounded(const std::string& number, std::size_t digits);
// A number text in the paper's style, every digit kept: "1.25e-01" -> "1.25E-01".
std::string upper_exponent(const std::string& number);
// An order such as 2, 10 or 2.5 without trailing zeros.
std::string order_text(const Real& order);

// ---- Layout ----------------------------------------------------------------------------------

// The text twin: `comments` (each line gets "# "), then the columns line and the rows, each cell
// left-aligned in a column as wide as its widest entry, two blanks apart, no trailing blanks.
// The rows are indented by the width of "# columns: " so that they sit under the names.
std::string text_twin(const std::vector<std::string>& comments, const std::vector<std::string>& columns,
                      const std::vector<std::vector<std::string>>& rows);

// A booktabs float: \begin{table}...\caption{caption}\label{label}... `spec` is the tabular
// column specification, `header` and `rows` are already LaTeX; a row of one cell is written as it
// is (a rule such as "\\midrule"). `size` is a font-size command
// ("\small", "\footnotesize", ...). Notes, if any, go under the table in \footnotesize.
std::string latex_table(const std::string& comment, const std::string& caption, const std::string& label,
                        const std::string& size, const std::string& spec, const std::vector<std::string>& header,
                        const std::vector<std::vector<std::string>>& rows,
                        const std::vector<std::string>& notes = {});
using levels::latex_escape;

// ---- Orders obtained a posteriori (Tables 3 and 4) --------------------------------------------
//
// The paper lists, for each extrapolation m, the order of accuracy "obtained" a posteriori, and
// stops at the first m where none is (degeneration). It never states its test; its text counts a
// single level ("we now attain a single result in the order of accuracy equal to 10 for the p_U
// set, i.e., p_4 = 10", Sec. 4.1, case II). The criterion used here:
//
//   An order P is obtained at m when the a-posteriori order p (p_U or p_E of rre's rows at m) lies
//   within `tolerance` of P on at least `min_levels` consecutive levels, where P is one of the
//   true orders the error expansion can have, P = p0 + k dp (k = 0, 1, ...; Eq. 6 and 34), and P
//   is at least the order obtained at m - 1 (the RRE removes one term per extrapolation, so the
//   obtained orders never decrease; this also keeps round-off noise, whose orders scatter far
//   below, from counting). The set is the orders obtained at m = 0, 1, ... up to the first m
//   where no P qualifies.
//
// Defaults: tolerance 0.1 (rre's own --order-tolerance, the threshold of its "non-asymptotic"
// diagnosis) and min_levels 1 (the paper's own practice, quoted above). If several P qualify at
// one m, the one with the longest run wins, then the one hit at more levels, then the smaller.
struct OrderCriterion {
    Real p0 = 2;
    Real dp = 2;
    Real tolerance = Real(1) / 10;
    int min_levels = 1;
};

struct OrderAtM {
    int m = 0;
    bool obtained = false;
    Real order = 0;               // P, when obtained
    std::vector<long> hits;       // the levels (Np) where |p - P| <= tolerance
    int run = 0;                  // longest run of consecutive hit levels
    // When not obtained: the value closest to an admissible P, for the report.
    bool any_value = false;       // false when rre gave no p at this m (all NA, or no rows)
    std::string closest_text;     // p as written by rre
    long closest_Np = 0;
    Real closest_order = 0;       // the admissible P it is closest to
};

// Orders obtained for one column ("p_U" or "p_E") of an rre output file: the entries for
// m = 0 .. first failure (that last entry has obtained == false), or up to the last m in the
// file when none fails.
std::vector<OrderAtM> obtained_orders(const paper::RreTable& table, const std::string& column,
                                      const OrderCriterion& criterion);
// The obtained orders as the paper prints a set, "{2,4,6,8}" (one token, for the text twin);
// "{}" when none. `separator` ", " gives the LaTeX form.
std::string order_set(const std::vector<OrderAtM>& orders, const std::string& separator = ",");
// One line of evidence per m, for the comments of the text twin.
std::vector<std::string> order_evidence(const std::vector<OrderAtM>& orders, const std::string& column,
                                        const OrderCriterion& criterion);
// The criterion in words, with its parameters: lines for the text twin, and one LaTeX sentence.
std::vector<std::string> criterion_text(const OrderCriterion& criterion);
std::string criterion_latex(const OrderCriterion& criterion);

// ---- Command lines ---------------------------------------------------------------------------

// Options every generator has: --data DIR (the data directory, default "data"), --txt FILE and
// --tex FILE (the two outputs, both required), --help.
struct CommonOptions {
    std::string data = "data";
    std::string txt;
    std::string tex;
    bool help = false;
};

// Adds the common options to `description`, bound to `options`.
void add_common_options(boost::program_options::options_description& description, CommonOptions& options);

// Parses the command line with Boost.Program_options (no positional arguments). Throws
// levels::UsageError for an unknown option, a bad value or a missing --txt / --tex.
void parse_command_line(int argc, char** argv, const boost::program_options::options_description& description,
                        const CommonOptions& options);

// Parses a float128 option value; throws UsageError naming the option.
Real parse_option_real(const std::string& option, const std::string& text);

// Writes both outputs atomically (levels::write_file_atomically).
void write_outputs(const CommonOptions& options, const std::string& txt, const std::string& tex);

// Runs `body` and maps exceptions to one stderr line, "PROGRAM: error: FILE:LINE: problem", and
// the exit code: 1 for bad data, 2 for a bad command line (docs/TEAM-NOTES.md).
int run_main(const char* program, int (*body)(int, char**), int argc, char** argv);

}  // namespace tables
