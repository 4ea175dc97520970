// memory_exhaustion_probe gmp|new FILE -o OUT: runs in the programs' harness (cli/program.hpp)
// with FILE as the memory subject and a temporary output open (levels::AtomicOutput to OUT), then
// asks for more memory than the test's `ulimit -v` allows: through MPFR (a number of 2^36 bits,
// 8 GiB of limbs), or through operator new (a vector of 2^33 bytes). The harness must end either
// with its one out-of-memory line naming FILE, exit status 1, and no temporary file left.
// Used by tests/cli/hostile_input.sh (the memory cases); not a program of the pipeline.
#include <mpfr.h>

#include <string>
#include <vector>

#include "atomic_file.hpp"
#include "errors.hpp"
#include "program.hpp"

int main(int argc, char** argv) {
    return cli::run_program("memory_exhaustion_probe", argc, argv, [](const std::vector<std::string>& arguments) {
        if (arguments.size() != 4 || (arguments[0] != "gmp" && arguments[0] != "new") || arguments[2] != "-o")
            throw levels::UsageError("usage: memory_exhaustion_probe gmp|new FILE -o OUT");
        cli::set_memory_subject(arguments[1]);
        levels::AtomicOutput output(arguments[3]);
        output.write("a partial output\n");
        if (arguments[0] == "gmp") {
            mpfr_t huge;
            mpfr_init2(huge, mpfr_prec_t(1) << 36);
            mpfr_set_ui(huge, 1, MPFR_RNDN);
            mpfr_clear(huge);
        } else {
            std::vector<char> huge(std::size_t(1) << 33, 'x');
            output.write(std::string(1, huge.back()));
        }
        output.commit();
        return levels::exit_ok;
    });
}
