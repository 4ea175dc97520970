# Fuzzing the levels-file reader: the structure, the streaming read with its limits and row
# checks, the exact decimal comparison and the precision choice.
#
# Standalone, with Debian's clang (libFuzzer, ASan, UBSan):
#   cmake -S fuzz -B build-fuzz -DCMAKE_CXX_COMPILER=clang++ && cmake --build build-fuzz
#   build-fuzz/fuzz_levels -max_total_time=20 build-fuzz/corpus fuzz/corpus
# From the top-level project (any compiler): fuzz_levels_replay runs the committed corpus under
# CTest, so that `make check` and the sanitizer build replay it.
cmake_minimum_required(VERSION 3.18)

if(CMAKE_SOURCE_DIR STREQUAL CMAKE_CURRENT_SOURCE_DIR)
  project(sph_rre_fuzz LANGUAGES CXX)
  set(CMAKE_CXX_STANDARD 17)
  set(CMAKE_CXX_STANDARD_REQUIRED ON)
  set(CMAKE_CXX_EXTENSIONS ON)  # gnu++17, as the main project: __float128
  if(NOT CMAKE_BUILD_TYPE)
    set(CMAKE_BUILD_TYPE RelWithDebInfo)
  endif()
  if(NOT CMAKE_CXX_COMPILER_ID MATCHES "Clang")
    message(FATAL_ERROR "libFuzzer needs clang: configure with -DCMAKE_CXX_COMPILER=clang++")
  endif()
  find_package(Boost 1.74 REQUIRED)
  # Boost's float128 includes <quadmath.h>, which Debian ships only in GCC's private include
  # directory. Adding that whole directory would shadow clang's own builtin headers, so the one
  # header is copied into the build tree instead.
  execute_process(COMMAND gcc -print-file-name=include OUTPUT_VARIABLE gcc_include
                  OUTPUT_STRIP_TRAILING_WHITESPACE)
  if(NOT EXISTS "${gcc_include}/quadmath.h")
    message(FATAL_ERROR "quadmath.h not found in '${gcc_include}' (install gcc, libquadmath is part of it)")
  endif()
  configure_file("${gcc_include}/quadmath.h" ${CMAKE_CURRENT_BINARY_DIR}/quadmath-include/quadmath.h COPYONLY)
  set(format_dir ${CMAKE_CURRENT_SOURCE_DIR}/../format)
  add_executable(fuzz_levels fuzz_levels.cpp ${format_dir}/levels_file.cpp ${format_dir}/message_text.cpp
                 ${format_dir}/decimal.cpp ${format_dir}/exact_precision.cpp ${format_dir}/table_text.cpp
                 ${format_dir}/escape.cpp)
  target_include_directories(fuzz_levels PRIVATE ${format_dir} ${format_dir}/..)
  target_include_directories(fuzz_levels SYSTEM PRIVATE ${CMAKE_CURRENT_BINARY_DIR}/quadmath-include)
  target_compile_options(fuzz_levels PRIVATE -Wall -Wextra -fsanitize=fuzzer,address,undefined
                         -fno-sanitize-recover=undefined -fno-omit-frame-pointer)
  target_link_options(fuzz_levels PRIVATE -fsanitize=fuzzer,address,undefined)
  # format/precision.hpp puts the 50- and 100-digit types on GNU MPFR.
  find_library(MPFR_LIBRARY mpfr REQUIRED)
  find_library(GMP_LIBRARY gmp REQUIRED)
  target_link_libraries(fuzz_levels PRIVATE Boost::boost quadmath ${MPFR_LIBRARY} ${GMP_LIBRARY})
  return()
endif()

add_executable(fuzz_levels_replay fuzz_levels.cpp replay_main.cpp)
target_link_libraries(fuzz_levels_replay PRIVATE levels_format)
if(SPH_TESTS)
  add_test(NAME fuzz.corpus_replay COMMAND fuzz_levels_replay ${CMAKE_CURRENT_SOURCE_DIR}/corpus)
endif()
