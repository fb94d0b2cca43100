rocketsim_test(test_closed_loop
  SOURCES ${CMAKE_CURRENT_SOURCE_DIR}/test_closed_loop.cpp ${CMAKE_CURRENT_SOURCE_DIR}/test_inject_fault.cpp
    ${CMAKE_CURRENT_SOURCE_DIR}/test_fdi_columns.cpp
  LIBS rocketsim_scenarios rocketsim_flight)
rocketsim_test(test_allocations
  SOURCES ${CMAKE_CURRENT_SOURCE_DIR}/test_allocations.cpp
  LIBS rocketsim_scenarios rocketsim_flight rocketsim_alloc_counter)
rocketsim_test(test_run_outputs
  SOURCES ${CMAKE_CURRENT_SOURCE_DIR}/test_run_outputs.cpp ${PROJECT_SOURCE_DIR}/tests/dynamics/nesc_csv.cpp
  LIBS rocketsim_scenarios rocketsim_flight)
rocketsim_test(test_orbit_insertion
  SOURCES ${CMAKE_CURRENT_SOURCE_DIR}/test_orbit_insertion.cpp
  LIBS rocketsim_scenarios rocketsim_flight)
rocketsim_test(test_alarm_level
  SOURCES ${CMAKE_CURRENT_SOURCE_DIR}/test_alarm_level.cpp
  LIBS rocketsim_flight)
rocketsim_test(test_orbit_status
  SOURCES ${CMAKE_CURRENT_SOURCE_DIR}/test_orbit_status.cpp
  LIBS rocketsim_scenarios rocketsim_flight)
rocketsim_test(test_analytic_redundancy
  SOURCES ${CMAKE_CURRENT_SOURCE_DIR}/test_analytic_redundancy.cpp ${PROJECT_SOURCE_DIR}/tests/dynamics/nesc_csv.cpp
  LIBS rocketsim_scenarios rocketsim_flight)
