# mechanism: kinematics, Eigen only (no GL, no assimp, no files).
add_library(unfurl_mechanism STATIC drive.cpp six_bar.cpp six_bar_statics.cpp antenna_layout.cpp)
target_link_libraries(unfurl_mechanism PUBLIC unfurl_core Eigen3::Eigen)
target_sources(unfurl_mechanism PRIVATE rope_pulley.cpp)
# general constraint solver (docs/constraint-solver.md) and the six-bar expressed in it
target_sources(unfurl_mechanism PRIVATE kinematic_model.cpp constraint_equations.cpp kinematic_solver.cpp
               kinematic_ring_example.cpp six_bar_model.cpp)
target_sources(unfurl_mechanism PRIVATE seven_bar_ring.cpp)
target_sources(unfurl_mechanism PRIVATE torsion_release.cpp)
