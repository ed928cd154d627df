# whole-program tests: they run build/unfurl as a user would and check exit codes and messages
unfurl_test(cli_test cli_test.cpp unfurl_image)
unfurl_test(render_gl_test render_gl_test.cpp unfurl_image unfurl_output)
add_dependencies(cli_test unfurl)
add_dependencies(render_gl_test unfurl)
# a user's own CAD files in a scene: every bad-file message, and a swapped rib drawn in place
unfurl_test(import_cli_test import_cli_test.cpp unfurl_core)
add_dependencies(import_cli_test unfurl)
unfurl_test(import_gl_test import_gl_test.cpp unfurl_assets unfurl_image)
add_dependencies(import_gl_test unfurl)
# --gl osmesa|egl: the same picture from either library, and the errors of a bad value
unfurl_test(gl_option_gl_test gl_option_gl_test.cpp unfurl_image)
add_dependencies(gl_option_gl_test unfurl)
# the render/encode pipeline alone, without GL (src/app is a program, so its source is compiled in)
unfurl_test(frame_pipeline_test frame_pipeline_test.cpp unfurl_image unfurl_output)
target_sources(frame_pipeline_test PRIVATE ${PROJECT_SOURCE_DIR}/src/app/frame_pipeline.cpp)
target_include_directories(frame_pipeline_test PRIVATE ${PROJECT_SOURCE_DIR}/src)
find_package(Threads REQUIRED)
target_link_libraries(frame_pipeline_test PRIVATE Threads::Threads)
# long renders: progress, shards and assemble, --frames A:B, resume, video
unfurl_test(long_render_gl_test long_render_gl_test.cpp unfurl_output)
add_dependencies(long_render_gl_test unfurl)
# [[view]] show, hide, ribs, frame_on, figures_only: what is drawn of a small scene
unfurl_test(view_parts_gl_test view_parts_gl_test.cpp unfurl_image)
add_dependencies(view_parts_gl_test unfurl)
