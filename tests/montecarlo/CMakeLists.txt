# Monte Carlo building blocks: statistics, parallel executor, runs.csv resume support.
rocketsim_test(test_montecarlo
  SOURCES test_stats.cpp test_executor.cpp test_runs_file.cpp
  LIBS rocketsim_montecarlo)
