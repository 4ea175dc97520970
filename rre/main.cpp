// rre: repeated Richardson extrapolation of a levels file. The work is in rre_core; the harness
// (cli/program.hpp) turns its errors into one line on stderr and an exit code.
#include <unistd.h>

#include "atomic_file.hpp"
#include "errors.hpp"
#include "levels_file.hpp"
#include "program.hpp"
#include "rre_app.hpp"

int main(int argc, char** argv) {
    return cli::run_program("rre", argc, argv, [](const std::vector<std::string>& arguments) {
        rre::Options options = rre::parse_command_line(arguments);
        if (options.help) return levels::exit_ok;  // the help or the version was printed
        cli::set_memory_subject(options.input.empty() || options.input == "-" ? "<stdin>" : options.input);
        // Standard input from a terminal would wait in silence for a file typed by hand.
        if (options.input == "-" && ::isatty(STDIN_FILENO))
            throw levels::UsageError("no input: name a levels file, or pipe one in (rre FILE --var COLUMN; "
                                     "rre --help for more)");
        options.terminal = ::isatty(STDOUT_FILENO) != 0;
        const levels::LevelsTable table = rre::read_input(options);
        cli::set_memory_subject(table.source);
        levels::write_file_atomically(options.output, rre::run(options, table));
        return levels::exit_ok;
    });
}
