#include "levels_run.hpp"
#include "levels_run_detail.hpp"

#include <algorithm>
#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

#include "errors.hpp"
#include "format/decimal.hpp"
#include "real_text.hpp"

namespace sph {

using levels_run_detail::jitter_active;
using levels_run_detail::smoothing_ratio_active;

namespace {

// |value| < 1
bool below_one(const levels::Decimal& d) { return d.zero || d.exponent < 0; }

std::string levels_text_of(const RunOptions& options) {
    return std::to_string(options.first_level) + ":" + std::to_string(options.last_level);
}


}  // namespace

bool decimal_is_one(const std::string& text) {
    return levels::compare_decimal(text, "1") == 0;
}

bool decimal_is_zero(const std::string& text) {
    return levels::compare_decimal(text, "0") == 0;
}

std::size_t parse_time_step(const std::string& text) {
    const std::string what = "--dt '" + text + "': ";
    const auto d = levels::parse_decimal(text);
    if (!d) throw levels::UsageError(what + "not a number (write a decimal such as 0.001 or 1e-3)");
    if (d->negative || d->zero) throw levels::UsageError(what + "the time step must be positive");
    // dt = digits 10^scale with `digits` a whole number without trailing zeros; then
    // 1 / dt = 10^-scale / digits must be a whole number N_t.
    const std::string whole = d->digits.substr(0, d->digits.find_last_not_of('0') + 1);
    const long scale = d->exponent - static_cast<long>(whole.size()) + 1;
    const std::string hint = "1/dt must be a whole number of steps to t = 1 (e.g. --dt 0.001 or 0.0009765625)";
    if (scale > 0 || (scale == 0 && whole != "1") || whole.size() > 19 || -scale > 38)
        throw levels::UsageError(what + hint);
    const unsigned long long digits = std::stoull(whole);
    unsigned __int128 power = 1;
    for (long k = 0; k < -scale; ++k) power *= 10;
    if (power % digits != 0) throw levels::UsageError(what + hint);
    const unsigned __int128 steps = power / digits;
    if (steps > max_time_steps)
        throw levels::UsageError(what + "more than " + std::to_string(max_time_steps) +
                                 " time steps (choose a larger dt)");
    return static_cast<std::size_t>(steps);
}

std::string reciprocal_decimal(std::size_t steps) {
    if (steps == 0) throw std::invalid_argument("reciprocal_decimal: zero");
    std::size_t rest = steps;
    int twos = 0, fives = 0;
    while (rest % 2 == 0) rest /= 2, ++twos;
    while (rest % 5 == 0) rest /= 5, ++fives;
    if (rest != 1) throw std::invalid_argument("reciprocal_decimal: 1/N has no finite decimal");
    const int places = std::max(twos, fives);
    if (places == 0) return "1";
    unsigned __int128 power = 1;
    for (int k = 0; k < places; ++k) power *= 10;
    unsigned __int128 digits = power / steps;  // 10^places / N, fewer than `places` digits
    std::string text;
    while (digits > 0) {
        text.insert(text.begin(), static_cast<char>('0' + static_cast<int>(digits % 10)));
        digits /= 10;
    }
    return "0." + std::string(static_cast<std::size_t>(places) - text.size(), '0') + text;
}

void check_run_options(const RunOptions& options) {
    const int cap = is_steady(options.which) ? max_steady_level : max_unsteady_level;
    const std::string levels = levels_text_of(options);
    if (options.first_level > options.last_level)
        throw levels::UsageError("--levels " + levels + ": the first level is above the last (write A:B with A <= B)");
    if (options.first_level < min_level || options.last_level > cap)
        throw levels::UsageError("--levels " + levels + ": out of range for case " + heat_case_name(options.which) +
                                 " (choose A and B in " + std::to_string(min_level) + ".." + std::to_string(cap) +
                                 "; N_p = 2^level)");
    if (options.field && options.first_level != options.last_level)
        throw levels::UsageError("--field writes one level, got --levels " + levels + " (use --levels G:G)");

    if (!options.smoothing_ratio.empty()) {
        const std::string what = "--smoothing-ratio '" + options.smoothing_ratio + "': ";
        const auto d = levels::parse_decimal(options.smoothing_ratio);
        if (!d) throw levels::UsageError(what + "not a number (write a decimal such as 1.5)");
        if (d->negative || d->zero) throw levels::UsageError(what + "k = h/dx must be positive");
        double k = 0;
        const int support = kernel_support(options.kernel);
        // The band holds about 2 R K + 1 diagonals: R K <= 256 keeps it within memory at every level.
        if (levels::parse_real(options.smoothing_ratio, k) != levels::NumberProblem::none)
            throw levels::UsageError(what + "out of range (use a K between 1/R and 256/R for the kernel's support R)");
        if (!(support * k <= 256))
            throw levels::UsageError(what + "too large: the support R K dx must stay within 256 dx (use K <= " +
                                     std::to_string(256 / support) + " for the " + kernel_name(options.kernel) +
                                     " kernel)");
        // The nearest neighbours (at dx) must lie inside the support R h = R k dx.
        if (!(support * k > 1))
            throw levels::UsageError(what + "the " + kernel_name(options.kernel) + " kernel's support " +
                                     std::to_string(support) + "h would not reach the nearest neighbour at dx (use K > 1/" +
                                     std::to_string(support) + ")");
    }
    if (!options.jitter.empty()) {
        const std::string what = "--jitter '" + options.jitter + "': ";
        const auto d = levels::parse_decimal(options.jitter);
        if (!d) throw levels::UsageError(what + "not a number (write a decimal such as 0.2)");
        if (d->negative || !below_one(*d))
            throw levels::UsageError(what + "the amplitude A (in units of dx) must be in [0, 1), so that particles keep their order");
    }
    if (options.seed_given && options.jitter.empty())
        throw levels::UsageError("--seed only applies to jittered particles (add --jitter A, or leave --seed out)");

    const bool steady = is_steady(options.which);
    const std::string for_case = std::string(" does not apply to case ") + heat_case_name(options.which);
    if (steady && options.fixed_steps > 0)
        throw levels::UsageError("--dt" + for_case + " (it is steady: leave --dt out, or use --case III)");
    if (steady && options.steps_per_spacing_given)
        throw levels::UsageError("--time-steps-per-h" + for_case + " (it is steady: leave it out, or use --case III)");
    if (steady && options.initial_given)
        throw levels::UsageError("--initial" + for_case + " (it has no initial condition: leave it out, or use --case III)");
    if (options.fixed_steps > 0 && options.steps_per_spacing_given)
        throw levels::UsageError("--dt and --time-steps-per-h both set the time step (give one of them)");
    if (options.fixed_steps > max_time_steps)
        throw levels::UsageError("--dt: more than " + std::to_string(max_time_steps) + " time steps (choose a larger dt)");
    if (options.steps_per_spacing < 1)
        throw levels::UsageError("--time-steps-per-h must be a whole number >= 1");
    if (!steady && options.steps_per_spacing > (max_time_steps >> options.last_level))
        throw levels::UsageError("--time-steps-per-h " + std::to_string(options.steps_per_spacing) + " with --levels " +
                                 levels + ": more than " + std::to_string(max_time_steps) +
                                 " time steps at the last level (lower R or the last level)");
}

std::string canonical_command(const RunOptions& options) {
    std::string command = std::string("solver --case ") + heat_case_name(options.which) + " --kernel " +
                          kernel_name(options.kernel) + " --levels " + levels_text_of(options) + " --precision " +
                          precision_text(options.precision);
    if (smoothing_ratio_active(options)) command += " --smoothing-ratio " + options.smoothing_ratio;
    if (jitter_active(options)) command += " --jitter " + options.jitter + " --seed " + std::to_string(options.seed);
    if (options.fixed_steps > 0) command += " --dt " + reciprocal_decimal(options.fixed_steps);
    if (options.steps_per_spacing != 1) command += " --time-steps-per-h " + std::to_string(options.steps_per_spacing);
    if (options.initial != InitialCondition::sine) command += std::string(" --initial ") + initial_condition_name(options.initial);
    if (options.field) command += " --field";
    return command;
}

namespace levels_run_detail {

bool jitter_active(const RunOptions& options) { return !options.jitter.empty() && !decimal_is_zero(options.jitter); }
bool smoothing_ratio_active(const RunOptions& options) {
    return !options.smoothing_ratio.empty() && !decimal_is_one(options.smoothing_ratio);
}

bool paper_scene(const RunOptions& options) {
    return !smoothing_ratio_active(options) && !jitter_active(options) && options.fixed_steps == 0 &&
           options.steps_per_spacing == 1 && options.initial == InitialCondition::sine;
}

// The second comment line: what was discretised. The paper's scene keeps its original wording.
std::string description(const RunOptions& options) {
    const bool steady = is_steady(options.which);
    if (paper_scene(options) && (options.kernel == KernelName::cubic || options.kernel == KernelName::quartic))
        return std::string("SPH Brookshaw Laplacian, ") + kernel_name(options.kernel) + " spline, h = dx = 1/Np, " +
               (steady ? "one TDMA solve" : "Crank-Nicolson with dt = h to t = 1");
    std::string text = std::string("SPH Brookshaw Laplacian, ") + kernel_description(options.kernel) + ", h = " +
                       (smoothing_ratio_active(options) ? options.smoothing_ratio + " dx" : std::string("dx")) +
                       ", dx = 1/Np, ";
    if (jitter_active(options))
        text += "jittered particles x_i = i dx + A dx u_i (A = " + options.jitter + ", seed " +
                std::to_string(options.seed) + "; x = 0, 1/2, 1 fixed), ";
    else
        text += "uniform particles, ";
    if (steady) return text + "one banded solve";
    text += "Crank-Nicolson with ";
    if (options.fixed_steps > 0)
        text += "fixed dt = " + reciprocal_decimal(options.fixed_steps) + " (" + std::to_string(options.fixed_steps) +
                " steps)";
    else if (options.steps_per_spacing != 1)
        text += "dt = dx/" + std::to_string(options.steps_per_spacing);
    else
        text += "dt = dx";
    text += " to t = 1, psi(x, 0) = ";
    text += options.initial == InitialCondition::sine ? "sin(pi x)" : "step (1 for |x - 1/2| < 1/4, 1/2 at the jumps)";
    return text;
}

}  // namespace levels_run_detail

}  // namespace sph
