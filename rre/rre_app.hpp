// The rre program as a library: command line -> Options -> output text. Throws
// levels::UsageError (exit 2) and levels::InputError (exit 1); only main() prints and exits.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "levels_file.hpp"
#include "precision.hpp"
#include "richardson.hpp"

namespace rre {

enum class Mode { table, best, gci };
enum class ReportFormat { text, markdown, latex };

struct Options {
    std::string input = "-";   // levels file; "-" reads standard input
    std::string output = "-";  // "-" writes standard output
    std::vector<std::string> vars{"psi_mid"};  // --var, repeatable with --best
    Orders orders = Orders::known;
    std::string p0 = "2";  // numbers stay text until the working type is known
    std::string dp = "2";
    // --exact VALUE / --exact-column COLUMN: at most one (of one kind) for the triangle and --gci;
    // with --best none, or one per --var, in the same order.
    std::vector<std::string> exact_values;
    std::vector<std::string> exact_columns;
    std::optional<levels::Precision> precision;
    std::optional<int> max_m;
    std::optional<std::string> order_tolerance;  // default "0.1"
    std::optional<std::string> noise_factor;     // default default_noise_factor
    std::optional<std::string> ratio_tolerance;  // default "1e-6"
    bool vars_given = false;
    Mode mode = Mode::table;
    ReportFormat format = ReportFormat::text;
    bool help = false;
};

inline const char* default_order_tolerance = "0.1";
inline const char* default_noise_factor = "10";
inline const char* default_ratio_tolerance = "1e-6";

// Parses the arguments after the program name. Throws levels::UsageError.
Options parse_command_line(const std::vector<std::string>& arguments);

std::string usage_text();

// The normalised command for the provenance line: "rre --var psi_mid --orders known ... FILE".
std::string command_text(const Options& options);

// The precision rre computes in for this table: the explicit --precision if it holds the input's
// digits (else UsageError), otherwise float128, 50 or 100 digits by the digits of the columns read.
levels::Precision choose_precision(const Options& options, const levels::LevelsTable& table);

// Runs rre on a parsed table and returns the output text: the triangle or the --best table (levels
// files), or the --gci report (a levels file of quantity/value pairs, Markdown or LaTeX).
std::string run(const Options& options, const levels::LevelsTable& table);

}  // namespace rre
