# dayflux-view: its own shaders embedded like the library's, a library of everything but main()
# (the tests reach it), and the program.
file(GLOB DAYFLUX_VIEWER_SHADERS CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/glsl/*.glsl)
set(DAYFLUX_VIEWER_SHADER_HEADER ${CMAKE_BINARY_DIR}/generated/viewer_shaders.h)
add_custom_command(
  OUTPUT ${DAYFLUX_VIEWER_SHADER_HEADER}
  COMMAND ${CMAKE_COMMAND} -DOUT=${DAYFLUX_VIEWER_SHADER_HEADER} -DSHADERS="${DAYFLUX_VIEWER_SHADERS}"
          -P ${CMAKE_SOURCE_DIR}/cmake/EmbedShaders.cmake
  DEPENDS ${DAYFLUX_VIEWER_SHADERS} ${CMAKE_SOURCE_DIR}/cmake/EmbedShaders.cmake
  COMMENT "Embedding the viewer's GLSL shaders")
add_custom_target(dayflux_viewer_shaders DEPENDS ${DAYFLUX_VIEWER_SHADER_HEADER})

file(GLOB_RECURSE DAYFLUX_VIEWER_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
list(FILTER DAYFLUX_VIEWER_SOURCES EXCLUDE REGEX "/viewer/main\\.cpp$")
add_library(dayflux_viewer STATIC ${DAYFLUX_VIEWER_SOURCES})
add_dependencies(dayflux_viewer dayflux_viewer_shaders)
target_include_directories(dayflux_viewer PUBLIC ${CMAKE_SOURCE_DIR})
target_compile_options(dayflux_viewer PRIVATE -Wall -Wextra)
target_link_libraries(dayflux_viewer PUBLIC dayflux_cli glfw)

add_executable(dayflux-view main.cpp)
target_compile_options(dayflux-view PRIVATE -Wall -Wextra)
target_link_libraries(dayflux-view PRIVATE dayflux_viewer)
# Next to the dayflux binary: build/dayflux-view.
set_target_properties(dayflux-view PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR})
