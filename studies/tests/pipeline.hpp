// The make pipeline of the failure studies, in-process: the solver program's library (sph_solver,
// run_text) writes a levels file, the rre program's library (rre_core, run) extrapolates it, and
// the study code reads the triangle. Same code paths, same text, as `make paper`.
#pragma once

#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>

#include "cli.hpp"
#include "levels_file.hpp"
#include "levels_run.hpp"
#include "precision_names.hpp"
#include "rre_app.hpp"
#include "study_analysis.hpp"

namespace studies_test {

inline levels::LevelsTable parse_levels(const std::string& text, const std::string& name) {
    std::istringstream in(text);
    return levels::read_levels(in, name);
}

// The solver's levels file for the options.
inline levels::LevelsTable solve(const sph::RunOptions& options) {
    return parse_levels(sph::run_text(options), "solver");
}

// The solver's levels file for a command line (the arguments after the program name), parsed by
// the program's own parser: the tests run exactly the commands the Makefile's section 7 runs.
inline levels::LevelsTable solve(const std::vector<std::string>& arguments) {
    std::vector<const char*> argv{"solver"};
    for (const auto& a : arguments) argv.push_back(a.c_str());
    const auto options = sph::parse_command_line(static_cast<int>(argv.size()), argv.data());
    if (!options) throw std::logic_error("solver --help in a test");
    return solve(*options);
}

inline sph::RunOptions run_options(sph::HeatCase which, int first, int last, levels::Precision precision) {
    sph::RunOptions o;
    o.which = which;
    o.kernel = sph::KernelName::cubic;
    o.first_level = first;
    o.last_level = last;
    o.precision = precision;
    return o;
}

// rre on a levels table with the given command-line arguments (no file names), as a table.
inline levels::LevelsTable rre_table(const levels::LevelsTable& input, const std::vector<std::string>& arguments) {
    const rre::Options options = rre::parse_command_line(arguments);
    return parse_levels(rre::run(options, input), "rre");
}

// A table read by the format library, as the report library's reader takes it.
inline studies::Triangle triangle_of(const levels::LevelsTable& table) {
    return studies::triangle_from(report::table_of(table));
}

inline studies::Triangle rre_triangle(const levels::LevelsTable& input, const std::vector<std::string>& arguments) {
    return triangle_of(rre_table(input, arguments));
}

}  // namespace studies_test
