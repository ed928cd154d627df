# app: the unfurl program. The only stage that sees every other, and the only one that catches.
find_package(Threads REQUIRED)
add_executable(unfurl main.cpp blank_view.cpp cli.cpp commands.cpp composite.cpp contact_sheet.cpp exit_code.cpp frame_pipeline.cpp plot_files.cpp render_resume.cpp scene_sampling.cpp)
target_link_libraries(unfurl PRIVATE unfurl_scene unfurl_animate unfurl_render unfurl_image unfurl_output unfurl_assets unfurl_plot
                             PkgConfig::CAIRO Threads::Threads)
target_compile_definitions(unfurl PRIVATE UNFURL_VERSION="${PROJECT_VERSION}"
                                          UNFURL_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
# unfurl diff, its report and JSON, and render --compare's golden suites (docs/diff.md)
target_sources(unfurl PRIVATE diff_command.cpp diff_report.cpp golden.cpp)
