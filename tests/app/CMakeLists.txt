# whole-program tests: they run build/unfurl as a user would and check exit codes and messages
unfurl_test(cli_test cli_test.cpp unfurl_image)
unfurl_test(render_gl_test render_gl_test.cpp unfurl_image unfurl_output)
add_dependencies(cli_test unfurl)
add_dependencies(render_gl_test unfurl)
# unfurl diff from the command line: files, folders, the report, --json and every bad input
unfurl_test(diff_cli_test diff_cli_test.cpp unfurl_image)
add_dependencies(diff_cli_test unfurl)
# unfurl diff and OpenImageIO's idiff agree on pass / fail (skipped where idiff is not installed)
unfurl_test(diff_idiff_test diff_idiff_test.cpp unfurl_image)
add_dependencies(diff_idiff_test unfurl)
# render --compare: a changed link length fails naming its figures, alternates, --update-golden
unfurl_test(golden_gl_test golden_gl_test.cpp unfurl_image)
add_dependencies(golden_gl_test unfurl)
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
