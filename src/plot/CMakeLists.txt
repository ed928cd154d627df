# plot: line plots and linkage diagrams drawn with Cairo (PNG, SVG) and their data as CSV. Knows numbers, no mechanism.
add_library(unfurl_plot STATIC plot.cpp nice_ticks.cpp cairo_check.cpp cairo_text.cpp overlay.cpp diagram.cpp)
target_link_libraries(unfurl_plot PUBLIC unfurl_core PRIVATE PkgConfig::CAIRO PkgConfig::FONTCONFIG)
