# mechanism: kinematics, Eigen only (no GL, no assimp, no files).
add_library(unfurl_mechanism STATIC six_bar.cpp six_bar_statics.cpp antenna_layout.cpp)
target_link_libraries(unfurl_mechanism PUBLIC unfurl_core Eigen3::Eigen)
target_sources(unfurl_mechanism PRIVATE rope_pulley.cpp)
