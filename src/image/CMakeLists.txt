# image: PNG encode/decode (libpng) and image comparison. Knows pixels, nothing of GL or scenes.
add_library(unfurl_image STATIC png.cpp diff.cpp)
target_link_libraries(unfurl_image PUBLIC unfurl_core PRIVATE PNG::PNG)
