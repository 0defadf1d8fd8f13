# The viewer's tests: one doctest program. The screenshot tests run dayflux-view under Xvfb
# (xvfb-run, Mesa's llvmpipe) on a solve of examples/office.gltf; the teaching-mode test draws
# its hemicubes on an offscreen context. Registered only where xvfb-run exists; a test that can
# open no display or context exits 77, which ctest reports as skipped.
find_package(doctest CONFIG REQUIRED)
include(doctest)
find_program(DAYFLUX_XVFB_RUN xvfb-run)
file(GLOB DAYFLUX_VIEWER_TESTS CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/test_*.cpp)
if(DAYFLUX_XVFB_RUN AND DAYFLUX_VIEWER_TESTS)
  add_executable(dayflux_viewer_tests ${CMAKE_SOURCE_DIR}/tests/doctest_main.cpp
                 ${CMAKE_SOURCE_DIR}/tests/support.cpp viewer_test_support.cpp ${DAYFLUX_VIEWER_TESTS})
  target_link_libraries(dayflux_viewer_tests PRIVATE dayflux_viewer doctest::doctest)
  target_include_directories(dayflux_viewer_tests PRIVATE ${CMAKE_SOURCE_DIR}/tests ${CMAKE_CURRENT_SOURCE_DIR})
  target_compile_options(dayflux_viewer_tests PRIVATE -Wall -Wextra)
  target_compile_definitions(dayflux_viewer_tests PRIVATE
                             DAYFLUX_EXAMPLES="${CMAKE_SOURCE_DIR}/examples"
                             DAYFLUX_EXE="$<TARGET_FILE:dayflux>"
                             DAYFLUX_VIEW_EXE="$<TARGET_FILE:dayflux-view>")
  add_dependencies(dayflux_viewer_tests dayflux dayflux-view)
  # Each test case is its own ctest entry, run under its own X server: doctest's discovery runs
  # a target's CROSSCOMPILING_EMULATOR before it, here a one-line wrapper round xvfb-run (-a
  # picks a free display).
  set(wrapper ${CMAKE_CURRENT_BINARY_DIR}/under-xvfb.sh)
  file(WRITE ${wrapper} "#!/bin/sh\nexec \"${DAYFLUX_XVFB_RUN}\" -a -s \"-screen 0 1280x1024x24\" \"$@\"\n")
  file(CHMOD ${wrapper} PERMISSIONS OWNER_READ OWNER_WRITE OWNER_EXECUTE GROUP_READ GROUP_EXECUTE
       WORLD_READ WORLD_EXECUTE)
  set_target_properties(dayflux_viewer_tests PROPERTIES CROSSCOMPILING_EMULATOR ${wrapper})
  # The office is solved once, by a fixture the screenshot tests share (they solve it themselves
  # when run by hand without DAYFLUX_VIEWER_OFFICE).
  set(office ${CMAKE_CURRENT_BINARY_DIR}/office-result)
  add_test(NAME "viewer: solve examples/office.gltf for the screenshots"
           COMMAND dayflux solve ${CMAKE_SOURCE_DIR}/examples/office.gltf --grid 0.85:0.5 --no-images
                   --quiet --out ${office})
  set_tests_properties("viewer: solve examples/office.gltf for the screenshots" PROPERTIES
                       FIXTURES_SETUP viewer_office)
  doctest_discover_tests(dayflux_viewer_tests TEST_PREFIX "viewer: "
    PROPERTIES SKIP_RETURN_CODE 77 FIXTURES_REQUIRED viewer_office
               ENVIRONMENT "DAYFLUX_VIEWER_OFFICE=${office}")
endif()
