# The GSL cross-check program. It links no solver or rre code: it runs the programs.
add_executable(crosscheck crosscheck.cpp sph_double.cpp run_program.cpp)
target_link_libraries(crosscheck PRIVATE levels_format program_harness GSL::gsl)
# The compensated sums (TwoSum, fma TwoProduct) must not be contracted into other fmas, and the
# committed table must not depend on -march: no floating contraction anywhere in this program.
target_compile_options(crosscheck PRIVATE -ffp-contract=off ${SPH_TOOL_OPTIMIZATION})

if(SPH_TESTS)
  add_executable(crosscheck_tests test_sph_double.cpp sph_double.cpp)
  target_include_directories(crosscheck_tests PRIVATE ${CMAKE_CURRENT_SOURCE_DIR} ${PROJECT_SOURCE_DIR})
  target_link_libraries(crosscheck_tests PRIVATE GSL::gsl test_main)
  target_compile_options(crosscheck_tests PRIVATE -ffp-contract=off)
  catch_discover_tests(crosscheck_tests)
endif()

# A short run under CTest, so that the sanitizer build exercises this program too. The full run
# (N_p up to 4096, the committed table) is `make crosscheck` (the Makefile's section 6).
if(SPH_TESTS AND TARGET solver AND TARGET rre)
  add_test(NAME crosscheck.quick
           COMMAND crosscheck --solver $<TARGET_FILE:solver> --rre $<TARGET_FILE:rre>
                   --work ${CMAKE_CURRENT_BINARY_DIR}/quick --field-min 3 --field-max 7
                   --steady-max 9 --unsteady-max 7 --romberg-levels 10
                   --txt ${CMAKE_CURRENT_BINARY_DIR}/quick/crosscheck.txt)
endif()
