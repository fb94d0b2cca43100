# Plot tooling (plots/plot_run.py): synthetic run directories -> PNGs.
# Needs Debian's /usr/bin/python3 with python3-matplotlib.
add_test(NAME PlotRun COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/test_plot_run.py)
set_tests_properties(PlotRun PROPERTIES ENVIRONMENT "ROCKETSIM_BINARY=$<TARGET_FILE:rocketsim>")

# plots/compare_runs.py and `rocketsim compare` (the binary's checks run when
# ROCKETSIM_BINARY is set, as here).
add_test(NAME CompareRuns COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/test_compare_runs.py)
set_tests_properties(CompareRuns PROPERTIES ENVIRONMENT "ROCKETSIM_BINARY=$<TARGET_FILE:rocketsim>")

# plots/plot_montecarlo.py: synthetic Monte Carlo runs.csv with known rates -> PNGs
# and the per-configuration table.
add_test(NAME PlotMonteCarlo COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/test_plot_montecarlo.py)
set_tests_properties(PlotMonteCarlo PROPERTIES ENVIRONMENT "ROCKETSIM_BINARY=$<TARGET_FILE:rocketsim>")
