# One flight: the scenario struct, the closed loop (truth, IMU, FDI, navigation, guidance,
# autopilot tick by tick), the runner that streams a run directory (its tables, its recorder),
# the flight report (summary.json and the digest), the orbit report, and per FDI channel the
# in-loop FDI, its record and the scorer that compares it with the injected faults.
add_library(rocketsim_flight STATIC
  closed_loop.cpp
  runner.cpp
  orbit_report.cpp
  run_tables.cpp
  run_recorder.cpp
  flight_report.cpp
  fdi_loop.cpp
  fdi_table.cpp
  fdi_scorer.cpp
  alarm_level.cpp
  fdi_monitor.cpp)
target_include_directories(rocketsim_flight PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(rocketsim_flight PUBLIC rocketsim_dynamics rocketsim_gnc rocketsim_output
                      rocketsim_sensors rocketsim_fdi)
target_link_libraries(rocketsim_flight PRIVATE Boost::boost fmt::fmt)
