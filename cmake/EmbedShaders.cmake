# Writes every shader in SHADERS into one header as a raw string constant named after the file:
# glsl/item_buffer.vert.glsl -> dayflux::shaders::item_buffer_vert.
separate_arguments(SHADERS)
set(content "// Generated from glsl/*.glsl by cmake/EmbedShaders.cmake; do not edit.\n#pragma once\nnamespace dayflux::shaders {\n")
foreach(shader ${SHADERS})
  get_filename_component(name ${shader} NAME)
  string(REGEX REPLACE "\\.glsl$" "" name ${name})
  string(REPLACE "." "_" name ${name})
  file(READ ${shader} source)
  string(APPEND content "inline constexpr const char* ${name} = R\"glsl(${source})glsl\";\n")
endforeach()
string(APPEND content "}  // namespace dayflux::shaders\n")
file(WRITE ${OUT}.tmp "${content}")
execute_process(COMMAND ${CMAKE_COMMAND} -E copy_if_different ${OUT}.tmp ${OUT})
