# rre: repeated Richardson extrapolation of any solver's levels file (docs/levels-format.md).
#
# rre_method: the method as header-only templates on the floating type (triangle.hpp, noise.hpp,
#   richardson.hpp, best.hpp, gci.hpp, lsq.hpp): what a consumer of the library links.
# rre_core: the rre program as a library (rre_app.hpp: Options, parse_command_line, run); it
#   throws, never exits. Its work is instantiated per working type (float128, 50 and 100 digits)
#   in run_TYPE.cpp, so that the precisions compile in parallel.
# rre: main.cpp, one call of cli::run_program.
add_library(rre_method INTERFACE)
target_include_directories(rre_method INTERFACE $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}>
                                                $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
target_link_libraries(rre_method INTERFACE levels_format)

add_library(rre_core STATIC options.cpp run.cpp run_float128.cpp run_real50.cpp run_real100.cpp report_plot.cpp)
target_link_libraries(rre_core PUBLIC rre_method PRIVATE program_harness)
# -O1: a run of rre costs milliseconds (binary128 and MPFR arithmetic are library calls either
# way), while the instantiations for its three types (float128, 50 and 100 digits) are most of
# its compile time.
target_compile_options(rre_core PRIVATE ${SPH_TOOL_OPTIMIZATION})

add_executable(rre main.cpp)
target_link_libraries(rre PRIVATE rre_core program_harness)

if(SPH_TESTS)
  add_executable(rre_tests
    tests/test_synthetic.cpp
    tests/test_romberg.cpp
    tests/test_table1.cpp
    tests/test_diagnosis.cpp
    tests/test_program.cpp
    tests/test_best_gci.cpp
    tests/test_spacing.cpp
    tests/test_lsq.cpp
    tests/test_uneven.cpp
    tests/test_coefficients.cpp
    tests/test_orders.cpp
    tests/test_input_forms.cpp)
  target_include_directories(rre_tests PRIVATE ${PROJECT_SOURCE_DIR}/tests)
  target_link_libraries(rre_tests PRIVATE rre_core program_harness test_main)
  catch_discover_tests(rre_tests)
  # The error contract end to end: exit codes, one stderr line, no output file.
  add_test(NAME rre_cli_contract
           COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/tests/cli_contract.sh $<TARGET_FILE:rre>)
  # On a pseudo-terminal: the one-line summary, the table into a pipe, no wait on a terminal's
  # stdin, --version, option suggestions (skipped without script(1)).
  add_test(NAME rre_terminal COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/tests/terminal.sh $<TARGET_FILE:rre>
                                     $<TARGET_FILE:solver>)
  set_tests_properties(rre_terminal PROPERTIES SKIP_RETURN_CODE 77 TIMEOUT 120)
  # --report as HTML and Markdown, without a browser (`make check-report` renders it in Chromium).
  add_test(NAME rre_report COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/tests/report.sh $<TARGET_FILE:rre>
                                   ${PROJECT_SOURCE_DIR}/data/solver/case1_cubic.txt)
  set_tests_properties(rre_report PROPERTIES SKIP_RETURN_CODE 77 TIMEOUT 120)
endif()

# The coverage benchmark (rre/coverage/README.md): rre --best and --lsq on sequences with known
# limits, written by coverage/generate.py into coverage/data; the table is coverage/coverage.txt.
add_executable(rre_coverage coverage/coverage.cpp)
target_link_libraries(rre_coverage PRIVATE rre_core program_harness)
if(SPH_TESTS)
  # Fails below the targets: every --best estimate bounds its error, clean, noisy and
  # non-constant-ratio sequences always get one, the clean median |E|/U is at least 1e-3.
  add_test(NAME rre_coverage_targets
           COMMAND rre_coverage --data ${CMAKE_CURRENT_SOURCE_DIR}/coverage/data --check
                   -o ${CMAKE_CURRENT_BINARY_DIR}/coverage_check.txt)
  # The committed sequences are what the generator writes, byte for byte (skipped without
  # Debian's python3-mpmath).
  add_test(NAME rre_coverage_generated
           COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/coverage/check_generated.sh ${CMAKE_CURRENT_SOURCE_DIR}/coverage)
  set_tests_properties(rre_coverage_generated PROPERTIES SKIP_RETURN_CODE 77)
endif()
