// The pictures of rre --report: gnuplot run as a child process (no shell), its SVG read back.
#pragma once

#include <string>

namespace rre::program {

// Runs `gnuplot` (found on PATH) on `script` with the data file `data` written beside it: the
// script names the data file as DATA (it is given as gnuplot's variable DATA on the command
// line) and writes SVG to standard output. Returns the SVG text. Throws std::runtime_error with
// one line when gnuplot cannot be run or fails ("gnuplot is needed for --report: ...").
std::string gnuplot_svg(const std::string& script, const std::string& data);

}  // namespace rre::program
