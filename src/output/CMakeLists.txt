# output: files that appear only when complete, and the manifest of what was written.
add_library(unfurl_output STATIC file_writer.cpp folder_lock.cpp sha256.cpp video.cpp progress.cpp)
target_link_libraries(unfurl_output PUBLIC unfurl_core)
