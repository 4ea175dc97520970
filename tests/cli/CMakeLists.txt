# Hostile-input contract: one CTest per case per program, driven by hostile_input.sh. The case
# list lives in the script (--list), so that the script is the single source. Cases that need root
# or another user and cannot have one exit 77: CTest reports them as skipped.
set(hostile_script ${CMAKE_CURRENT_SOURCE_DIR}/hostile_input.sh)
set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS ${hostile_script})
if(SPH_TESTS)
  # A program of the harness that runs out of memory on purpose (the "memory" cases).
  add_executable(memory_exhaustion_probe memory_exhaustion_probe.cpp)
  target_link_libraries(memory_exhaustion_probe PRIVATE program_harness)
  # rre and solver are tested as programs; "atomic" is format's atomic_write_probe under signals.
  set(hostile_target_rre rre)
  set(hostile_target_solver solver)
  set(hostile_target_table table1)
  set(hostile_target_work_precision work_precision)
  set(hostile_target_atomic atomic_write_probe)
  set(hostile_target_memory memory_exhaustion_probe)
  foreach(program rre solver table work_precision atomic memory)
    set(target ${hostile_target_${program}})
    # table1 and work_precision come from paper/ and bench/, added after this directory
    # (unconditionally); $<TARGET_FILE:> resolves them at generation time.
    if(TARGET ${target} OR program MATCHES "^(table|work_precision)$")
      execute_process(COMMAND bash ${hostile_script} --list ${program}
                      OUTPUT_VARIABLE cases OUTPUT_STRIP_TRAILING_WHITESPACE RESULT_VARIABLE status)
      if(NOT status EQUAL 0)
        message(FATAL_ERROR "hostile_input.sh --list ${program} failed")
      endif()
      separate_arguments(cases UNIX_COMMAND "${cases}")
      foreach(c IN LISTS cases)
        add_test(NAME cli.${program}.${c}
                 COMMAND bash ${hostile_script} ${program} $<TARGET_FILE:${target}> ${c})
        set_tests_properties(cli.${program}.${c} PROPERTIES LABELS hostile SKIP_RETURN_CODE 77 TIMEOUT 120)
      endforeach()
    endif()
  endforeach()
endif()

# The Makefile, run against stand-ins for the tools its recipes call (tests/make/): two runs in one
# clone never run cmake in one build tree at once (build_lock); a goal's Debian packages come in
# one apt-get run, never two at once (deps_install); an edit in any source folder reaches the
# build (sources_rebuild); two make paper runs at once in a clone under a path with a space both
# succeed, and make -q and make -n then say that nothing is left to do (concurrent_paper).
if(SPH_TESTS)
  foreach(make_test build_lock deps_install sources_rebuild concurrent_paper)
    add_test(NAME make.${make_test} COMMAND bash ${PROJECT_SOURCE_DIR}/tests/make/${make_test}.sh ${PROJECT_SOURCE_DIR})
    set_tests_properties(make.${make_test} PROPERTIES LABELS hostile TIMEOUT 300)
  endforeach()
  # The docs name only make targets, files and options that exist (tests/make/docs_names.py).
  add_test(NAME make.docs_names COMMAND python3 ${PROJECT_SOURCE_DIR}/tests/make/docs_names.py ${PROJECT_SOURCE_DIR})
  set_tests_properties(make.docs_names PROPERTIES TIMEOUT 120)
endif()

# Output formats that cannot be broken or injected (injection.sh: JSON, CSV, Markdown, LaTeX).
set(injection_script ${CMAKE_CURRENT_SOURCE_DIR}/injection.sh)
set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS ${injection_script})
if(SPH_TESTS AND TARGET rre)
  execute_process(COMMAND bash ${injection_script} --list OUTPUT_VARIABLE injection_cases
                  OUTPUT_STRIP_TRAILING_WHITESPACE)
  separate_arguments(injection_cases UNIX_COMMAND "${injection_cases}")
  foreach(c IN LISTS injection_cases)
    add_test(NAME cli.rre.injection.${c} COMMAND bash ${injection_script} $<TARGET_FILE:rre> ${c})
    set_tests_properties(cli.rre.injection.${c} PROPERTIES LABELS hostile SKIP_RETURN_CODE 77 TIMEOUT 60)
  endforeach()
endif()
