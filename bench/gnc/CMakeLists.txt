# One strapdown navigation update and one onboard-model tick.
add_executable(bench_gnc bench_gnc.cpp)
target_link_libraries(bench_gnc PRIVATE rocketsim_scenarios benchmark::benchmark)
