# bench/: the benchmark of issue 5, `sph_bench` (bench.hpp lists its sub-commands), driven by
# bench/bench.mk (`make bench`, the timing file of Table 2, the work-precision charts). Added by
# add_subdirectory(bench) at the top level; the program is <build>/bench/sph_bench.
#
# Benchmarks are not tests: nothing here asserts a time. The tests below check the baseline's
# numbers (against the closed form of the discrete system and against our solver) and the
# benchmark's own bookkeeping.

add_executable(sph_bench
  main.cpp
  race.cpp
  table2.cpp
  wp_run.cpp
  wp_measure_hardware.cpp
  wp_measure_mpfr.cpp
  wp_report.cpp)
target_include_directories(sph_bench PRIVATE ${CMAKE_CURRENT_SOURCE_DIR} ${PROJECT_SOURCE_DIR}/solver/tests)
target_link_libraries(sph_bench PRIVATE sph_solver rre_core levels_format)
# The report writer and the command line are not timed: the tools' -O1 (top-level CMakeLists.txt).
set_source_files_properties(main.cpp wp_report.cpp PROPERTIES COMPILE_OPTIONS "${SPH_TOOL_OPTIMIZATION}")

if(SPH_TESTS)
  add_executable(bench_tests tests/test_baseline.cpp tests/test_work_precision_rules.cpp)
  target_include_directories(bench_tests PRIVATE ${CMAKE_CURRENT_SOURCE_DIR} ${PROJECT_SOURCE_DIR}/tests
                             ${PROJECT_SOURCE_DIR}/solver/tests)
  target_link_libraries(bench_tests PRIVATE sph_solver test_main)
  catch_discover_tests(bench_tests)
endif()
