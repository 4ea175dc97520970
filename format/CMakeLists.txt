if(SPH_TESTS)
  find_package(Threads REQUIRED)
  add_executable(format_tests tests/test_real_text.cpp tests/test_levels_file.cpp tests/test_reader_stream.cpp
                 tests/test_exact_precision.cpp tests/test_atomic_file.cpp tests/test_decimal.cpp
                 tests/test_table_text.cpp tests/test_escape.cpp)
  target_include_directories(format_tests PRIVATE ${PROJECT_SOURCE_DIR}/tests)
  target_link_libraries(format_tests PRIVATE levels_format test_main Threads::Threads)
  catch_discover_tests(format_tests)
  # A program that writes part of an output and waits, so that tests/cli can send it a signal
  # while the temporary file exists (hostile_input.sh, the atomic cases).
  add_executable(atomic_write_probe tests/atomic_write_probe.cpp)
  target_link_libraries(atomic_write_probe PRIVATE levels_format)
endif()
