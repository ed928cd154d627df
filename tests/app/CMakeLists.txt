# whole-program tests: they run build/unfurl as a user would and check exit codes and messages
unfurl_test(cli_test cli_test.cpp unfurl_image)
unfurl_test(render_gl_test render_gl_test.cpp unfurl_image unfurl_output)
add_dependencies(cli_test unfurl)
add_dependencies(render_gl_test unfurl)
