# Benchmarks (Google Benchmark, not tests): six-bar closed form and general solver, seven-bar ring double.
add_executable(mechanism_bench mechanism_bench.cpp)
target_link_libraries(mechanism_bench PRIVATE unfurl_mechanism benchmark::benchmark)
