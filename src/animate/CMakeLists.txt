# animate: binds the mechanism's body poses to the parts' meshes and composes draw lists.
add_library(unfurl_animate STATIC antenna_animation.cpp camera_path.cpp colormap.cpp materials.cpp reflector_binding.cpp rope_mesh.cpp spring_twist.cpp)
target_link_libraries(unfurl_animate PUBLIC unfurl_core unfurl_mechanism unfurl_assets unfurl_reflector)
