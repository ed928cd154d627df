# The render stage: OpenGL 4.5 core on OSMesa or EGL, a DrawList in, an sRGB Image out.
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
  shaders/oit_composite.frag
  shaders/lighting.glsl
  shaders/gbuffer.vert
  shaders/gbuffer.frag
  shaders/deferred.frag
  shaders/multisampled.glsl
  shaders/fxaa.frag
  shaders/surface.glsl)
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

# a pointer for every GL 1.0..4.5 function, generated from Khronos' glcorearb.h (libgl-dev)
find_file(GL_COREARB_H GL/glcorearb.h REQUIRED)
set(gl_functions_dir ${CMAKE_CURRENT_BINARY_DIR}/generated)
set(gl_functions_h ${gl_functions_dir}/render/gl_functions.h)
set(gl_functions_cpp ${gl_functions_dir}/render/gl_functions.cpp)
add_custom_command(
  OUTPUT ${gl_functions_h} ${gl_functions_cpp}
  COMMAND ${CMAKE_COMMAND} -DHEADER=${GL_COREARB_H} -DOUT_H=${gl_functions_h}
          -DOUT_CPP=${gl_functions_cpp} -P ${PROJECT_SOURCE_DIR}/cmake/gl_functions.cmake
  DEPENDS ${GL_COREARB_H} ${PROJECT_SOURCE_DIR}/cmake/gl_functions.cmake
  COMMENT "Generating the GL function loader"
  VERBATIM)
add_custom_target(unfurl_gl_functions DEPENDS ${gl_functions_h} ${gl_functions_cpp})

add_library(unfurl_render STATIC
  renderer.cpp
  cull_order.cpp
  shader_program.cpp
  gl_context.cpp
  gl_context_osmesa.cpp
  gl_context_egl.cpp
  ${gl_functions_cpp}
  ${embedded_cpp})
add_dependencies(unfurl_render unfurl_gl_functions)
# tests include shader_program.h, hence gl_api.h and the generated header: PUBLIC
target_include_directories(unfurl_render PUBLIC ${gl_functions_dir})
# libOSMesa and libEGL are opened at run time (dlopen), not linked, so the binary starts where
# either one is missing (Mesa >= 25.1 has no OSMesa); their headers are needed to build
target_include_directories(unfurl_render PRIVATE ${OSMESA_INCLUDE_DIRS} ${EGL_INCLUDE_DIRS})
target_link_libraries(unfurl_render PUBLIC unfurl_core PRIVATE ${CMAKE_DL_LIBS})
