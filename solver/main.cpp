// solver: the SPH solver of the paper's three cases; writes a levels file (cli.hpp, levels_run.hpp).
#include <unistd.h>

#include "atomic_file.hpp"
#include "cli.hpp"
#include "errors.hpp"
#include "levels_run.hpp"
#include "memory_policy.hpp"
#include "program.hpp"

int main(int argc, char** argv) {
    sph::keep_freed_memory();
    return cli::run_program("solver", argc, argv, [](const std::vector<std::string>& arguments) {
        const auto options = sph::parse_command_line(arguments);
        if (!options) return levels::exit_ok;  // --help or --version, printed
        sph::check_memory(*options);
        // Both outputs checked and opened before the work, committed together after it: a bad
        // --timing path costs no solve, and no run leaves one output without the other.
        std::vector<std::string> paths{options->output}, names{"-o"};
        if (!options->timing_output.empty()) {
            paths.push_back(options->timing_output);
            names.push_back("--timing");
        }
        auto outputs = levels::open_outputs(paths, names);
        // Progress only on a terminal: CI logs and make -j stay quiet.
        const sph::RunOutput output = sph::run(*options, ::isatty(STDERR_FILENO) == 1);
        outputs[0]->write(output.levels);
        if (outputs.size() > 1) outputs[1]->write(output.timing);
        levels::commit_together(outputs);
        return levels::exit_ok;
    });
}
