// The rre program as a library: command line -> Options -> output text. Throws
// levels::UsageError (exit 2) and levels::InputError (exit 1); only main() prints and exits.
// A light header: no Boost.Multiprecision, no Boost.Program_options, so that a caller that only
// runs rre (the benchmark, the failure studies' tests) compiles fast.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "orders.hpp"

namespace levels {
struct LevelsTable;
}

namespace rre {

// What rre writes: the triangle (default), --best, --gci, --lsq, or --report FILE (HTML or Markdown).
enum class Mode { table, best, gci, lsq, report };
// --format: the table forms of every mode; --gci also as Markdown or LaTeX.
enum class OutputFormat { text, csv, json, markdown, latex };
// The form of --best, --gci and --lsq in text: one line per variable (summary) or the full table.
// automatic: the summary when standard output is a terminal and no -o or --format is given, so
// that files and pipes keep getting the table.
enum class Layout { automatic, table, summary };

struct Options {
    std::string input = "-";   // levels file; "-" reads standard input
    std::string output = "-";  // "-" writes standard output
    std::vector<std::string> vars{"psi_mid"};  // --var, repeatable (or a comma-separated list, '\,' a comma)
    bool vars_given = false;
    std::string spacing = "h";          // --spacing COLUMN: the grid spacing h
    std::optional<std::string> cells;   // --cells COLUMN: h = N^(-1/D) from the cell counts N
    std::optional<int> dim;             // --dim D, with --cells
    std::optional<int> digits;          // --digits N: at most N significant digits per number
    Orders orders = Orders::known;
    std::string p0 = "2";  // numbers stay text until the working type is known
    bool p0_given = false;  // --p0 given: with --lsq, the formal order of Eca and Hoekstra's procedure
    std::string dp = "2";
    // --exact VALUE / --exact-column COLUMN: none, or one per --var in the same order.
    std::vector<std::string> exact_values;
    std::vector<std::string> exact_columns;
    std::optional<std::string> precision;  // a levels::parse_precision name, checked by run()
    std::optional<int> max_m;
    std::optional<std::string> order_tolerance;  // default "0.1"
    std::optional<std::string> noise_factor;     // default default_noise_factor
    std::optional<std::string> ratio_tolerance;  // default "1e-6"
    Mode mode = Mode::table;
    OutputFormat format = OutputFormat::text;
    Layout layout = Layout::automatic;  // --table, --summary
    bool report_markdown = false;       // --report FILE.md (else FILE.html)
    bool terminal = false;  // standard output is a terminal (set by main; in-process callers leave it false)
    bool help = false;  // --help or --version was printed: nothing to run

    // Whether this run writes the one-line summary rather than the table.
    bool summary() const {
        if (mode == Mode::table || mode == Mode::report || format != OutputFormat::text) return false;
        if (layout != Layout::automatic) return layout == Layout::summary;
        return terminal && output == "-";
    }
};

inline const char* default_order_tolerance = "0.1";
inline const char* default_noise_factor = "10";
inline const char* default_ratio_tolerance = "1e-6";

// The working types rre computes in: binary128 ("float128"), 50 and 100 decimal digits. A narrower
// type would only add round-off to the extrapolation; every input value is read exactly into the
// narrowest of them that holds it (format/exact_precision.hpp). nullopt for any other name.
std::optional<int> working_precision(const std::string& name);  // the levels::Precision, as an int
inline const char* working_precision_choices() { return "float128, 50 or 100"; }

// Parses the arguments after the program name (cli::Options: -h/--help and --version print and
// set `help`). Throws levels::UsageError.
Options parse_command_line(const std::vector<std::string>& arguments);

// The normalised command for the provenance line: "rre --var psi_mid --orders known ... FILE".
std::string command_text(const Options& options);

// Reads the levels file of the command line (options.input, "-" for standard input), checking
// each row as it streams in for what rre needs (the columns it reads are numbers, h strictly
// decreasing): a bad row ends the read at its line, whatever follows it.
levels::LevelsTable read_input(const Options& options);

// Runs rre on a parsed table and returns the output text in options.format.
std::string run(const Options& options, const levels::LevelsTable& table);

}  // namespace rre
