# paper/lib: the report library (report_support) of every report generator and the failure
# studies: the reader of rre output, the one criterion of "order obtained", the
# binary128 round-off bound, the ledger's verdicts, the paper's transcribed numbers, and the
# layout of text twins and booktabs tables. Its headers are light (no Boost.Multiprecision, no
# Boost.Program_options): only table_io.cpp includes the levels-file headers.
add_compile_options(${SPH_TOOL_OPTIMIZATION})

add_library(report_support STATIC
  layout.cpp table_io.cpp rre_output.cpp paper_values.cpp order_criterion.cpp
  roundoff_bound.cpp verdict.cpp three_way.cpp ledger_rules.cpp ledger.cpp)
target_include_directories(report_support PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(report_support PUBLIC levels_format program_harness)

if(SPH_TESTS)
  add_executable(report_support_tests tests/test_rre_output.cpp tests/test_order_criterion.cpp
                 tests/test_roundoff_bound.cpp tests/test_verdict.cpp tests/test_ledger_rules.cpp tests/test_ledger.cpp)
  target_link_libraries(report_support_tests PRIVATE report_support reference_core rre_core test_main)
  target_compile_definitions(report_support_tests PRIVATE SPH_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
  catch_discover_tests(report_support_tests)
endif()
