// reference: the exact discrete solution of the paper's SPH system (cases I, II, III) as a levels
// file with 100 significant digits, from closed forms in 420-bit MPFR (discrete_solutions.hpp).
//
//   reference --case I --levels 3:16 -o data/reference/case1.txt
#include <string>
#include <vector>

#include "atomic_file.hpp"
#include "discrete_solutions.hpp"
#include "errors.hpp"
#include "options.hpp"
#include "program.hpp"

namespace {

int body(const std::vector<std::string>& arguments) {
    std::string case_text, levels_text, output = "-";
    cli::Options options("reference", "usage: reference --case I|II|III --levels A:B [-o FILE]",
                         "Writes the exact discrete solution of the paper's SPH system (3-point stencil, h = 1/Np)\n"
                         "for N_p = 2^A ... 2^B: columns Np h psi_mid psi_mean exact_mid exact_mean, 100 digits.");
    options.text("case", case_text, "I|II|III", "I (psi'' = e^x), II (psi'' = -pi^2 sin(pi x)), III (heat equation, t = 1)")
        .text("levels", levels_text, "A:B", "levels N_p = 2^A ... 2^B, 1 <= A <= B <= 20")
        .text("output,o", output, "FILE", "write FILE (atomically) instead of standard output")
        .require("case")
        .require("levels");
    if (options.parse(arguments) == cli::Options::Outcome::done) return levels::exit_ok;
    const reference::HeatCase which = reference::parse_case(case_text);
    const auto [first, last] = cli::parse_range("--levels", levels_text);
    if (first < 1 || last > 20 || first > last)
        throw levels::UsageError("--levels " + levels_text + ": expected 1 <= A <= B <= 20");
    levels::write_file_atomically(output, reference::levels_text(which, static_cast<int>(first), static_cast<int>(last)));
    return levels::exit_ok;
}

}  // namespace

int main(int argc, char** argv) { return cli::run_program("reference", argc, argv, body); }
