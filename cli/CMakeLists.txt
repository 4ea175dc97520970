# The harness every program runs in: one main wrapper (errors -> one stderr line and an exit
# code), one command-line parser, and the version from project(VERSION).
add_library(program_harness STATIC program.cpp options.cpp)
target_include_directories(program_harness PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(program_harness PUBLIC levels_format PRIVATE Boost::program_options)
set_source_files_properties(program.cpp PROPERTIES COMPILE_DEFINITIONS "SPHRRE_VERSION=\"${PROJECT_VERSION}\"")

if(SPH_TESTS)
  add_executable(cli_tests tests/test_options.cpp)
  target_link_libraries(cli_tests PRIVATE program_harness test_main)
  catch_discover_tests(cli_tests)
endif()
