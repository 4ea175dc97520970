#include "cli.hpp"

#include <algorithm>
#include <charconv>
#include <cstdint>
#include <tuple>
#include <utility>

#include "errors.hpp"
#include "options.hpp"

namespace sph {

namespace {

const char* usage =
    "usage: solver --case I|II|III --kernel cubic|quartic|quintic|wendland-c2|gaussian --levels A:B\n"
    "              [--precision double|long-double|float128|50|100] [-o FILE] [--format text|csv|json]\n"
    "              [--timing FILE] [--field] [--smoothing-ratio K] [--jitter A [--seed S]]\n"
    "              [--dt VALUE | --time-steps-per-h R] [--initial sine|step]   (case III)";

const char* about =
    "Solves the paper's heat-conduction cases with SPH for N_p = 2^A ... 2^B and writes a levels file\n"
    "(columns Np h psi_mid psi_mean exact_mid exact_mean; see docs/levels-format.md). With --timing,\n"
    "the CPU time of every level goes to a file of its own; the levels file stays the same.";

// "A:B" -> (A, B); check_run_options judges the range. A level beyond any int is out of range too.
std::pair<int, int> parse_levels(const std::string& text) {
    const auto [first, last] = cli::parse_range("--levels", text);
    const auto level = [](long value) { return static_cast<int>(std::min<long>(value, max_steady_level + 1)); };
    return {level(first), level(last)};
}

// A whole decimal number, nothing else (no sign, no spaces).
template <class Integer>
Integer parse_whole(const std::string& option, const std::string& text) {
    Integer value = 0;
    const char* first = text.data();
    const char* last = first + text.size();
    const auto [end, error] = std::from_chars(first, last, value);
    if (first == last || error != std::errc() || end != last)
        throw levels::UsageError(option + " '" + text + "': expected a whole number, e.g. " + option + " 4");
    return value;
}

}  // namespace

std::optional<RunOptions> parse_command_line(const std::vector<std::string>& arguments) {
    std::string case_name, kernel, levels_text, precision = "float128", format = "text";
    std::optional<std::string> smoothing_ratio, jitter, seed, dt, steps_per_h, initial;
    RunOptions run;
    cli::Options options("solver", usage, about);
    options.text("case", case_name, "CASE", "I (psi'' = e^x), II (psi'' = -pi^2 sin(pi x)) or III (heat equation to t = 1)")
        .text("kernel", kernel, "KERNEL", "cubic, quartic, quintic, wendland-c2 or gaussian")
        .text("levels", levels_text, "A:B", "N_p = 2^A ... 2^B (1 <= A <= B <= 20; <= 16 for case III)")
        .text("precision", precision, "TYPE", "double, long-double, float128 (default), 50 or 100")
        .text("output,o", run.output, "FILE", "output file (default: standard output)")
        .text("format", format, "FORM", "text (the levels file, default), csv or json")
        .text("timing", run.timing_output, "FILE", "write the CPU time of every level to FILE")
        .flag("field", run.field, "write x psi exact for the one level of --levels G:G")
        .text("smoothing-ratio", smoothing_ratio, "K", "K = h/dx > 0 (default 1)")
        .text("jitter", jitter, "A", "A in [0, 1): interior particles at i dx + A dx u, u uniform in [-1/2, 1/2)")
        .text("seed", seed, "S", "seed of the jitter, 0 .. 2^64 - 1 (default 1)")
        .text("dt", dt, "VALUE", "case III: fixed time step, 1/dt a whole number (default dt = dx)")
        .text("time-steps-per-h", steps_per_h, "R", "case III: dt = dx/R, R a whole number (default 1)")
        .text("initial", initial, "NAME", "case III: sine (default) or step")
        .require("case")
        .require("kernel")
        .require("levels");
    if (options.parse(arguments) == cli::Options::Outcome::done) return std::nullopt;

    const auto which = parse_heat_case(case_name);
    if (!which) throw levels::UsageError("--case '" + case_name + "': unknown case (use I, II or III)");
    run.which = *which;

    const auto parsed_kernel = parse_kernel_name(kernel);
    if (!parsed_kernel)
        throw levels::UsageError("--kernel '" + kernel + "': unknown kernel (use " + kernel_choices() + ")");
    run.kernel = *parsed_kernel;

    const auto parsed_precision = parse_precision_name(precision);
    if (!parsed_precision)
        throw levels::UsageError("--precision '" + precision + "': unknown precision (use one of " +
                                 precision_choices() + ")");
    run.precision = *parsed_precision;

    const auto parsed_format = parse_output_format(format);
    if (!parsed_format) throw levels::UsageError("--format '" + format + "': unknown form (use text, csv or json)");
    run.format = *parsed_format;

    std::tie(run.first_level, run.last_level) = parse_levels(levels_text);
    if (options.given("timing") && run.timing_output.empty())
        throw levels::UsageError("--timing needs a file name (e.g. --timing data/timing/case1.txt)");
    if (smoothing_ratio) run.smoothing_ratio = *smoothing_ratio;
    if (jitter) run.jitter = *jitter;
    if (seed) {
        run.seed_given = true;
        run.seed = parse_whole<std::uint64_t>("--seed", *seed);
    }
    if (dt) run.fixed_steps = parse_time_step(*dt);
    if (steps_per_h) {
        run.steps_per_spacing_given = true;
        run.steps_per_spacing = parse_whole<std::size_t>("--time-steps-per-h", *steps_per_h);
        if (run.steps_per_spacing < 1)
            throw levels::UsageError("--time-steps-per-h 0: R must be at least 1 (dt = dx/R)");
    }
    if (initial) {
        const auto parsed = parse_initial_condition(*initial);
        if (!parsed) throw levels::UsageError("--initial '" + *initial + "': unknown initial condition (use sine or step)");
        run.initial = *parsed;
        run.initial_given = true;
    }
    check_run_options(run);
    return run;
}

std::optional<RunOptions> parse_command_line(int argc, const char* const argv[]) {
    std::vector<std::string> arguments;
    for (int i = 1; i < argc; ++i) arguments.emplace_back(argv[i]);
    return parse_command_line(arguments);
}

}  // namespace sph
