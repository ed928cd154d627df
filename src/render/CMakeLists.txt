# The render stage: OSMesa + OpenGL 4.5 core, a DrawList in, an sRGB Image out.
# Links only unfurl_core; includes animate/draw_list.h as a data header, never the animate library.
set(unfurl_shaders
  shaders/common.glsl
  shaders/background.vert
  shaders/background.frag
  shaders/mesh.vert
  shaders/mesh.frag
  shaders/shadow.vert
  shaders/shadow.frag
  shaders/line.vert
  shaders/line.frag
  shaders/ao.frag
  shaders/ao_blur.frag
  shaders/oit_composite.frag)
set(shader_paths "")
foreach(shader IN LISTS unfurl_shaders)
  list(APPEND shader_paths ${PROJECT_SOURCE_DIR}/${shader})
endforeach()
string(REPLACE ";" "," shader_arg "${unfurl_shaders}")

# shaders become string constants at build time; re-run whenever a shader or the script changes
set(embedded_cpp ${CMAKE_CURRENT_BINARY_DIR}/embedded_shaders.cpp)
add_custom_command(
  OUTPUT ${embedded_cpp}
  COMMAND ${CMAKE_COMMAND} -DOUTPUT=${embedded_cpp} -DSOURCE_DIR=${PROJECT_SOURCE_DIR}
          -DSHADERS=${shader_arg} -P ${PROJECT_SOURCE_DIR}/cmake/embed_shaders.cmake
  DEPENDS ${shader_paths} ${PROJECT_SOURCE_DIR}/cmake/embed_shaders.cmake
  COMMENT "Embedding shaders"
  VERBATIM)

add_library(unfurl_render STATIC
  renderer.cpp
  shader_program.cpp
  ${embedded_cpp})
target_link_libraries(unfurl_render PUBLIC unfurl_core PRIVATE PkgConfig::OSMESA)
