// run_levels in 50 digits (levels_run_detail.hpp), and the parts of the run layer that need the
// precisions' types and names (format/precision.hpp, which brings Boost.Multiprecision's MPFR
// back-end): this translation unit parses that header anyway, the others need not. (100 digits
// has a file of its own: one file for both compiles in half as long again as the two.)
#include <cmath>
#include <limits>

#include "levels_run_typed.hpp"
#include "memory_limit.hpp"
#include "precision.hpp"
#include "program.hpp"

namespace sph {

namespace levels_run_detail {
template RunOutput run_levels<levels::real50>(const RunOptions& options, bool show_progress);
// Instantiated in their own files: declared here so that run() below does not instantiate them again.
extern template RunOutput run_levels<double>(const RunOptions& options, bool show_progress);
extern template RunOutput run_levels<long double>(const RunOptions& options, bool show_progress);
extern template RunOutput run_levels<levels::float128>(const RunOptions& options, bool show_progress);
extern template RunOutput run_levels<levels::real100>(const RunOptions& options, bool show_progress);
}  // namespace levels_run_detail

RunOptions::RunOptions() : precision(levels::Precision::float128), format(levels::TableFormat::text) {}

std::optional<levels::Precision> parse_precision_name(const std::string& name) { return levels::parse_precision(name); }

const char* precision_text(levels::Precision precision) { return levels::precision_name(precision); }

const char* precision_choices() { return levels::precision_choices(); }

std::optional<levels::TableFormat> parse_output_format(const std::string& name) {
    return levels::parse_table_format(name);
}

std::string provenance_line(const RunOptions& options) {
    const int digits = levels::with_precision(options.precision, [](auto real) {
        return levels::round_trip_digits<decltype(real)>();
    });
    return canonical_command(options) + "; type " + levels::precision_name(options.precision) + "; digits " +
           std::to_string(digits) + "; " + cli::version_text();
}

// The instantiations are in four translation units (levels_run_ieee.cpp, levels_run_float128.cpp,
// levels_run_100.cpp and this one), so that a parallel build compiles them at once.
RunOutput run(const RunOptions& options, bool show_progress) {
    check_run_options(options);
    check_memory(options);
    return levels::with_precision(options.precision, [&](auto real) {
        return levels_run_detail::run_levels<decltype(real)>(options, show_progress);
    });
}

double memory_needed(const RunOptions& options) {
    // The band of the last (largest) level: the couplings reach R K dx (support R, k = h/dx),
    // one more with jitter.
    double k = 1;
    if (levels_run_detail::smoothing_ratio_active(options)) (void)levels::parse_real(options.smoothing_ratio, k);
    const double bandwidth = std::ceil(kernel_support(options.kernel) * k) + (levels_run_detail::jitter_active(options) ? 1 : 0);
    const double particles = std::ldexp(1.0, options.last_level) + 1;
    const double value_bytes = levels::with_precision(options.precision, [](auto real) {
        using Real = decltype(real);
        constexpr bool wide = levels::round_trip_digits<Real>() > levels::round_trip_digits<levels::float128>();
        // An MPFR number's limbs are on the heap: one limb more for MPFR's header, and malloc's
        // chunk header, rounded to its 16 bytes.
        const double limbs = std::ceil(std::numeric_limits<Real>::digits / 64.0);
        return static_cast<double>(sizeof(Real)) + (wide ? std::ceil(((limbs + 1) * 8 + 8) / 16) * 16 : 0.0);
    });
    // At the peak of a level the band is held about twice (the matrix and its factorization, or
    // the couplings it is made of), beside some eight vectors of one value per particle. Peak
    // resident sizes measured: 2.0 values per band entry at --smoothing-ratio 128 (float128, 50
    // and 100 digits), 9 values per particle in all at k = 1 (where this model says 18). A
    // quarter more for what the measurements did not see.
    const double values = particles * (2 * (2 * bandwidth + 1) + 8);
    // The text of the output: --field prints three numbers per particle.
    const double digits = levels::with_precision(options.precision, [](auto real) {
        return static_cast<double>(levels::round_trip_digits<decltype(real)>());
    });
    const double text = options.field ? 2 * particles * 3 * (digits + 10) : 0;
    return 1.25 * values * value_bytes + text;
}

void check_memory(const RunOptions& options) {
    if (const auto shortfall = levels::memory_shortfall(memory_needed(options)))
        throw levels::UsageError("--levels " + std::to_string(options.first_level) + ":" +
                                 std::to_string(options.last_level) + " (precision " +
                                 precision_text(options.precision) +
                                 (levels_run_detail::smoothing_ratio_active(options) ? ", --smoothing-ratio " + options.smoothing_ratio : "") +
                                 "): the run " + *shortfall +
                                 "; memory doubles with each level (lower the last level, the precision or K)");
}

std::string run_text(const RunOptions& options, bool show_progress) { return run(options, show_progress).levels; }

}  // namespace sph
