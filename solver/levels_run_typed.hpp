// run_levels<Real> (levels_run_detail.hpp), defined for the per-precision translation units.
#pragma once

#include <cstdio>
#include <stdexcept>
#include <string>
#include <vector>

#include "cpu_time.hpp"
#include "errors.hpp"
#include "format/table_text.hpp"
#include "heat_solver.hpp"
#include "level_timing.hpp"
#include "levels_file.hpp"
#include "levels_run_detail.hpp"
#include "progress.hpp"
#include "real_text.hpp"

namespace sph::levels_run_detail {

// The repeat rule of --timing (level_timing.hpp): a field that took less than 2 ms is repeated in
// batches of at least 2 ms, psi_mean's quadrature in batches of at least 0.5 ms; the median of 3
// batches per call.
constexpr double min_field_sample_seconds = 2e-3;
constexpr double min_mean_sample_seconds = 5e-4;
constexpr int timing_samples = 3;

template <class Real>
Real parse_option_value(const std::string& option, const std::string& text) {
    Real value;
    const levels::NumberProblem problem = levels::parse_real(text, value);
    if (problem != levels::NumberProblem::none)
        throw levels::UsageError(option + " '" + text + "': " + levels::describe(problem) + " in this precision");
    return value;
}

template <class Real>
LevelSetup<Real> level_setup(const RunOptions& options) {
    LevelSetup<Real> setup;
    if (smoothing_ratio_active(options))
        setup.smoothing_ratio = parse_option_value<Real>("--smoothing-ratio", options.smoothing_ratio);
    if (jitter_active(options)) {
        setup.jittered = true;
        setup.jitter_amplitude = parse_option_value<Real>("--jitter", options.jitter);
        setup.seed = options.seed;
    }
    setup.fixed_steps = options.fixed_steps;
    setup.steps_per_spacing = options.steps_per_spacing;
    setup.initial = options.initial;
    return setup;
}

inline std::string seconds_text(double seconds) { return levels::scientific_text(seconds, 5); }

// The progress weight of a level (progress.hpp): its work up to a constant factor.
inline double level_weight(const RunOptions& options, std::size_t intervals) {
    const double n = static_cast<double>(intervals);
    if (is_steady(options.which)) return n;
    const double steps = options.fixed_steps > 0 ? static_cast<double>(options.fixed_steps)
                                                 : n * static_cast<double>(options.steps_per_spacing);
    return n * steps;
}

template <class Real>
RunOutput run_levels(const RunOptions& options, bool show_progress) {
    const std::string provenance = provenance_line(options);
    HeatProblem<Real> problem{options.which};
    problem.initial = options.initial;
    const LevelSetup<Real> setup = level_setup<Real>(options);
    const bool field = options.field;
    const bool timed = !options.timing_output.empty();
    levels::LevelsWriter writer(provenance, field ? std::vector<std::string>{"x", "psi", "exact"}
                                                  : std::vector<std::string>{"Np", "h", "psi_mid", "psi_mean",
                                                                             "exact_mid", "exact_mean"});
    writer.comment(description(options));
    std::vector<std::vector<std::string>> timing_rows;
    const std::string load_at_start = timed ? load_average() : std::string();

    std::vector<std::size_t> all_intervals;
    std::vector<double> weights;
    for (int level = options.first_level; level <= options.last_level; ++level) {
        all_intervals.push_back(std::size_t(1) << level);
        weights.push_back(level_weight(options, all_intervals.back()));
    }
    RunProgress progress(show_progress, std::string("case ") + heat_case_name(options.which), weights, all_intervals);
    const ProgressCallback advance =
        show_progress ? ProgressCallback([&](std::size_t done, std::size_t total) { progress.advance(done, total); })
                      : ProgressCallback();

    const Real exact_mid = problem.exact_mid();
    const Real exact_mean = problem.exact_mean();
    for (std::size_t k = 0; k < all_intervals.size(); ++k) {
        const std::size_t intervals = all_intervals[k];
        progress.start_level(k);
        const double start = cpu_seconds();
        LevelSolution<Real> solution = solve_level_field<Real>(options.which, options.kernel, intervals, setup,
                                                               CrankNicolsonPath::automatic, advance);
        const double field_done = cpu_seconds();
        finish_level(solution);
        const double mean_done = cpu_seconds();
        progress.finish_level();
        if (field) {
            for (std::size_t i = 0; i < solution.psi.size(); ++i) {
                const Real& x = solution.particles.positions[i];
                writer.row({levels::format_real(x), levels::format_real(solution.psi[i]),
                            levels::format_real(problem.exact(x))});
            }
        } else {
            writer.row({std::to_string(intervals), levels::format_real(solution.particles.spacing),
                        levels::format_real(solution.psi_mid), levels::format_real(solution.psi_mean),
                        levels::format_real(exact_mid), levels::format_real(exact_mean)});
        }
        if (!timed) continue;
        // The repeats must reproduce the run bit for bit: a solver that is not deterministic would
        // make both the timing and the levels file meaningless.
        const RepeatedTiming field_time = time_if_short(
            field_done - start,
            [&] {
                const LevelSolution<Real> again =
                    solve_level_field<Real>(options.which, options.kernel, intervals, setup);
                if (!(again.psi_mid == solution.psi_mid))
                    throw std::runtime_error("--timing: the repeated solve of N_p = " + std::to_string(intervals) +
                                             " gave another psi(1/2): the solver is not deterministic");
            },
            min_field_sample_seconds, timing_samples);
        const RepeatedTiming mean_time = time_if_short(
            mean_done - field_done,
            [&] {
                if (!(level_mean(solution) == solution.psi_mean))
                    throw std::runtime_error("--timing: the repeated psi_mean of N_p = " + std::to_string(intervals) +
                                             " differs: the quadrature is not deterministic");
            },
            min_mean_sample_seconds, timing_samples);
        timing_rows.push_back({heat_case_name(options.which), precision_text(options.precision), std::to_string(intervals),
                    levels::format_real(solution.particles.spacing), seconds_text(field_time.seconds),
                    std::to_string(field_time.samples), std::to_string(field_time.batch),
                    seconds_text(mean_time.seconds), std::to_string(mean_time.samples),
                    std::to_string(mean_time.batch)});
    }

    RunOutput output;
    output.levels = writer.render(options.format);
    if (timed) {
        levels::LevelsWriter timing(provenance, {"case", "precision", "Np", "h", "cpu_psi_s", "psi_samples", "psi_batch",
                                                 "cpu_psi_mean_s", "mean_samples", "mean_batch"});
        timing.comment("CPU time of each level of the run above (machine-dependent; the levels file it wrote is the "
                       "same with or without --timing)");
        timing.comment(machine_text() + "; load average (1, 5, 15 min) " + load_at_start + " at start, " +
                       load_average() + " at end");
        timing.comment("process CPU time (CLOCK_PROCESS_CPUTIME_ID), seconds per call. cpu_psi_s: the field "
                       "(particles, assembly, solve, psi(1/2)); cpu_psi_mean_s: the trapezoid rule for psi_mean");
        timing.comment("samples 1: the call as the run made it; otherwise the call took less than 2 ms (the field) "
                       "or 0.5 ms (psi_mean) and was repeated: batch calls per sample, at least that long, and the "
                       "median of the samples per call");
        for (const auto& row : timing_rows) timing.row(row);
        output.timing = timing.text();
    }
    return output;
}

}  // namespace sph::levels_run_detail
