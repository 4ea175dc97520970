// One command-line parser for every program, over Boost.Program_options (which only options.cpp
// includes, so that a program's main compiles without it).
//
//   cli::Options options("rre", "usage: rre [FILE|-] [--var COLUMN]...", "Repeated Richardson ...");
//   options.texts("var", vars, "COLUMN", "variable to extrapolate (repeatable)")
//          .text("output,o", output, "FILE", "write FILE instead of standard output")
//          .flag("best", best, "best estimate and its uncertainty")
//          .positional("FILE", inputs, 1);
//   if (options.parse(arguments) == cli::Options::Outcome::done) return 0;  // --help, --version
//
// Every program gets -h/--help and --version. Unknown options, missing values, repeated single
// options, missing required options and bad integers are levels::UsageError, with a hint to
// run PROGRAM --help. Values are kept as the text given unless an integer is declared: numbers
// that enter a computation are parsed later, in the working floating type.
#pragma once

#include <memory>
#include <optional>
#include <string>
#include <utility>
#include <vector>

namespace cli {

class Options {
public:
    Options(std::string program, std::string usage, std::string about);
    ~Options();
    Options(const Options&) = delete;
    Options& operator=(const Options&) = delete;

    // `names` is "long" or "long,s" (a one-letter short form). `metavar` names the value in the
    // help text. A target keeps its value when the option is absent (its default).
    Options& flag(const std::string& names, bool& target, const std::string& help);
    Options& text(const std::string& names, std::string& target, const std::string& metavar, const std::string& help);
    Options& text(const std::string& names, std::optional<std::string>& target, const std::string& metavar,
                  const std::string& help);
    // Repeatable: every occurrence in order.
    Options& texts(const std::string& names, std::vector<std::string>& target, const std::string& metavar,
                   const std::string& help);
    // A whole decimal number in [min, max], end-checked ("12x" and "1e3" are refused).
    Options& integer(const std::string& names, long& target, long min, long max, const std::string& metavar,
                     const std::string& help);
    Options& integer(const std::string& names, std::optional<long>& target, long min, long max,
                     const std::string& metavar, const std::string& help);
    // Positional arguments, at most `max_count` of them (-1: any number).
    Options& positional(const std::string& metavar, std::vector<std::string>& target, int max_count);
    // The named long option must be given.
    Options& require(const std::string& long_name);

    enum class Outcome { run, done };
    // Parses the arguments after the program name. `done` after printing the help or the version
    // on standard output: the caller exits 0.
    Outcome parse(const std::vector<std::string>& arguments);

    // Whether the long option appeared on the command line (after parse).
    bool given(const std::string& long_name) const;

    std::string help_text() const;

private:
    struct State;
    std::unique_ptr<State> state_;
};

// A whole decimal number in [min, max], end-checked; UsageError naming `what` otherwise.
long parse_integer(const std::string& what, const std::string& text, long min, long max);

// The values of structured options, end-checked, each a UsageError naming `option` and the text
// otherwise. The caller checks what the numbers or names mean.
//   "A:B", two whole decimal numbers without a sign (a range of levels, "3:16")
std::pair<long, long> parse_range(const std::string& option, const std::string& text);
//   "KEY=FILE", both parts non-empty, split at the first '='. `form` names the parts for the
//   message, with an example: "LABEL=FILE, e.g. a=x.txt".
std::pair<std::string, std::string> parse_binding(const std::string& option, const std::string& text,
                                                  const std::string& form);

}  // namespace cli
