#include "program.hpp"

#include <algorithm>
#include <cerrno>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <exception>
#include <gmp.h>
#include <iostream>
#include <new>
#include <unistd.h>

#include "atomic_file.hpp"
#include "errors.hpp"
#include "message_text.hpp"

#ifndef SPHRRE_VERSION
#error "SPHRRE_VERSION is set by cli/CMakeLists.txt from project(VERSION)"
#endif

namespace cli {

const char* version_text() { return "sph_rre " SPHRRE_VERSION; }
const char* project_name() { return "sph_rre"; }
const char* version_number() { return SPHRRE_VERSION; }

std::string one_line(const std::string& text) { return levels::one_line(text); }

namespace {

const char* program_name = "program";
std::string memory_subject_text;  // "FILE: " or ""

const char* const out_of_memory_advice =
    "out of memory (free memory, raise the limit (ulimit -v), or ask for less: fewer levels, a lower precision)";

// The out-of-memory line, formatted while memory is still there: the GMP hook below prints it
// without allocating.
char memory_failure_line[2048];
std::size_t memory_failure_length = 0;

void prepare_memory_failure_line() {
    const int length = std::snprintf(memory_failure_line, sizeof memory_failure_line, "%s: error: %s%s\n", program_name,
                                     memory_subject_text.c_str(), out_of_memory_advice);
    memory_failure_length = length < 0 ? 0 : std::min(static_cast<std::size_t>(length), sizeof memory_failure_line - 1);
    if (memory_failure_length > 0) memory_failure_line[memory_failure_length - 1] = '\n';
}

// GMP (and MPFR, which allocates through it) cannot report an allocation failure to its caller:
// the manual says the allocation function must not return, and that a longjmp or a C++
// exception out of it has undefined results (MPFR, for one, widens the exponent range for the
// length of a call and restores it on the way out). So the hook ends the program itself, as the
// one-line contract says: the line, the temporary files removed, exit status 1.
[[noreturn]] void gmp_out_of_memory() {
    levels::remove_temporary_files();
    std::size_t written = 0;
    while (written < memory_failure_length) {
        const ssize_t n = ::write(STDERR_FILENO, memory_failure_line + written, memory_failure_length - written);
        if (n < 0 && errno == EINTR) continue;
        if (n <= 0) break;
        written += static_cast<std::size_t>(n);
    }
    ::_exit(levels::exit_bad_data);
}

extern "C" void* gmp_allocate(std::size_t size) {
    void* block = std::malloc(size);
    if (!block && size > 0) gmp_out_of_memory();
    return block;
}

extern "C" void* gmp_reallocate(void* block, std::size_t, std::size_t size) {
    void* moved = std::realloc(block, size);
    if (!moved && size > 0) gmp_out_of_memory();
    return moved;
}

extern "C" void gmp_free(void* block, std::size_t) { std::free(block); }

// A std::bad_alloc that cannot propagate (out of a destructor or a noexcept function) ends in
// std::terminate: the same line then, instead of an abort.
[[noreturn]] void on_terminate() {
    if (const std::exception_ptr current = std::current_exception()) {
        try {
            std::rethrow_exception(current);
        } catch (const std::bad_alloc&) {
            gmp_out_of_memory();
        } catch (...) {
        }
    }
    static const char text[] = ": error: an internal error ended the program (std::terminate)\n";
    (void)!::write(STDERR_FILENO, program_name, std::strlen(program_name));
    (void)!::write(STDERR_FILENO, text, sizeof text - 1);
    levels::remove_temporary_files();
    std::abort();
}

// Standard output flushed and closed, as coreutils' close_stdout does: text lost on a full
// device, a closed descriptor or an I/O error is an error, not a success. Empty when all went
// well, else the problem.
std::string close_standard_output() {
    std::cout.flush();
    bool failed = !std::cout;
    if (std::fflush(stdout) != 0) failed = true;
    int error = errno;
    if (std::ferror(stdout)) failed = true;
    // The descriptor itself: some file systems report a write error only at close. Closing an
    // already closed descriptor (`prog >&-` with nothing written) is no error.
    if (!failed && ::close(STDOUT_FILENO) != 0 && errno != EBADF) {
        failed = true;
        error = errno;
    }
    if (!failed) return "";
    return std::string("standard output: write error") + (error != 0 ? std::string(": ") + std::strerror(error) : "") +
           " (the text printed is incomplete)";
}

}  // namespace

void set_memory_subject(const std::string& file) {
    memory_subject_text = file.empty() ? std::string() : one_line(file) + ": ";
    prepare_memory_failure_line();
}

int run_program(const char* program, int argc, char** argv, const ProgramBody& body) {
    program_name = program;
    prepare_memory_failure_line();
    mp_set_memory_functions(gmp_allocate, gmp_reallocate, gmp_free);
    std::set_terminate(on_terminate);
    const auto report = [&](const std::string& problem) {
        std::cerr << program << ": error: " << one_line(problem) << '\n' << std::flush;
    };
    int code = levels::exit_bad_data;
    try {
        const std::vector<std::string> arguments(argv + (argc > 0 ? 1 : 0), argv + argc);
        code = body(arguments);
    } catch (const levels::UsageError& error) {
        report(error.what());
        code = levels::exit_usage;
    } catch (const levels::InputError& error) {
        report(error.where_and_what());
        code = levels::exit_bad_data;
    } catch (const std::bad_alloc&) {
        // The stack is unwound: what the work held is free again, so the line can be built.
        report(memory_subject_text + out_of_memory_advice);
        code = levels::exit_bad_data;
    } catch (const std::exception& error) {
        report(error.what());
        code = levels::exit_bad_data;
    } catch (...) {
        report("an unexpected error (not a standard exception)");
        code = levels::exit_bad_data;
    }
    const std::string output_problem = close_standard_output();
    if (!output_problem.empty() && code == levels::exit_ok) {
        report(output_problem);
        code = levels::exit_bad_data;
    }
    return code;
}

}  // namespace cli
