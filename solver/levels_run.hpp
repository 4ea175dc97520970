// What the `solver` program does, as a library: options -> the text of a levels file (or of one
// level's field), and optionally of a timing file. The command line is parsed in cli.hpp; main.cpp
// only wires the two together.
//
// Light on purpose: the command line and main include this header, and it pulls in no numerics.
// The precision and the output form are enums of the format library (precision.hpp and
// levels_file.hpp, which bring Boost.Multiprecision); they are declared here without their
// enumerators (an opaque enum declaration names a complete type), and RunOptions' constructor,
// defined where the enumerators are known, sets their defaults.
#pragma once

#include <cstddef>
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "names.hpp"

namespace levels {
enum class Precision;    // precision.hpp
enum class TableFormat;  // levels_file.hpp
}  // namespace levels

namespace sph {

// Levels are g in N_p = 2^g. Steady cases: 1 <= A <= B <= 20 (N_p up to 1048576, well under a
// second per level). Case III costs N_p^2 / 2 particle-steps per level, growing fourfold per
// level: its last level is capped at 16.
constexpr int min_level = 1;
constexpr int max_steady_level = 20;
constexpr int max_unsteady_level = 16;

// Case III: at most this many time steps (--dt, --time-steps-per-h).
constexpr std::size_t max_time_steps = std::size_t(1) << 24;

struct RunOptions {
    RunOptions();  // precision float128, format text (levels_run.cpp)

    HeatCase which = HeatCase::I;
    KernelName kernel = KernelName::cubic;
    int first_level = 3;
    int last_level = 3;
    levels::Precision precision;
    std::string output = "-";   // "-" is standard output
    levels::TableFormat format;  // --format: text (the levels file), csv or json
    std::string timing_output;   // --timing FILE: the CPU time of every level ("" = none)
    bool field = false;          // one level: columns x psi exact
    // The failure studies' options; the defaults are the paper's scene. Numbers are kept as the
    // text given, parsed in the working type, and written back as given.
    std::string smoothing_ratio;  // --smoothing-ratio K (k = h/dx); empty: 1
    std::string jitter;           // --jitter A; empty: none
    bool seed_given = false;      // --seed S
    std::uint64_t seed = 1;
    std::size_t fixed_steps = 0;  // --dt 1/N_t: N_t (0: dt = h)
    std::size_t steps_per_spacing = 1;  // --time-steps-per-h R
    bool steps_per_spacing_given = false;
    InitialCondition initial = InitialCondition::sine;  // --initial
    bool initial_given = false;
};

// The names of the precisions and output forms on the command line (levels::parse_precision,
// levels::parse_table_format).
std::optional<levels::Precision> parse_precision_name(const std::string& name);
const char* precision_text(levels::Precision precision);  // "float128", "long-double", ...
const char* precision_choices();
std::optional<levels::TableFormat> parse_output_format(const std::string& name);

// Throws levels::UsageError when the levels are out of range, reversed, or several with --field,
// and when an option is given for a case it does not apply to or with a bad value.
void check_run_options(const RunOptions& options);

// --dt VALUE: the number of steps N_t = 1/VALUE, which must be a whole number in 1 .. max_time_steps
// (VALUE an exact decimal, e.g. 0.001 or 1e-3). Throws levels::UsageError otherwise.
std::size_t parse_time_step(const std::string& text);

// The exact decimal of 1/N for N = 2^a 5^b ("0.001" for 1000), how --dt is written back.
std::string reciprocal_decimal(std::size_t steps);

// True when the option's value (a decimal text) is exactly 1, or exactly 0: such values are the
// defaults and are left out of the provenance.
bool decimal_is_one(const std::string& text);
bool decimal_is_zero(const std::string& text);

// "solver --case I --kernel cubic --levels 3:16 --precision float128" (+ the non-default options
// of the failure studies, + " --field"): the arguments in a fixed order; the output files and
// their form (-o, --format, --timing) are left out, as they do not change the numbers.
std::string canonical_command(const RunOptions& options);

// The first comment line of every file the run writes: the canonical command, the working type,
// its round-trip digits and the program's version, e.g.
// "solver --case I --kernel cubic --levels 3:16 --precision float128; type float128; digits 36; sph_rre 2.0.0".
std::string provenance_line(const RunOptions& options);

// The memory a run takes at its largest level, in bytes, estimated from its options (the band of
// the SPH matrix, which grows with N_p and the kernel's support R K, and the working type); and
// the check run() makes before any work: levels::UsageError when that exceeds the memory the
// machine and the process's limits allow (format/memory_limit.hpp).
double memory_needed(const RunOptions& options);
void check_memory(const RunOptions& options);

struct RunOutput {
    std::string levels;  // the levels file (or the field) in the requested form
    std::string timing;  // the timing file, when options.timing_output is set; else empty
};

// Runs every level. `show_progress`: a progress line on stderr (level k of n, an estimate of the
// time left), which main asks for only when stderr is a terminal.
RunOutput run(const RunOptions& options, bool show_progress = false);

// run(options).levels.
std::string run_text(const RunOptions& options, bool show_progress = false);

}  // namespace sph
