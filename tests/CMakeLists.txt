find_package(doctest CONFIG REQUIRED)
include(doctest)

# CPU-only tests: one binary, each test case its own ctest entry.
file(GLOB DAYFLUX_CPU_TESTS CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/test_*.cpp)
add_executable(dayflux_tests doctest_main.cpp support.cpp scene_builder.cpp validation_log.cpp ${DAYFLUX_CPU_TESTS})
target_link_libraries(dayflux_tests PRIVATE dayflux_cli doctest::doctest)
target_compile_definitions(dayflux_tests PRIVATE DAYFLUX_TEST_DATA="${CMAKE_CURRENT_SOURCE_DIR}/data"
                           DAYFLUX_EXAMPLES="${CMAKE_SOURCE_DIR}/examples")
doctest_discover_tests(dayflux_tests)

# GL tests run once per back-end (Mitsuba style): the same test binary, told which context kind to
# make by --gl=NAME. Each back-end's discovery needs its own EXTRA_ARGS: doctest names the include
# file it writes after them, and two calls with the same arguments overwrite each other's list. A
# back-end that does not work on this machine makes the test exit 77, which ctest reports as
# skipped; CI sets DAYFLUX_GL_REQUIRED=1, which makes that a failure.
set(DAYFLUX_GL_BACKENDS osmesa egl)
file(GLOB DAYFLUX_GL_TESTS CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/gl/test_*.cpp)
if(DAYFLUX_GL_TESTS)
  add_executable(dayflux_gl_tests doctest_main.cpp support.cpp scene_builder.cpp validation_log.cpp ${DAYFLUX_GL_TESTS})
  target_link_libraries(dayflux_gl_tests PRIVATE dayflux_cli doctest::doctest)
  target_include_directories(dayflux_gl_tests PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
  target_compile_definitions(dayflux_gl_tests PRIVATE DAYFLUX_TEST_DATA="${CMAKE_CURRENT_SOURCE_DIR}/data"
                             DAYFLUX_EXAMPLES="${CMAKE_SOURCE_DIR}/examples")
  foreach(backend ${DAYFLUX_GL_BACKENDS})
    doctest_discover_tests(dayflux_gl_tests TEST_PREFIX "${backend}:" EXTRA_ARGS "--gl=${backend}"
      PROPERTIES SKIP_RETURN_CODE 77)
    # The whole binary as one process: contexts made and destroyed by one test must not break
    # the next one's.
    add_test(NAME "${backend}: every GL test case in one process"
             COMMAND dayflux_gl_tests "--gl=${backend}")
    set_tests_properties("${backend}: every GL test case in one process" PROPERTIES
                         SKIP_RETURN_CODE 77 RUN_SERIAL FALSE)
  endforeach()
endif()

# Command-line tests: the dayflux binary on files in tests/data, checking exit status and messages.
file(GLOB DAYFLUX_CLI_TESTS CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/cli/test_*.cpp)
if(DAYFLUX_CLI_TESTS)
  add_executable(dayflux_cli_tests doctest_main.cpp support.cpp cli/cli_support.cpp ${DAYFLUX_CLI_TESTS})
  target_link_libraries(dayflux_cli_tests PRIVATE dayflux_cli doctest::doctest)
  target_compile_definitions(dayflux_cli_tests PRIVATE DAYFLUX_TEST_DATA="${CMAKE_CURRENT_SOURCE_DIR}/data"
                             DAYFLUX_EXAMPLES="${CMAKE_SOURCE_DIR}/examples"
                             DAYFLUX_EXE="$<TARGET_FILE:dayflux>")
  target_include_directories(dayflux_cli_tests PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
  add_dependencies(dayflux_cli_tests dayflux)
  doctest_discover_tests(dayflux_cli_tests)
endif()
