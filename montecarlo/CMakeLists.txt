# Generic Monte Carlo building blocks: statistics (binomial intervals, percentiles, histograms,
# ROC), a deterministic parallel executor and resume support for a streamed runs.csv.
add_library(rocketsim_montecarlo STATIC
  stats.cpp
  executor.cpp
  runs_file.cpp)
target_include_directories(rocketsim_montecarlo PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(rocketsim_montecarlo PRIVATE Boost::headers)
