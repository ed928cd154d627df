# Tests mirror src/: tests/<stage>/<file>_test.cpp tests src/<stage>/<file>.cpp.
# Tests that need a GL context are named *_gl_test and labelled `gl`.
include(GoogleTest)

# unfurl_test(<name> <source> <libraries...>): one GoogleTest executable, registered with ctest.
function(unfurl_test name source)
  add_executable(${name} ${source})
  target_link_libraries(${name} PRIVATE ${ARGN} GTest::gtest GTest::gtest_main)
  target_include_directories(${name} PRIVATE ${PROJECT_SOURCE_DIR}/tests)
  target_compile_definitions(${name} PRIVATE
    UNFURL_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
    UNFURL_BINARY_DIR="${PROJECT_BINARY_DIR}")
  set(labels "")
  if(name MATCHES "_gl_test$")
    set(labels gl)
  endif()
  gtest_discover_tests(${name} WORKING_DIRECTORY ${PROJECT_BINARY_DIR}
                       PROPERTIES LABELS "${labels}" DISCOVERY_TIMEOUT 60)
endfunction()

foreach(stage core scene mechanism reflector assets animate render image plot output app)
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${stage}/CMakeLists.txt)
    add_subdirectory(${stage})
  endif()
endforeach()
# the golden suite: every scene's figures against tests/golden/<scene>/ (tests/golden/README.md)
add_subdirectory(golden)
# the scene parser under libFuzzer, built with clang++ by the test itself (tests/fuzz/README.md)
add_subdirectory(fuzz)
# every crash and hang reproducer of issue 14 (tools/repro/*.sh) ends in exit 0, 2 or 3 within 60 s
# under `ulimit -v 8000000`; they need the program and none of the test binaries
add_test(NAME hostile_reproducers
         COMMAND bash ${PROJECT_SOURCE_DIR}/tools/hostile-reproducers.sh $<TARGET_FILE:unfurl> ${PROJECT_BINARY_DIR}/test_scratch/hostile_reproducers)
set_tests_properties(hostile_reproducers PROPERTIES TIMEOUT 900)
