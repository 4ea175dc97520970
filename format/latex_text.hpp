// Text for LaTeX: the one escape every generated .tex file uses (rre --gci, the tables, the
// ledger, numbers, the benchmark's report section).
#pragma once

#include <string>

namespace levels {

// Escapes TeX's special characters, and takes |, < and > from math mode: OT1 text fonts have no
// such glyphs and print others in their place.
std::string latex_escape(const std::string& text);

}  // namespace levels
