// Runs the rre program in-process, as main() would, on a levels text: the harness of the
// program-level tests (test_program.cpp, test_best_gci.cpp).
#pragma once

#include <sstream>
#include <string>
#include <vector>

#include "levels_file.hpp"
#include "rre_app.hpp"

namespace testing {

// The command line split at white space (no quoting: the tests' arguments need none).
inline std::vector<std::string> words(const std::string& text) {
    std::istringstream in(text);
    std::vector<std::string> out;
    std::string word;
    while (in >> word) out.push_back(word);
    return out;
}

// The lines of a text, without their '\n'.
inline std::vector<std::string> lines_of(const std::string& text) {
    std::vector<std::string> lines;
    std::istringstream in(text);
    std::string line;
    while (std::getline(in, line)) lines.push_back(line);
    return lines;
}

// rre's output text for `arguments` on the levels file `levels_text` (named t.levels).
inline std::string run_rre(const std::string& arguments, const std::string& levels_text) {
    std::istringstream in(levels_text);
    return rre::run(rre::parse_command_line(words(arguments)), levels::read_levels(in, "t.levels"));
}

}  // namespace testing
