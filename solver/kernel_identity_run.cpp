#include "kernel_identity_run.hpp"

#include <charconv>
#include <utility>

#include "errors.hpp"
#include "kernel_identity.hpp"
#include "levels_file.hpp"
#include "options.hpp"
#include "program.hpp"

namespace sph {

namespace {

std::pair<int, int> parse_range(const std::string& option, const std::string& text, int cap) {
    const std::string hint = option + " '" + text + "': expected A:B with 1 <= A <= B <= " + std::to_string(cap) +
                             ", e.g. 3:" + std::to_string(cap);
    const auto [first, last] = cli::parse_range(option, text);
    if (first < 1 || last < first || last > cap) throw levels::UsageError(hint);
    return {static_cast<int>(first), static_cast<int>(last)};
}

template <class Real>
KernelIdentityResult compare_all(const KernelIdentityOptions& options, const std::string& command) {
    KernelIdentityResult result;
    levels::LevelsWriter writer(command + "; type " + options.precision + "; " + cli::version_text(),
                                {"case", "Np", "entries", "identical"});
    writer.comment(std::string("the systems of the ") + kernel_name(options.first) + " and the " +
                   kernel_name(options.second) + " kernel on uniform particles, h = dx, compared bit for bit");
    writer.comment("entries: coefficients compared. Every case: the Laplacian's interior band (each stored entry "
                   "inside the matrix), both boundary couplings and the row excess of every row; cases I and II: the "
                   "right-hand side f - (boundary term); case III: the Crank-Nicolson matrices I - (dt/2) A and "
                   "I + (dt/2) A (dt = h), the row excess of the first and the boundary source dt b");
    writer.comment("identical: entries both systems hold with the same bit pattern (an entry only one of them "
                   "holds counts as different); no solve is run");
    for (const HeatCase which : {HeatCase::I, HeatCase::II, HeatCase::III}) {
        const bool steady = is_steady(which);
        const int first = steady ? options.steady_first : options.unsteady_first;
        const int last = steady ? options.steady_last : options.unsteady_last;
        for (int level = first; level <= last; ++level) {
            const std::size_t intervals = std::size_t(1) << level;
            const SystemComparison c = compare_named_kernel_systems<Real>(which, intervals, options.first, options.second);
            writer.row({heat_case_name(which), std::to_string(intervals), std::to_string(c.entries),
                        std::to_string(c.identical)});
            if (!c.all_identical() && result.differing_rows++ == 0)
                result.first_difference = std::string("case ") + heat_case_name(which) + ", N_p = " +
                                          std::to_string(intervals) + ": " + std::to_string(c.entries - c.identical) +
                                          " of " + std::to_string(c.entries) + " coefficients differ";
        }
    }
    result.text = writer.text();
    return result;
}

std::string command_of(const KernelIdentityOptions& o) {
    return std::string("kernel_identity --kernels ") + kernel_name(o.first) + "," + kernel_name(o.second) +
           " --steady-levels " + std::to_string(o.steady_first) + ":" + std::to_string(o.steady_last) +
           " --unsteady-levels " + std::to_string(o.unsteady_first) + ":" + std::to_string(o.unsteady_last) +
           " --precision " + o.precision;
}

}  // namespace

std::optional<KernelIdentityOptions> parse_kernel_identity_command_line(const std::vector<std::string>& arguments) {
    KernelIdentityOptions o;
    std::string kernels = "cubic,quartic", steady = "3:16", unsteady = "3:15";
    cli::Options options("kernel_identity",
                         "usage: kernel_identity [--kernels K1,K2] [--steady-levels A:B] [--unsteady-levels A:B]\n"
                         "                       [--precision double|long-double|float128] [-o FILE]",
                         "Assembles the systems of two kernels for cases I, II (steady levels) and III (unsteady\n"
                         "levels), N_p = 2^A ... 2^B, and compares every coefficient bit for bit. Writes one row per\n"
                         "case and level (case Np entries identical); exits 1 when any coefficient differs.");
    options.text("kernels", kernels, "K1,K2", "the two kernels (default cubic,quartic)")
        .text("steady-levels", steady, "A:B", "levels of cases I and II (default 3:16)")
        .text("unsteady-levels", unsteady, "A:B", "levels of case III (default 3:15)")
        .text("precision", o.precision, "TYPE", "double, long-double or float128 (default)")
        .text("output,o", o.output, "FILE", "output file (default: standard output)");
    if (options.parse(arguments) == cli::Options::Outcome::done) return std::nullopt;
    const std::size_t comma = kernels.find(',');
    const auto first = parse_kernel_name(kernels.substr(0, comma));
    const auto second = comma == std::string::npos ? std::nullopt : parse_kernel_name(kernels.substr(comma + 1));
    if (!first || !second)
        throw levels::UsageError("--kernels '" + kernels + "': expected two kernels K1,K2 out of " + kernel_choices());
    o.first = *first;
    o.second = *second;
    std::tie(o.steady_first, o.steady_last) = parse_range("--steady-levels", steady, 20);
    std::tie(o.unsteady_first, o.unsteady_last) = parse_range("--unsteady-levels", unsteady, 16);
    if (o.precision != "double" && o.precision != "long-double" && o.precision != "float128")
        throw levels::UsageError("--precision '" + o.precision +
                                 "': bit patterns are compared for double, long-double or float128");
    return o;
}

KernelIdentityResult kernel_identity(const KernelIdentityOptions& options) {
    const std::string command = command_of(options);
    if (options.precision == "double") return compare_all<double>(options, command);
    if (options.precision == "long-double") return compare_all<long double>(options, command);
    return compare_all<boost::multiprecision::float128>(options, command);
}

}  // namespace sph
