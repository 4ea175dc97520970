// sph_bench: the benchmark (bench.hpp). The first argument names the sub-command; its options are
// parsed by the project's harness (cli::Options), errors reported by cli::run_program.
#include <iostream>
#include <iterator>
#include <string>
#include <vector>

#include "bench.hpp"
#include "errors.hpp"
#include "memory_policy.hpp"
#include "options.hpp"
#include "program.hpp"

namespace {

const char* usage =
    "usage: sph_bench race [--data DIR] [-o FILE] [--summary FILE] [--repeats N] [--case3-last-level G]\n"
    "       sph_bench steady [-o FILE] [--repeats N]\n"
    "Timings are process CPU time, medians of repeats; every output is machine-dependent (bench/bench.hpp).\n"
    "Progress goes to stderr when it is a terminal. sph_bench SUBCOMMAND --help lists the options.";

int race(const std::vector<std::string>& arguments) {
    bench::RaceOptions o;
    long repeats = o.repeats, last = o.case3_last_level;
    cli::Options options("sph_bench race", usage, "Case III race, cost floors and the RRE share.");
    options.text("data", o.data, "DIR", "the pipeline's data directory (default data)")
        .text("output,o", o.output, "FILE", "the race table (default data/timing/bench.txt)")
        .text("summary", o.summary, "FILE", "also write the headline numbers as key/value rows")
        .integer("repeats", repeats, 1, 100, "N", "alternating repeats of each race run (default 3)")
        .integer("case3-last-level", last, 3, 15, "G", "case III levels timed for the RRE share (default 13)");
    if (options.parse(arguments) == cli::Options::Outcome::done) return levels::exit_ok;
    o.repeats = static_cast<int>(repeats);
    o.case3_last_level = static_cast<int>(last);
    return bench::run_race(o);
}

int steady(const std::vector<std::string>& arguments) {
    bench::SteadyOptions o;
    long repeats = o.repeats;
    cli::Options options("sph_bench steady", usage, "Case I: our solver against a textbook binary128 solve.");
    options.text("output,o", o.output, "FILE", "the table (default data/timing/bench_steady.txt)")
        .integer("repeats", repeats, 1, 1000, "N", "samples of each solve (default 7)");
    if (options.parse(arguments) == cli::Options::Outcome::done) return levels::exit_ok;
    o.repeats = static_cast<int>(repeats);
    return bench::run_steady(o);
}

// The sub-commands, as ninja lists its tools: a name and the function that parses its options
// and runs it.
struct SubCommand {
    const char* name;
    int (*run)(const std::vector<std::string>& arguments);
};
constexpr SubCommand sub_commands[] = {{"race", race}, {"steady", steady}};

std::string sub_command_names() {
    std::string names;
    for (std::size_t k = 0; k < std::size(sub_commands); ++k)
        names += std::string(k == 0 ? "" : (k + 1 == std::size(sub_commands) ? " or " : ", ")) + sub_commands[k].name;
    return names;
}

int body(const std::vector<std::string>& arguments) {
    if (arguments.empty())
        throw levels::UsageError("name a sub-command: " + sub_command_names() + " (run sph_bench --help)");
    const std::string& command = arguments[0];
    const std::vector<std::string> rest(arguments.begin() + 1, arguments.end());
    if (command == "--help" || command == "-h" || command == "--version") {
        cli::Options options("sph_bench", usage, "");
        options.parse({command});
        return levels::exit_ok;
    }
    for (const SubCommand& sub_command : sub_commands)
        if (command == sub_command.name) return sub_command.run(rest);
    throw levels::UsageError("unknown sub-command '" + command + "' (" + sub_command_names() +
                             "; run sph_bench --help)");
}

}  // namespace

// Both contestants of each race run in this process under the solver's heap policy (memory_policy.hpp).
int main(int argc, char** argv) {
    sph::keep_freed_memory();
    return cli::run_program("sph_bench", argc, argv, body);
}
