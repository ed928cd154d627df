# Benchmarks, not tests. render_raw_bench: the raw llvmpipe limit of `unfurl render` (draw and
# read-back alone), for bench/render_benchmark.sh.
add_executable(render_raw_bench render_raw_bench.cpp)
target_link_libraries(render_raw_bench PRIVATE unfurl_scene unfurl_animate unfurl_render)

# Google Benchmark, where it is installed: six-bar closed form and general solver, seven-bar ring double.
if(benchmark_FOUND)
  add_executable(mechanism_bench mechanism_bench.cpp)
  target_link_libraries(mechanism_bench PRIVATE unfurl_mechanism benchmark::benchmark)
endif()
