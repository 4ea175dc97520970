# bench/: the benchmark `sph_bench` (bench.hpp: the case III race, the case I race against a
# textbook solve; `make bench`), and the pipeline's work-precision program `work_precision`
# (work_precision_run.hpp: charts, cost table and Table 2's RRE column from the runs' timing files).
#
# Benchmarks are not tests: nothing here asserts a time. The tests below check the baselines'
# numbers (against the closed forms of the discrete systems and against our solver) and the
# work-precision rules.

# The RRE timed in-process (rre::run), for work_precision; rre_core at its own -O1 (rre/CMakeLists.txt).
add_library(rre_timing STATIC rre_timing.cpp)
target_include_directories(rre_timing PUBLIC ${CMAKE_CURRENT_SOURCE_DIR} ${PROJECT_SOURCE_DIR}/solver)
target_link_libraries(rre_timing PUBLIC levels_format PRIVATE rre_core)

# A report tool: parses and writes a few thousand numbers, at the tools' -O1 (top-level CMakeLists.txt).
add_library(work_precision_run STATIC work_precision_run.cpp)
target_link_libraries(work_precision_run PUBLIC rre_timing program_harness levels_format sph_names)
add_executable(work_precision work_precision_main.cpp)
target_link_libraries(work_precision PRIVATE work_precision_run)
set_source_files_properties(work_precision_main.cpp work_precision_run.cpp PROPERTIES
                            COMPILE_OPTIONS "${SPH_TOOL_OPTIMIZATION}")

add_executable(sph_bench main.cpp race.cpp rre_share.cpp steady_race.cpp)
target_include_directories(sph_bench PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(sph_bench PRIVATE sph_solver rre_core levels_format program_harness quadmath)
# The command line is not timed: the tools' -O1.
set_source_files_properties(main.cpp PROPERTIES COMPILE_OPTIONS "${SPH_TOOL_OPTIMIZATION}")

if(SPH_TESTS)
  add_executable(bench_tests tests/test_baseline.cpp tests/test_textbook_steady.cpp tests/test_work_precision_rules.cpp
                 tests/test_work_precision_program.cpp)
  target_include_directories(bench_tests PRIVATE ${CMAKE_CURRENT_SOURCE_DIR} ${PROJECT_SOURCE_DIR}/tests
                             ${PROJECT_SOURCE_DIR}/solver/tests)
  target_link_libraries(bench_tests PRIVATE work_precision_run sph_solver test_main quadmath)
  catch_discover_tests(bench_tests)
endif()
