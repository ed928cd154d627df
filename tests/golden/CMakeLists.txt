# The golden suite (README.md here): every figure `render` writes for every scene of scenes/
# (figures/{stowed,half,deployed}_<view>.png and each [[figure]]) against tests/golden/<scene>/,
# in one `render --compare` a scene. A failure leaves the rendered figures, the diff pictures and
# the report in build/golden_suite/<scene>/ (figures/, compare/index.html), never in the source.
#
# Size 360x200: 200 px tall is the least that keeps the labels, legend, caption and scale bar
# (plot/overlay.h, kMinLabelledHeightPx), so the overlays are tested too, and 16:9-ish at 72,000
# pixels keeps a reference at 10-45 KB (about 1.1 MB for the five scenes). --frames 0:1 draws frame 0
# only (the stowed figure reuses it), the other figures and the plots, and no video.
set(UNFURL_GOLDEN_RENDER --size 360x200 --frames 0:1 --video none --quiet)
# Tolerances (docs/diff.md): --fail 0.1 lets a channel move by up to 25 of 255 levels, what a
# different Mesa/LLVM/CPU does to an anti-aliased edge or a glyph's coverage (llvmpipe rounds its
# MSAA resolve and blending per build); --fail-percent 0.3 lets 216 of the 72,000 pixels go past
# that, edge pixels that flip by a coverage sample. Measured on six_bar:
# turning anti-aliasing off altogether (--msaa 1) fails 1.9-2.5 % of the pixels of each figure, a
# rocker 1 mm longer 2.5-6.1 %, 10 mm longer 5-12 % (golden_gl_test) - all well past 0.3 %, while a
# renderer update that moves edges by a level or a sample stays far below it. No --hard-fail: an
# edge moved by one pixel changes that pixel completely, so any value would act as --fail 0.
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
