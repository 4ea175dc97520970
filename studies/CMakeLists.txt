# The failure studies: study_summary reads rre's output triangles through the report library
# (paper/lib) and writes the numbers and figure data the report quotes (the Makefile's section 7
# runs it); studies_tests checks, for each study, that rre's diagnosis flags the failure and says `ok`
# where the method works.

# Report tools: the top level's -O1 for every target here (CMakeLists.txt, SPH_TOOL_OPTIMIZATION).
add_compile_options(${SPH_TOOL_OPTIMIZATION})

add_library(study_analysis STATIC study_analysis.cpp study_tables.cpp)
target_include_directories(study_analysis PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(study_analysis PUBLIC report_support reference_core)

add_executable(study_summary study_summary.cpp)
target_link_libraries(study_summary PRIVATE study_analysis program_harness)

if(SPH_TESTS)
  add_executable(studies_tests
    tests/test_study_analysis.cpp
    tests/test_study_tables.cpp
    tests/test_precision.cpp
    tests/test_wrong_orders.cpp
    tests/test_variants_studies.cpp)
  target_include_directories(studies_tests PRIVATE ${PROJECT_SOURCE_DIR}/tests)
  target_link_libraries(studies_tests PRIVATE study_analysis sph_solver rre_core test_main)
  catch_discover_tests(studies_tests)
endif()
