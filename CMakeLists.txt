# unfurl: renders deployable prime-focus antennas in motion, headless, deterministically.
cmake_minimum_required(VERSION 3.22)
project(unfurl VERSION 0.1.0 LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "" FORCE)
endif()
set(CMAKE_RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR})

# every target in the project compiles warning-clean
add_compile_options(-Wall -Wextra -Wpedantic -Wshadow -Wnon-virtual-dtor -Wold-style-cast
                    -Wcast-align -Wunused -Woverloaded-virtual)

find_package(Eigen3 3.4 REQUIRED NO_MODULE)
find_package(assimp 5.2 REQUIRED)
find_package(PNG REQUIRED)
find_package(tomlplusplus 3 REQUIRED)
find_package(PkgConfig REQUIRED)
# OSMesa and EGL: headers only at build time; the libraries are opened at run time (src/render)
pkg_check_modules(OSMESA REQUIRED osmesa)
pkg_check_modules(EGL REQUIRED egl)
pkg_check_modules(CAIRO REQUIRED IMPORTED_TARGET cairo)
pkg_check_modules(FONTCONFIG REQUIRED IMPORTED_TARGET fontconfig)

add_subdirectory(src)

include(CTest)
if(BUILD_TESTING)
  find_package(GTest REQUIRED)
  add_subdirectory(tests)
endif()

# benchmarks: the rendering benchmark's raw limit always, the Google Benchmark ones where it is installed
find_package(benchmark QUIET)
add_subdirectory(bench)
