// levels_text<Real> (levels_run_detail.hpp), defined for the per-precision translation units.
#pragma once

#include <chrono>
#include <cstdio>
#include <string>
#include <vector>

#include "errors.hpp"
#include "heat_solver.hpp"
#include "levels_file.hpp"
#include "levels_run_detail.hpp"
#include "real_text.hpp"

namespace sph::levels_run_detail {

// Case III progress on a terminal: one line, rewritten at most every 0.2 s.
class ProgressLine {
public:
    ProgressLine(bool enabled, const std::string& what) : enabled_(enabled), what_(what) {}
    ~ProgressLine() {
        if (enabled_ && shown_) std::fprintf(stderr, "\r%*s\r", 72, "");
    }
    ProgressCallback callback() {
        if (!enabled_) return {};
        return [this](std::size_t done, std::size_t total) {
            const auto now = std::chrono::steady_clock::now();
            if (done != total && now - last_ < std::chrono::milliseconds(200)) return;
            last_ = now;
            shown_ = true;
            std::fprintf(stderr, "\rsolver: %s: step %zu of %zu (%3.0f%%)", what_.c_str(), done, total,
                         100.0 * static_cast<double>(done) / static_cast<double>(total));
            std::fflush(stderr);
        };
    }

private:
    bool enabled_;
    bool shown_ = false;
    std::string what_;
    std::chrono::steady_clock::time_point last_{};
};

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

template <class Real>
std::string levels_text(const RunOptions& options, bool show_progress) {
    const std::string provenance = canonical_command(options) + "; type " + levels::precision_name(options.precision) +
                                   "; digits " + std::to_string(levels::round_trip_digits<Real>());
    HeatProblem<Real> problem{options.which};
    problem.initial = options.initial;
    const LevelSetup<Real> setup = level_setup<Real>(options);
    const bool field = options.field;
    levels::LevelsWriter writer(provenance, field ? std::vector<std::string>{"x", "psi", "exact"}
                                                  : std::vector<std::string>{"Np", "h", "psi_mid", "psi_mean",
                                                                             "exact_mid", "exact_mean"});
    writer.comment(description(options));
    const Real exact_mid = problem.exact_mid();
    const Real exact_mean = problem.exact_mean();
    for (int level = options.first_level; level <= options.last_level; ++level) {
        const std::size_t intervals = std::size_t(1) << level;
        ProgressLine progress(show_progress && !is_steady(options.which),
                              std::string("case III Np = ") + std::to_string(intervals));
        const LevelSolution<Real> solution = with_kernel(options.kernel, [&](auto kernel) {
            return solve_level<Real>(options.which, kernel, intervals, setup, CrankNicolsonPath::automatic,
                                     progress.callback());
        });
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
    }
    return writer.text();
}

}  // namespace sph::levels_run_detail
