# assets: mesh import/export through assimp and the thesis's parametric parts.
add_library(unfurl_assets STATIC
  mesh_builder.cpp
  mesh_cache.cpp
  mesh_import_boundary.cpp
  mesh_io.cpp
  mesh_normals.cpp
  mesh_precheck.cpp
  outline.cpp
  thesis_parts.cpp)
target_link_libraries(unfurl_assets PUBLIC unfurl_core PRIVATE assimp::assimp)
target_sources(unfurl_assets PRIVATE mass_properties.cpp)
