# The scene stage: TOML scene file -> SceneDesc (plain data with source locations).
add_library(unfurl_scene STATIC scene_parser.cpp)
target_link_libraries(unfurl_scene PUBLIC unfurl_core PRIVATE tomlplusplus::tomlplusplus)
