# paper/scripts: the generators of the reproduction report (issue 3) - the ledger, the numbers
# quoted in paper/main.tex and the data of Fig. 15. Added by add_subdirectory(scripts) in
# paper/CMakeLists.txt (or the top level); the table generators are not here.

add_library(paper_support STATIC decimal_text.cpp rre_table.cpp ledger_core.cpp)
target_include_directories(paper_support PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(paper_support PUBLIC levels_format)

add_executable(ledger ledger.cpp)
target_link_libraries(ledger PRIVATE paper_support)

add_executable(numbers numbers.cpp)
target_link_libraries(numbers PRIVATE paper_support)

add_executable(best_orders best_orders.cpp)
target_link_libraries(best_orders PRIVATE paper_support)

if(SPH_TESTS)
  add_executable(paper_scripts_tests tests/test_paper_scripts.cpp)
  target_link_libraries(paper_scripts_tests PRIVATE paper_support test_main)
  catch_discover_tests(paper_scripts_tests)
endif()
