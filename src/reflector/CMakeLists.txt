# reflector: the knit-mesh gores between the ribs and their surface accuracy, Eigen only (no GL,
# no assimp, no files). Derivations: docs/surface-accuracy.md.
add_library(unfurl_reflector STATIC
  paraboloid.cpp
  gore_surface.cpp
  flat_gore_accuracy.cpp
  ruze.cpp
  surface_accuracy.cpp
  bound_gore.cpp)
target_link_libraries(unfurl_reflector PUBLIC unfurl_core Eigen3::Eigen)
