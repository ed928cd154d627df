# whole-program tests: they run build/unfurl as a user would and check exit codes and messages
unfurl_test(cli_test cli_test.cpp unfurl_image)
unfurl_test(render_gl_test render_gl_test.cpp unfurl_image unfurl_output)
add_dependencies(cli_test unfurl)
add_dependencies(render_gl_test unfurl)
# unfurl diff from the command line: files, folders, the report, --json and every bad input
unfurl_test(diff_cli_test diff_cli_test.cpp unfurl_image)
add_dependencies(diff_cli_test unfurl)
# unfurl diff and OpenImageIO's idiff agree on pass / fail (idiff missing: a skip, with CI set a failure)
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
# composite frames' layout, columns and errors, without GL (composite.cpp compiled in)
unfurl_test(composite_test composite_test.cpp unfurl_plot unfurl_image unfurl_scene)
target_sources(composite_test PRIVATE ${PROJECT_SOURCE_DIR}/src/app/composite.cpp)
target_include_directories(composite_test PRIVATE ${PROJECT_SOURCE_DIR}/src)
target_link_libraries(composite_test PRIVATE PkgConfig::CAIRO)
# composite frames from render: the view byte for byte the still's, the plots moving, the video
unfurl_test(composite_gl_test composite_gl_test.cpp unfurl_plot unfurl_image unfurl_scene)
target_sources(composite_gl_test PRIVATE ${PROJECT_SOURCE_DIR}/src/app/composite.cpp)
target_include_directories(composite_gl_test PRIVATE ${PROJECT_SOURCE_DIR}/src)
target_link_libraries(composite_gl_test PRIVATE PkgConfig::CAIRO)
add_dependencies(composite_gl_test unfurl)
# the scenes' plots and diagrams (src/app is a program, so their sources are compiled in)
unfurl_test(plot_files_test plot_files_test.cpp unfurl_scene unfurl_animate unfurl_output unfurl_plot)
target_sources(plot_files_test PRIVATE ${PROJECT_SOURCE_DIR}/src/app/plot_files.cpp
                                       ${PROJECT_SOURCE_DIR}/src/app/scene_sampling.cpp
                                       ${PROJECT_SOURCE_DIR}/src/app/composite.cpp)
target_link_libraries(plot_files_test PRIVATE unfurl_image PkgConfig::CAIRO)
target_include_directories(plot_files_test PRIVATE ${PROJECT_SOURCE_DIR}/src)
# [[view]] show, hide, ribs, frame_on, figures_only: what is drawn of a small scene
unfurl_test(view_parts_gl_test view_parts_gl_test.cpp unfurl_image)
add_dependencies(view_parts_gl_test unfurl)
# the contact sheet's frames, box filter and layout, without GL (contact_sheet.cpp compiled in)
unfurl_test(contact_sheet_test contact_sheet_test.cpp unfurl_plot)
target_sources(contact_sheet_test PRIVATE ${PROJECT_SOURCE_DIR}/src/app/contact_sheet.cpp)
target_include_directories(contact_sheet_test PRIVATE ${PROJECT_SOURCE_DIR}/src)
target_link_libraries(contact_sheet_test PRIVATE PkgConfig::CAIRO)
# composite '*' patterns: a glob matcher with no recursion, whatever the pattern's length
unfurl_test(composite_glob_test composite_glob_test.cpp unfurl_plot unfurl_image unfurl_scene)
target_sources(composite_glob_test PRIVATE ${PROJECT_SOURCE_DIR}/src/app/composite.cpp)
target_include_directories(composite_glob_test PRIVATE ${PROJECT_SOURCE_DIR}/src)
target_link_libraries(composite_glob_test PRIVATE PkgConfig::CAIRO)
# the scene's bounds and the command line's numeric options, through build/unfurl (no GL)
unfurl_test(scene_bounds_cli_test scene_bounds_cli_test.cpp)
add_dependencies(scene_bounds_cli_test unfurl)
# the seven-bar scene's ring: all that differs from the six-bar's picture, and only where it runs
unfurl_test(seven_bar_render_gl_test seven_bar_render_gl_test.cpp unfurl_image)
add_dependencies(seven_bar_render_gl_test unfurl)
# argument and scene mistakes no other test reached (tools/untested-throws.py): exit 2, the message
unfurl_test(cli_messages_test cli_messages_test.cpp unfurl_core)
add_dependencies(cli_messages_test unfurl)
# render-folder mistakes that need a render first: a damaged frame to assemble, --compare without frame 0
unfurl_test(render_messages_gl_test render_messages_gl_test.cpp unfurl_core)
add_dependencies(render_messages_gl_test unfurl)
# single output files a user names that are devices, FIFOs, links, folders or `-`; a full disk
unfurl_test(special_files_cli_test special_files_cli_test.cpp unfurl_core)
add_dependencies(special_files_cli_test unfurl)
unfurl_test(special_files_gl_test special_files_gl_test.cpp unfurl_core)
add_dependencies(special_files_gl_test unfurl)
# papercuts (issue 14, items 16-18): bare unfurl, --video values, singular counts, folder diff's
# report and unreadable pairs, plot CSV column names, the docs' example scene with an STL
unfurl_test(papercuts_cli_test papercuts_cli_test.cpp unfurl_image)
add_dependencies(papercuts_cli_test unfurl)
# papercuts of render: --quiet says nothing on success; "1 frame"
unfurl_test(papercuts_gl_test papercuts_gl_test.cpp)
add_dependencies(papercuts_gl_test unfurl)
# mesh files that crashed or hung assimp, as a user's part in `unfurl check` (issue 14, item 11)
find_package(ZLIB REQUIRED)
unfurl_test(import_boundary_cli_test import_boundary_cli_test.cpp unfurl_core ZLIB::ZLIB)
add_dependencies(import_boundary_cli_test unfurl)
# the output folder as the user's disk: stale sweep, lock, manifest after a failure, --resume, plot
unfurl_test(output_folder_gl_test output_folder_gl_test.cpp unfurl_output)
add_dependencies(output_folder_gl_test unfurl)
# main()'s exit codes: 2 input, 3 machine and memory, 4 a failed internal check or a stray exception
unfurl_test(exit_code_test exit_code_test.cpp unfurl_core)
target_sources(exit_code_test PRIVATE ${PROJECT_SOURCE_DIR}/src/app/exit_code.cpp)
target_include_directories(exit_code_test PRIVATE ${PROJECT_SOURCE_DIR}/src)
# the pipeline when its caller fails: the writer never touches the caller's buffers (issue 14 item 8)
unfurl_test(frame_pipeline_fault_test frame_pipeline_fault_test.cpp unfurl_image unfurl_output)
target_sources(frame_pipeline_fault_test PRIVATE ${PROJECT_SOURCE_DIR}/src/app/frame_pipeline.cpp)
target_include_directories(frame_pipeline_fault_test PRIVATE ${PROJECT_SOURCE_DIR}/src)
target_link_libraries(frame_pipeline_fault_test PRIVATE Threads::Threads)
# contact sheets past Cairo's 32767 px: an error, not a crash; split into pages (issue 14 item 10)
unfurl_test(contact_sheet_pages_test contact_sheet_pages_test.cpp unfurl_plot)
target_sources(contact_sheet_pages_test PRIVATE ${PROJECT_SOURCE_DIR}/src/app/contact_sheet.cpp)
target_include_directories(contact_sheet_pages_test PRIVATE ${PROJECT_SOURCE_DIR}/src)
target_link_libraries(contact_sheet_pages_test PRIVATE PkgConfig::CAIRO)
# faults mid-render: a camera failing on the GL thread (exit 2, its line), a view that draws nothing
unfurl_test(render_faults_gl_test render_faults_gl_test.cpp)
add_dependencies(render_faults_gl_test unfurl)
# the manifest's msaa is the samples the frames have, not the number asked for
unfurl_test(manifest_msaa_gl_test manifest_msaa_gl_test.cpp unfurl_output)
add_dependencies(manifest_msaa_gl_test unfurl)
