# One flight: the scenario struct, the closed loop (truth, IMU, FDI, navigation, guidance,
# autopilot tick by tick), the runner that streams a run directory, the orbit report, and the
# FDI monitor with its scoring against the injected faults.
add_library(rocketsim_flight STATIC
  closed_loop.cpp
  runner.cpp
  orbit_report.cpp
  fdi_loop.cpp
  fdi_table.cpp
  fdi_scorer.cpp
  fdi_monitor.cpp)
target_include_directories(rocketsim_flight PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(rocketsim_flight PUBLIC rocketsim_dynamics rocketsim_gnc rocketsim_output
                      rocketsim_sensors rocketsim_fdi)
target_link_libraries(rocketsim_flight PRIVATE Boost::boost)
