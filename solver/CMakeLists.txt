# The SPH solver: header-only numerics (kernels, assembly, TDMA, Crank-Nicolson) plus the run
# layer and command line, as the library `sph_solver` that the tests and benchmarks link; the
# program `solver` is a thin main (build/bin/solver).

# levels_run_<type>.cpp: one precision each, compiled in parallel (levels_run_detail.hpp).
# The names of cases, kernels and initial conditions (names.hpp), without the numerics.
add_library(sph_names INTERFACE)
target_include_directories(sph_names INTERFACE ${CMAKE_CURRENT_SOURCE_DIR})

add_library(sph_solver STATIC levels_run.cpp levels_run_ieee.cpp levels_run_float128.cpp levels_run_50.cpp levels_run_100.cpp cli.cpp
            progress.cpp)
target_include_directories(sph_solver PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(sph_solver PUBLIC sph_names levels_format binary128 program_harness Boost::boost quadmath)
# The working types other than binary128 run for seconds at most in the pipeline (hardware or MPFR
# arithmetic, the same at -O1: measured 3.2 s against 3.2 s for case III 3:12 in 50 digits), and
# compile in two thirds of the time at -O1. binary128 keeps -O3: its inline arithmetic is the case
# III hot loop.
set_source_files_properties(levels_run_ieee.cpp levels_run_50.cpp levels_run_100.cpp PROPERTIES COMPILE_OPTIONS "${SPH_TOOL_OPTIMIZATION}")

add_executable(solver main.cpp)
target_link_libraries(solver PRIVATE sph_solver program_harness)

# kernel_identity: the cubic and quartic systems compared bit for bit at every pipeline level
# (kernel_identity.hpp). A library of its own, so that the solver does not wait for it.
add_library(sph_kernel_identity STATIC kernel_identity_run.cpp)
target_link_libraries(sph_kernel_identity PUBLIC sph_solver)
# Assembly and comparison of some million numbers, under a second at -O1, which compiles in half the time.
set_source_files_properties(kernel_identity_run.cpp PROPERTIES COMPILE_OPTIONS "${SPH_TOOL_OPTIMIZATION}")
add_executable(kernel_identity kernel_identity_main.cpp)
target_link_libraries(kernel_identity PRIVATE sph_kernel_identity program_harness)

# cpp_bin_float against mpfr_float for the 50- and 100-digit types, on a case III level. Not built
# by default: `cmake --build B --target solver_backend_timing`. MPFR comes with levels_format.
add_executable(solver_backend_timing EXCLUDE_FROM_ALL bench/backend_timing.cpp)
target_link_libraries(solver_backend_timing PRIVATE sph_solver program_harness)

if(SPH_TESTS)
  # One file per module (kernels, assembly, particles, banded solver, Crank-Nicolson, heat cases,
  # run layer, command line), and the solver against the closed forms of its discrete systems.
  add_executable(solver_tests
    tests/test_kernels.cpp
    tests/test_assembly.cpp
    tests/test_particles.cpp
    tests/test_banded_solver.cpp
    tests/test_crank_nicolson.cpp
    tests/test_heat_cases.cpp
    tests/test_closed_forms.cpp
    tests/test_levels_run.cpp
    tests/test_command_line.cpp
    tests/test_names.cpp)
  target_include_directories(solver_tests PRIVATE ${PROJECT_SOURCE_DIR}/tests)
  target_link_libraries(solver_tests PRIVATE sph_kernel_identity sph_solver test_main)
  catch_discover_tests(solver_tests)
endif()
