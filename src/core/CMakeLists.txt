add_library(unfurl_core STATIC error.cpp suggest.cpp warning.cpp)
target_include_directories(unfurl_core PUBLIC ${PROJECT_SOURCE_DIR}/src)
target_link_libraries(unfurl_core PUBLIC Eigen3::Eigen)
