#include "program.hpp"

#include <exception>
#include <iostream>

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

int run_program(const char* program, int argc, char** argv, const ProgramBody& body) {
    const auto report = [&](const std::string& problem) {
        std::cerr << program << ": error: " << one_line(problem) << '\n' << std::flush;
    };
    try {
        const std::vector<std::string> arguments(argv + (argc > 0 ? 1 : 0), argv + argc);
        return body(arguments);
    } catch (const levels::UsageError& error) {
        report(error.what());
        return levels::exit_usage;
    } catch (const levels::InputError& error) {
        report(error.where_and_what());
        return levels::exit_bad_data;
    } catch (const std::exception& error) {
        report(error.what());
        return levels::exit_bad_data;
    } catch (...) {
        report("an unexpected error (not a standard exception)");
        return levels::exit_bad_data;
    }
}

}  // namespace cli
