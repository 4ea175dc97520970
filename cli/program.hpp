// The harness every program of the project runs in: its `main` is one call of run_program.
//
//   int main(int argc, char** argv) { return cli::run_program("rre", argc, argv, rre::main_body); }
//
// run_program maps what the libraries throw to one line on stderr and an exit code, the same way
// in every program (ninja's rule: a library reports errors to main and never exits itself):
//   levels::UsageError  -> "PROGRAM: error: PROBLEM"            exit 2
//   levels::InputError  -> "PROGRAM: error: FILE:LINE: PROBLEM"  exit 1
//   std::bad_alloc      -> "PROGRAM: error: FILE: out of memory (...)"  exit 1
//   any std::exception  -> "PROGRAM: error: PROBLEM"            exit 1
// An allocation failure inside GMP or MPFR, which cannot throw, prints the same out-of-memory
// line, removes the temporary files of levels::AtomicOutput and exits with 1 at once.
// Standard output is flushed and closed at the end, and a failure there (a full device, a closed
// descriptor) turns a success into "PROGRAM: error: standard output: write error: ..." exit 1.
// The line is made safe to print: control characters, newlines and NUL are escaped, so an
// error is always exactly one line whatever the file name or token it quotes.
#pragma once

#include <functional>
#include <string>
#include <vector>

namespace cli {

// The body gets the arguments after the program name and returns the exit code.
using ProgramBody = std::function<int(const std::vector<std::string>& arguments)>;

int run_program(const char* program, int argc, char** argv, const ProgramBody& body);

// The file the program works on, named by the out-of-memory line ("FILE: out of memory ...");
// "" for none. Set it as soon as the input is known.
void set_memory_subject(const std::string& file);

// The project and its version, from project(VERSION) in CMakeLists.txt: "sph_rre 2.0.0".
// Provenance lines carry it, so that every output says which release wrote it.
const char* version_text();
// Its two parts, for --version in GNU's form "rre (sph_rre) 2.0.0".
const char* project_name();
const char* version_number();

// `text` as one printable line (levels::one_line): newline, carriage return and tab as \n, \r, \t,
// NUL as \0, other control bytes (and DEL) as \xNN; the backslash and bytes of 0x80 and above
// (UTF-8 file names) are kept.
std::string one_line(const std::string& text);

}  // namespace cli
