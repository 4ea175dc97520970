cmake_minimum_required(VERSION 3.18)
# The project's version: `--version` of every program and the provenance line of every output.
project(sph_rre VERSION 2.0.0 LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS ON)  # gnu++17: __float128 literals and libquadmath
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE Release)
endif()

option(SPH_SANITIZE "Build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
option(SPH_TESTS "Build the Catch2 test suites" ON)

find_package(Boost 1.74 REQUIRED COMPONENTS program_options)
include(GNUInstallDirs)
find_package(GSL REQUIRED)

add_compile_options(-Wall -Wextra)

# Every program in one place: build/bin/solver, build/bin/rre, build/bin/table1, ...
set(CMAKE_RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/bin)

# Optimization where it pays. The solver's binary128 path and the benchmark keep the build type's
# -O3. The report tools (tables, ledger, numbers, the studies' summaries, the cross-check driver)
# parse and print a few thousand numbers per run: at -O1 they compile in about half the time, a
# large part of a clean `make paper`, and run as fast to within the noise (paper/ and studies/
# set it for their whole directory, tests included). The RRE core (rre/CMakeLists.txt), the
# solver's paths in the other precisions (solver/CMakeLists.txt) and the test programs take it too.
set(SPH_TOOL_OPTIMIZATION $<$<CONFIG:Release>:-O1>)
if(SPH_SANITIZE)
  add_compile_options(-fsanitize=address,undefined -fno-omit-frame-pointer -fno-sanitize-recover=undefined)
  add_link_options(-fsanitize=address,undefined)
endif()

# The interface format: levels files, exact number text, atomic output, error types.
add_library(levels_format STATIC format/levels_file.cpp format/atomic_file.cpp
            format/message_text.cpp format/decimal.cpp format/exact_precision.cpp format/table_text.cpp
            format/escape.cpp format/memory_limit.cpp)
# Its files are named both ways while the tree moves to path-qualified names: "format/decimal.hpp"
# (from the project root) and "levels_file.hpp".
target_include_directories(levels_format PUBLIC $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/format>
                                                 $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}>
                                                 $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
find_library(MPFR_LIBRARY mpfr REQUIRED)
find_library(GMP_LIBRARY gmp REQUIRED)
# By name, not by the paths found above: the installed package then links the consumer's own
# libmpfr and libgmp (sphrreConfig.cmake checks that they exist).
target_link_libraries(levels_format PUBLIC Boost::boost quadmath mpfr gmp)
# Boost 1.74's mpfr.hpp trips -Wmaybe-uninitialized inside its own move constructor.
target_compile_options(levels_format PUBLIC -Wno-maybe-uninitialized)
target_compile_features(levels_format PUBLIC cxx_std_17)

if(SPH_TESTS)
  find_package(Catch2 2.13 REQUIRED)
  include(CTest)
  include(Catch)
  add_library(test_main STATIC tests/test_main.cpp)
  target_link_libraries(test_main PUBLIC Catch2::Catch2)
  # Every test program links test_main and so compiles at the tools' -O1: the tests' run time is a
  # few percent of `make check`, their compile time most of it. Catch2's own main needs no
  # optimisation at all.
  target_compile_options(test_main PRIVATE $<$<CONFIG:Release>:-O0> INTERFACE ${SPH_TOOL_OPTIMIZATION})
endif()

add_subdirectory(format)
add_subdirectory(cli)
add_subdirectory(binary128)
add_subdirectory(solver)
add_subdirectory(rre)
add_subdirectory(crosscheck)
add_subdirectory(tests/cli)
add_subdirectory(fuzz)
add_subdirectory(reference)
add_subdirectory(paper)
add_subdirectory(studies)
add_subdirectory(bench)

# The largest test programs compile as unity builds (batches of their files in one translation
# unit each): their files share the heavy headers and many template instantiations, which then
# compile once per batch instead of once per file. A file in such a batch keeps its helpers in an
# anonymous namespace under names of its own.
if(SPH_TESTS)
  foreach(test_program solver_tests rre_tests studies_tests bench_tests)
    set_target_properties(${test_program} PROPERTIES UNITY_BUILD ON)
  endforeach()
  # Batches of a few files, so that no single translation unit (the solver's tests would be one
  # of about 30 CPU-s) is the last job of a parallel build.
  set_target_properties(solver_tests PROPERTIES UNITY_BUILD_BATCH_SIZE 3)
  set_target_properties(rre_tests PROPERTIES UNITY_BUILD_BATCH_SIZE 4)
endif()

# Precompiled headers (GCC). Boost.Multiprecision's float128 and mpfr front ends and Boost.Math's
# constants take 2 to 4 s to parse in every translation unit that uses a working type; loading one
# precompiled copy takes about 0.6 s. The copy is made once per build tree and reused by every
# target below. The headers stay self-contained: each one still includes what it uses, and a build
# without the copy (-DSPH_PRECOMPILED_HEADERS=OFF, or another compiler) compiles the same code.
# Since every file of these targets sees the copy's headers first, file-local helpers need names
# that no std function has (docs/CONTRIBUTING.md).
# GCC takes the copy for any -O level above -O0; were it ever refused, the forced include falls
# back to a plain one (and -Winvalid-pch says so). Not for binary128_tests: it includes <mpfr.h>
# with MPFR_WANT_FLOAT128 defined, which must come before any other inclusion.
option(SPH_PRECOMPILED_HEADERS "Precompile the heavy Boost headers once (GCC)" ON)
if(SPH_PRECOMPILED_HEADERS AND CMAKE_CXX_COMPILER_ID STREQUAL "GNU")
  add_library(heavy_headers OBJECT cmake/heavy_headers.cpp)
  target_link_libraries(heavy_headers PRIVATE Boost::boost)
  target_compile_options(heavy_headers PRIVATE -Wno-maybe-uninitialized)
  target_precompile_headers(heavy_headers PRIVATE <boost/multiprecision/float128.hpp>
                            <boost/multiprecision/mpfr.hpp> <boost/math/constants/constants.hpp>)
  set(SPH_HEAVY_HEADER_USERS levels_format sph_solver sph_kernel_identity rre_core rre rre_coverage reference_core
      crosscheck work_precision_run rre_timing report_support table2 sph_bench)
  if(SPH_TESTS)
    list(APPEND SPH_HEAVY_HEADER_USERS solver_tests rre_tests bench_tests studies_tests format_tests
         report_support_tests reference_tests fuzz_levels_replay)
  endif()
  foreach(target_name ${SPH_HEAVY_HEADER_USERS})
    target_precompile_headers(${target_name} REUSE_FROM heavy_headers)
  endforeach()
endif()

# What `make paper` builds (the Makefile's programs stamp): the pipeline's programs, not the tests.
# One target, because the generated Makefile builds the targets named on one command line one
# after the other, while the dependencies of a single target build in parallel.
add_custom_target(pipeline_programs)
add_dependencies(pipeline_programs solver kernel_identity rre rre_coverage reference table1 table2 table3 table4 table5
                 ledger numbers best_orders study_summary crosscheck work_precision)

# ---- Installation: the programs, and the levels and RRE libraries as a CMake package ------------
# cmake --install build --prefix P puts solver and rre in P/bin, the headers in P/include/sphrre/
# and the package in P/lib/cmake/sphrre, so that another project can write
#   find_package(sphrre 2 REQUIRED)
#   target_link_libraries(mytool PRIVATE sphrre::levels sphrre::rre)
# and #include <sphrre/levels_file.hpp>. tests/consumer is such a project (a CTest builds it).
include(CMakePackageConfigHelpers)
install(TARGETS solver rre RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
set_target_properties(levels_format PROPERTIES EXPORT_NAME levels)
set_target_properties(rre_method PROPERTIES EXPORT_NAME rre)
install(TARGETS levels_format rre_method EXPORT sphrreTargets ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR})
# The public headers only, under include/sphrre/: the levels file with its number text, errors
# and precision names (levels_file.hpp and what it includes), and the method's headers of rre/
# (header-only templates on the floating type; they include the format's by plain name). The
# rest of format/ (atomic output, exact decimals, LaTeX text, the precision choice) is the
# programs' internals: compiled into the library, not part of its interface. consumer_test.sh
# compiles every installed header together, so a public header that includes an internal one fails.
set(SPHRRE_LEVELS_HEADERS levels_file.hpp errors.hpp message_text.hpp real_text.hpp precision.hpp precision_names.hpp)
list(TRANSFORM SPHRRE_LEVELS_HEADERS PREPEND ${PROJECT_SOURCE_DIR}/format/)
set(SPHRRE_METHOD_HEADERS orders.hpp triangle.hpp noise.hpp richardson.hpp best.hpp gci.hpp lsq.hpp)
list(TRANSFORM SPHRRE_METHOD_HEADERS PREPEND ${PROJECT_SOURCE_DIR}/rre/)
install(FILES ${SPHRRE_LEVELS_HEADERS} ${SPHRRE_METHOD_HEADERS} DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}/sphrre)
install(EXPORT sphrreTargets NAMESPACE sphrre:: DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/sphrre)
configure_package_config_file(cmake/sphrreConfig.cmake.in ${PROJECT_BINARY_DIR}/sphrreConfig.cmake
                              INSTALL_DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/sphrre)
write_basic_package_version_file(${PROJECT_BINARY_DIR}/sphrreConfigVersion.cmake COMPATIBILITY SameMajorVersion)
install(FILES ${PROJECT_BINARY_DIR}/sphrreConfig.cmake ${PROJECT_BINARY_DIR}/sphrreConfigVersion.cmake
        DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/sphrre)

# The package end to end: install into a temporary prefix, build tests/consumer against it.
# (Not under the sanitizers: the consumer is built without them and cannot link their runtime.)
if(SPH_TESTS AND NOT SPH_SANITIZE)
  add_test(NAME install.consumer
           COMMAND bash ${PROJECT_SOURCE_DIR}/tests/consumer/consumer_test.sh ${PROJECT_BINARY_DIR}
                   ${PROJECT_SOURCE_DIR}/tests/consumer)
endif()
