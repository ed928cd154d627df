# The golden suite (README.md here): every figure `render` writes for every scene of scenes/
# (figures/{stowed,half,deployed}_<view>.png and each [[figure]]) against tests/golden/<scene>/,
# in one `render --compare` a scene. A failure leaves the rendered figures, the diff pictures and
# the report in build/golden_suite/<scene>/ (figures/, compare/index.html), never in the source.
#
# Size 360x200: 200 px tall is the least that keeps the labels, legend, caption and scale bar
# (plot/overlay.h, kMinLabelledHeightPx), so the overlays are tested too, and 16:9-ish at 72,000
# pixels keeps a reference near 20-60 KB (written at zlib level 9). --frames 0:1 draws frame 0
# only (the stowed figure reuses it), the other figures and the plots, and no video.
set(UNFURL_GOLDEN_RENDER --size 360x200 --frames 0:1 --video none --quiet)
# Tolerances (docs/diff.md): --fail 0.1 lets a channel move by up to 25 of 255 levels, what a
# different Mesa/LLVM/CPU does to an anti-aliased edge or a glyph's coverage (llvmpipe rounds its
# MSAA resolve and blending per build); --fail-percent 0.3 lets 216 of the 72,000 pixels go past
# that, about one edge pixel in four of a figure's silhouettes. A rocker 10 mm longer moves every
# rib by tens of pixels (thousands fail: golden_gl_test), a renderer update moves no edge by more
# than a pixel. No --hard-fail: an edge moved by one pixel changes that pixel completely.
set(UNFURL_GOLDEN_TOLERANCE --fail 0.1 --fail-percent 0.3)

file(GLOB golden_scenes CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/scenes/*.toml)
set(update_commands "")
foreach(scene_file ${golden_scenes})
  get_filename_component(scene ${scene_file} NAME_WE)
  add_test(NAME GoldenSuite.${scene}
           COMMAND unfurl render ${scene_file} --out ${PROJECT_BINARY_DIR}/golden_suite/${scene}
                   ${UNFURL_GOLDEN_RENDER} --compare ${CMAKE_CURRENT_SOURCE_DIR}/${scene} ${UNFURL_GOLDEN_TOLERANCE})
  set_tests_properties(GoldenSuite.${scene} PROPERTIES LABELS gl)
  list(APPEND update_commands
       COMMAND unfurl render ${scene_file} --out ${PROJECT_BINARY_DIR}/golden_suite/${scene}
               ${UNFURL_GOLDEN_RENDER} --compare ${CMAKE_CURRENT_SOURCE_DIR}/${scene} ${UNFURL_GOLDEN_TOLERANCE}
               --update-golden)
endforeach()
# `cmake --build build --target update-golden`: rewrites the references that fail (or are missing)
# and removes those of figures no scene draws any more; look at build/golden_suite/*/compare first
add_custom_target(update-golden ${update_commands} DEPENDS unfurl WORKING_DIRECTORY ${PROJECT_SOURCE_DIR}
                  COMMENT "unfurl render --compare tests/golden/<scene> --update-golden, every scene" VERBATIM)
