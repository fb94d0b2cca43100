# Throughput of the shipped fdi_rates Monte Carlo campaign, 1 and 2 worker threads.
add_executable(bench_campaign bench_campaign.cpp)
target_link_libraries(bench_campaign PRIVATE rocketsim_montecarlo benchmark::benchmark)
